# amaranth: UnusedElaboratable=no
"""Seeded bus fuzzing of `ikcordic_top` (run through sim/test_fuzz.py and `make fuzz`).

Random transactions: reads and writes of random addresses (defined, read-only, undefined),
random data, random wait states and gaps, Start by the pin and by CONTROL (often while
busy), waits for End/Err, idle stretches, resets at random moments (also mid-computation),
and whole valid poses now and then so that computations also succeed. Every read, the End
and Err lines after every transaction and the edge on which a computation ends are checked
against `bus_model.BusModel` (register file, STATUS/ERR_CODE/CYCLES, the CM's state machine,
results from the bit-exact model); `hold` is checked on every access and every output port on
every cycle for X/U.

``FUZZ_SEED`` and ``FUZZ_N`` (transactions) reproduce a run; the seed is in the failure message.
``FUZZ_SABOTAGE=1`` makes the model expect a wrong STATUS after every Start (to show that the
fuzz test does catch a wrong expectation: the run must fail).
"""

import os

import cocotb
import numpy as np
from cocotb.clock import Clock
from cocotb.triggers import FallingEdge, ReadOnly, RisingEdge
from cocotb.utils import get_sim_time

from ikcordic.coproc.regmap import CURRENT_BASE, POSE_BASE, ControlBit, Reg
from ikcordic.coproc.top import IKCoprocessor
from ikcordic.ik.solvers import FixedSolver, fixed_inputs
from ikcordic.model.fk import fk
from ikcordic.robot import Robot

import harness
from bus_model import INPUTS, BusModel, OutputWatch

ROBOT = Robot.load("paper")


def _bits(h) -> str:
    return h._handle.get_signal_val_binstr()


PERIOD_NS = 10


