"""A co-processor with a second arithmetic core (``units(arith=2)``: one more entry in the
execution-unit table) run in amaranth.sim over its host bus: STATUS, ERR_CODE, CYCLES, the
joints, the SOL_* registers and every VALUE_* equal what the bit-exact model and the CM's
rules (``coproc.outcome``) give. The model's values do not depend on the schedule, so the
judge is the same as for the default design; only the cycles differ, and they are the
variant's own schedule's."""

import numpy as np
import pytest
from amaranth.sim import Simulator

from ikcordic.coproc.outcome import outcome
from ikcordic.coproc.regmap import CURRENT_BASE, POSE_BASE, RESULT_BASE, VALUE_BASE, Reg
from ikcordic.coproc.top import IKCoprocessor
from ikcordic.cores.units import units
from ikcordic.ik.equations import CURRENT_INPUTS, POSE_INPUTS
from ikcordic.ik.solvers import FixedSolver, fixed_inputs
from ikcordic.model.fk import fk
from ikcordic.robot import Robot

ROBOT = Robot.load("paper")
SOL = ("SOL_CHOSEN", "SOL_VALID", "SOL_SINGULAR", "SOL_LIMITS")


def _poses():
    rng = np.random.default_rng(11)
    q = rng.uniform(-np.pi, np.pi, (3, 6))
    q[:, 4] = np.clip(q[:, 4], 0.4, 2.7)             # off the wrist singularity
    p, R = fk(ROBOT, q)
    cur = q + rng.normal(0, 0.2, q.shape)
    far = np.array([[4.0, 0.0, 0.5]])                 # out of reach: an err stop
    return (np.concatenate([p, far]), np.concatenate([R, R[:1]]),
            np.concatenate([cur, cur[:1]]))


@pytest.fixture(scope="module")
def run():
    top = IKCoprocessor(ROBOT, units=units(arith=2))
    assert top.cycles < IKCoprocessor(ROBOT).cycles    # the second slot is used
    p, R, cur = _poses()
    w = top.cfg.width
    got = []

    async def access(ctx, addr, write, data=0):
        ctx.set(top.cs, 1)
        ctx.set(top.gab, addr)
        ctx.set(top.wr if write else top.rd, 1)
        ctx.set(top.gdb_w, data & ((1 << w) - 1))
        await ctx.tick()                               # the first cycle: hold
        await ctx.tick()
        v = ctx.get(top.gdb_r)
        ctx.set(top.cs, 0)
        ctx.set(top.wr if write else top.rd, 0)
        await ctx.tick()
        return v

    async def tb(ctx):
        for k in range(len(p)):
            codes, _ = fixed_inputs(p[k:k + 1], R[k:k + 1], cur[k:k + 1], top.cfg.fmt)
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
            regs = {r: await access(ctx, Reg[r], False)
                    for r in ("STATUS", "ERR_CODE", "CYCLES") + SOL}
            regs["joints"] = [await access(ctx, RESULT_BASE + i, False) for i in range(6)]
            regs["values"] = {name: await access(ctx, VALUE_BASE + idx, False)
                              for name, idx in top.regmap.values.items()}
            got.append(regs)

    sim = Simulator(top)
    sim.add_clock(1e-8)
    sim.add_testbench(tb)
    sim.run()
    return top, (p, R, cur), got


def test_two_arith_units_equal_the_model(run):
    top, (p, R, cur), got = run
    solver = FixedSolver(ROBOT, top.cfg)
    mask = (1 << top.cfg.width) - 1
    kinds = []
    for k, regs in enumerate(got):
        res = solver.solve(p[k:k + 1], R[k:k + 1], cur[k:k + 1])
        want = outcome(top, res)
        assert regs["STATUS"] == want.status, k
        assert regs["ERR_CODE"] == want.err_code, k
        assert regs["CYCLES"] == want.cycles, k
        if want.joints is None:
            kinds.append("stopped")
            continue
        kinds.append("solved")
        assert regs["joints"] == [j & mask for j in want.joints], k
        assert {r: regs[r] for r in SOL} == want.sol, k
        codes, _ = fixed_inputs(p[k:k + 1], R[k:k + 1], cur[k:k + 1], top.cfg.fmt)
        model = {**{n: int(v[0]) for n, v in codes.items()}, **top.const_codes,
                 **{n: int(v[0]) for n, v in res.values.items()}}
        bad = [n for n in top.regmap.values if regs["values"][n] != model[n] & mask]
        assert not bad, (k, bad[:5])
    assert kinds == ["solved"] * 3 + ["stopped"]
