"""What the AXI4-Lite and Wishbone wrappers share: one 32-bit register access at a time,
turned into an access of the co-processor's native bus (``coproc.top``), and its response.

- **Address**: a register's word address (the wrappers take it from their bus).
- **Packing**: a register's bits in the low bits of the 32-bit word; reads of fixed-point
  registers are sign-extended from the format's width, every other read is zero-extended
  (:attr:`ikcordic.coproc.regmap.Register.signed`); a write takes the low bits.
- **Error**: the response carries ``error`` when the native decode refused the access, i.e.
  exactly when it set BUS_ERR (its ``fault`` output: undefined address, read of a write-only
  or write to a read-only register, Start while busy), and for a write without every byte
  lane that holds the register's bits (lanes 0 and 1 for 16-bit data), which the bridge
  hands to the native decode as ``refuse`` so that BUS_ERR is set for it too.

- **Float windows**: a word from WIDE_BASE on is two native registers (``regmap.bus32_word``):
  two native accesses, the low half first; a write needs all four byte lanes; the error is
  either access's. A word past the native address space is refused.

Timing: a request is taken in one cycle; the native access raises cs with rd/wr until
``hold`` is low (two cycles); the response is valid from the next cycle until it is taken,
and the next request can be taken in that cycle (the native bus needs the strobe low for a
cycle between accesses, which this gives). So an access takes three cycles at full rate.
"""

from __future__ import annotations

from amaranth.hdl import Cat, Module, Mux, Signal
from amaranth.lib import data, stream, wiring
from amaranth.lib.wiring import In, Out

from ikcordic.coproc.hostbus import BusPins, HostBusSignature
from ikcordic.coproc.regmap import WIDE_BASE, RegisterMap, bus32_word
from ikcordic.cores.fixed import CoreConfig
from ikcordic.robot import Robot

__all__ = ["DATA_WIDTH", "LANES", "NativeBridge", "words_end", "BridgedCoprocessor", "add_bridged_coprocessor",
           "signed_ranges", "needed_lanes"]

DATA_WIDTH = 32           # the wrappers' data bus
LANES = DATA_WIDTH // 8   # byte lanes (strobes, selects)


def signed_ranges(regmap: RegisterMap) -> list[tuple[int, int]]:
    """Runs ``(first, last)`` of consecutive addresses whose registers are signed."""
    runs: list[list[int]] = []
    for addr in sorted(a for a, r in regmap.by_addr().items() if r.signed):
        if runs and runs[-1][1] == addr - 1:
            runs[-1][1] = addr
        else:
            runs.append([addr, addr])
    return [tuple(r) for r in runs]


def words_end(regmap: RegisterMap) -> int:
    """The first 32-bit bus word past the native address space (its float windows' words
    end there): such a word is refused."""
    return bus32_word(1 << regmap.addr_bits)


