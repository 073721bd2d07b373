"""cocotb hosts of the AXI4-Lite and Wishbone wrappers (``ikcordic_axil``, ``ikcordic_wb``),
driven by bus models we did not write: cocotbext-axi's ``AxiLiteMaster`` and
cocotbext-wishbone's ``WishboneMaster`` (pipelined, with ``wb_stall_o``).

A host checks every response against the register map: a read's 32-bit word must be the
register's bits sign-extended (fixed-point registers, from the format's width) or
zero-extended (the others), and the response must be OKAY/ACK or SLVERR/ERR, never DECERR,
EXOKAY or RTY. :meth:`StdBusHost.access` returns the word and whether the response was an
error, for the misuse tests and the fuzz; ``read``/``write`` raise :class:`BusError` on one.

``wait_end`` polls STATUS, or with ``use_irq`` waits for the ``irq`` pin, reads IRQ_PENDING
and clears it (the interrupt-driven host of the README's C example).

Back-pressure: ``pause(p)`` makes each channel's valid (AW, W, AR) or ready (B, R) low with
probability ``p`` per cycle (AXI); on Wishbone the master waits ``idle`` cycles before a
strobe and the slave stalls by itself.
"""

from __future__ import annotations

import logging

import cocotb
from cocotb.triggers import FallingEdge, ReadOnly, RisingEdge
from cocotb.utils import get_sim_time

from ikcordic.coproc.regmap import ControlBit, IrqBit, Reg, RegisterMap, StatusBit, bus32_word
from ikcordic.rtlsim.bus import RegisterHost

__all__ = ["BusError", "StdBusHost", "AxiLiteHost", "WishboneHost", "HOSTS", "host_for",
           "random_pauses"]

FULL_LANES = 0xF


class BusError(AssertionError):
    """A response the host did not expect (an error where the access is legal, a malformed
    word, a response code the wrapper must never give)."""


def random_pauses(rng, p: float):
    """An endless 0/1 sequence, 1 (pause) with probability ``p``: a pause generator."""
    while True:
        yield int(rng.random() < p)


