"""The CORDIC core's RTL (ikcordic.cores.cordic): its Verilog ports and register names, and bit for
bit what ``model()`` says (on every stage register, every cycle, with stalls and clears), under
amaranth.sim. The model's own accuracy: test_cordic_model.py.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from amaranth.back import verilog
from amaranth.sim import Simulator

from ikcordic.contract import default_config
from ikcordic.cores.cordic import Cordic
from ikcordic.cores.fixed import CoreConfig, Fixed

from pipecheck import advance, compare_depths

DEFAULT = CoreConfig()
WIDE = default_config(18)                                           # the 18-bit build
# Outside the accepted space (the tools refuse it): only for a fast RTL simulation of the
# pipeline's mechanics (stalls, bubbles, sclr), which do not depend on the size.
SMALL = CoreConfig(fmt=Fixed(8, 4), iterations=6, guard_bits=2)


# ------------------------------------------------------------------ RTL: names in the Verilog

@pytest.mark.parametrize("cfg", [DEFAULT, WIDE], ids=["16bit", "18bit"])
def test_verilog_ports_and_stage_names(cfg):
    c = Cordic(cfg)
    v = verilog.convert(c, name="cordic", emit_src=False)
    header = v[v.index("module cordic("):].split(";", 1)[0]
    ports = set(header[header.index("(") + 1:header.rindex(")")].replace(" ", "").split(","))
    assert ports == {"clk", "rst", "ce", "nd", "mode", "ori", "sclr", "x_in", "y_in", "z_in",
                     "x_out", "y_out", "z_out", "rdy", "err"}
    for name, (w, s) in c.stage_register_shapes().items():
        decl = f"reg {'signed ' if s else ''}{f'[{w - 1}:0] ' if w > 1 else ''}{name} "
        assert decl in v, decl
    assert "*" in v and "mul_x" in v


# ------------------------------------------------------------------ RTL vs model, cycle by cycle

def _stimulus(cfg, n, rng):
    """Random samples in all four modes, interleaved, plus edge codes and domain errors."""
    f = cfg.fmt
    mode = rng.integers(0, 2, n)
    ori = rng.integers(0, 2, n)
    x = rng.integers(f.min_code, f.max_code + 1, n)
    y = rng.integers(f.min_code, f.max_code + 1, n)
    z = rng.integers(f.min_code, f.max_code + 1, n)
    # most samples in-domain, so the datapath is exercised, not just the err path
    pi = int(f.to_code(math.pi))
    z = np.where((ori == 0) & (rng.random(n) < 0.8), z % (2 * pi + 1) - pi, z)
    z = np.where((mode == 1) & (ori == 0) & (rng.random(n) < 0.8), z // 3, z)
    hv = (mode == 1) & (ori == 1) & (rng.random(n) < 0.8)
    x = np.where(hv, np.abs(x) + 1, x).clip(f.min_code, f.max_code)
    y = np.where(hv, (y * (np.abs(x) - 1)) // (f.max_code + 1), y)
    edge = [f.min_code, f.max_code, 0, 1, -1]
    k = min(n // 4, 20)
    x[:k] = rng.choice(edge, k)
    y[:k] = rng.choice(edge, k)
    return x, y, z, mode, ori


def _simulate(cfg, *, n, ce_prob=1.0, nd_prob=1.0, sclr_at=(), seed=0, check_all_zero=()):
    """Drive ``n`` samples; compare every occupied stage register with model() after every
    edge. Returns the indices of the samples that came out (in order)."""
    rng = np.random.default_rng(seed)
    dut = Cordic(cfg)
    x, y, z, mode, ori = _stimulus(cfg, n, rng)
    want = dut.model(x, y, z, mode, ori)
    L = dut.latency
    shapes = dut.stage_register_shapes()
    names = dut.stage_registers()
    sim = Simulator(dut)
    sim.add_clock(1e-6)
    delivered, problems = [], []

    async def tb(ctx):
        regs = dut.stage_signals

        def valid_of(d):
            return dut.rdy if d == L - 1 else regs[f"{names[d][0][:-2]}_vld"]
        slots = [None] * L
        i = cycle = 0
        while i < n or any(s is not None for s in slots):
            ce = int(rng.random() < ce_prob)
            nd = int(i < n and rng.random() < nd_prob)
            sclr = int(cycle in sclr_at)
            ctx.set(dut.ce, ce)
            ctx.set(dut.nd, nd)
            ctx.set(dut.sclr, sclr)
            if nd:
                for port, arr in ((dut.x_in, x), (dut.y_in, y), (dut.z_in, z),
                                  (dut.mode, mode), (dut.ori, ori)):
                    ctx.set(port, int(arr[i]))
            else:  # garbage on the data pins while nd is low must not matter
                ctx.set(dut.x_in, int(rng.integers(-100, 100)))
            await ctx.tick()
            slots = advance(slots, ce=ce, sample=i if nd else None, sclr=sclr)
            if ce and nd and not sclr:
                i += 1
            elif sclr and nd and ce:
                i += 1          # offered on the clearing edge: dropped
            cycle += 1
            if cycle in check_all_zero:
                nonzero = [nm for nm, sig in regs.items() if ctx.get(sig) != 0]
                if nonzero:
                    problems.append(f"cycle {cycle}: not cleared: {nonzero[:5]}")
            rdy, err = ctx.get(dut.rdy), ctx.get(dut.err)
            if err and not rdy:
                problems.append(f"cycle {cycle}: err without rdy")
            if rdy != (slots[-1] is not None):
                problems.append(f"cycle {cycle}: rdy={rdy}, want sample {slots[-1]}")
            if ce and rdy and slots[-1] is not None:
                delivered.append(slots[-1])
            problems.extend(compare_depths(ctx, regs, names, shapes, want.stages, slots, cycle,
                                           valid_of=valid_of))
            if len(problems) > 10 or cycle > 20 * (n + L):
                break

    sim.add_testbench(tb)
    sim.run()
    assert not problems, "\n".join(problems[:10])
    return delivered, want


def test_rtl_matches_model_back_to_back_small():
    delivered, _ = _simulate(SMALL, n=120, seed=1)
    assert delivered == list(range(120))          # one per clock, in order


def test_rtl_matches_model_with_stalls_and_bubbles_small():
    delivered, _ = _simulate(SMALL, n=80, ce_prob=0.7, nd_prob=0.6, seed=2)
    assert delivered == list(range(80))


def test_rtl_sclr_empties_the_pipeline_small():
    L = Cordic(SMALL).latency
    # samples accepted before the clear never come out; everything is 0 right after it
    delivered, _ = _simulate(SMALL, n=40, sclr_at=(L // 2, L + 9), seed=3,
                             check_all_zero=(L // 2 + 1, L + 10))
    assert delivered and delivered == sorted(delivered)
    assert all(s >= L // 2 for s in delivered)   # the first L//2 samples were cleared
    assert len(delivered) < 40


@pytest.mark.parametrize("cfg", [DEFAULT, WIDE], ids=["16bit", "18bit"])
def test_rtl_matches_model_full_size(cfg):
    delivered, _ = _simulate(cfg, n=200, ce_prob=0.85, nd_prob=0.9, seed=4)
    assert delivered == list(range(200))


def test_rtl_latency_and_ce_freeze():
    """A single sample: rdy exactly `latency` enabled edges after it is presented, and a
    stretch of ce = 0 in the middle delays it by exactly that many clocks."""
    cfg = SMALL
    for hold in (0, 5):
        dut = Cordic(cfg)
        sim = Simulator(dut)
        sim.add_clock(1e-6)
        seen = []

        async def tb(ctx, hold=hold):
            ctx.set(dut.x_in, 5)
            ctx.set(dut.y_in, 3)
            ctx.set(dut.mode, 0)
            ctx.set(dut.ori, 1)
            ctx.set(dut.nd, 1)
            ctx.set(dut.ce, 1)
            for edge in range(1, dut.latency + hold + 5):
                await ctx.tick()
                ctx.set(dut.nd, 0)
                ctx.set(dut.ce, 0 if 3 <= edge < 3 + hold else 1)
                if ctx.get(dut.rdy):
                    seen.append(edge)
                    frozen = ctx.get(dut.x_out)
            # outputs hold after rdy drops
            assert ctx.get(dut.x_out) == frozen

        sim.add_testbench(tb)
        sim.run()
        # rdy after the latency-th enabled edge (the sampling edge counts as the first), for
        # one clock; `hold` disabled clocks in the middle delay it by exactly `hold`
        assert seen == [dut.latency + hold], (hold, seen)