def needed_lanes(regmap: RegisterMap) -> int:
    """Byte lanes a write must strobe: those holding the native data bus's bits."""
    return -(-regmap.bus_width // 8)


class NativeBridge(wiring.Component):
    """``req`` (address, write, data, byte lanes) in, ``resp`` (data, error, write) out; the
    other ports are the host bus with the adapter lines, flipped (``native_signature``)."""

    def __init__(self, regmap: RegisterMap, width: int):
        self.regmap, self.width = regmap, width
        ab, bw = regmap.addr_bits, regmap.bus_width
        if bw > DATA_WIDTH:
            raise ValueError(f"{bw}-bit registers do not fit a {DATA_WIDTH}-bit bus")
        req = data.StructLayout({"addr": ab, "write": 1, "data": DATA_WIDTH, "sel": LANES})
        resp = data.StructLayout({"data": DATA_WIDTH, "error": 1, "write": 1})
        self.native_signature = HostBusSignature(ab, bw, adapter=True).flip()
        super().__init__({
            "req": In(stream.Signature(req)), "resp": Out(stream.Signature(resp)),
            **self.native_signature.members,
        })

    def elaborate(self, platform):
        m = Module()
        busy = Signal(name="access")          # a native access is under way
        gap = Signal(name="access_gap")       # between a wide word's two native accesses
        addr = Signal.like(self.gab, name="access_addr")
        write = Signal(name="access_write")
        wdata = Signal(DATA_WIDTH, name="access_data")
        lanes_ok = Signal(name="access_lanes_ok")
        wide = Signal(name="access_wide")     # a float window's word: two native accesses
        low = Signal(name="access_low")       # ... of which this is the first
        low_data = Signal(16, name="access_low_data")
        low_fault = Signal(name="access_low_fault")
        beyond = Signal(name="access_beyond")   # a word past the native addresses: refused
        req, resp = self.req, self.resp
        bw = self.regmap.bus_width

        m.d.comb += req.ready.eq(~busy & ~gap & (~resp.valid | resp.ready))
        with m.If(resp.valid & resp.ready):
            m.d.sync += resp.valid.eq(0)
        with m.If(req.valid & req.ready):
            p = req.payload
            is_wide = p.addr >= WIDE_BASE
            m.d.sync += [busy.eq(1), write.eq(p.write), wdata.eq(p.data), wide.eq(is_wide),
                         low.eq(is_wide), beyond.eq(p.addr >= words_end(self.regmap)),
                         addr.eq(Mux(is_wide, WIDE_BASE + ((p.addr - WIDE_BASE) << 1), p.addr)),
                         lanes_ok.eq(Mux(is_wide, p.sel.all(),
                                         p.sel[:needed_lanes(self.regmap)].all()))]

        part = Mux(wide & ~low, wdata[16:], wdata)      # the high half in the second access
        m.d.comb += [self.gab.eq(addr), self.gdb_w.eq(Mux(wide, part[:16], wdata[:bw])),
                     self.cs.eq(busy), self.rd.eq(busy & ~write), self.wr.eq(busy & write),
                     self.refuse.eq((write & ~lanes_ok) | beyond)]

        signed = Signal(name="access_signed")
        m.d.comb += signed.eq(0)
        for lo, hi in signed_ranges(self.regmap):
            with m.If(~wide & (addr >= lo) & (addr <= hi)):
                m.d.comb += signed.eq(1)
        code = self.gdb_r[:self.width]
        packed = Mux(signed, code.as_signed(), self.gdb_r)    # extended to 32 bits
        with m.If(gap):
            m.d.sync += [gap.eq(0), busy.eq(1), addr.eq(addr + 1)]
        with m.If(busy & ~self.hold):
            m.d.sync += busy.eq(0)
            with m.If(low):     # the low half done: the high one after a cycle without strobe
                m.d.sync += [low.eq(0), gap.eq(1), low_data.eq(self.gdb_r[:16]),
                             low_fault.eq(self.fault)]
            with m.Else():
                m.d.sync += [resp.valid.eq(1), resp.payload.write.eq(write),
                             resp.payload.error.eq(self.fault | (wide & low_fault)),
                             resp.payload.data.eq(Mux(write, 0, Mux(
                                 wide, Cat(low_data, self.gdb_r[:16]), packed)))]
        return m


class BridgedCoprocessor(wiring.Component):
    """A wrapper: the co-processor (``self.coproc``, with adapter ports; ``description``: see
    ``IKCoprocessor``) behind a bridge, and ``irq``; a subclass declares its bus ports
    (``bus_ports(regmap)``) and wires them to the bridge in ``connect(m, bridge)``."""

    def __init__(self, robot: Robot, cfg: CoreConfig = CoreConfig(), description=None):
        from ikcordic.coproc.top import IKCoprocessor
        self.coproc = IKCoprocessor(robot, cfg, adapter_ports=True, description=description)
        self.robot, self.cfg, self.regmap = robot, cfg, self.coproc.regmap
        super().__init__({**self.bus_ports(self.regmap), "irq": Out(1)})

    def bus_ports(self, regmap: RegisterMap) -> dict:
        raise NotImplementedError

    @property
    def cycles(self) -> int:
        """Clock cycles from Start to End (the co-processor's)."""
        return self.coproc.cycles

    def elaborate(self, platform):
        m = Module()
        bridge = add_bridged_coprocessor(m, self.coproc)
        m.d.comb += self.irq.eq(self.coproc.irq)
        self.connect(m, bridge)
        return m

    def connect(self, m, bridge) -> None:
        raise NotImplementedError


def add_bridged_coprocessor(m, coproc) -> NativeBridge:
    """``coproc`` (an ``IKCoprocessor(..., adapter_ports=True)``) and a bridge to it as
    submodules of ``m``; its start pin tied low (a wrapper starts through CONTROL.START).
    Returns the bridge."""
    if not coproc.adapter_ports:
        raise ValueError("the bridge needs IKCoprocessor(..., adapter_ports=True)")
    bridge = NativeBridge(coproc.regmap, coproc.cfg.width)
    m.submodules.coproc = coproc
    m.submodules.bridge = bridge
    wiring.connect(m, BusPins(bridge, bridge.native_signature),
                   BusPins(coproc, coproc.bus_signature))
    m.d.comb += coproc.start.eq(0)
    return bridge
