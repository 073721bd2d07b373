"""The chooser (amaranth.sim, through its ports) against the branch rule of
``ikcordic.branches.choose``: the nearest feasible branch, the lowest index on a tie.

Distances are drawn from a few values so that ties (the common case on the co-processor,
where branches share joints) and all-infeasible sets are frequent."""

import numpy as np
import pytest
from amaranth.sim import Simulator

from ikcordic.branches import N_BRANCHES, choose
from ikcordic.coproc.chooser import CHOOSE_CYCLES, Chooser

WIDTH = 16


def _cases(rng, n):
    for _ in range(n):
        spread = rng.choice([2, 4, 1 << 15])          # many ties, some, almost none
        dist = rng.integers(0, spread, N_BRANCHES)
        feasible = rng.random(N_BRANCHES) < rng.choice([0.2, 0.6, 1.0])
        yield dist, feasible


def test_tournament_is_the_branch_rule():
    rng = np.random.default_rng(5)
    cases = list(_cases(rng, 600))
    # one distance input per branch, each marking its own: a RUN cycle after a clear loads
    # every branch's maximum
    ch = Chooser(WIDTH, inputs=N_BRANCHES)
    sim = Simulator(ch)
    sim.add_clock(1e-6)
    got = []

    async def tb(ctx):
        for b in range(N_BRANCHES):
            ctx.set(ch.mask[b], 1 << b)
        for dist, feasible in cases:
            ctx.set(ch.clear, 1)
            await ctx.tick()
            ctx.set(ch.clear, 0)
            for b, d in enumerate(dist):
                ctx.set(ch.dist[b], int(d))
            ctx.set(ch.run, 1)
            await ctx.tick()
            ctx.set(ch.run, 0)
            ctx.set(ch.out_of_limits, sum(int(not f) << b for b, f in enumerate(feasible)))
            ctx.set(ch.step, 1)
            for _ in range(CHOOSE_CYCLES):
                await ctx.tick()
            ctx.set(ch.step, 0)
            await ctx.tick()         # idle: the result holds
            got.append((ctx.get(ch.index), ctx.get(ch.any)))

    sim.add_testbench(tb)
    sim.run()
    ties = 0
    for (dist, feasible), (index, any_) in zip(cases, got):
        assert any_ == int(feasible.any()), (dist, feasible)
        if feasible.any():
            masked = np.where(feasible, dist.astype(float), np.inf)
            want = int(choose(masked[:, None])[0])
            assert index == want, (dist, feasible, index, want)
            ties += int((masked == masked[want]).sum() > 1)
    assert ties > 100          # the tie rule was exercised


@pytest.mark.parametrize("inputs", [1, 2, 3])
def test_running_max_of_every_marked_result(inputs):
    """The per-branch running maximum with one distance-writing unit (the default) or more
    (``units(arith=n)``: several may mark the same branch in one cycle): against NumPy."""
    rng = np.random.default_rng(inputs)
    ch = Chooser(WIDTH, inputs=inputs)
    results, masks, run, clear = ch.dist, ch.mask, ch.run, ch.clear
    steps = []
    for _ in range(400):
        steps.append((rng.integers(0, 6, inputs), rng.integers(0, 1 << N_BRANCHES, inputs),
                      rng.random() < 0.8, rng.random() < 0.05))
    sim = Simulator(ch)
    sim.add_clock(1e-6)
    got = []

    async def tb(ctx):
        for vals, bms, r, c in steps:
            for sig, v in zip(results, vals):
                ctx.set(sig, int(v))
            for sig, v in zip(masks, bms):
                ctx.set(sig, int(v))
            ctx.set(run, int(r))
            ctx.set(clear, int(c))
            await ctx.tick()
            got.append([ctx.get(reg) for reg in ch.bmax])

    sim.add_testbench(tb)
    sim.run()
    want = np.zeros(N_BRANCHES, dtype=int)
    both = 0
    for (vals, bms, r, c), g in zip(steps, got):
        if c:
            want[:] = 0
        elif r:
            for b in range(N_BRANCHES):
                marked = [int(v) for v, bm in zip(vals, bms) if bm >> b & 1]
                both += len(marked) > 1
                want[b] = max([want[b]] + marked)
        assert g == want.tolist()
    assert inputs == 1 or both > 100        # several marked results in one cycle, often
