"""`ikcordic_axil`: the co-processor behind an AXI4-Lite slave (ports in the verilog-axi
naming: ``s_axil_*``, ``clk``, ``rst`` synchronous and active high), plus ``irq``.

Byte address = register word address x 4 (the two low address bits are ignored); 32-bit
data packed by :mod:`ikcordic.coproc.bridge`; BRESP/RRESP SLVERR exactly for the accesses
that set STATUS.BUS_ERR (the register map's misuse rules, missing byte lanes included),
OKAY otherwise. AW and W are taken independently, in either order, each held until the write
is done; reads go on while a write waits for its other half and during a computation. With
both a read and a complete write waiting, they take turns. One access is in flight at a time:
a response waits for BREADY/RREADY before the next access starts. AWPROT/ARPROT are ignored.
"""

from __future__ import annotations

from amaranth.hdl import Mux, Signal
from amaranth.lib.wiring import In, Out

from ikcordic.coproc.bridge import DATA_WIDTH, LANES, BridgedCoprocessor

__all__ = ["IKAxiLite", "OKAY", "SLVERR"]

OKAY, SLVERR = 0b00, 0b10


class IKAxiLite(BridgedCoprocessor):
    def bus_ports(self, regmap):
        aw = regmap.addr_bits + 2          # byte address
        return {
            "s_axil_awaddr": In(aw), "s_axil_awprot": In(3), "s_axil_awvalid": In(1),
            "s_axil_awready": Out(1),
            "s_axil_wdata": In(DATA_WIDTH), "s_axil_wstrb": In(LANES), "s_axil_wvalid": In(1),
            "s_axil_wready": Out(1),
            "s_axil_bresp": Out(2), "s_axil_bvalid": Out(1), "s_axil_bready": In(1),
            "s_axil_araddr": In(aw), "s_axil_arprot": In(3), "s_axil_arvalid": In(1),
            "s_axil_arready": Out(1),
            "s_axil_rdata": Out(DATA_WIDTH), "s_axil_rresp": Out(2), "s_axil_rvalid": Out(1),
            "s_axil_rready": In(1),
        }

    def connect(self, m, bridge):
        req, resp = bridge.req, bridge.resp

        # The write's halves, each held from its handshake until the write is taken.
        aw_full, aw_addr = Signal(name="aw_full"), Signal(self.regmap.addr_bits, name="aw_addr")
        w_full = Signal(name="w_full")
        w_data, w_strb = Signal(DATA_WIDTH, name="w_data"), Signal(LANES, name="w_strb")
        m.d.comb += [self.s_axil_awready.eq(~aw_full), self.s_axil_wready.eq(~w_full)]
        with m.If(self.s_axil_awvalid & ~aw_full):
            m.d.sync += [aw_full.eq(1), aw_addr.eq(self.s_axil_awaddr[2:])]
        with m.If(self.s_axil_wvalid & ~w_full):
            m.d.sync += [w_full.eq(1), w_data.eq(self.s_axil_wdata), w_strb.eq(self.s_axil_wstrb)]

        # Reads and complete writes take turns.
        write_waits = aw_full & w_full
        read_turn = Signal(name="read_turn")
        pick_read = Signal(name="pick_read")
        m.d.comb += [
            pick_read.eq(self.s_axil_arvalid & (~write_waits | read_turn)),
            req.valid.eq(write_waits | self.s_axil_arvalid),
            req.payload.write.eq(~pick_read),
            req.payload.addr.eq(Mux(pick_read, self.s_axil_araddr[2:], aw_addr)),
            req.payload.data.eq(w_data), req.payload.sel.eq(w_strb),
            self.s_axil_arready.eq(req.ready & pick_read),
        ]
        with m.If(req.valid & req.ready):
            m.d.sync += read_turn.eq(~pick_read)
            with m.If(~pick_read):
                m.d.sync += [aw_full.eq(0), w_full.eq(0)]

        resp_code = Mux(resp.payload.error, SLVERR, OKAY)
        m.d.comb += [
            self.s_axil_bvalid.eq(resp.valid & resp.payload.write),
            self.s_axil_bresp.eq(resp_code),
            self.s_axil_rvalid.eq(resp.valid & ~resp.payload.write),
            self.s_axil_rresp.eq(resp_code),
            self.s_axil_rdata.eq(resp.payload.data),
            resp.ready.eq(Mux(resp.payload.write, self.s_axil_bready, self.s_axil_rready)),
        ]
