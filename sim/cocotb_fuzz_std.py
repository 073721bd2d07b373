# amaranth: UnusedElaboratable=no
"""Seeded fuzz of the AXI4-Lite and Wishbone wrappers (run through sim/test_fuzz.py): the
native bus's fuzz (``cocotb_fuzz.RandomTraffic``, ``bus_model.BusModel``) with the
third-party masters of ``ikcordic.rtlsim.std_bus`` as the host.

Each step issues a batch of 1..6 random accesses at once (AXI: reads and writes in flight
together on their channels; Wishbone: one pipelined cycle): random addresses (defined,
read-only, undefined), data, byte lanes (now and then missing ones), CONTROL writes (Start,
often while busy), IRQ_ENABLE/IRQ_PENDING, whole valid poses, under random back-pressure;
between batches idle stretches and resets. A monitor of the native access inside the
wrapper (the bridge's request register) gives the edge each access takes effect at, which
the model is told; every response is then checked against the model's prediction for its
access: read data (packed as the register map says), SLVERR/ERR exactly when the access set
BUS_ERR, and after every batch the ``irq`` pin. Outputs are watched for X/U every cycle.

``FUZZ_SEED``, ``FUZZ_N`` (accesses) reproduce a run; ``FUZZ_SABOTAGE=1`` makes the model
expect a wrong STATUS after every Start (the run must fail).
"""

import os
from collections import deque

import cocotb
import numpy as np
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, FallingEdge, ReadOnly, RisingEdge

from ikcordic.coproc.regmap import WIDE_BASE, ControlBit, IrqBit, Reg, bus32_word, native_of_word
from ikcordic.rtlsim.bus import raw_bits
from ikcordic.rtlsim.std_bus import host_for

import harness
from bus_model import OutputWatch
from cocotb_fuzz import RandomTraffic
from cocotb_std_bus import PORTS, bus_of

PERIOD_NS = 10


class NativeMonitor:
    """Each access the bridge makes on the native bus, in order: its model prediction."""

    def __init__(self, fz):
        self.fz = fz
        dut = fz.dut
        # the native access as the bridge drives it (gab, gdb_w, refuse: a float window's
        # word is two native accesses)
        self.h = {k: self._handle(dut, k) for k in ("access", "access_write", "access_lanes_ok",
                                                    "gab", "gdb_w", "refuse")}
        self.reads, self.writes = deque(), deque()
        cocotb.start_soon(self._run())

    #: the same net under another name in the flattened VHDL (``gab`` is the address register)
    ALIASES = {"gab": "access_addr"}

    @classmethod
    def _handle(cls, dut, name):
        for n in (name, cls.ALIASES.get(name)):
            if n is None:
                continue
            try:
                return getattr(dut.bridge, n)
            except AttributeError:
                pass
            try:
                return getattr(dut, f"bridge_{n}")      # the flattened VHDL
            except AttributeError:
                pass
        raise AttributeError(f"the bridge's {name} is not visible in {dut._name}")

    async def _run(self):
        before = "0"
        while True:
            await RisingEdge(self.fz.dut.clk)
            await ReadOnly()
            now = raw_bits(self.h["access"])
            if now == "1" and before == "0":
                self._take(int(raw_bits(self.h["gab"]), 2),
                           raw_bits(self.h["access_write"]) == "1",
                           int(raw_bits(self.h["gdb_w"]), 2),
                           raw_bits(self.h["access_lanes_ok"]) == "1",
                           raw_bits(self.h["refuse"]) == "1")
            before = now

    def _take(self, addr, write, data, lanes_ok, refuse):
        fz, model = self.fz, self.fz.model
        e = fz.drv.edge + 1          # taken at this edge; the native access acts on the next
        if write:
            model.write(e, addr, data, refuse=refuse)
            fz.sabotage_start(addr, data)
            self.writes.append((addr, model.refused, data, lanes_ok))
        else:
            want = model.read(e, addr, refuse=refuse)
            self.reads.append((addr, want, model.refused))

    def pop(self, write: bool, word: int):
        """The native access(es) of one bus access to ``word``: (native address, refused,
        data, lanes ok) for a write, (native address, prediction, refused) for a read; a
        float window's word is its two native accesses, combined (None: not all seen)."""
        queue = self.writes if write else self.reads
        if word < WIDE_BASE:
            return queue.popleft() if queue else None
        if len(queue) < 2:
            queue.clear()
            return None
        lo, hi = queue.popleft(), queue.popleft()
        if write:
            return lo[0], lo[1] or hi[1], lo[2] | hi[2] << 16, lo[3]
        want = None if lo[1] is None or hi[1] is None else lo[1] | hi[1] << 16
        return lo[0], want, lo[2] or hi[2]


