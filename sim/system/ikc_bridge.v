// PicoRV32 native memory interface -> the co-processor's host bus (GAB/GDB, cs/rd/wr, hold).
//
// One co-processor register per 32-bit word: CPU byte address base + 4 a is register a. A
// 16-bit register behind a 32-bit bus cannot sit at a 2-byte stride here, because PicoRV32
// puts only word addresses on its bus (mem_addr[1:0] = 0 for every load), so the halfword a
// load wants is not visible outside the CPU. Stores must cover the low halfword
// (every byte lane of the register's DATA_BITS; wstrb[1:0] = 2'b11 for 16 bits: sh or sw at
// base + 4 a); any other store is not passed on and sets
// `misuse` (sticky), which the testbench reports.
//
// From word WIDE_BASE on (the float windows), a 32-bit word is two native registers,
// WIDE_BASE + 2 (w - WIDE_BASE) (bits 15:0) and the next (31:16), as the AXI4-Lite and
// Wishbone wrappers' bridge has it (ikcordic.coproc.bridge): two native accesses, the low
// half first, with the strobe low for an edge between them; a store there must be a sw.
//
// Timing, as the paper's AT91M40800 with programmable wait states drives the bus (and as
// ikcordic.rtlsim.bus.HostBus does): the strobe is high for 1 + WAIT_STATES clock edges
// and until `hold` is seen low at an edge, then low for at least one edge before the next
// access; gab and gdb_w are stable while the strobe is high. A read's mem_ready comes one
// clock after the strobe drops, with gdb_r as it was at the strobe's last edge.
//
// Writes are posted (a one-access write buffer, as a CPU's bus interface commonly has): a
// store the bridge can pass on is answered the clock after it is taken, and its native
// access(es) run while the CPU goes on; the CPU waits only when it comes back to the bridge
// before they are done. Nothing is lost: the host bus sees the same accesses in the same
// order, and a store the bridge cannot pass on is refused (`misuse`) when it is taken
// (PicoRV32's native bus has no write error to report later). A read holds the CPU to its
// end.
module ikc_bridge #(
    parameter integer WAIT_STATES = 3,
    parameter integer ADDR_BITS = 9,
    parameter integer DATA_BITS = 16,     // below 32
    parameter integer WIDE_BASE = 512
) (
    input  wire                 clk,
    input  wire                 rst,
    // CPU side: `valid` is mem_valid qualified by the address decoder
    input  wire                 valid,
    input  wire [31:0]          addr,
    input  wire [31:0]          wdata,
    input  wire [3:0]           wstrb,
    output reg                  ready,
    output reg  [31:0]          rdata,
    // co-processor side
    output reg  [ADDR_BITS-1:0] gab,
    output reg  [DATA_BITS-1:0] gdb_w,
    input  wire [DATA_BITS-1:0] gdb_r,
    output reg                  cs,
    output reg                  rd,
    output reg                  wr,
    input  wire                 hold,
    output reg                  misuse
);
    localparam IDLE = 2'd0, STROBE = 2'd1, ACK = 2'd2, GAP = 2'd3;
    localparam integer LANES = (DATA_BITS + 7) / 8;     // byte lanes a store must cover
    reg [1:0] state;
    reg [7:0] edges;     // edges the strobe has been high for, less one
    reg wide, low;       // a float window's word; its low half under way
    reg writing;
    reg [15:0] low_data, high_data;
    wire [ADDR_BITS-1:0] word = addr[ADDR_BITS+1:2];
    wire is_wide = word >= WIDE_BASE;

    always @(posedge clk) begin
        if (rst) begin
            state <= IDLE;
            ready <= 1'b0;
            rdata <= 32'd0;
            gab <= {ADDR_BITS{1'b0}};
            gdb_w <= {DATA_BITS{1'b0}};
            {cs, rd, wr} <= 3'b000;
            edges <= 8'd0;
            misuse <= 1'b0;
            {wide, low, writing} <= 3'b000;
            low_data <= 16'd0;
            high_data <= 16'd0;
        end else begin
            ready <= 1'b0;
            case (state)
                IDLE:
                    if (valid) begin
                        if (wstrb != 4'b0000 && (is_wide ? wstrb != 4'b1111
                                                 : wstrb[LANES-1:0] != {LANES{1'b1}})) begin
                            misuse <= 1'b1;       // not a store of the register's lanes: dropped
                            ready <= 1'b1;
                            state <= ACK;
                        end else begin
                            gab <= is_wide ? WIDE_BASE + ((word - WIDE_BASE) << 1) : word;
                            gdb_w <= is_wide ? wdata[15:0] : wdata[DATA_BITS-1:0];
                            high_data <= wdata[31:16];
                            {wide, low} <= {is_wide, is_wide};
                            writing <= wstrb != 4'b0000;
                            ready <= wstrb != 4'b0000;      // posted
                            cs <= 1'b1;
                            rd <= wstrb == 4'b0000;
                            wr <= wstrb != 4'b0000;
                            edges <= 8'd0;
                            state <= STROBE;
                        end
                    end
                STROBE:
                    if (edges >= WAIT_STATES && !hold) begin
                        {cs, rd, wr} <= 3'b000;
                        if (low) begin    // the high half next, after an edge without strobe
                            low <= 1'b0;
                            low_data <= gdb_r[15:0];
                            state <= GAP;
                        end else begin
                            rdata <= wide ? {gdb_r[15:0], low_data}
                                          : {{(32-DATA_BITS){1'b0}}, gdb_r};
                            // a posted write was answered when it was taken
                            ready <= !writing;
                            state <= ACK;
                        end
                    end else if (edges != 8'hFF) begin
                        edges <= edges + 8'd1;
                    end
                GAP: begin
                    gab <= gab + 1'b1;
                    gdb_w <= {{(DATA_BITS-16){1'b0}}, high_data};
                    cs <= 1'b1;
                    rd <= !writing;
                    wr <= writing;
                    edges <= 8'd0;
                    state <= STROBE;
                end
                default:           // ACK: the CPU takes mem_ready and drops mem_valid (or,
                                   // after a posted write, the strobe's edge low)
                    state <= IDLE;
            endcase
        end
    end
endmodule
