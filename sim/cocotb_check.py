# amaranth: UnusedElaboratable=no
"""cocotb tests of the self-check (run through sim/test_check.py, on `ikcordic_top` built with
``describe(..., check=True)``): its timing, its STATUS bits and interrupt, Start while it
runs, and that it catches a wrong result (a flip-flop upset injected into the simulator).

The rules under test (``coproc.cm``, the register map): End and the joints at the same edge
as without the check, BUSY held; STATUS.CHECKED ``top.check_cycles`` edges after End, with
its IRQ_PENDING bit one edge later; a failed check ends with Err, ERR_CODE CHECK_MISMATCH and
DONE cleared; an error before End (unreachable, invalid) is not followed by a check; joints
whose forward kinematics is off the pose end with Err, ERR_CODE FK_RESIDUAL and
STATUS.FK_RESIDUAL. (That the forward kinematics catches what both computations get wrong
alike, a stuck core output, is sim/test_faults.py's; that its residuals are bit-exact,
sim/test_top.py's check variant.)
"""

import cocotb
import numpy as np
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, FallingEdge, ReadOnly, RisingEdge

from ikcordic.coproc.regmap import (
    CONFIG_CHECK_BIT,
    CURRENT_BASE,
    POSE_BASE,
    RESULT_BASE,
    ControlBit,
    ErrCode,
    IrqBit,
    Reg,
    StatusBit,
)
from ikcordic.coproc.top import IKCoprocessor
from ikcordic.ik.equations import CURRENT_INPUTS, POSE_INPUTS
from ikcordic.ik.fkcheck import DIRECTION_RESIDUALS, POSITION_RESIDUALS, FkChecker
from ikcordic.ik.solvers import FixedSolver, fixed_inputs
from ikcordic.model.fk import fk
from ikcordic.robot import N_JOINTS, Robot
from ikcordic.rtlsim.bus import HostBus, read_bits
from ikcordic.tools.accuracy import regular_joints

import harness

ROBOT = Robot.load("paper")
S = StatusBit


async def setup(dut):
    cocotb.start_soon(Clock(dut.clk, 10, unit="ns").start())
    dut.rst.value = 1
    bus = HostBus(dut, harness.config_from_env().width, 0, period_ns=10)
    await ClockCycles(dut.clk, 3)
    await FallingEdge(dut.clk)
    dut.rst.value = 0
    return bus


def cases(top, n, seed=3):
    """(pose codes, current codes, model result row) for n regular poses, one unreachable."""
    rng = np.random.default_rng(seed)
    q = regular_joints(ROBOT, top.cfg.fmt, rng, n)
    p, R = fk(ROBOT, q)
    cur = q + rng.uniform(-0.05, 0.05, q.shape)
    p[-1] *= 2.5                                     # out of reach
    codes, _ = fixed_inputs(p, R, cur, top.cfg.fmt)
    res = FixedSolver(ROBOT, top.cfg).solve(p, R, cur)
    return [([int(codes[k][i]) for k in POSE_INPUTS], [int(codes[k][i]) for k in CURRENT_INPUTS],
             res, i) for i in range(n)]


async def write_inputs(bus, pose, current):
    for i, c in enumerate(pose):
        await bus.write(POSE_BASE + i, c)
    for i, c in enumerate(current):
        await bus.write(CURRENT_BASE + i, c)


async def start_pin(dut):
    """Pulse Start; returns after the edge that samples it (edge 0)."""
    await FallingEdge(dut.clk)
    dut.start.value = 1
    await RisingEdge(dut.clk)
    await FallingEdge(dut.clk)
    dut.start.value = 0


async def edges_until(dut, line, limit=2000):
    """Rising edges (from now, between edges) until ``line`` reads 1."""
    for k in range(limit):
        await ReadOnly()
        if read_bits(line):
            await FallingEdge(dut.clk)
            return k
        await RisingEdge(dut.clk)
    raise AssertionError(f"{line._path} did not rise within {limit} edges")


