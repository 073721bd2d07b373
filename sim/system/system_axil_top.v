// The AXI4-Lite variant of system_top.v (make system's "axil" bus): picorv32_axi, the CPU with
// its AXI4-Lite master, and through axil_decoder.v the RAM (axil_ram.v), the co-processor's
// AXI4-Lite wrapper ikcordic_axil (gen/verilog) and the result port; one clock. Same memory
// map, interrupt wiring and CPU configuration as system_top.v, and the same ports, so that
// the testbench (harness.cpp, built with --prefix Vsystem_top) serves both:
//   ikc_valid/ikc_ready    the CPU's side of a co-processor access: its address (or data)
//                          valid at the wrapper's port, and the response taken
//   ikc_cs ... ikc_gdb_r   the paper's bus inside ikcordic_axil, between its bridge and the
//   ikc_done, ikc_err      co-processor, and the End/Err lines (hierarchical references: the
//                          wrapper has no such pins), checked by the same host-bus rules
//   bridge_misuse          an error response (SLVERR) on the CPU's bus, sticky: PicoRV32
//                          ignores bresp/rresp, so the testbench stops on it
//   fault, fault_addr      an unmapped address (the decoder's DECERR), or a result-port
//                          access that is not a word store
// Register a at IKC_BASE + 4 a (ikcordic_axil: byte address = word address x 4).
`include "system.vh"

module system_axil_top #(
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
    parameter integer IKC_WIDE_BASE = 512,  // unused: the wrapper's bridge has its own
    parameter integer WAIT_STATES = 3,      // unused: the wrapper's timing is its own
    parameter integer COPROC = 1            // unused: always with the co-processor
) (
    input  wire        clk,
    input  wire        rst,
    output wire        result_valid,
    output wire [1:0]  result_reg,
    output wire [31:0] result_data,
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
    output reg         bridge_misuse,
    output reg         fault,
    output reg  [31:0] fault_addr,
    output wire        trap
);
    localparam [31:0] IKC_SPAN = 32'd4 << IKC_ADDR_BITS;    // a register per word
    localparam [31:0] RESULT_SPAN = 32'd12;     // data, mark, exit
    localparam integer N = 3;                   // 0 RAM, 1 co-processor, 2 result port

    wire [31:0] awaddr, wdata, araddr, rdata;
    wire [2:0]  awprot, arprot;
    wire [3:0]  wstrb;
    wire        awvalid, awready, wvalid, wready, bvalid, bready, arvalid, arready;
    wire        rvalid, rready;
    wire [1:0]  bresp, rresp;

    picorv32_axi #(`SYSTEM_CPU_CONFIG) cpu (
        .clk(clk), .resetn(!rst), .trap(trap),
        .mem_axi_awvalid(awvalid), .mem_axi_awready(awready), .mem_axi_awaddr(awaddr),
        .mem_axi_awprot(awprot),
        .mem_axi_wvalid(wvalid), .mem_axi_wready(wready), .mem_axi_wdata(wdata),
        .mem_axi_wstrb(wstrb),
        .mem_axi_bvalid(bvalid), .mem_axi_bready(bready),
        .mem_axi_arvalid(arvalid), .mem_axi_arready(arready), .mem_axi_araddr(araddr),
        .mem_axi_arprot(arprot),
        .mem_axi_rvalid(rvalid), .mem_axi_rready(rready), .mem_axi_rdata(rdata),
        .pcpi_valid(), .pcpi_insn(), .pcpi_rs1(), .pcpi_rs2(),
        .pcpi_wr(1'b0), .pcpi_rd(32'd0), .pcpi_wait(1'b0), .pcpi_ready(1'b0),
        .irq({31'd0, ikc_irq} << IKC_IRQ), .eoi(), .trace_valid(), .trace_data()
    );

    wire [32*N-1:0] s_awaddr, s_wdata, s_araddr, s_rdata;
    wire [3*N-1:0]  s_awprot, s_arprot;
    wire [4*N-1:0]  s_wstrb;
    wire [2*N-1:0]  s_bresp, s_rresp;
    wire [N-1:0]    s_awvalid, s_awready, s_wvalid, s_wready, s_bvalid, s_bready;
    wire [N-1:0]    s_arvalid, s_arready, s_rvalid, s_rready;
    wire            unmapped;
    wire [31:0]     unmapped_addr;
    axil_decoder #(
        .N(N), .BASES({RESULT_BASE, IKC_BASE, RAM_BASE}),
        .SPANS({RESULT_SPAN, IKC_SPAN, RAM_BYTES[31:0]})
    ) decoder (
        .clk(clk), .rst(rst),
        .m_awaddr(awaddr), .m_awprot(awprot), .m_awvalid(awvalid), .m_awready(awready),
        .m_wdata(wdata), .m_wstrb(wstrb), .m_wvalid(wvalid), .m_wready(wready),
        .m_bresp(bresp), .m_bvalid(bvalid), .m_bready(bready),
        .m_araddr(araddr), .m_arprot(arprot), .m_arvalid(arvalid), .m_arready(arready),
        .m_rdata(rdata), .m_rresp(rresp), .m_rvalid(rvalid), .m_rready(rready),
        .s_awaddr(s_awaddr), .s_awprot(s_awprot), .s_awvalid(s_awvalid),
        .s_awready(s_awready), .s_wdata(s_wdata), .s_wstrb(s_wstrb), .s_wvalid(s_wvalid),
        .s_wready(s_wready), .s_bresp(s_bresp), .s_bvalid(s_bvalid), .s_bready(s_bready),
        .s_araddr(s_araddr), .s_arprot(s_arprot), .s_arvalid(s_arvalid),
        .s_arready(s_arready), .s_rdata(s_rdata), .s_rresp(s_rresp), .s_rvalid(s_rvalid),
        .s_rready(s_rready), .unmapped(unmapped), .unmapped_addr(unmapped_addr)
    );

    axil_ram #(.BASE(RAM_BASE), .BYTES(RAM_BYTES)) ram (
        .clk(clk), .rst(rst),
        .s_axil_awaddr(s_awaddr[0 +: 32]), .s_axil_awvalid(s_awvalid[0]),
        .s_axil_awready(s_awready[0]), .s_axil_wdata(s_wdata[0 +: 32]),
        .s_axil_wstrb(s_wstrb[0 +: 4]), .s_axil_wvalid(s_wvalid[0]),
        .s_axil_wready(s_wready[0]), .s_axil_bresp(s_bresp[0 +: 2]),
        .s_axil_bvalid(s_bvalid[0]), .s_axil_bready(s_bready[0]),
        .s_axil_araddr(s_araddr[0 +: 32]), .s_axil_arvalid(s_arvalid[0]),
        .s_axil_arready(s_arready[0]), .s_axil_rdata(s_rdata[0 +: 32]),
        .s_axil_rresp(s_rresp[0 +: 2]), .s_axil_rvalid(s_rvalid[0]),
        .s_axil_rready(s_rready[0])
    );

    // The co-processor: the wrapper takes the register's word address from bits 10:2.
    wire [31:0] ikc_awaddr = s_awaddr[32 +: 32] - IKC_BASE;
    wire [31:0] ikc_araddr = s_araddr[32 +: 32] - IKC_BASE;
    ikcordic_axil coproc (
        .clk(clk), .rst(rst),
        .s_axil_awaddr(ikc_awaddr[IKC_ADDR_BITS+1:0]), .s_axil_awprot(s_awprot[3 +: 3]),
        .s_axil_awvalid(s_awvalid[1]), .s_axil_awready(s_awready[1]),
        .s_axil_wdata(s_wdata[32 +: 32]), .s_axil_wstrb(s_wstrb[4 +: 4]),
        .s_axil_wvalid(s_wvalid[1]), .s_axil_wready(s_wready[1]),
        .s_axil_bresp(s_bresp[2 +: 2]), .s_axil_bvalid(s_bvalid[1]),
        .s_axil_bready(s_bready[1]),
        .s_axil_araddr(ikc_araddr[IKC_ADDR_BITS+1:0]), .s_axil_arprot(s_arprot[3 +: 3]),
        .s_axil_arvalid(s_arvalid[1]), .s_axil_arready(s_arready[1]),
        .s_axil_rdata(s_rdata[32 +: 32]), .s_axil_rresp(s_rresp[2 +: 2]),
        .s_axil_rvalid(s_rvalid[1]), .s_axil_rready(s_rready[1]),
        .irq(ikc_irq)
    );
    assign ikc_cs = coproc.cs;
    assign ikc_rd = coproc.rd;
    assign ikc_wr = coproc.wr;
    assign ikc_hold = coproc.hold;
    assign ikc_gab = coproc.gab;
    assign ikc_gdb_w = coproc.gdb_w;
    assign ikc_gdb_r = coproc.gdb_r;
    // End and Err as the CM drives them (the wrapper has no such ports, and Amaranth drops the
    // co-processor's unused done/err ports there: the local bus's status is what they show)
    assign ikc_done = coproc.coproc.local__status__done;
    assign ikc_err = coproc.coproc.local__status__err;

    // The CPU's side of a co-processor access: from its address (or data) at the port to
    // the response taken.
    reg ikc_open;
    wire ikc_response = (s_bvalid[1] && s_bready[1]) || (s_rvalid[1] && s_rready[1]);
    assign ikc_valid = s_awvalid[1] || s_wvalid[1] || s_arvalid[1] || ikc_open;
    assign ikc_ready = ikc_response;
    always @(posedge clk) begin
        if (rst) ikc_open <= 1'b0;
        else if (ikc_response) ikc_open <= 1'b0;
        else if (ikc_valid) ikc_open <= 1'b1;
    end

    // Result port: word stores, answered the next clock; anything else is a fault.
    reg         res_bvalid, res_rvalid;
    wire        res_write = s_awvalid[2] && s_wvalid[2] && !res_bvalid;
    assign s_awready[2] = res_write;
    assign s_wready[2] = res_write;
    assign s_bresp[2*2 +: 2] = 2'b00;
    assign s_bvalid[2] = res_bvalid;
    assign s_arready[2] = !res_rvalid;
    assign s_rdata[32*2 +: 32] = 32'd0;
    assign s_rresp[2*2 +: 2] = 2'b10;
    assign s_rvalid[2] = res_rvalid;
    assign result_valid = res_write && s_wstrb[4*2 +: 4] == 4'b1111;
    assign result_reg = s_awaddr[32*2 + 2 +: 2];
    assign result_data = s_wdata[32*2 +: 32];
    always @(posedge clk) begin
        if (rst) begin
            {res_bvalid, res_rvalid} <= 2'b00;
        end else begin
            if (res_write) res_bvalid <= 1'b1;
            else if (s_bready[2]) res_bvalid <= 1'b0;
            if (s_arvalid[2] && !res_rvalid) res_rvalid <= 1'b1;
            else if (s_rready[2]) res_rvalid <= 1'b0;
        end
    end

    always @(posedge clk) begin
        if (rst) begin
            fault <= 1'b0;
            fault_addr <= 32'd0;
            bridge_misuse <= 1'b0;
        end else begin
            if (!fault && unmapped) begin
                fault <= 1'b1;
                fault_addr <= unmapped_addr;
            end else if (!fault && ((res_write && s_wstrb[4*2 +: 4] != 4'b1111)
                                    || (s_arvalid[2] && !res_rvalid))) begin
                fault <= 1'b1;
                fault_addr <= res_write ? s_awaddr[32*2 +: 32] : s_araddr[32*2 +: 32];
            end
            if ((s_bvalid[1] && s_bready[1] && s_bresp[2 +: 2] != 2'b00)
                || (s_rvalid[1] && s_rready[1] && s_rresp[2 +: 2] != 2'b00))
                bridge_misuse <= 1'b1;
        end
    end
endmodule