class StdFuzz(RandomTraffic):
    def __init__(self, dut, cfg, rng, **kw):
        super().__init__(dut, cfg, rng, **kw)
        self.bus = bus_of(dut)
        self.lanes = -(-self.top.regmap.bus_width // 8)
        # the 32-bit bus's words: a float window's two native parts are one word
        self.defined = sorted({bus32_word(a) for a in self.defined})

    async def start(self):
        self.drv = host_for(self.bus, self.dut, self.top.regmap, self.top.cfg.width,
                            period_ns=PERIOD_NS)
        self.mon = NativeMonitor(self)

    def rand_lanes(self):
        if self.rng.random() < 0.85:          # every needed lane: lanes 0 .. lanes - 1 and more
            legal = (1 << int(self.rng.integers(self.lanes, 5))) - 1
            if self.bus == "wb":
                legal |= int(self.rng.integers(0, 16))
            return legal
        if self.bus == "axil":        # contiguous lanes only (AxiLiteMaster)
            first = int(self.rng.integers(0, 4))
            count = int(self.rng.integers(1, 5 - first))
            return ((1 << count) - 1) << first
        return int(self.rng.integers(1, 16))

    def rand_op(self):
        r = self.rng.random()
        if r < 0.45:
            return (self.rand_addr(), False, 0, 0xF)
        if r < 0.75:
            return (self.rand_addr(), True, self.rand_data(), self.rand_lanes())
        if r < 0.88:
            data = int(self.rng.choice([1, 1, 2, 3, 0, 4, self.rand_data()]))
            return (Reg.CONTROL, True, data, 0xF)
        if r < 0.94:
            return (Reg.IRQ_ENABLE, True, int(self.rng.integers(0, 4)), 0xF)
        mask = IrqBit.DONE.mask | IrqBit.ERR.mask
        return (Reg.IRQ_PENDING, True, int(self.rng.integers(0, mask + 1)), 0xF)

    async def batch(self, ops):
        dut = self.dut
        if self.bus == "wb":
            got = await self.drv.cycle(ops)
        else:
            tasks = [cocotb.start_soon(self.drv.access(*op)) for op in ops]
            got = [await t for t in tasks]
        for (addr, write, data, lanes), (word, error) in zip(ops, got):
            kind = "write" if write else "read"
            self.counts[kind] = self.counts.get(kind, 0) + 1
            self.counts["error"] = self.counts.get("error", 0) + error
            taken = self.mon.pop(write, addr)
            if taken is None:
                self.check(False, f"no native access seen for {'write' if write else 'read'} "
                                  f"0x{addr:03X}")
                continue
            wide = addr >= WIDE_BASE
            if write:
                seen, refused, seen_data, lanes_ok = taken
                need = 0xF if wide else (1 << self.lanes) - 1
                strobed = sum(0xFF << 8 * i for i in range(4) if lanes >> i & 1)
                mask = 0xFFFFFFFF if wide else self.model.bus_mask
                self.check(lanes_ok == ((lanes & need) == need) and
                           seen_data & strobed == data & strobed & mask,
                           f"write 0x{addr:03X} 0x{data:X} lanes 0b{lanes:04b} reached the "
                           f"native bus as 0x{seen_data:X}, lanes ok {lanes_ok}")
            else:
                seen, want, refused = taken
                if want is not None and seen == native_of_word(addr):
                    self.debug_checked += addr in self.model.debug
                    expect = self.drv.expected_word(addr, want)
                    self.check(word == expect, f"read 0x{addr:03X} = 0x{word:08X}, model "
                                               f"0x{expect:08X}")
            native = native_of_word(addr) & ((1 << self.top.regmap.addr_bits) - 1)
            self.check(seen == native, f"native access to 0x{seen:03X}, bus access to "
                                       f"0x{addr:03X}")
            self.check(error == refused, f"{'write' if write else 'read'} 0x{addr:03X} "
                                         f"(data 0x{data:X}, lanes 0b{lanes:04b}): error "
                                         f"response {error}, model {refused}")
            self.t += 1
        await FallingEdge(dut.clk)
        await ReadOnly()
        irq = self.model.irq(self.drv.edge + 1)
        self.check(raw_bits(dut.irq) == str(irq), f"irq = {raw_bits(dut.irq)}, model {irq}")
        await FallingEdge(dut.clk)

    async def step(self):
        rng = self.rng
        r = rng.random()
        self.drv.pause(rng, float(rng.choice([0.0, 0.0, 0.3, 0.6])))
        if r < 0.8:
            await self.batch([self.rand_op() for _ in range(int(rng.integers(1, 7)))])
        elif r < 0.88:
            await self.batch([(a, True, c, 0xF) for a, c in self.pose_writes()]
                             + [(Reg.CONTROL, True, ControlBit.START.mask, 0xF)])
        elif r < 0.92:
            await ClockCycles(self.dut.clk, int(rng.integers(1, 120)))
            await FallingEdge(self.dut.clk)
        elif r < 0.98:                # until the computation ends, then what it ended with
            run = self.model.run
            if run is not None:
                await ClockCycles(self.dut.clk, max(1, run.end + 2 - self.drv.edge))
                await FallingEdge(self.dut.clk)
            await self.batch([(Reg.STATUS, False, 0, 0xF), (Reg.ERR_CODE, False, 0, 0xF),
                              (Reg.IRQ_PENDING, False, 0, 0xF)])
        else:
            self.counts["reset"] = self.counts.get("reset", 0) + 1
            await self.reset(int(rng.integers(1, 4)))


@cocotb.test()
async def fuzz_std_bus(dut):
    cfg = harness.config_from_env()
    seed = int(os.environ.get("FUZZ_SEED", harness.seed_from_env()))
    n = int(os.environ.get("FUZZ_N", harness.vectors_from_env(500)))
    cocotb.start_soon(Clock(dut.clk, PERIOD_NS, unit="ns").start())
    fz = StdFuzz(dut, cfg, np.random.default_rng(seed),
                 sabotage=os.environ.get("FUZZ_SABOTAGE") == "1")
    dut.rst.value = 1
    await ClockCycles(dut.clk, 1)
    await fz.start()
    await ClockCycles(dut.clk, 2)
    await FallingEdge(dut.clk)
    dut.rst.value = 0
    fz.model.reset()
    watch = OutputWatch(dut, PORTS[fz.bus])
    while fz.t < n and not fz.errors:
        await fz.step()
    fz.finish(fz.bus, seed, n, watch)
