"""`ikcordic_wb`: the co-processor behind a Wishbone B4 slave in pipelined mode (``wb_*``
ports with ``wb_stall_o``; ``clk``, ``rst`` synchronous and active high), plus ``irq``.

``wb_adr_i`` is the register's word address; 32-bit data packed by
:mod:`ikcordic.coproc.bridge`; every request accepted (``wb_cyc_i & wb_stb_i`` with
``wb_stall_o`` low) gets one ``wb_ack_o`` or, exactly for the accesses that set STATUS.BUS_ERR
(the register map's misuse rules, missing ``wb_sel_i`` lanes included), one ``wb_err_o``, in
order, for one cycle. ``wb_stall_o`` is high while an access is under way (one in flight); a
master that drops ``wb_cyc_i`` gets no response for what is in flight, although an accepted
access does take effect.
"""

from __future__ import annotations

from amaranth.lib.wiring import In, Out

from ikcordic.coproc.bridge import DATA_WIDTH, LANES, BridgedCoprocessor

__all__ = ["IKWishbone"]


class IKWishbone(BridgedCoprocessor):
    def bus_ports(self, regmap):
        return {
            "wb_adr_i": In(regmap.addr_bits), "wb_dat_i": In(DATA_WIDTH),
            "wb_dat_o": Out(DATA_WIDTH), "wb_sel_i": In(LANES), "wb_we_i": In(1),
            "wb_stb_i": In(1), "wb_cyc_i": In(1), "wb_ack_o": Out(1), "wb_err_o": Out(1),
            "wb_stall_o": Out(1),
        }

    def connect(self, m, bridge):
        req, resp = bridge.req, bridge.resp
        m.d.comb += [
            req.valid.eq(self.wb_cyc_i & self.wb_stb_i),
            req.payload.addr.eq(self.wb_adr_i), req.payload.write.eq(self.wb_we_i),
            req.payload.data.eq(self.wb_dat_i), req.payload.sel.eq(self.wb_sel_i),
            self.wb_stall_o.eq(~req.ready),
            resp.ready.eq(1),                 # Wishbone has no response back-pressure
            self.wb_ack_o.eq(resp.valid & ~resp.payload.error & self.wb_cyc_i),
            self.wb_err_o.eq(resp.valid & resp.payload.error & self.wb_cyc_i),
            self.wb_dat_o.eq(resp.payload.data),
        ]
