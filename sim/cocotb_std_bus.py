# amaranth: UnusedElaboratable=no
"""cocotb tests of the AXI4-Lite and Wishbone wrappers (`ikcordic_axil`, `ikcordic_wb`; run
through sim/test_std_bus.py), driven by third-party bus models (cocotbext-axi's
AxiLiteMaster, cocotbext-wishbone's WishboneMaster; `ikcordic.rtlsim.std_bus`).

The same end-to-end checks as the native bus (sim/cocotb_top.py's scoreboard: status, error
code, cycles, joints, H1..H8 and every VALUE_* register, read over the wrapper, bit for bit
against the fixed model) with random back-pressure on every channel, polling and
interrupt-driven hosts; reads and writes issued concurrently during a computation; every misuse the register map
defines answered with SLVERR / ERR and BUS_ERR, every legal access with OKAY / ACK; the
interrupt's enable, pending and clear rules. The toplevel's name picks the bus.
"""

import cocotb
import numpy as np
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, FallingEdge, ReadOnly

from ikcordic.coproc.regmap import (
    CURRENT_BASE,
    POSE_BASE,
    RESULT_BASE,
    ControlBit,
    IrqBit,
    Reg,
    StatusBit,
)
from ikcordic.coproc.top import IKCoprocessor
from ikcordic.ik.equations import CURRENT_INPUTS, POSE_INPUTS
from ikcordic.ik.solvers import fixed_inputs
from ikcordic.model.circle import circle_poses
from ikcordic.rtlsim.std_bus import host_for
from ikcordic.robot import N_JOINTS

import harness
from bus_model import OutputWatch
from cocotb_top import (
    ROBOT,
    TopScoreboard,
    not_rotation_scale,
    pose_codes,
    poses,
    read_debug,
    run_pose,
    write_inputs,
)

PERIOD_NS = 10
PORTS = {"axil": ("s_axil_awready", "s_axil_wready", "s_axil_bvalid", "s_axil_bresp",
                  "s_axil_arready", "s_axil_rvalid", "s_axil_rdata", "s_axil_rresp", "irq"),
         "wb": ("wb_dat_o", "wb_ack_o", "wb_err_o", "wb_stall_o", "irq")}
START, CLEAR = ControlBit.START.mask, ControlBit.CLEAR.mask
DONE, ERR = IrqBit.DONE.mask, IrqBit.ERR.mask


def bus_of(dut) -> str:
    return dut._name.lower().removeprefix("ikcordic_")


async def setup(dut):
    cfg = harness.config_from_env()
    top = IKCoprocessor(ROBOT, cfg)
    cocotb.start_soon(Clock(dut.clk, PERIOD_NS, unit="ns").start())
    dut.rst.value = 1
    # not at time 0 (std_bus.host_for)
    await ClockCycles(dut.clk, 1)
    host = host_for(bus_of(dut), dut, top.regmap, cfg.width, period_ns=PERIOD_NS)
    await ClockCycles(dut.clk, 2)
    await FallingEdge(dut.clk)
    dut.rst.value = 0
    await ClockCycles(dut.clk, 2)
    await FallingEdge(dut.clk)
    return top, host, OutputWatch(dut, PORTS[bus_of(dut)])


def check_watch(watch):
    assert not watch.bad, "\n".join(watch.bad)


@cocotb.test()
async def std_random_poses(dut):
    """Random, boundary, singular, unreachable and circle poses under random back-pressure
    (none, light, heavy), polling and interrupt-driven in turn; every register checked."""
    top, host, watch = await setup(dut)
    rng = np.random.default_rng(harness.seed_from_env())
    n = harness.vectors_from_env(40)
    p, R, cur = poses(rng, n, top.cfg.fmt.lsb)
    sb = TopScoreboard(dut, top)
    await host.enable_irq()
    for i in range(len(p)):
        host.pause(rng, float(rng.choice([0.0, 0.3, 0.6])))
        host.use_irq = bool(i % 2)
        await run_pose(host, top, sb, p[i], R[i], cur[i], f"pose {i}")
        assert len(sb.errors) < 5, "\n".join(sb.errors)
    dut._log.info("%s: poses %s, %d register checks, %d accesses, %d interrupts",
                  bus_of(dut), sb.counts, sb.checked_values, host.accesses, host.irqs)
    assert not sb.errors, "\n".join(sb.errors)
    assert host.errors == 0 and host.irqs == len(p) // 2
    assert sb.counts.get("ok", 0) >= n // 3 and sb.counts.get("unreachable", 0) >= 1 \
        and sb.counts.get("singular", 0) >= 1 and sb.counts.get("invalid", 0) >= 1, sb.counts
    check_watch(watch)


