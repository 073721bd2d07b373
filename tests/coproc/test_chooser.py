"""The chooser's registered tournament (amaranth.sim) against the branch rule of
``ikcordic.branches.choose``: the nearest feasible branch, the lowest index on a tie.

Distances are drawn from a few values so that ties (the common case on the co-processor,
where branches share joints) and all-infeasible sets are frequent."""

import numpy as np
import pytest
from amaranth.hdl import Module
from amaranth.sim import Simulator

from ikcordic.branches import N_BRANCHES, choose
from ikcordic.coproc.chooser import CHOOSE_CYCLES, Chooser, add_running_max, add_tournament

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
    ch = Chooser(WIDTH)
    m = Module()
    add_tournament(m, ch, WIDTH)
    sim = Simulator(m)
    sim.add_clock(1e-6)
    got = []

    async def tb(ctx):
        for dist, feasible in cases:
            for reg, d in zip(ch.bmax, dist):
                ctx.set(reg, int(d))
            ctx.set(ch.feasible, sum(int(f) << b for b, f in enumerate(feasible)))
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
    from amaranth.hdl import Signal, signed

    rng = np.random.default_rng(inputs)
    ch = Chooser(WIDTH)
    results = [Signal(signed(WIDTH), name=f"r{k}") for k in range(inputs)]
    masks = [Signal(N_BRANCHES, name=f"bm{k}") for k in range(inputs)]
    run, clear = Signal(), Signal()
    m = Module()
    add_running_max(m, ch, run, list(zip(results, masks)), clear)
    steps = []
    for _ in range(400):
        steps.append((rng.integers(0, 6, inputs), rng.integers(0, 1 << N_BRANCHES, inputs),
                      rng.random() < 0.8, rng.random() < 0.05))
    sim = Simulator(m)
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
