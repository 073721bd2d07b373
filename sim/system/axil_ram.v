// On-chip RAM behind an AXI4-Lite slave port, for the AXI4-Lite system (system_axil_top.v):
// code, data, stack and the job, loaded by $readmemh from the +firmware=FILE and +job=FILE
// plusargs (hex files of 32-bit words). One transaction per direction at a time: a read is
// answered the clock after its address is taken; a write is taken when its address and data
// are both valid (a slave may wait for both) and answered the next clock. Always OKAY:
// the decoder in front of it sends only addresses inside it.
`include "system.vh"

module axil_ram #(
    parameter [31:0] BASE = 32'h0000_0000,
    parameter integer BYTES = 262144
) (
    input  wire        clk,
    input  wire        rst,
    input  wire [31:0] s_axil_awaddr,
    input  wire        s_axil_awvalid,
    output wire        s_axil_awready,
    input  wire [31:0] s_axil_wdata,
    input  wire [3:0]  s_axil_wstrb,
    input  wire        s_axil_wvalid,
    output wire        s_axil_wready,
    output wire [1:0]  s_axil_bresp,
    output reg         s_axil_bvalid,
    input  wire        s_axil_bready,
    input  wire [31:0] s_axil_araddr,
    input  wire        s_axil_arvalid,
    output wire        s_axil_arready,
    output reg  [31:0] s_axil_rdata,
    output wire [1:0]  s_axil_rresp,
    output reg         s_axil_rvalid,
    input  wire        s_axil_rready
);
    localparam integer WORDS = BYTES / 4;
    reg [31:0] mem [0:WORDS-1];
    `SYSTEM_RAM_IMAGE(mem, WORDS)

    assign s_axil_arready = !s_axil_rvalid;
    assign s_axil_awready = s_axil_awvalid && s_axil_wvalid && !s_axil_bvalid;
    assign s_axil_wready = s_axil_awready;
    assign s_axil_bresp = 2'b00;
    assign s_axil_rresp = 2'b00;
    wire [31:0] ri = (s_axil_araddr - BASE) >> 2;
    wire [31:0] wi = (s_axil_awaddr - BASE) >> 2;

    always @(posedge clk) begin
        if (rst) begin
            s_axil_rvalid <= 1'b0;
            s_axil_bvalid <= 1'b0;
        end else begin
            if (s_axil_rvalid && s_axil_rready) s_axil_rvalid <= 1'b0;
            if (s_axil_arvalid && s_axil_arready) begin
                s_axil_rdata <= mem[ri];
                s_axil_rvalid <= 1'b1;
            end
            if (s_axil_bvalid && s_axil_bready) s_axil_bvalid <= 1'b0;
            if (s_axil_awready) begin
                if (s_axil_wstrb[0]) mem[wi][7:0] <= s_axil_wdata[7:0];
                if (s_axil_wstrb[1]) mem[wi][15:8] <= s_axil_wdata[15:8];
                if (s_axil_wstrb[2]) mem[wi][23:16] <= s_axil_wdata[23:16];
                if (s_axil_wstrb[3]) mem[wi][31:24] <= s_axil_wdata[31:24];
                s_axil_bvalid <= 1'b1;
            end
        end
    end
endmodule