@cocotb.test()
async def std_concurrent_during_computation(dut):
    """While the co-processor computes one pose: reads of STATUS, CYCLES and JOINT_Qn and
    writes of the next pose, issued together (AXI: on independent channels, in flight at once;
    Wishbone: one pipelined cycle), under back-pressure. The reads see BUSY and the previous
    joints, the writes are OKAY and go to the next computation: each Start solves the pose
    written during the one before (every register checked)."""
    top, host, watch = await setup(dut)
    rng = np.random.default_rng(harness.seed_from_env() + 1)
    sb = TopScoreboard(dut, top)
    pc, Rc, q0 = circle_poses(ROBOT, points=8)
    mask = (1 << top.cfg.width) - 1
    await run_pose(host, top, sb, pc[1], Rc[1], q0, "before")
    previous = [j & mask for j in sb.joints]
    await write_inputs(host, *pose_codes(top, pc[2], Rc[2], q0))
    for k in range(3):
        host.pause(rng, (0.0, 0.2, 0.4)[k])
        await host.write(Reg.CONTROL, START)                   # solves pose k + 2
        pose, current = pose_codes(top, pc[k + 3], Rc[k + 3], q0)
        writes = [(POSE_BASE + i, True, c) for i, c in enumerate(pose)]
        writes += [(CURRENT_BASE + i, True, c) for i, c in enumerate(current)]
        rng.shuffle(writes)
        reads = [(RESULT_BASE + i, False, 0) for i in range(N_JOINTS)]
        ops = [(Reg.STATUS, False, 0), (Reg.CYCLES, False, 0)]
        for i in range(len(writes)):                          # reads early, between writes
            ops += [writes[i]] + ([reads[i]] if i < len(reads) else [])
        got = await host.concurrent(ops)
        assert not any(e for _, e in got), [hex(o[0]) for o, (_, e) in zip(ops, got) if e]
        read = {o[0]: host.unpack(o[0], w) for o, (w, _) in zip(ops, got) if not o[1]}
        assert read[Reg.STATUS] & StatusBit.BUSY.mask, hex(read[Reg.STATUS])
        assert 0 < read[Reg.CYCLES] < top.cycles, read[Reg.CYCLES]
        assert [read[RESULT_BASE + i] for i in range(N_JOINTS)] == previous, (read, previous)
        await host.wait_end()
        got = await host.results()
        got.update(await read_debug(host, top))
        assert got["joints"] is not None, got
        got["joints"] = [j & mask for j in got["joints"]]
        sb.check(f"solved while the next pose was written ({k})", pc[k + 2], Rc[k + 2], q0, got)
        assert got["joints"] != previous
        previous = got["joints"]
    assert not sb.errors, "\n".join(sb.errors)
    assert (await host.read(Reg.STATUS)) & StatusBit.BUS_ERR.mask == 0
    check_watch(watch)