class Driver:
    """Pin wiggles for one transaction at a time. ``edge``: the number of the last rising
    clock edge (from the simulation time, so that no edge goes uncounted)."""

    def __init__(self, dut):
        self.dut = dut
        for s in (dut.cs, dut.rd, dut.wr, dut.start, dut.rst):
            s.value = 0
        dut.gab.value = 0
        dut.gdb_w.value = 0

    @property
    def edge(self) -> int:
        return int(get_sim_time(unit="ns") // PERIOD_NS)

    async def tick(self):
        await RisingEdge(self.dut.clk)

    async def access(self, addr, write, data, wait_states, check):
        """At a falling edge: raise the strobe; returns (edge of the access, read data)."""
        d = self.dut
        d.gab.value = addr
        d.gdb_w.value = data
        d.cs.value = 1
        (d.wr if write else d.rd).value = 1
        await ReadOnly()
        check(_bits(d.hold) == "1", f"hold low before the access to 0x{addr:03X}")
        await self.tick()
        e = self.edge
        await ReadOnly()
        check(_bits(d.hold) == "0", f"hold high after the first cycle at 0x{addr:03X}")
        value = int(_bits(d.gdb_r), 2)
        for _ in range(wait_states):
            await self.tick()
        await FallingEdge(d.clk)
        d.cs.value = d.rd.value = d.wr.value = 0
        return e, value


@cocotb.test()
async def fuzz_bus(dut):
    cfg = harness.config_from_env()
    seed = int(os.environ.get("FUZZ_SEED", harness.seed_from_env()))
    n = int(os.environ.get("FUZZ_N", harness.vectors_from_env(1000)))
    sabotage = os.environ.get("FUZZ_SABOTAGE") == "1"
    rng = np.random.default_rng(seed)
    top = IKCoprocessor(ROBOT, cfg)
    model = BusModel(top, FixedSolver(ROBOT, cfg))
    regmap = top.regmap
    defined = sorted(regmap.by_addr())
    n_addr = 1 << regmap.addr_bits
    bw = regmap.bus_width
    errors, counts = [], {}

    def check(ok, msg):
        if not ok and len(errors) < 10:
            errors.append(f"transaction {t}, edge {drv.edge}: {msg}")

    cocotb.start_soon(Clock(dut.clk, PERIOD_NS, unit="ns").start())
    drv = Driver(dut)
    t = 0

    async def do_reset(cycles):
        await FallingEdge(dut.clk)
        dut.rst.value = 1
        for _ in range(cycles):
            await drv.tick()
        await FallingEdge(dut.clk)
        dut.rst.value = 0
        model.reset()

    await do_reset(3)
    watch = OutputWatch(dut)

    # A few valid poses (codes), written whole now and then so that computations succeed.
    q = rng.uniform(-np.pi, np.pi, (32, 6))
    p, R = fk(ROBOT, q)
    codes, _ = fixed_inputs(p, R, q + rng.uniform(-0.05, 0.05, q.shape), cfg.fmt)
    good = [[int(codes[k][i]) for k in INPUTS] for i in range(len(p))]

    def rand_addr():
        r = rng.random()
        if r < 0.55:
            return int(rng.choice(defined[:64]))          # ID .. results, terms: common
        if r < 0.8:
            return int(rng.choice(defined))
        return int(rng.integers(0, n_addr))               # anything, undefined included

    def rand_data():
        r = rng.random()
        if r < 0.3:
            return int(rng.integers(-64, 64)) & ((1 << bw) - 1)
        if r < 0.5:
            return int(rng.choice([0, 1, 2, 3, 0x8000, 0x7FFF, 0xFFFF]))
        return int(rng.integers(0, 1 << bw))

    trace = os.environ.get("FUZZ_TRACE") == "1"

    async def read(addr, ws):
        e, v = await drv.access(addr, False, 0, ws, check)
        if trace:
            dut._log.info("edge %d: read 0x%03X -> 0x%X", e, addr, v)
        want = model.read(e, addr)
        if want is not None:
            check(v == want, f"read 0x{addr:03X} = 0x{v:X}, model 0x{want:X}")
        return v

    async def write(addr, data, ws):
        e, _ = await drv.access(addr, True, data, ws, check)
        model.write(e, addr, data)
        if trace:
            dut._log.info("edge %d: write 0x%03X <- 0x%X (run %s)", e, addr, data, model.run)
        if sabotage and addr == Reg.CONTROL and data & ControlBit.START.mask and model.run is not None:
            model.run.out.status ^= 1 << 1

    while t < n:
        kind = str(rng.choice(["read", "write", "control", "pin", "wait", "idle", "pose", "reset"],
                          p=[0.38, 0.23, 0.1, 0.06, 0.1, 0.07, 0.03, 0.03]))
        counts[kind] = counts.get(kind, 0) + 1
        ws = int(rng.integers(0, 8))
        await FallingEdge(dut.clk)
        if kind == "read":
            await read(rand_addr(), ws)
        elif kind == "write":
            await write(rand_addr(), rand_data(), ws)
        elif kind == "control":
            await write(Reg.CONTROL, int(rng.choice([1, 1, 2, 3, 0, 4, rand_data()])), ws)
        elif kind == "pin":
            dut.start.value = 1
            await drv.tick()
            model.start(drv.edge)
            if trace:
                dut._log.info("edge %d: start pin (run %s)", drv.edge, model.run)
            for _ in range(int(rng.integers(0, 4))):       # held high: one Start only
                await drv.tick()
            await FallingEdge(dut.clk)
            dut.start.value = 0
        elif kind == "wait":                                 # for End/Err, edge-exact
            model.busy(drv.edge + 1)
            end = model.run.end if model.run is not None else None
            for _ in range(top.cycles + 2):
                await drv.tick()
                await ReadOnly()
                if _bits(dut.done) == "1" or _bits(dut.err) == "1":
                    break
            if end is not None:
                if drv.edge != end:
                    await FallingEdge(dut.clk)
                    code = await read(Reg.ERR_CODE, 0)
                    check(False, f"End/Err after edge {drv.edge}, model {end} (ERR_CODE "
                                 f"0x{code:X}, inputs {model.host})")
            await FallingEdge(dut.clk)
        elif kind == "idle":
            for _ in range(int(rng.integers(1, 40))):
                await drv.tick()
        elif kind == "pose":
            row = good[int(rng.integers(0, len(good)))]
            for i, c in enumerate(row):
                await FallingEdge(dut.clk)
                addr = (POSE_BASE + i) if i < 12 else (CURRENT_BASE + i - 12)
                await write(addr, c & ((1 << bw) - 1), int(rng.integers(0, 3)))
            t += len(row) - 1
        elif kind == "reset":
            await do_reset(int(rng.integers(1, 4)))
        await ReadOnly()
        done, err = model.lines(drv.edge + 1)
        check((_bits(dut.done), _bits(dut.err)) == (str(done), str(err)),
              f"after {kind}: End/Err = {_bits(dut.done)}/{_bits(dut.err)}, model {done}/{err}")
        t += 1
        if errors:
            break
    errors += watch.bad
    ends = {}
    for out in model.computations.values():
        k = "done" if out.joints is not None else f"err {out.err_code:#x}"
        ends[k] = ends.get(k, 0) + 1
    dut._log.info("fuzz seed %d: %d transactions, %d edges, %s; distinct computations: %s",
                  seed, t, drv.edge, counts, ends)
    assert not errors, f"FUZZ_SEED={seed} FUZZ_N={n}:\n" + "\n".join(errors)
