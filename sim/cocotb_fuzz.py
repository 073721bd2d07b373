# amaranth: UnusedElaboratable=no
"""Seeded bus fuzzing of `ikcordic_top` (run through sim/test_fuzz.py and `make fuzz`).

Random transactions: reads and writes of random addresses (defined, read-only, undefined),
random data, random wait states and gaps, Start by the pin and by CONTROL (often while
busy), waits for End/Err, idle stretches, resets at random moments (also mid-computation),
and whole valid poses now and then so that computations also succeed. Every read, the End
and Err lines after every transaction and the edge on which a computation ends are checked
against `bus_model.BusModel` (STATUS/ERR_CODE/CYCLES, joints, the VALUE_*/TERM_* debug
registers when idle, the CM's state machine, results from the bit-exact model,
IRQ_ENABLE/IRQ_PENDING and the irq line); `hold` is checked on every access and every output
port on
every cycle for X/U.

``FUZZ_SEED`` and ``FUZZ_N`` (transactions) reproduce a run; the seed is in the failure message.
``FUZZ_SABOTAGE=1`` makes the model expect a wrong STATUS after every Start (to show that the
fuzz test does catch a wrong expectation: the run must fail).
"""

import os

import cocotb
import numpy as np
from cocotb.clock import Clock
from cocotb.triggers import FallingEdge, ReadOnly

from ikcordic.coproc.floatwin import slow_accesses
from ikcordic.coproc.regmap import CURRENT_BASE, POSE_BASE, ControlBit, Reg, StatusBit
from ikcordic.coproc.top import IKCoprocessor
from ikcordic.ik.solvers import FixedSolver, fixed_inputs
from ikcordic.model.fk import fk
from ikcordic.robot import N_JOINTS, Robot
from ikcordic.rtlsim.bus import HostBus, raw_bits

import harness
from bus_model import INPUTS, BusModel, OutputWatch

ROBOT = Robot.load("paper")


PERIOD_NS = 10


class RandomTraffic:
    """What the bus fuzzers share: the model, random addresses and data, a few valid poses,
    the error list. ``drv`` (set by a subclass) has ``edge`` and ``tick``."""

    def __init__(self, dut, cfg, rng, sabotage=False, trace=False):
        self.dut, self.rng, self.sabotage, self.trace = dut, rng, sabotage, trace
        self.top = IKCoprocessor(ROBOT, cfg)
        self.model = BusModel(self.top, FixedSolver(ROBOT, cfg))
        regmap = self.top.regmap
        self.defined = sorted(set(regmap.by_addr()) | set(regmap.float_parts()))
        self.n_addr = 1 << regmap.addr_bits
        self.bw = regmap.bus_width
        self.errors, self.counts, self.t = [], {}, 0
        self.debug_checked = 0      # VALUE_*/TERM_* reads the model predicted
        # A few valid poses (codes), written whole now and then so that computations succeed.
        q = rng.uniform(-np.pi, np.pi, (32, N_JOINTS))
        p, R = fk(ROBOT, q)
        codes, _ = fixed_inputs(p, R, q + rng.uniform(-0.05, 0.05, q.shape), cfg.fmt)
        self.good = [[int(codes[k][i]) for k in INPUTS] for i in range(len(p))]

    def check(self, ok, msg):
        if not ok and len(self.errors) < 10:
            self.errors.append(f"transaction {self.t}, edge {self.drv.edge}: {msg}")

    def log(self, fmt, *args):
        if self.trace:
            self.dut._log.info(fmt, *args)

    def sabotage_start(self, addr, data):
        """With ``sabotage``: a wrong expectation for a computation just started."""
        if (self.sabotage and addr == Reg.CONTROL and data & ControlBit.START.mask
                and self.model.run is not None):
            self.model.run.out.status ^= StatusBit.DONE.mask

    async def reset(self, cycles):
        await FallingEdge(self.dut.clk)
        self.dut.rst.value = 1
        for _ in range(cycles):
            await self.drv.tick()
        await FallingEdge(self.dut.clk)
        self.dut.rst.value = 0
        self.model.reset()

    def pose_writes(self):
        """(address, code) of a whole valid pose and current joints."""
        row = self.good[int(self.rng.integers(0, len(self.good)))]
        return [((POSE_BASE + i) if i < 12 else (CURRENT_BASE + i - 12), c & ((1 << self.bw) - 1))
                for i, c in enumerate(row)]

    def finish(self, what, seed, n, watch):
        """Log the run and fail with the seed on any error."""
        ends = {}
        for out, _ in self.model.computations.values():
            k = "done" if out.joints is not None else f"err {out.err_code:#x}"
            ends[k] = ends.get(k, 0) + 1
        self.dut._log.info("fuzz %s seed %d: %d transactions, %d edges, %s; distinct "
                           "computations: %s; %d VALUE_*/TERM_* reads checked", what, seed,
                           self.t, self.drv.edge, self.counts, ends, self.debug_checked)
        errors = self.errors + watch.bad
        assert not errors, f"FUZZ_SEED={seed} FUZZ_N={n}:\n" + "\n".join(errors)

    def rand_addr(self):
        r = self.rng.random()
        if r < 0.55:
            return int(self.rng.choice(self.defined[:64]))    # ID .. results, terms: common
        if r < 0.8:
            return int(self.rng.choice(self.defined))
        return int(self.rng.integers(0, self.n_addr))         # anything, undefined included

    def rand_data(self):
        r, bw = self.rng.random(), self.bw
        if r < 0.3:
            return int(self.rng.integers(-64, 64)) & ((1 << bw) - 1)
        if r < 0.5:
            return int(self.rng.choice([0, 1, 2, 3, 0x8000, 0x7FFF, 0xFFFF]))
        return int(self.rng.integers(0, 1 << bw))