def misuse_table(top, bus):
    """(label, addr, write, data, lanes, refused): every misuse the register map defines and a
    legal neighbour of each; ``refused`` from the map's access rules alone."""
    regs = top.regmap.by_addr()
    undefined = next(a for a in range(1 << top.regmap.addr_bits) if a not in regs)
    last = (1 << top.regmap.addr_bits) - 1
    px = POSE_BASE
    full = 0xF
    rows = [
        ("read ID", Reg.ID, False, 0, full, False),
        ("read undefined", undefined, False, 0, full, True),
        ("read the last address", last, False, 0, full, last not in regs),
        ("read CONTROL (write-only)", Reg.CONTROL, False, 0, full, True),
        ("write ID (read-only)", Reg.ID, True, 5, full, True),
        ("write JOINT_Q1 (read-only)", RESULT_BASE, True, 5, full, True),
        ("write undefined", undefined, True, 5, full, True),
        ("write POSE_PX, lanes 0-1", px, True, 0x1234, 0b0011, False),
        ("write POSE_PX, lanes 0-2", px, True, 0x1235, 0b0111, False),
        ("write POSE_PX, lane 0 only", px, True, 0x0077, 0b0001, True),
        ("write POSE_PX, lane 1 only", px, True, 0x7700, 0b0010, True),
        ("write POSE_PX, lanes 2-3 only", px, True, 0x12340000, 0b1100, True),
        ("write CONTROL, lane 0 only (CLEAR)", Reg.CONTROL, True, CLEAR, 0b0001, True),
        ("write IRQ_ENABLE", Reg.IRQ_ENABLE, True, 0, full, False),
        ("read IRQ_PENDING", Reg.IRQ_PENDING, False, 0, full, False),
    ]
    if bus == "wb":                # AxiLiteMaster strobes contiguous lanes only
        rows.append(("write POSE_PX, lanes 0 and 3", px, True, 0x99000099, 0b1001, True))
    return rows


@cocotb.test()
async def std_misuse_responses(dut):
    """Each access of the misuse table: an error response exactly where the map refuses it,
    BUS_ERR set exactly then (and cleared by CONTROL.CLEAR), no effect of a refused write;
    Start while busy: SLVERR/ERR, BUS_ERR, the computation undisturbed."""
    top, host, watch = await setup(dut)
    bus = bus_of(dut)
    value_px = 0
    for label, addr, write, data, lanes, refused in misuse_table(top, bus):
        word, error = await host.access(addr, write, data, lanes)
        assert error == refused, f"{bus} {label}: error response {error}, map says {refused}"
        status = await host.read(Reg.STATUS)
        assert bool(status & StatusBit.BUS_ERR.mask) == refused, f"{label}: STATUS 0x{status:X}"
        if refused and not write:
            assert word == 0, f"{label}: refused read returned 0x{word:X}"
        if addr == POSE_BASE and not refused:
            value_px = data & 0xFFFF
        assert await host.read(POSE_BASE) == value_px, label
        await host.write(Reg.CONTROL, CLEAR)
        assert not (await host.read(Reg.STATUS)) & StatusBit.BUS_ERR.mask
    # Start while busy: refused, flagged; the running computation ends normally.
    pc, Rc, q0 = circle_poses(ROBOT, points=8)
    sb = TopScoreboard(dut, top)
    await run_pose(host, top, sb, pc[1], Rc[1], q0, "first")
    await host.write(Reg.CONTROL, START)
    _, error = await host.access(Reg.CONTROL, True, START)
    assert error, "Start while busy: no error response"
    await host.wait_end()
    status = await host.read(Reg.STATUS)
    assert status & StatusBit.BUS_ERR.mask and status & StatusBit.DONE.mask, hex(status)
    assert await host.read(Reg.CYCLES) == top.cycles
    check_watch(watch)


@cocotb.test()
async def std_interrupt(dut):
    """IRQ_ENABLE selects, IRQ_PENDING latches End and Err, a write of 1 clears, reset
    clears; the irq pin follows pending & enable."""
    top, host, watch = await setup(dut)
    pc, Rc, q0 = circle_poses(ROBOT, points=8)
    sb = TopScoreboard(dut, top)

    async def irq():
        await ReadOnly()
        v = str(dut.irq.value)
        await FallingEdge(dut.clk)
        return v

    await host.enable_irq(ERR)
    await run_pose(host, top, sb, pc[1], Rc[1], q0, "done, ERR enabled only")
    assert await host.read(Reg.IRQ_PENDING) == DONE and await irq() == "0"
    await host.write(Reg.IRQ_ENABLE, DONE)
    assert await irq() == "1"
    await host.write(Reg.IRQ_PENDING, ERR)               # clears nothing pending
    assert await host.read(Reg.IRQ_PENDING) == DONE and await irq() == "1"
    await host.write(Reg.IRQ_PENDING, DONE)
    assert await host.read(Reg.IRQ_PENDING) == 0 and await irq() == "0"
    # An error: ERR pending, DONE not.
    await host.enable_irq(DONE | ERR)
    await run_pose(host, top, sb, pc[1], Rc[1] * not_rotation_scale(top.cfg.fmt.lsb), q0,
                   "not a rotation")
    assert await host.read(Reg.IRQ_PENDING) == ERR and await irq() == "1"
    # Both pending, then reset: all clear, enable too.
    await run_pose(host, top, sb, pc[2], Rc[2], q0, "done after err")
    assert await host.read(Reg.IRQ_PENDING) == DONE | ERR
    dut.rst.value = 1
    await ClockCycles(dut.clk, 2)
    await FallingEdge(dut.clk)
    dut.rst.value = 0
    assert await irq() == "0"
    assert await host.read(Reg.IRQ_PENDING) == 0 and await host.read(Reg.IRQ_ENABLE) == 0
    assert not sb.errors, "\n".join(sb.errors)
    check_watch(watch)


