"""The logic of coproc.muxes against Python's own operators, over every input."""

import pytest
from amaranth.hdl import Module, Signal
from amaranth.sim import Simulator

from ikcordic.coproc.muxes import below, mux_tree


@pytest.mark.parametrize("bits", [1, 3, 7])
def test_below_is_less_than_for_every_constant(bits):
    x = Signal(bits)
    m = Module()
    outs = {n: Signal(name=f"below_{n + 1}") for n in range(-1, (1 << bits) + 2)}
    m.d.comb += [o.eq(below(x, n)) for n, o in outs.items()]
    sim = Simulator(m)
    bad = []

    async def tb(ctx):
        for v in range(1 << bits):
            ctx.set(x, v)
            bad.extend((v, n) for n, o in outs.items() if ctx.get(o) != (v < n))

    sim.add_testbench(tb)
    sim.run()
    assert not bad


@pytest.mark.parametrize("count", [1, 5, 8])
def test_mux_tree_selects_every_value(count):
    sel = Signal(3)
    m = Module()
    out = Signal(8)
    m.d.comb += out.eq(mux_tree([10 * k + 3 for k in range(count)], sel, 8))
    sim = Simulator(m)
    got = []

    async def tb(ctx):
        for v in range(count):
            ctx.set(sel, v)
            got.append(ctx.get(out))

    sim.add_testbench(tb)
    sim.run()
    assert got == [10 * k + 3 for k in range(count)]