class StdBusHost(RegisterHost):
    """``signed``: the addresses of the fixed-point registers; ``bus_width``: the native
    data width; ``wide``: the words of the float windows, 32 bits each (all from the register
    map: :func:`host_for`)."""

    def __init__(self, dut, width: int, bus_width: int, signed, period_ns: int = 10,
                 wide=()):
        self.dut, self.width, self.period_ns = dut, width, period_ns
        self.signed = set(signed)
        self.wide = set(wide)
        self.bus_mask = (1 << bus_width) - 1
        self.use_irq = False
        self.accesses = self.errors = self.irqs = 0

    async def tick(self, n: int = 1) -> None:
        for _ in range(n):
            await RisingEdge(self.dut.clk)

    @property
    def edge(self) -> int:
        return int(get_sim_time(unit="ns") // self.period_ns)

    def expected_word(self, addr: int, bits: int) -> int:
        """The 32-bit word a read of ``addr`` whose register holds ``bits`` must return."""
        if addr in self.signed:
            code = bits & ((1 << self.width) - 1)
            return (code - (1 << self.width) if code >> (self.width - 1) else code) & 0xFFFFFFFF
        return bits & (0xFFFFFFFF if addr in self.wide else self.bus_mask)

    def unpack(self, addr: int, word: int) -> int:
        bits = word & (0xFFFFFFFF if addr in self.wide else self.bus_mask)
        if word != self.expected_word(addr, bits):
            raise BusError(f"read 0x{addr:03X}: word 0x{word:08X} is not the register's "
                           f"{'sign' if addr in self.signed else 'zero'}-extension")
        return bits

    async def access(self, addr: int, write: bool, data: int = 0,
                     lanes: int = FULL_LANES) -> tuple[int, bool]:
        """One access: (the read word, 0 for a write; True if the response was an error)."""
        word, error = await self._access(addr, write, data, lanes)
        self.accesses += 1
        self.errors += error
        return word, error

    async def concurrent(self, ops) -> list[tuple[int, bool]]:
        """Accesses (addr, write, data) issued together: on AXI each as soon as its channel
        takes it (reads and writes in flight at once), on Wishbone as one pipelined cycle.
        [(word, error)] in the order of ``ops``."""
        tasks = [cocotb.start_soon(self.access(a, w, d)) for a, w, d in ops]
        return [await t for t in tasks]

    async def write(self, addr: int, value: int) -> None:
        _, error = await self.access(addr, True, value)
        if error:
            raise BusError(f"write 0x{addr:03X} <- 0x{value:X}: error response")

    async def read(self, addr: int) -> int:
        word, error = await self.access(addr, False)
        if error:
            raise BusError(f"read 0x{addr:03X}: error response")
        return self.unpack(addr, word)

    async def start(self, use_pin: bool = False) -> None:
        if use_pin:
            raise ValueError("the wrappers have no start pin: Start is CONTROL.START")
        if self.use_irq:      # an event of an earlier computation is not this one's end
            await self.write(Reg.IRQ_PENDING, IrqBit.DONE.mask | IrqBit.ERR.mask)
        await self.write(Reg.CONTROL, ControlBit.START.mask)

    async def enable_irq(self, bits: int = IrqBit.DONE.mask | IrqBit.ERR.mask) -> None:
        await self.write(Reg.IRQ_ENABLE, bits)

    async def wait_end(self, timeout: int = 100_000) -> None:
        if not self.use_irq:
            for _ in range(timeout):
                if await self.read(Reg.STATUS) & (StatusBit.DONE.mask | StatusBit.ERR.mask):
                    return
            raise TimeoutError("STATUS shows neither DONE nor ERR")
        for _ in range(timeout):
            await RisingEdge(self.dut.clk)
            await ReadOnly()
            if str(self.dut.irq.value) == "1":
                break
        else:
            raise TimeoutError("no irq after Start")
        await FallingEdge(self.dut.clk)
        pending = await self.read(Reg.IRQ_PENDING)
        if not pending & (IrqBit.DONE.mask | IrqBit.ERR.mask):
            raise BusError(f"irq high with IRQ_PENDING 0x{pending:X}")
        await self.write(Reg.IRQ_PENDING, pending)            # acknowledge
        await ReadOnly()
        if str(self.dut.irq.value) != "0":
            raise BusError("irq still high after IRQ_PENDING was cleared")
        await FallingEdge(self.dut.clk)
        self.irqs += 1


def _quiet(*names):
    for name in names:
        logging.getLogger(name).setLevel(logging.WARNING)


class AxiLiteHost(StdBusHost):
    """``ikcordic_axil`` through cocotbext-axi's ``AxiLiteMaster`` (byte address = word x 4)."""

    def __init__(self, dut, *args, **kw):
        from cocotbext.axi import AxiLiteBus, AxiLiteMaster
        super().__init__(dut, *args, **kw)
        self.master = AxiLiteMaster(AxiLiteBus.from_prefix(dut, "s_axil"), dut.clk, dut.rst)
        _quiet(self.master.write_if.log.name, self.master.read_if.log.name)

    def pause(self, rng, p: float) -> None:
        w, r = self.master.write_if, self.master.read_if
        for ch in (w.aw_channel, w.w_channel, w.b_channel, r.ar_channel, r.r_channel):
            ch.set_pause_generator(random_pauses(rng, p) if p > 0 else None)
            if p == 0:
                ch.pause = False     # clearing the generator leaves its last value in force

    @staticmethod
    def _lane_span(lanes: int) -> tuple[int, int]:
        """(first lane, count) of a contiguous lane mask: what AxiLiteMaster can strobe."""
        first = (lanes & -lanes).bit_length() - 1
        count = bin(lanes).count("1")
        if lanes == 0 or lanes != ((1 << count) - 1) << first:
            raise ValueError(f"AxiLiteMaster strobes contiguous lanes only, not 0b{lanes:04b}")
        return first, count

    async def _access(self, addr, write, data, lanes):
        from cocotbext.axi import AxiResp
        if write:
            first, count = self._lane_span(lanes)
            payload = (data & 0xFFFFFFFF).to_bytes(4, "little")[first:first + count]
            resp = (await self.master.write(addr * 4 + first, payload)).resp
            word = 0
        else:
            got = await self.master.read(addr * 4, 4)
            resp, word = got.resp, int.from_bytes(got.data, "little")
        if resp not in (AxiResp.OKAY, AxiResp.SLVERR):
            raise BusError(f"0x{addr:03X}: response {resp!r} (only OKAY and SLVERR are defined)")
        return word, resp == AxiResp.SLVERR


class WishboneHost(StdBusHost):
    """``ikcordic_wb`` through cocotbext-wishbone's ``WishboneMaster`` (pipelined: the
    slave's ``wb_stall_o`` is connected)."""

    SIGNALS = {"cyc": "cyc_i", "stb": "stb_i", "we": "we_i", "adr": "adr_i", "datwr": "dat_i",
               "datrd": "dat_o", "ack": "ack_o", "sel": "sel_i", "err": "err_o",
               "stall": "stall_o"}

    def __init__(self, dut, *args, **kw):
        from cocotbext.wishbone.driver import WishboneMaster
        super().__init__(dut, *args, **kw)
        self.master = WishboneMaster(dut, "wb", dut.clk, width=32, timeout=1000,
                                     signals_dict=self.SIGNALS)
        _quiet(self.master.log.name)
        self.rng, self.p = None, 0.0

    def pause(self, rng, p: float) -> None:
        self.rng, self.p = rng, p

    def _idle(self) -> int:
        return int(self.rng.geometric(1 - self.p)) - 1 if self.rng is not None and self.p else 0

    async def cycle(self, ops):
        """One Wishbone cycle of several (addr, write, data, sel) operations, pipelined:
        [(word, error)] in order."""
        from cocotbext.wishbone.driver import WBOp
        res = await self.master.send_cycle([
            WBOp(adr=a, dat=(d & 0xFFFFFFFF) if w else None, idle=self._idle(), sel=s)
            for a, w, d, s in ops])
        if len(res) != len(ops):
            raise BusError(f"{len(ops)} operations, {len(res)} responses")
        out = []
        for (addr, *_), r in zip(ops, res):
            if r.ack not in (1, 2):
                raise BusError(f"0x{addr:03X}: reply code {r.ack} (only ACK and ERR are defined)")
            out.append((int(r.datrd), r.ack == 2))
        return out

    async def concurrent(self, ops) -> list[tuple[int, bool]]:
        out = await self.cycle([(a, w, d, FULL_LANES) for a, w, d in ops])
        self.accesses += len(ops)
        self.errors += sum(e for _, e in out)
        return out

    async def _access(self, addr, write, data, lanes):
        (word, error), = await self.cycle([(addr, write, data, lanes)])
        return (0 if write else word), error


HOSTS = {"axil": AxiLiteHost, "wb": WishboneHost}


def host_for(bus: str, dut, regmap: RegisterMap, width: int, **kw) -> StdBusHost:
    """The host of wrapper ``bus`` (``axil``, ``wb``) for a register map. Create it after
    the first clock edge: on Icarus a master that sets its outputs at time 0 leaves the
    Wishbone wrapper's responses X (its first evaluation is lost)."""
    return HOSTS[bus](dut, width, regmap.bus_width,
                      [r.addr for r in regmap.registers if r.signed],
                      wide={bus32_word(a) for a in regmap.float_parts()}, **kw)
