"""``ikcordic_wb`` as a LiteX peripheral: what a LiteX SoC adds to put the co-processor on its
bus (:func:`add_ikcordic`), and the simulation SoC of ``ikcordic.flows.litex_soc``
(:class:`IKCordicSimSoC`: litex_sim's platform, VexRiscv, ROM, SRAM, UART).

Imports Migen and LiteX (``pip install -e '.[litex]'``): import this module only once they
are known to be there (``ikcordic.flows.litex_soc`` checks first).

The committed ``gen/verilog/ikcordic_wb.v`` is instantiated as it is. Two things sit between
it and LiteX:

- **Classic to pipelined Wishbone.** LiteX's bus is Wishbone B3 classic: the master holds
  ``stb`` up to and including the cycle of ``ack``. ``ikcordic_wb`` is a B4 *pipelined* slave
  (``wb_stall_o``, docs/bus_wrappers.md): it takes a request in every cycle that has
  ``cyc & stb`` and ``stall`` low, and its stall is low again in the cycle of its ``ack``, so
  a classic master's ``stb`` held in that cycle would be taken as a second access (a second
  Start, a second write-1-to-clear). :class:`IKCordicWishbone` passes ``stb`` on only while
  no request of this bus cycle is in flight (the standard classic-to-pipelined bridge of the
  B4 specification, section 5.2).
- **The interrupt.** The co-processor keeps its own IRQ_ENABLE/IRQ_PENDING (the README's
  driver acknowledges by writing IRQ_PENDING), so no LiteX EventManager is put in front of
  ``irq``: the pin goes to the CPU's interrupt line that LiteX's IRQ manager allocates
  (``soc.irq.add``), through the ``ev.irq`` attribute that LiteX's finalisation wires, and
  LiteX writes the line's number into ``generated/soc.h`` as ``IKCORDIC_INTERRUPT``.

The register window is a non-cached (``io``) region of ``4 << addr_bits`` bytes: register
``a`` at ``IKCORDIC_BASE + 4 * a`` (``generated/mem.h``), the README's ``IKC_REG_STRIDE 4``.
"""

from __future__ import annotations

import json
from pathlib import Path
from types import SimpleNamespace

from migen import ClockSignal, If, Instance, ResetSignal, Signal
from migen.genlib.io import CRG

from litex.build.generic_platform import Pins, Subsignal
from litex.build.sim import SimPlatform
from litex.build.sim.config import SimConfig
from litex.build.sim.platform import SimFinish
from litex.gen import LiteXModule
from litex.soc.integration.soc import SoCRegion
from litex.soc.integration.soc_core import SoCCore
from litex.soc.interconnect import wishbone

__all__ = ["IKCordicWishbone", "add_ikcordic", "MODULE", "SIM_IO", "SYS_CLK_HZ",
           "IKCordicSimSoC", "sim_config"]

#: The Verilog module (and file stem in gen/verilog/) that is instantiated.
MODULE = "ikcordic_wb"


class IKCordicWishbone(LiteXModule):
    """``ikcordic_wb`` behind a classic Wishbone slave ``bus`` (32-bit, word addresses);
    ``irq`` is the co-processor's pin, also as ``ev.irq`` for LiteX's IRQ manager."""

    def __init__(self, platform, verilog: Path, addr_bits: int):
        self.addr_bits = addr_bits
        self.bus = wishbone.Interface(data_width=32, address_width=32, addressing="word")
        self.irq = Signal()
        self.ev = SimpleNamespace(irq=self.irq)

        # # #

        bus = self.bus
        stall = Signal()
        in_flight = Signal()        # this bus cycle's request was taken, its response not seen
        stb = Signal()
        self.comb += stb.eq(bus.cyc & bus.stb & ~in_flight)
        self.sync += If(~bus.cyc | bus.ack | bus.err, in_flight.eq(0)
                        ).Elif(stb & ~stall, in_flight.eq(1))
        self.specials += Instance(
            MODULE,
            i_clk=ClockSignal("sys"), i_rst=ResetSignal("sys"),
            i_wb_adr_i=bus.adr[:addr_bits], i_wb_dat_i=bus.dat_w, o_wb_dat_o=bus.dat_r,
            i_wb_sel_i=bus.sel, i_wb_we_i=bus.we, i_wb_stb_i=stb, i_wb_cyc_i=bus.cyc,
            o_wb_ack_o=bus.ack, o_wb_err_o=bus.err, o_wb_stall_o=stall,
            o_irq=self.irq,
        )
        platform.add_source(str(verilog))


def add_ikcordic(soc, gen: Path, origin: int, name: str = "ikcordic") -> IKCordicWishbone:
    """Put ``gen/verilog/ikcordic_wb.v`` on ``soc``'s bus at ``origin`` (a non-cached region of
    ``4 << addr_bits`` bytes, addr_bits from ``gen/regmap.json``) and its ``irq`` on an
    interrupt line of the CPU. Call it in the SoC's ``__init__``, after ``SoCCore.__init__``."""
    addr_bits = json.loads((gen / "regmap.json").read_text())["addr_bits"]
    core = IKCordicWishbone(soc.platform, gen / "verilog" / f"{MODULE}.v", addr_bits)
    setattr(soc, name, core)
    soc.bus.add_slave(name, core.bus, SoCRegion(origin=origin, size=4 << addr_bits,
                                                   cached=False))
    soc.irq.add(name, use_loc_if_exists=True)
    return core


# The simulation SoC -------------------------------------------------------------------------

#: The pads of litex_sim's platform (litex.tools.litex_sim._io) that this SoC uses: the clock,
#: the reset and the serial stream of LiteX's "sim" UART (its serial2console module).
SIM_IO = [
    ("sys_clk", 0, Pins(1)),
    ("sys_rst", 0, Pins(1)),
    ("serial", 0,
        Subsignal("source_valid", Pins(1)), Subsignal("source_ready", Pins(1)),
        Subsignal("source_data", Pins(8)),
        Subsignal("sink_valid", Pins(1)), Subsignal("sink_ready", Pins(1)),
        Subsignal("sink_data", Pins(8))),
]
#: litex_sim's system clock (the sim UART has no baud rate: the figure names the clock only).
SYS_CLK_HZ = 1_000_000


class IKCordicSimSoC(SoCCore):
    """litex_sim's SoC cut to what this needs: ``cpu_type`` (VexRiscv) with an integrated ROM
    (the firmware: ``rom_init``, a list of 32-bit words) and SRAM, LiteX's sim UART, its
    SimFinish CSR (the firmware ends the simulation) and ``ikcordic_wb`` at ``origin``."""

    def __init__(self, gen: Path, origin: int, rom_init=(), cpu_type="vexriscv",
                 cpu_variant="standard", rom_size=0x10000, sram_size=0x4000):
        platform = SimPlatform("SIM", list(SIM_IO))
        self.crg = CRG(platform.request("sys_clk"))
        SoCCore.__init__(self, platform, clk_freq=SYS_CLK_HZ, ident="ikcordic LiteX SoC",
                         cpu_type=cpu_type, cpu_variant=cpu_variant, uart_name="sim",
                         integrated_rom_size=rom_size, integrated_rom_init=list(rom_init),
                         integrated_sram_size=sram_size)
        self.sim_finish = SimFinish()
        self.comb += platform.trace.eq(1)
        add_ikcordic(self, gen, origin)


def sim_config():
    """litex_sim's Verilator configuration for this SoC: the clock and the UART on stdout."""
    cfg = SimConfig()
    cfg.add_clocker("sys_clk", freq_hz=SYS_CLK_HZ)
    cfg.add_module("serial2console", "serial")
    return cfg