@cocotb.test()
async def check_timing_status_and_irq(dut):
    """End with DONE and BUSY, the joints readable; CHECKED check_cycles edges later, BUSY
    low, the interrupt one edge after that; joints equal the bit-exact model; an unreachable
    pose ends with Err at its usual edge and no check."""
    top = IKCoprocessor(ROBOT, harness.config_from_env(), check=True)
    bus = await setup(dut)
    config = await bus.read(Reg.CONFIG)
    assert config >> CONFIG_CHECK_BIT & 1, hex(config)
    await bus.write(Reg.IRQ_ENABLE, IrqBit.CHECKED.mask)
    for pose, current, res, i in cases(top, 6):
        await write_inputs(bus, pose, current)
        await start_pin(dut)
        to_end = 1 + await edges_until(dut, dut.err if res.status[i] else dut.done)
        status = await bus.read(Reg.STATUS)
        if res.status[i]:                            # unreachable: Err, no check
            assert to_end == int(await bus.read(Reg.CYCLES)), to_end
            assert status & S.ERR.mask and not status & (S.BUSY.mask | S.CHECKED.mask), \
                hex(status)
            assert await bus.read(Reg.ERR_CODE) == ErrCode.UNREACHABLE
            continue
        assert to_end == top.cycles, (to_end, top.cycles)
        assert status & S.DONE.mask and status & S.BUSY.mask and not status & S.CHECKED.mask, \
            hex(status)
        joints = [await bus.read_signed(RESULT_BASE + k) for k in range(N_JOINTS)]
        want = [int(v) for v in top.cfg.fmt.to_code(res.q[i])]
        assert joints == want, (joints, want)
        await edges_until(dut, dut.irq)            # the bus reads above took some edges
        status = await bus.read(Reg.STATUS)
        assert status & S.CHECKED.mask and status & S.DONE.mask, hex(status)
        assert not status & (S.BUSY.mask | S.ERR.mask), hex(status)
        # End and CHECKED both happened (pending latches every event; only CHECKED is enabled)
        assert await bus.read(Reg.IRQ_PENDING) == IrqBit.DONE.mask | IrqBit.CHECKED.mask
        await bus.write(Reg.IRQ_PENDING, (1 << len(IrqBit)) - 1)
    # the exact edge of CHECKED: start, wait for End, then count without bus traffic
    pose, current, res, i = cases(top, 2, seed=5)[0]
    await write_inputs(bus, pose, current)
    await start_pin(dut)
    await edges_until(dut, dut.done)
    # CHECKED check_cycles edges after End's edge, its interrupt one edge later
    assert await edges_until(dut, dut.irq) == top.check_cycles + 1


@cocotb.test()
async def check_start_while_checking_is_refused(dut):
    """A Start between End and CHECKED is misuse (BUSY): BUS_ERR, ignored, the check ends
    as it would have."""
    top = IKCoprocessor(ROBOT, harness.config_from_env(), check=True)
    bus = await setup(dut)
    pose, current, res, i = cases(top, 2, seed=7)[0]
    await write_inputs(bus, pose, current)
    await start_pin(dut)
    await edges_until(dut, dut.done)
    await bus.write(Reg.CONTROL, ControlBit.START.mask)
    status = await bus.read(Reg.STATUS)
    assert status & S.BUS_ERR.mask and status & S.DONE.mask and status & S.BUSY.mask, \
        hex(status)
    status = await bus.wait_checked()
    assert status & S.CHECKED.mask and not status & S.ERR.mask, hex(status)
    joints = [await bus.read_signed(RESULT_BASE + k) for k in range(N_JOINTS)]
    assert joints == [int(v) for v in top.cfg.fmt.to_code(res.q[i])]


async def _flip(dut, handle, bit):
    v = read_bits(handle)
    handle.value = v ^ (1 << bit)


@cocotb.test()
async def check_catches_an_upset(dut):
    """A joint register flipped during the check, an input the first computation latched
    flipped before the second one reads it (a position: other joints; a rotation entry: not a
    rotation any more): Err, ERR_CODE CHECK_MISMATCH, DONE cleared; the next computation is
    checked again."""
    top = IKCoprocessor(ROBOT, harness.config_from_env(), check=True)
    bus = await setup(dut)
    pose, current, res, i = cases(top, 2, seed=9)[0]
    for handle, bit, at in ((dut.cm.local__status__joints__2, 9, 40),
                            (dut.io.v_px, 5, -100), (dut.io.v_nz, 10, -150)):
        await write_inputs(bus, pose, current)
        await start_pin(dut)
        if at < 0:                                   # during the first computation
            await ClockCycles(dut.clk, top.cycles + at)
            await FallingEdge(dut.clk)
            await _flip(dut, handle, bit)
        await edges_until(dut, dut.done)
        if at > 0:                                   # during the check
            await ClockCycles(dut.clk, at)
            await FallingEdge(dut.clk)
            await _flip(dut, handle, bit)
        status = await bus.wait_checked()
        assert status & S.ERR.mask and not status & (S.DONE.mask | S.CHECKED.mask), hex(status)
        assert await bus.read(Reg.ERR_CODE) == ErrCode.CHECK_MISMATCH
    await write_inputs(bus, pose, current)         # no fault: checked
    await bus.start()
    await bus.wait_end()
    status = await bus.wait_checked()
    assert status & S.CHECKED.mask and not status & S.ERR.mask, hex(status)


