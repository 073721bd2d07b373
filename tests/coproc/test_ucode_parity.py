"""The microcode's parity (coproc.cm): a word the CM reads with one bit flipped, in the ROM
(a bit of the word or its parity bit) or in the register after it, ends the computation with
Err, ERR_CODE UCODE_PARITY and no joints; the same pose without the flip is solved. Run in
amaranth.sim over the host bus, the flip made in the microcode the design is built from (as an
upset in the block RAM's contents would be)."""

import numpy as np
import pytest
from amaranth.sim import Simulator

from ikcordic.coproc.regmap import CURRENT_BASE, POSE_BASE, RESULT_BASE, ErrCode, Reg, StatusBit
from ikcordic.coproc.top import IKCoprocessor
from ikcordic.ik.equations import CURRENT_INPUTS, POSE_INPUTS
from ikcordic.ik.solvers import FixedSolver, fixed_inputs
from ikcordic.model.fk import fk
from ikcordic.robot import Robot

ROBOT = Robot.load("paper")


def _pose():
    q = np.array([[0.7, -0.4, 0.9, 0.3, 1.1, -0.8]])
    p, R = fk(ROBOT, q)
    return p, R, q + 0.05


def _run(top):
    """One pose through the host bus: (STATUS, ERR_CODE, CYCLES, joints)."""
    p, R, cur = _pose()
    w = top.cfg.width
    out = {}

    async def access(ctx, addr, write, data=0):
        ctx.set(top.cs, 1)
        ctx.set(top.gab, addr)
        ctx.set(top.wr if write else top.rd, 1)
        ctx.set(top.gdb_w, data & ((1 << w) - 1))
        await ctx.tick()
        await ctx.tick()
        v = ctx.get(top.gdb_r)
        ctx.set(top.cs, 0)
        ctx.set(top.wr if write else top.rd, 0)
        await ctx.tick()
        return v

    async def tb(ctx):
        codes, _ = fixed_inputs(p, R, cur, top.cfg.fmt)
        for i, name in enumerate(POSE_INPUTS):
            await access(ctx, POSE_BASE + i, True, int(codes[name][0]))
        for i, name in enumerate(CURRENT_INPUTS):
            await access(ctx, CURRENT_BASE + i, True, int(codes[name][0]))
        ctx.set(top.start, 1)
        await ctx.tick()
        ctx.set(top.start, 0)
        for _ in range(2 * top.cycles):
            if ctx.get(top.done) or ctx.get(top.err):
                break
            await ctx.tick()
        for r in ("STATUS", "ERR_CODE", "CYCLES"):
            out[r] = await access(ctx, Reg[r], False)
        out["joints"] = [await access(ctx, RESULT_BASE + i, False) for i in range(6)]

    sim = Simulator(top)
    sim.add_clock(1e-8)
    sim.add_testbench(tb)
    sim.run()
    return out


def _flipped(t: int, bit: int | None):
    """The default co-processor with bit ``bit`` of microcode word t flipped (None: its
    parity bit), the stored parity that of the word as generated."""
    top = IKCoprocessor(ROBOT)
    uc = top.ucode
    packed, parity = uc.packed, [uc.parity(k) for k in range(len(uc))]
    uc.parity = lambda k: parity[k] ^ (bit is None and k == t)
    if bit is not None:
        uc.packed = lambda k: packed(k) ^ ((k == t) << bit)
    return top


def test_a_clean_microcode_solves_the_pose():
    top = IKCoprocessor(ROBOT)
    got = _run(top)
    assert got["STATUS"] & StatusBit.DONE.mask and got["ERR_CODE"] == ErrCode.NONE
    want = FixedSolver(ROBOT, top.cfg).solve(*_pose())
    assert got["CYCLES"] == top.cycles and any(got["joints"]) and want is not None


# word 0 (loaded as a constant before RUN: an upset in its register), words in the middle,
# the last word (checked in the cycle after RUN), a bit of each field's region, the parity bit
CASES = [(0, 3), (1, 0), (57, 40), (120, 91), ("last", 17), (90, None)]


@pytest.mark.parametrize("t, bit", CASES)
def test_a_flipped_bit_ends_with_err_and_no_joints(t, bit):
    top = IKCoprocessor(ROBOT)
    t = len(top.ucode) - 1 if t == "last" else t
    bad = _flipped(t, bit)
    got = _run(bad)
    assert got["STATUS"] & StatusBit.ERR.mask and not got["STATUS"] & StatusBit.DONE.mask
    assert got["ERR_CODE"] == ErrCode.UCODE_PARITY, got
    assert got["joints"] == [0] * 6                     # never written
    # caught within a cycle of the word: RUN cycle t (latch first, the check a cycle later)
    assert got["CYCLES"] <= 1 + t + 2, got
