# amaranth: UnusedElaboratable=no
"""cocotb tests of the whole co-processor `ikcordic_top` (run through sim/test_top.py).

The host-bus driver (`ikcordic.rtlsim.bus.HostBus`) writes pose and current joints, starts, waits
for End/Err and reads back status, error code, cycle count, joints, the TERM_* registers and
every VALUE_* register (the latched inputs, the constants and, from the trace RAM, every
intermediate the CM produced). The scoreboard compares all of it bit for bit with the fixed
model: the data-flow graph evaluated through the cores' `model()`s.
"""

import cocotb
import numpy as np
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, FallingEdge, ReadOnly, RisingEdge

from ikcordic.branches import N_BRANCHES
from ikcordic.coproc.floatwin import slow_accesses
from ikcordic.coproc.outcome import outcome
from ikcordic.coproc.regmap import (
    CURRENT_BASE,
    POSE_BASE,
    RESULT_BASE,
    SOL_BASE,
    SOL_STRIDE,
    TERM_BASE,
    VALUE_BASE,
    ControlBit,
    ErrCode,
    Reg,
    StatusBit,
)
from ikcordic.coproc.top import IKCoprocessor
from ikcordic.ik.equations import CURRENT_INPUTS, POSE_INPUTS
from ikcordic.ik.fkcheck import FK_INPUTS
from ikcordic.ik.solvers import FixedSolver, fixed_inputs
from ikcordic.model.circle import circle_poses
from ikcordic.model.fk import fk
from ikcordic.robot import N_JOINTS, Robot
from ikcordic.rtlsim.bus import HostBus

import harness
from bus_model import OutputWatch

ROBOT = Robot.load("paper")
SOL_NAMES = ("SOL_CHOSEN", "SOL_VALID", "SOL_SINGULAR", "SOL_LIMITS")


def bit(name):
    return StatusBit[name].mask


START, CLEAR = ControlBit.START.mask, ControlBit.CLEAR.mask


def not_rotation_scale(lsb):
    """A factor that makes a rotation a non-rotation in any format: n.n - 1 = 25 LSB (far
    beyond the pose check's ORTHO_TOL_LSB; 1.003 at Q3.12, as the tests were written)."""
    return 1.0 + 12.5 * lsb