@cocotb.test()
async def std_float_windows(dut):
    """The float windows as one 32-bit word per binary32 and two per binary64: the pose
    written as binary64, then as binary32, the joints and a branch read back in both
    formats, against floatio's model and the same codes through the fixed-point registers; a
    refused value (NaN) and a word past the windows answered as the register map says."""
    from ikcordic.coproc.bridge import words_end
    from ikcordic.coproc.floatio import BINARY32, BINARY64, from_code, to_code
    from ikcordic.coproc.regmap import FLOAT_INPUTS, INPUT_ERR_BASE, bus32_word

    from cocotb_top import _pattern

    top, host, watch = await setup(dut)
    rm, cfg = top.regmap, top.cfg
    w, fr = cfg.width, cfg.frac
    signed = lambda c: c - (1 << w) if c >> (w - 1) else c   # noqa: E731
    pc, Rc, q0 = circle_poses(ROBOT, points=8)
    rng = np.random.default_rng(harness.seed_from_env())

    async def put(f, bits):
        for k in range(f.parts // 2):
            await host.write(bus32_word(f.addr) + k, bits >> (32 * k) & 0xFFFFFFFF)

    async def get(f):
        out = 0
        for k in range(f.parts // 2):
            out |= await host.read(bus32_word(f.addr) + k) << (32 * k)
        return out

    for ieee, short in ((BINARY64, "F64"), (BINARY32, "F32")):
        host.pause(rng, 0.3)
        codes, _ = fixed_inputs(pc[2][None], Rc[2][None], q0[None], cfg.fmt)
        values = [float(cfg.fmt.to_float(codes[k][0])) - 0.4 * cfg.fmt.lsb
                  for k in POSE_INPUTS + CURRENT_INPUTS]
        want = []
        for name, v in zip(FLOAT_INPUTS, values):
            bits = _pattern(v, ieee)
            await put(rm.float_named(f"{short}_{name}"), bits)
            want.append(to_code(bits, ieee, w, fr))
        assert [signed(await host.read(rm[n].addr)) for n in FLOAT_INPUTS] == want
        await host.start()
        await host.wait_end()
        by_float = await host.results()
        fixed = await host.solve(want[:len(POSE_INPUTS)], want[len(POSE_INPUTS):])
        assert by_float == fixed and fixed["joints"] is not None, (by_float, fixed)
        for name in [f"JOINT_Q{k + 1}" for k in range(N_JOINTS)] + ["SOL_B5_Q2", "POSE_AZ"]:
            code = signed(await host.read(rm[name].addr))
            for s2, fmt in (("F64", BINARY64), ("F32", BINARY32)):
                assert await get(rm.float_named(f"{s2}_{name}")) == from_code(code, fmt, fr)
    host.pause(rng, 0.0)
    f = rm.float_named("F64_POSE_NZ")
    await put(f, (BINARY64.exp_max << BINARY64.mant_bits) | 1)          # a NaN
    await host.start()
    await host.wait_end()
    out = await host.results()
    assert out["err_code"] == INPUT_ERR_BASE + FLOAT_INPUTS.index("POSE_NZ"), out
    _, error = await host.access(words_end(rm), False)
    assert error, "a word past the float windows: no error response"
    _, error = await host.access(bus32_word(f.addr), True, 0, 0b0011)   # two lanes of four
    assert error, "a float word written with missing lanes: no error response"
    await host.write(Reg.CONTROL, CLEAR)
    await host.write(rm["POSE_NZ"].addr, want[FLOAT_INPUTS.index("POSE_NZ")])
    check_watch(watch)