@cocotb.test()
async def check_flags_joints_off_the_pose(dut):
    """A joint the check computes the forward kinematics of, wrong with its parity bit right
    (the register and its parity bit both flipped right after the relatch: a wrong value
    written consistently, which neither parity nor the comparison sees): Err, ERR_CODE
    FK_RESIDUAL, STATUS.FK_RESIDUAL, DONE cleared; the residual of the joint's direction
    (VALUE_FK_E_N2 .. : q5 turns n and a about their third axis) is over its bound, as the
    bit-exact model computes it with that joint."""
    top = IKCoprocessor(ROBOT, harness.config_from_env(), check=True)
    bus = await setup(dut)
    pose, current, res, i = cases(top, 2, seed=5)[0]
    reg = top.schedule.registers["fk_q5"]
    data = getattr(dut.io, f"local__file__{reg}")
    parity = getattr(dut.io, f"local__file_parity__{reg}")
    await write_inputs(bus, pose, current)
    await start_pin(dut)
    await edges_until(dut, dut.done)            # the relatch wrote the register at End's edge
    await _flip(dut, data, 10)                  # 1024 LSB: 0.25 rad
    await _flip(dut, parity, 0)
    status = await bus.wait_checked()
    assert status & S.ERR.mask and status & S.FK_RESIDUAL.mask, hex(status)
    assert not status & (S.DONE.mask | S.CHECKED.mask), hex(status)
    assert await bus.read(Reg.ERR_CODE) == ErrCode.FK_RESIDUAL
    # the model with that joint: the same residuals, over the bound
    q = top.cfg.fmt.to_code(res.q[i]).astype(np.int64)
    wrong = q.copy()
    wrong[4] ^= 1 << 10
    checker = FkChecker(ROBOT, top.cfg)
    codes = {k: np.array([v]) for k, v in zip(POSE_INPUTS, pose)}
    expect = checker.fixed(codes, wrong[None, :])
    assert expect["failed"][0]
    for name in POSITION_RESIDUALS + DIRECTION_RESIDUALS:
        got = await bus.read_signed(top.regmap[f"VALUE_{name.upper()}"].addr)
        assert got == int(expect[name][0]), (name, got, int(expect[name][0]))
    await write_inputs(bus, pose, current)         # no fault: checked, the flag cleared
    await bus.start()
    await bus.wait_end()
    status = await bus.wait_checked()
    assert status & S.CHECKED.mask and not status & (S.ERR.mask | S.FK_RESIDUAL.mask), \
        hex(status)


@cocotb.test()
async def check_trace_parity(dut):
    """The trace RAM's parity (the same IO in the design with and without the check): a bit of
    a value's trace word flipped (in its own bank, at its row) reads back flipped, with
    STATUS.TRACE_PARITY set (sticky, a read later); CONTROL.CLEAR clears it; a word without
    a flip does not set it."""
    top = IKCoprocessor(ROBOT, harness.config_from_env(), check=True)
    bus = await setup(dut)
    pose, current, res, i = cases(top, 2, seed=7)[0]
    await write_inputs(bus, pose, current)
    await bus.start()
    await bus.wait_end()
    assert (await bus.wait_checked()) & S.CHECKED.mask
    sched, producer = top.schedule, top.graph.producer()
    value = "pwy"
    port = sched.result_ports(producer[value])[producer[value].outs.index(value)]
    row, addr = top.regmap.trace_rows[value], top.regmap[f"VALUE_{value.upper()}"].addr
    other = top.regmap["VALUE_PWX"].addr
    good = await bus.read(addr)
    assert good == int(res.values[value][i]) & 0xFFFF
    assert not (await bus.read(Reg.STATUS)) & S.TRACE_PARITY.mask
    word = getattr(dut.io, f"trace_{port}")[row]
    await FallingEdge(dut.clk)
    await _flip(dut, word, 3)
    assert await bus.read(addr) == good ^ (1 << 3)
    assert (await bus.read(Reg.STATUS)) & S.TRACE_PARITY.mask
    await bus.write(Reg.CONTROL, ControlBit.CLEAR.mask)
    assert not (await bus.read(Reg.STATUS)) & S.TRACE_PARITY.mask
    await bus.read(other)
    assert not (await bus.read(Reg.STATUS)) & S.TRACE_PARITY.mask
