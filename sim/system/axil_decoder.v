// AXI4-Lite address decoder: one master, N slaves, slave k at BASE[k] .. BASE[k] + SPAN[k] - 1
// (32-bit fields of the packed BASES and SPANS, slave 0 in the low bits). One transaction
// per direction at a time, which is all an AXI4-Lite master such as picorv32_axi issues: a
// write opens when its address is valid (its data waits until then) and closes with its
// response; a read opens with its address and closes with its data. Addresses go to the
// slave as they are (not rebased), without a register stage: the decoder adds no clock.
// An address in no window is answered DECERR by the decoder itself, after the address (and,
// for a write, the data) has been taken, and raises `unmapped` (sticky) with the address in
// `unmapped_addr` for the testbench.
module axil_decoder #(
    parameter integer N = 3,
    parameter [32*N-1:0] BASES = 0,
    parameter [32*N-1:0] SPANS = 0
) (
    input  wire            clk,
    input  wire            rst,
    // master
    input  wire [31:0]     m_awaddr,
    input  wire [2:0]      m_awprot,
    input  wire            m_awvalid,
    output wire            m_awready,
    input  wire [31:0]     m_wdata,
    input  wire [3:0]      m_wstrb,
    input  wire            m_wvalid,
    output wire            m_wready,
    output wire [1:0]      m_bresp,
    output wire            m_bvalid,
    input  wire            m_bready,
    input  wire [31:0]     m_araddr,
    input  wire [2:0]      m_arprot,
    input  wire            m_arvalid,
    output wire            m_arready,
    output wire [31:0]     m_rdata,
    output wire [1:0]      m_rresp,
    output wire            m_rvalid,
    input  wire            m_rready,
    // slaves: field k of each packed bus is slave k's
    output wire [32*N-1:0] s_awaddr,
    output wire [3*N-1:0]  s_awprot,
    output wire [N-1:0]    s_awvalid,
    input  wire [N-1:0]    s_awready,
    output wire [32*N-1:0] s_wdata,
    output wire [4*N-1:0]  s_wstrb,
    output wire [N-1:0]    s_wvalid,
    input  wire [N-1:0]    s_wready,
    input  wire [2*N-1:0]  s_bresp,
    input  wire [N-1:0]    s_bvalid,
    output wire [N-1:0]    s_bready,
    output wire [32*N-1:0] s_araddr,
    output wire [3*N-1:0]  s_arprot,
    output wire [N-1:0]    s_arvalid,
    input  wire [N-1:0]    s_arready,
    input  wire [32*N-1:0] s_rdata,
    input  wire [2*N-1:0]  s_rresp,
    input  wire [N-1:0]    s_rvalid,
    output wire [N-1:0]    s_rready,
    output reg             unmapped,
    output reg  [31:0]     unmapped_addr
);
    localparam integer NONE = N;          // the decoder's own DECERR responder
    localparam [1:0] DECERR = 2'b11;

    function integer decode(input [31:0] addr);
        integer k;
        begin
            decode = NONE;
            for (k = N - 1; k >= 0; k = k - 1)
                if (addr - BASES[32*k +: 32] < SPANS[32*k +: 32]) decode = k;
        end
    endfunction

    // -- write: address, data, response ---------------------------------------------------
    reg         w_open, aw_done, w_done, w_err;
    reg  [7:0]  w_sel_q;
    wire        w_act = w_open || m_awvalid;
    wire [7:0]  w_sel = w_open ? w_sel_q : decode(m_awaddr);
    wire        w_none = w_sel == NONE;
    assign m_awready = w_act && !aw_done && (w_none || s_awready[w_sel % N]);
    assign m_wready = w_act && !w_done && (w_none || s_wready[w_sel % N]);
    assign m_bvalid = w_open && (w_none ? w_err : s_bvalid[w_sel % N]);
    assign m_bresp = w_none ? DECERR : s_bresp[2*(w_sel % N) +: 2];

    // -- read: address, data ------------------------------------------------------------------
    reg         r_open, ar_done, r_err;
    reg  [7:0]  r_sel_q;
    wire [7:0]  r_sel = r_open ? r_sel_q : decode(m_araddr);
    wire        r_none = r_sel == NONE;
    assign m_arready = (r_open || m_arvalid) && !ar_done && (r_none || s_arready[r_sel % N]);
    assign m_rvalid = r_open && (r_none ? r_err : s_rvalid[r_sel % N]);
    assign m_rdata = r_none ? 32'd0 : s_rdata[32*(r_sel % N) +: 32];
    assign m_rresp = r_none ? DECERR : s_rresp[2*(r_sel % N) +: 2];

    genvar k;
    generate
        for (k = 0; k < N; k = k + 1) begin : port
            assign s_awaddr[32*k +: 32] = m_awaddr;
            assign s_awprot[3*k +: 3] = m_awprot;
            assign s_awvalid[k] = m_awvalid && w_act && !aw_done && w_sel == k;
            assign s_wdata[32*k +: 32] = m_wdata;
            assign s_wstrb[4*k +: 4] = m_wstrb;
            assign s_wvalid[k] = m_wvalid && w_act && !w_done && w_sel == k;
            assign s_bready[k] = m_bready && w_open && w_sel == k;
            assign s_araddr[32*k +: 32] = m_araddr;
            assign s_arprot[3*k +: 3] = m_arprot;
            assign s_arvalid[k] = m_arvalid && !ar_done && r_sel == k;
            assign s_rready[k] = m_rready && r_open && r_sel == k;
        end
    endgenerate

    always @(posedge clk) begin
        if (rst) begin
            {w_open, aw_done, w_done, w_err, r_open, ar_done, r_err} <= 7'd0;
            w_sel_q <= NONE;
            r_sel_q <= NONE;
            unmapped <= 1'b0;
            unmapped_addr <= 32'd0;
        end else begin
            if (!w_open && m_awvalid) begin
                w_open <= 1'b1;
                w_sel_q <= w_sel;
            end
            if (m_awvalid && m_awready) aw_done <= 1'b1;
            if (m_wvalid && m_wready) w_done <= 1'b1;
            if (w_open && w_none && aw_done && w_done && !w_err) w_err <= 1'b1;
            if (m_bvalid && m_bready) {w_open, aw_done, w_done, w_err} <= 4'd0;

            if (!r_open && m_arvalid) begin
                r_open <= 1'b1;
                r_sel_q <= r_sel;
            end
            if (m_arvalid && m_arready) ar_done <= 1'b1;
            if (r_open && r_none && ar_done && !r_err) r_err <= 1'b1;
            if (m_rvalid && m_rready) {r_open, ar_done, r_err} <= 3'd0;

            if (!unmapped && m_awvalid && !w_open && w_none) begin
                unmapped <= 1'b1;
                unmapped_addr <= m_awaddr;
            end else if (!unmapped && m_arvalid && !r_open && r_none) begin
                unmapped <= 1'b1;
                unmapped_addr <= m_araddr;
            end
        end
    end
endmodule