class BusFuzz(RandomTraffic):
    """Random transactions against the RTL, each checked against :class:`BusModel`."""

    KINDS = ("read", "write", "control", "pin", "wait", "idle", "pose", "reset")
    WEIGHTS = (0.38, 0.23, 0.1, 0.06, 0.1, 0.07, 0.03, 0.03)

    def __init__(self, dut, cfg, rng, sabotage=False, trace=False):
        super().__init__(dut, cfg, rng, sabotage, trace)
        self.drv = HostBus(dut, cfg.width, period_ns=PERIOD_NS,
                           slow=slow_accesses(self.top.regmap))
        dut.rst.value = 0

    async def read(self, addr, ws):
        e, v = await self.drv.access(addr, False, 0, wait_states=ws, idle=False,
                                     check=self.check)
        self.log("edge %d: read 0x%03X -> 0x%X", e, addr, v)
        want = self.model.read(e, addr)
        if want is not None:
            self.check(v == want, f"read 0x{addr:03X} = 0x{v:X}, model 0x{want:X}")
            self.debug_checked += addr in self.model.debug
        return v

    async def write(self, addr, data, ws):
        e, _ = await self.drv.access(addr, True, data, wait_states=ws, idle=False,
                                     check=self.check)
        model = self.model
        model.write(e, addr, data)
        self.log("edge %d: write 0x%03X <- 0x%X (run %s)", e, addr, data, model.run)
        self.sabotage_start(addr, data)

    async def pin(self):
        """A Start on the pin, held high for a few cycles: one Start only."""
        dut, drv = self.dut, self.drv
        dut.start.value = 1
        await drv.tick()
        self.model.start(drv.edge)
        self.log("edge %d: start pin (run %s)", drv.edge, self.model.run)
        for _ in range(int(self.rng.integers(0, 4))):
            await drv.tick()
        await FallingEdge(dut.clk)
        dut.start.value = 0

    async def wait_end(self):
        """Wait for End/Err, edge-exact against the model."""
        dut, drv, model = self.dut, self.drv, self.model
        model.busy(drv.edge + 1)
        end = model.run.end if model.run is not None else None
        for _ in range(self.top.cycles + 2):
            await drv.tick()
            await ReadOnly()
            if raw_bits(dut.done) == "1" or raw_bits(dut.err) == "1":
                break
        if end is not None and drv.edge != end:
            await FallingEdge(dut.clk)
            code = await self.read(Reg.ERR_CODE, 0)
            self.check(False, f"End/Err after edge {drv.edge}, model {end} (ERR_CODE "
                              f"0x{code:X}, inputs {model.host})")
        await FallingEdge(dut.clk)

    async def pose(self):
        """A whole valid pose and current joints (the computation after it succeeds)."""
        writes = self.pose_writes()
        for addr, c in writes:
            await FallingEdge(self.dut.clk)
            await self.write(addr, c, int(self.rng.integers(0, 3)))
        self.t += len(writes) - 1

    async def step(self):
        """One random transaction, then End/Err checked against the model."""
        rng, dut = self.rng, self.dut
        kind = str(rng.choice(self.KINDS, p=self.WEIGHTS))
        self.counts[kind] = self.counts.get(kind, 0) + 1
        ws = int(rng.integers(0, 8))
        await FallingEdge(dut.clk)
        if kind == "read":
            await self.read(self.rand_addr(), ws)
        elif kind == "write":
            await self.write(self.rand_addr(), self.rand_data(), ws)
        elif kind == "control":
            await self.write(Reg.CONTROL, int(rng.choice([1, 1, 2, 3, 0, 4, self.rand_data()])),
                             ws)
        elif kind == "pin":
            await self.pin()
        elif kind == "wait":
            await self.wait_end()
        elif kind == "idle":
            for _ in range(int(rng.integers(1, 40))):
                await self.drv.tick()
        elif kind == "pose":
            await self.pose()
        elif kind == "reset":
            await self.reset(int(rng.integers(1, 4)))
        await ReadOnly()
        done, err = self.model.lines(self.drv.edge + 1)
        irq = self.model.irq(self.drv.edge + 1)
        got = (raw_bits(dut.done), raw_bits(dut.err), raw_bits(dut.irq))
        self.check(got == (str(done), str(err), str(irq)),
                   f"after {kind}: End/Err/irq = {'/'.join(got)}, model {done}/{err}/{irq}")
        self.t += 1


@cocotb.test()
async def fuzz_bus(dut):
    cfg = harness.config_from_env()
    seed = int(os.environ.get("FUZZ_SEED", harness.seed_from_env()))
    n = int(os.environ.get("FUZZ_N", harness.vectors_from_env(1000)))
    cocotb.start_soon(Clock(dut.clk, PERIOD_NS, unit="ns").start())
    fz = BusFuzz(dut, cfg, np.random.default_rng(seed),
                 sabotage=os.environ.get("FUZZ_SABOTAGE") == "1",
                 trace=os.environ.get("FUZZ_TRACE") == "1")
    await fz.reset(3)
    watch = OutputWatch(dut)
    while fz.t < n and not fz.errors:
        await fz.step()
    fz.finish("native", seed, n, watch)
