"""The host bus of the paper's Fig. 8 (GAB/GDB with cs/rd/wr and the wait line ``hold``), the
Start/End/Err/irq lines beside it, and a bus adapter's two extra lines: each written once,
as wiring signatures seen from the co-processor. The native top's ports, the bridge of the
AXI4-Lite and Wishbone wrappers, the ECP5 pin plan and the simulated systems' Verilog
parameters are derived from them.

The bus's rules (what an access is, when ``hold`` drops, when read data is valid) are in
``coproc.top``'s docstring.
"""

from __future__ import annotations

from amaranth.lib import wiring
from amaranth.lib.wiring import In, Out

__all__ = ["HostBusSignature", "LINES", "ADAPTER", "bus_members", "BusPins"]


def bus_members(addr_bits: int, data_bits: int) -> dict:
    """GAB (``gab``), GDB (``gdb_w`` in, ``gdb_r`` out: two directions, as an FPGA's pins
    have no tristate inside), the strobes and ``hold`` (the paper's wait signal; ``wait``
    is a reserved word)."""
    return {"gab": In(addr_bits), "gdb_w": In(data_bits), "gdb_r": Out(data_bits),
            "cs": In(1), "rd": In(1), "wr": In(1), "hold": Out(1)}


#: Start in; End (``done``: ``end`` is reserved in Verilog and VHDL), Err and the interrupt out.
LINES = {"start": In(1), "done": Out(1), "err": Out(1), "irq": Out(1)}

#: What a bus adapter needs beyond the paper's bus: ``refuse`` (sampled with an access:
#: refuse it as misuse) and ``fault`` (valid once ``hold`` is low: the access was refused).
ADAPTER = {"refuse": In(1), "fault": Out(1)}


class HostBusSignature(wiring.Signature):
    """The bus (and, with ``adapter``, the adapter lines) as the co-processor sees it; a
    bridge takes ``.flip()``."""

    def __init__(self, addr_bits: int, data_bits: int, adapter: bool = False):
        self.addr_bits, self.data_bits, self.adapter = addr_bits, data_bits, adapter
        super().__init__({**bus_members(addr_bits, data_bits), **(ADAPTER if adapter else {})})


class BusPins:
    """The members of ``signature`` of a component whose own signature is flat (the top's
    ``gab``, ``cs``, ...): only those, for a block that drives the bus."""

    def __init__(self, component, signature: wiring.Signature):
        self.signature = signature
        for name in signature.members:
            setattr(self, name, getattr(component, name))