def poses(rng, n, lsb):
    """Reachable random poses (current joints near the truth), branch boundaries, both
    singularities, unreachable poses and the start of the paper's circle. ``lsb``: the
    format's LSB (the non-rotations are off by a number of LSB)."""
    q = rng.uniform(-np.pi, np.pi, (n, N_JOINTS))
    k = n // 8
    q[:k, 4] = rng.choice([0.0, np.pi], k)                       # wrist singular
    q[k:2 * k, 2] = np.pi / 2 + rng.uniform(-0.01, 0.01, k)     # elbow stretched
    s = np.clip(ROBOT.l2 * np.cos(q[2 * k:3 * k, 1]) / ROBOT.l3, -1, 1)
    q[2 * k:3 * k, 2] = q[2 * k:3 * k, 1] - np.arcsin(s)         # wrist centre near the axis
    p, R = fk(ROBOT, q)
    current = q + rng.uniform(-0.05, 0.05, q.shape)
    current[3 * k:4 * k] = rng.uniform(-np.pi, np.pi, (k, N_JOINTS))     # far from any branch
    p[4 * k:5 * k] *= rng.uniform(1.6, 2.5, (k, 1))              # mostly out of reach
    # Not rotations: one entry off by 2..40 LSB, scaled by 1 + 12.5 LSB (n.n - 1 = 25 LSB,
    # 1.003 at Q3.12), a reflection (det -1).
    j = 5 * k
    R[j:j + k // 2] += np.eye(3)[rng.integers(0, 3, k // 2)][:, :, None] * \
        np.eye(3)[rng.integers(0, 3, k // 2)][:, None, :] * \
        (rng.choice([-1, 1], k // 2) * rng.uniform(2, 40, k // 2) * lsb)[:, None, None]
    R[j + k // 2] *= not_rotation_scale(lsb)
    R[j + k // 2 + 1, :, 2] *= -1
    pc, Rc, q0 = circle_poses(ROBOT, points=40)
    p = np.concatenate([pc[:4], p])
    R = np.concatenate([Rc[:4], R])
    current = np.concatenate([np.repeat(q0[None], 4, 0), current])
    return p, R, current


class TopScoreboard:
    """Mirror of the VALUE_* registers (latched inputs, constants, the trace) and the joint
    registers; expected values from the fixed model."""

    def __init__(self, dut, top: IKCoprocessor):
        self.dut, self.top = dut, top
        self.sched = top.schedule
        self.graph = top.graph
        self.solver = FixedSolver(ROBOT, top.cfg, check=top.check)
        assert self.solver.graph.nodes == top.graph.nodes
        self.values = top.regmap.values          # value name -> VALUE index
        # a trace row the CM never wrote reads 0 (block RAM initialised to 0); so does an
        # input register after reset
        self.mirror = {name: top.const_codes.get(name, 0) for name in self.values}
        self.joints = [0] * N_JOINTS
        self.sol = {name: 0 for name in SOL_NAMES}    # SOL_CHOSEN and the masks
        self.errors = []
        self.checked_values = 0
        self.counts = {}
        w = top.cfg.width
        self.mask = (1 << w) - 1
        # cycle at which each value is written
        self.write_cycle = {}
        for n in self.graph.nodes:
            for o in n.outs:
                if o is not None:
                    self.write_cycle[o] = self.sched.ready(n)

    def check(self, label, p, R, current, got):
        # with the check, the first computation's forward-kinematics inputs are the JOINT_Q
        # registers at Start
        res = self.solver.solve(p[None], R[None], current[None],
                                fk_joints=np.array([self.joints]))
        codes = {k: int(v[0]) for k, v in
                 fixed_inputs(p[None], R[None], current[None], self.top.cfg.fmt)[0].items()}
        want = outcome(self.top, res)         # the CM's rules, written once
        err = []
        for name in POSE_INPUTS + CURRENT_INPUTS:
            self.mirror[name] = codes[name]
        # VALUE_FK_Q*: latched from JOINT_Q at Start, then (the check) the joints written
        fk_in = [n for n in FK_INPUTS if n in self.values]
        for i, name in enumerate(fk_in):
            self.mirror[name] = (want.joints if want.joints is not None else self.joints)[i]
        for name in self.values:
            if name in self.write_cycle and (want.stop_cycle is None
                                             or self.write_cycle[name] <= want.stop_cycle):
                self.mirror[name] = int(res.values[name][0])
        if want.joints is not None:
            self.joints = want.joints
            self.sol = dict(want.sol)
            if want.status & bit("DONE") and got["joints"] != [j & self.mask for j in self.joints]:
                err.append(f"joints {got['joints']} != model {self.joints}")
        for name, v in got["sol"].items():
            if v != self.sol[name]:
                err.append(f"{name} = 0x{v:02X} != model 0x{self.sol[name]:02X}")
        b = got["sol_branch"]
        for i, v in enumerate(got["sol_joints"]):
            want_v = self.mirror[self.graph.solutions[b][i]] & self.mask
            if v != want_v:
                err.append(f"SOL_B{b}_Q{i + 1} = {v} != model {want_v}")
        kind = ("invalid" if want.err_code == ErrCode.INVALID
                else "unreachable" if want.err_code == ErrCode.UNREACHABLE
                else "error" if want.err_code
                else "ok" if want.status & ~bit("CHECKED") == bit("DONE")
                else "singular")
        self.counts[kind] = self.counts.get(kind, 0) + 1
        status = got["status"]
        if status & ~bit("BUS_ERR") != want.status:
            err.append(f"STATUS 0x{status:04X} != 0x{want.status:04X}")
        if got["err_code"] != want.err_code:
            err.append(f"ERR_CODE 0x{got['err_code']:X} != 0x{want.err_code:X}")
        if got["cycles"] != want.cycles:
            err.append(f"CYCLES {got['cycles']} != {want.cycles}")
        for name, idx in self.values.items():
            v = got["values"][idx]
            if v != self.mirror[name] & self.mask:
                err.append(f"VALUE_{name.upper()} = {v} != model {self.mirror[name] & self.mask}")
            self.checked_values += 1
        for i, term in enumerate(self.graph.terms.values()):
            t = got["terms"][i]
            if t != self.mirror[term] & self.mask:
                err.append(f"TERM {term} read {t} != model {self.mirror[term] & self.mask}")
        if err:
            self.errors.append(f"{label}: " + "; ".join(err[:6]))


async def setup(dut, wait_states=0):
    cocotb.start_soon(Clock(dut.clk, 10, unit="ns").start())
    dut.rst.value = 1
    bus = HostBus(dut, harness.config_from_env().width, wait_states)
    await ClockCycles(dut.clk, 3)
    await FallingEdge(dut.clk)
    dut.rst.value = 0
    return bus


async def read_debug(bus, top, rng=None):
    """TERM_*, every VALUE_* (in VALUE index order), SOL_CHOSEN and the SOL_* masks, and one
    random branch's SOL_B<b>_Q<n> as the host reads them."""
    b = int((rng or np.random.default_rng(0)).integers(0, N_BRANCHES))
    return {"terms": [await bus.read(TERM_BASE + i) for i in range(len(top.graph.terms))],
            "values": [await bus.read(VALUE_BASE + i) for i in range(len(top.regmap.values))],
            "sol": {name: await bus.read(Reg[name]) for name in SOL_NAMES},
            "sol_branch": b,
            "sol_joints": [await bus.read(SOL_BASE + SOL_STRIDE * b + i) for i in range(N_JOINTS)]}


async def run_pose(bus, top, sb, p, R, cur, label, use_pin=False, rng=None):
    codes, _ = fixed_inputs(p[None], R[None], cur[None], top.cfg.fmt)
    got = await bus.solve([int(codes[k][0]) for k in POSE_INPUTS],
                          [int(codes[k][0]) for k in CURRENT_INPUTS], use_pin=use_pin)
    if top.check and got["status"] & bit("DONE"):      # with the check: to its end
        await bus.wait_checked()
        got = await bus.results()
    got.update(await read_debug(bus, top, rng))
    if got["joints"] is not None:
        got["joints"] = [j & ((1 << top.cfg.width) - 1) for j in got["joints"]]
    sb.check(label, p, R, cur, got)


@cocotb.test()
async def top_random_poses(dut):
    """Random, boundary, singular, unreachable and circle poses; every register checked."""
    cfg = harness.config_from_env()
    top = IKCoprocessor(ROBOT, cfg, units=harness.units_from_env(),
                        check=harness.check_from_env())
    rng = np.random.default_rng(harness.seed_from_env())
    n = harness.vectors_from_env(60)
    p, R, cur = poses(rng, n, cfg.fmt.lsb)
    bus = await setup(dut, wait_states=int(rng.integers(0, 4)))
    sb = TopScoreboard(dut, top)
    for i in range(len(p)):
        bus.wait_states = int(rng.integers(0, 8))
        await run_pose(bus, top, sb, p[i], R[i], cur[i], f"pose {i}", use_pin=bool(i % 2),
                       rng=rng)
        assert len(sb.errors) < 5, "\n".join(sb.errors)
    dut._log.info("poses: %s, %d register checks, %d bus accesses",
                  sb.counts, sb.checked_values, bus.accesses)
    assert not sb.errors, "\n".join(sb.errors)
    assert sb.counts.get("ok", 0) >= n // 3 and sb.counts.get("unreachable", 0) >= 1 \
        and sb.counts.get("singular", 0) >= 1 and sb.counts.get("invalid", 0) >= 1, sb.counts


@cocotb.test()
async def top_start_while_busy_and_back_to_back(dut):
    """Start while busy is ignored and flagged; back-to-back Starts give the same answer."""
    cfg = harness.config_from_env()
    top = IKCoprocessor(ROBOT, cfg, units=harness.units_from_env())
    bus = await setup(dut)
    sb = TopScoreboard(dut, top)
    p, R, q0 = circle_poses(ROBOT, points=8)
    await run_pose(bus, top, sb, p[1], R[1], q0, "first")
    first = list(sb.joints)
    # Start, then Start again while busy: flagged, ignored; the result is the normal one.
    await bus.write(Reg.CONTROL, START)
    await bus.write(Reg.CONTROL, START)
    await ReadOnly()
    assert int(dut.done.value) == 0
    for _ in range(400):
        await RisingEdge(dut.clk)
        await ReadOnly()
        if int(dut.done.value):
            break
    await FallingEdge(dut.clk)
    status = await bus.read(Reg.STATUS)
    assert status & bit("BUS_ERR") and status & bit("DONE"), hex(status)
    joints = [await bus.read(RESULT_BASE + i) for i in range(N_JOINTS)]
    assert joints == [j & ((1 << cfg.width) - 1) for j in first], (joints, first)
    await bus.write(Reg.CONTROL, CLEAR)
    assert not (await bus.read(Reg.STATUS)) & bit("BUS_ERR")
    # Back to back: Start right after End, with no new inputs: the same result again.
    for k in range(3):
        await run_pose(bus, top, sb, p[1], R[1], q0, f"again {k}", use_pin=bool(k % 2))
    assert sb.joints == first
    # Writes to read-only and undefined addresses are flagged and change nothing.
    await bus.write(RESULT_BASE, 123)           # read-only
    await bus.write(POSE_BASE - 1, 1)           # undefined
    assert (await bus.read(Reg.STATUS)) & bit("BUS_ERR")
    assert (await bus.read(RESULT_BASE)) == first[0] & ((1 << cfg.width) - 1)
    # A current joint outside (-pi, pi] (a host that does not wrap): taken modulo 2 pi, so
    # the same computation as with the wrapped code (every register, End, no error).
    fmt = cfg.fmt
    codes, _ = fixed_inputs(p[1][None], R[1][None], q0[None], fmt)
    pose = [int(codes[k][0]) for k in POSE_INPUTS]
    current = [int(codes[k][0]) for k in CURRENT_INPUTS]
    P = int(fmt.to_code(np.pi))
    wrapped = await bus.solve(pose, current)
    current[0] += 2 * P if current[0] <= 0 else -2 * P
    assert abs(fmt.to_float(current[0])) > np.pi
    unwrapped = await bus.solve(pose, current)
    assert unwrapped == wrapped and wrapped["status"] & bit("DONE"), (unwrapped, wrapped)
    assert not sb.errors, "\n".join(sb.errors)


# --- misuse: defined behaviour under host bugs (issue 6) ------------------------------------

async def wait_end(dut, limit=400):
    """Cycles until End or Err (at a ReadOnly phase), or None."""
    for k in range(limit):
        await RisingEdge(dut.clk)
        await ReadOnly()
        if int(dut.done.value) or int(dut.err.value):
            return k
    return None


async def start_pin(bus):
    bus.dut.start.value = 1
    await bus.tick()
    await FallingEdge(bus.clk)
    bus.dut.start.value = 0


def pose_codes(top, p, R, cur):
    codes, valid = fixed_inputs(p[None], R[None], cur[None], top.cfg.fmt)
    assert valid[0], f"pose {p} not representable in {top.cfg.fmt.name} (codes would be 0)"
    return [int(codes[k][0]) for k in POSE_INPUTS], [int(codes[k][0]) for k in CURRENT_INPUTS]


async def write_inputs(bus, pose, current):
    for i, c in enumerate(pose):
        await bus.write(POSE_BASE + i, c)
    for i, c in enumerate(current):
        await bus.write(CURRENT_BASE + i, c)


class _Misuse:
    """The misuse scenarios of :func:`top_misuse`, sharing one bus, scoreboard and poses."""

    def __init__(self, dut, top, bus, sb):
        self.dut, self.top, self.bus, self.sb = dut, top, bus, sb
        self.cfg = top.cfg
        self.p, self.R, self.q0 = circle_poses(ROBOT, points=8)

    async def reads_while_busy(self):
        dut, top, bus, sb, cfg = self.dut, self.top, self.bus, self.sb, self.cfg
        p, R, q0 = self.p, self.R, self.q0
        mask = (1 << cfg.width) - 1
        # 1. Reads of results while busy return the previous results; STATUS shows only BUSY.
        await run_pose(bus, top, sb, p[1], R[1], q0, "A")
        first = [j & mask for j in sb.joints]
        await write_inputs(bus, *pose_codes(top, p[3], R[3], q0))
        await bus.write(Reg.CONTROL, START)
        during = [await bus.read(RESULT_BASE + i) for i in range(N_JOINTS)]
        st = await bus.read(Reg.STATUS)
        assert during == first, (during, first)
        assert st & ~bit("BUS_ERR") == bit("BUSY"), hex(st)
        assert await wait_end(dut) is not None
        await FallingEdge(dut.clk)

    async def reset_mid_computation(self):
        dut, top, bus = self.dut, self.top, self.bus
        p, R, q0 = self.p, self.R, self.q0
        # 2. Reset in mid-computation, at several points: clean idle (STATUS 0, End/Err low,
        #    no End or Err afterwards), and the next computation is correct.
        for cut in (1, 30, 100, top.cycles - 2):
            await write_inputs(bus, *pose_codes(top, p[2], R[2], q0))
            await start_pin(bus)
            await ClockCycles(dut.clk, cut)
            await FallingEdge(dut.clk)
            dut.rst.value = 1
            await ClockCycles(dut.clk, 2)
            await FallingEdge(dut.clk)
            dut.rst.value = 0
            await ReadOnly()
            assert int(dut.done.value) == 0 and int(dut.err.value) == 0
            assert await wait_end(dut, top.cycles + 50) is None, f"spurious End/Err after reset at {cut}"
            await FallingEdge(dut.clk)
            assert await bus.read(Reg.STATUS) == 0
            assert ([await bus.read(RESULT_BASE + i) for i in range(N_JOINTS)]
                    == [0] * N_JOINTS)      # reset value
            sb = TopScoreboard(dut, top)   # the register file is back at its reset values
            await run_pose(bus, top, sb, p[4], R[4], q0, f"after reset at {cut}")
        self.sb = sb

    async def err_then_start(self):
        dut, top, bus, sb, cfg = self.dut, self.top, self.bus, self.sb, self.cfg
        p, R, q0 = self.p, self.R, self.q0
        # 3. An error in mid-computation flushes the cores (sclr); a Start right at Err must see
        #    no stale result (the CM would stop with ERR_CODE internal). The good inputs (only the
        #    registers that differ from the bad ones: the circle keeps its orientation) are
        #    written while busy, before the Err, with no wait states. An unreachable pose stops
        #    at C3 (cycle 45 at Q3.12, earlier in narrower formats: fewer CORDIC iterations)
        #    with CORDIC operations in flight (without the flush this case fails: checked).
        bus.wait_states = 0
        cases = (("unreachable", p[5] * 2.0, p[6], None),
                 ("unreachable, other pose", p[6] * 1.8, p[5], None))
        for label, bad_p, good_p, bad_q1 in cases:
            good_R = R[5] if bad_q1 is not None else R[6]
            pose, current = pose_codes(top, bad_p, R[5], q0)
            if bad_q1 is not None:
                current[0] = int(cfg.fmt.to_code(bad_q1))
            await write_inputs(bus, pose, current)
            await bus.write(Reg.CONTROL, START)
            good_pose, good_cur = pose_codes(top, good_p, good_R, q0)
            for base, new, old in ((POSE_BASE, good_pose, pose), (CURRENT_BASE, good_cur, current)):
                for i, (a, b) in enumerate(zip(new, old)):
                    if a != b:
                        await bus.write(base + i, a)
            assert (await bus.read(Reg.STATUS)) & bit("BUSY"), f"{label}: Err came before the writes"
            assert await wait_end(dut) is not None
            assert int(dut.err.value) == 1
            await FallingEdge(dut.clk)
            await start_pin(bus)
            assert await wait_end(dut) is not None
            await FallingEdge(dut.clk)
            got = {"status": await bus.read(Reg.STATUS), "err_code": await bus.read(Reg.ERR_CODE),
                   "cycles": await bus.read(Reg.CYCLES),
                   "joints": [await bus.read(RESULT_BASE + i) for i in range(N_JOINTS)],
                   **(await read_debug(bus, top))}
            sb.check(f"good pose right after Err ({label})", good_p, good_R, q0, got)
            assert not sb.errors, "\n".join(sb.errors)
        bus.wait_states = 1
        return got

    async def restart_and_invalid(self, got):
        dut, top, bus, cfg = self.dut, self.top, self.bus, self.cfg
        p, R, q0 = self.p, self.R, self.q0
        # 4. Start with no new inputs: the same answer, same cycles.
        await start_pin(bus)
        assert await wait_end(dut) is not None
        await FallingEdge(dut.clk)
        assert [await bus.read(RESULT_BASE + i) for i in range(N_JOINTS)] == got["joints"]
        assert await bus.read(Reg.CYCLES) == got["cycles"]

        # 5. A rotation that is not a rotation (scaled by 1 + 12.5 LSB: n.n - 1 is 25 LSB): Err,
        #    ERR_CODE invalid, STATUS.INVALID, full length, joints unchanged.
        out = await bus.solve(*pose_codes(top, p[6], R[6] * not_rotation_scale(cfg.fmt.lsb), q0))
        assert out["status"] & ~bit("BUS_ERR") == bit("ERR") | bit("INVALID"), hex(out["status"])
        assert out["err_code"] == ErrCode.INVALID and out["cycles"] == top.cycles, out
        assert [await bus.read(RESULT_BASE + i) for i in range(N_JOINTS)] == got["joints"]
        # ... and the next good pose clears it.
        out = await bus.solve(*pose_codes(top, p[6], R[6], q0))
        assert out["status"] & ~bit("BUS_ERR") == bit("DONE") and out["err_code"] == 0, out


@cocotb.test()
async def top_misuse(dut):
    """Reads while busy, reset in mid-computation, an error (and the cores' sclr flush) in
    mid-computation directly followed by a Start, Start with no new inputs; no X/U on any
    output throughout."""
    cfg = harness.config_from_env()
    top = IKCoprocessor(ROBOT, cfg, units=harness.units_from_env())
    bus = await setup(dut, wait_states=1)
    watch = OutputWatch(dut)
    m = _Misuse(dut, top, bus, TopScoreboard(dut, top))
    await m.reads_while_busy()
    await m.reset_mid_computation()
    got = await m.err_then_start()
    await m.restart_and_invalid(got)
    assert not m.sb.errors, "\n".join(m.sb.errors)
    assert not watch.bad, "\n".join(watch.bad)
    dut._log.info("misuse: %d cycles watched, %d bus accesses", watch.cycles, bus.accesses)


# --- float windows: IEEE-754 in and out (issue 24) -----------------------------------------

def _pattern(v: float, ieee) -> int:
    import struct
    if ieee.bits == 32:
        return struct.unpack("<I", struct.pack("<f", v))[0]
    return struct.unpack("<Q", struct.pack("<d", v))[0]


async def write_float(bus, f, bits):
    for k in range(f.parts):
        await bus.write(f.addr + k, bits >> (16 * k) & 0xFFFF)


async def read_float(bus, f):
    out = 0
    for k in range(f.parts):
        out |= (await bus.read(f.addr + k) & 0xFFFF) << (16 * k)
    return out


@cocotb.test()
async def top_float_windows(dut):
    """Pose and current joints written as binary64 and as binary32, joints and a branch read
    back in both: the codes are the exact rounding of what was written (floatio's model,
    itself judged against rational arithmetic in tests/coproc/test_floatio.py), the joints
    those of the same codes through the fixed-point registers, every float read the exact
    pattern of the fixed-point register. Then the refusals and the misuse of the windows."""
    from ikcordic.coproc.floatio import BINARY32, BINARY64, from_code, to_code
    from ikcordic.coproc.regmap import FLOAT_INPUTS, INPUT_ERR_BASE

    cfg = harness.config_from_env()
    top = IKCoprocessor(ROBOT, cfg, units=harness.units_from_env())
    rm, w, fr = top.regmap, cfg.width, cfg.frac
    bus = await setup(dut, wait_states=1)
    bus.slow = slow_accesses(rm)
    mask = (1 << w) - 1
    signed = lambda c: c - (1 << w) if c >> (w - 1) else c   # noqa: E731
    p, R, q0 = circle_poses(ROBOT, points=8)
    checked = 0
    # the formats this configuration has a window for (binary32 holds codes of <= 24 bits)
    present = {f.format for f in rm.floats}
    formats = [(f, s) for f, s in ((BINARY64, "F64"), (BINARY32, "F32")) if f.name in present]
    for (ieee, short), i in zip(formats, (1, 5)):       # a pose each
        codes, _ = fixed_inputs(p[i][None], R[i][None], q0[None], cfg.fmt)
        values = [float(cfg.fmt.to_float(codes[k][0])) + 0.3 * cfg.fmt.lsb
                  for k in POSE_INPUTS + CURRENT_INPUTS]      # between two codes
        want = []
        for name, v in zip(FLOAT_INPUTS, values):
            bits = _pattern(v, ieee)
            await write_float(bus, rm.float_named(f"{short}_{name}"), bits)
            want.append(to_code(bits, ieee, w, fr))
        got = [signed(await bus.read(rm[n].addr) & mask) for n in FLOAT_INPUTS]
        assert got == want, (short, got, want)
        await bus.start()
        await bus.wait_end()
        by_float = await bus.results()
        fixed = await bus.solve(want[:len(POSE_INPUTS)], want[len(POSE_INPUTS):])
        assert by_float == fixed and fixed["joints"] is not None, (by_float, fixed)
        b = (i + 3) % N_BRANCHES
        for name in [f"JOINT_Q{k + 1}" for k in range(N_JOINTS)] + \
                    [f"SOL_B{b}_Q1", f"SOL_B{b}_Q5", FLOAT_INPUTS[0], FLOAT_INPUTS[-1]]:
            code = signed(await bus.read(rm[name].addr) & mask)
            for fmt, fmt_short in formats:
                bits = await read_float(bus, rm.float_named(f"{fmt_short}_{name}"))
                assert bits == from_code(code, fmt, fr), (fmt_short, name, code, hex(bits))
                checked += 1

    # Refusals: the register keeps its value, the next Start is Err with the input's code.
    target = FLOAT_INPUTS.index("CURRENT_Q3")
    reg = rm["CURRENT_Q3"].addr
    before = await bus.read(reg)
    big = 2.0 ** (w - fr - 1)
    for ieee, short in formats:
        f = rm.float_named(f"{short}_CURRENT_Q3")
        nan = (ieee.exp_max << ieee.mant_bits) | 1 << (ieee.mant_bits - 1)
        for label, bits in (("NaN", nan), ("+inf", ieee.exp_max << ieee.mant_bits),
                            ("-inf", 1 << (ieee.bits - 1) | ieee.exp_max << ieee.mant_bits),
                            ("2^(int bits)", _pattern(big, ieee)),
                            ("-(2^(int bits) + 1 LSB)", _pattern(-big - cfg.fmt.lsb, ieee)),
                            ("1e30", _pattern(1e30, ieee))):
            await write_float(bus, f, bits)
            assert await bus.read(reg) == before, label
            await bus.start()
            await bus.wait_end()
            out = await bus.results()
            assert out["status"] & ~bit("BUS_ERR") == bit("ERR") | bit("INPUT_REFUSED") and \
                out["cycles"] == 2 and \
                out["err_code"] == INPUT_ERR_BASE + target, (short, label, out)
        for label, bits in (("-0.0", 1 << (ieee.bits - 1)), ("subnormal", 1),
                            ("-subnormal", 1 << (ieee.bits - 1) | 3)):
            await write_float(bus, f, bits)
            assert await bus.read(reg) == 0, (short, label)
            await bus.start()
            await bus.wait_end()
            out = await bus.results()
            assert out["err_code"] != INPUT_ERR_BASE + target, (short, label, out)
        await bus.write(reg, before)
    # Misuse: parts out of order, a result's window written: BUS_ERR, nothing converted.
    await bus.write(Reg.CONTROL, CLEAR)
    f = rm.float_named("F64_POSE_PX")
    old = await bus.read(rm["POSE_PX"].addr)
    await bus.write(f.addr + 1, 0x1234)
    assert (await bus.read(Reg.STATUS)) & bit("BUS_ERR")
    await bus.write(Reg.CONTROL, CLEAR)
    for k in (0, 1, 3):                            # part 2 left out
        await bus.write(f.addr + k, 0x4000)
    assert (await bus.read(Reg.STATUS)) & bit("BUS_ERR")
    assert await bus.read(rm["POSE_PX"].addr) == old
    await bus.write(Reg.CONTROL, CLEAR)
    await write_float(bus, rm.float_named(f"{formats[-1][1]}_JOINT_Q1"), 0)   # a result
    assert (await bus.read(Reg.STATUS)) & bit("BUS_ERR")
    dut._log.info("float windows: %d float reads checked", checked)
