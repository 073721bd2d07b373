"""CORDIC core: model vs float (accuracy), domain/err rules, and RTL vs model (amaranth.sim).

Two separate questions, as in docs/cordic.md: is ``model()`` accurate (against the float
reference, with the tolerances stated here), and does the RTL do bit for bit what ``model()``
says (on every stage register, every cycle, with stalls and clears)?
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from amaranth.back import verilog
from amaranth.sim import Simulator

from ikcordic.contract import CORDIC_BOUND, default_config
from ikcordic.cores.cordic import (
    ROT_Z_SLACK,
    Cordic,
    Mode,
    Ori,
    arctan_table,
    arctanh_table,
    cordic_reference,
)
from ikcordic.cores.fixed import CoreConfig, Fixed
from ikcordic.tools.accuracy import MODES, measure

from pipecheck import advance, compare_depths

DEFAULT = CoreConfig()
WIDE = default_config(18)                                           # the 18-bit build
# Outside the accepted space (the tools refuse it): only for a fast RTL simulation of the
# pipeline's mechanics (stalls, bubbles, sclr), which do not depend on the size.
SMALL = CoreConfig(fmt=Fixed(8, 4), iterations=6, guard_bits=2)

# The accuracy contract's bounds, in output LSB (max, mean), over each mode's domain (the
# committed per-configuration figures are checked much tighter by tests/test_contract.py).
TOL_DEFAULT = TOL_WIDE = {m: (CORDIC_BOUND.max_lsb, CORDIC_BOUND.mean_lsb) for m in MODES}


# ------------------------------------------------------------------ model vs float reference

@pytest.mark.parametrize("cfg,tol", [(DEFAULT, TOL_DEFAULT), (WIDE, TOL_WIDE)],
                         ids=["16bit", "18bit"])
def test_model_accuracy_over_domain(cfg, tol):
    rows = measure(cfg, n=6000, seed=11)
    for mode, row in rows.items():
        mx, mean = tol[mode]
        assert row["max"] <= mx and row["mean"] <= mean, (mode, row)
        assert row["err_in_domain"] == 0, (mode, row)
        assert row["overflow"] == 0, (mode, row)


def test_reference_is_the_true_function():
    # independent spot values, not derived from the model
    x, y, z = cordic_reference(1.0, 0.0, math.pi / 6, Mode.CIRCULAR, Ori.ROTATION)
    assert (x, y, z) == pytest.approx((math.sqrt(3) / 2, 0.5, 0.0))
    x, y, z = cordic_reference(-1.0, 0.0, 0.25, Mode.CIRCULAR, Ori.VECTORING)
    assert (x, y, z) == pytest.approx((1.0, 0.0, 0.25 + math.pi))
    x, y, z = cordic_reference(5.0, 4.0, 0.0, Mode.HYPERBOLIC, Ori.VECTORING)
    assert (x, y, z) == pytest.approx((3.0, 0.0, 0.5 * math.log(9.0)))
    x, y, z = cordic_reference(1.0, 0.0, 1.0, Mode.HYPERBOLIC, Ori.ROTATION)
    assert (x, y, z) == pytest.approx((math.cosh(1), math.sinh(1), 0.0))


def _run(cfg, x, y, z, mode, ori):
    f = cfg.fmt
    return Cordic(cfg).model(f.to_code(x), f.to_code(y), f.to_code(z), mode, ori)


def test_known_values_default():
    f = DEFAULT.fmt
    # circular rotation of (1, 0) by 3 rad: needs the quadrant pre-rotation
    r = _run(DEFAULT, 1.0, 0.0, 3.0, 0, 0)
    assert abs(f.to_float(r.x[0]) - math.cos(3.0)) < 2 * f.lsb
    assert abs(f.to_float(r.y[0]) - math.sin(3.0)) < 2 * f.lsb
    assert r.z[0] == 0 and not r.err[0]
    # atan2 in the left half-plane, including y = 0, x < 0 -> +pi
    r = _run(DEFAULT, [-3.0, -2.0, 0.0], [0.0, -2.0, -1.5], 0.0, 0, 1)
    assert np.allclose(f.to_float(r.z), [math.pi, -0.75 * math.pi, -math.pi / 2], atol=2 * f.lsb)
    assert np.allclose(f.to_float(r.x), [3.0, math.sqrt(8), 1.5], atol=2 * f.lsb)
    assert not r.err.any()


def test_hyperbolic_vectoring_near_one():
    # the paper's theta3 case: sqrt((2 l2 l3)^2 - H1^2) with 2 l2 l3 = 1.8, |H1/1.8| ~ 0.998
    f = DEFAULT.fmt
    for ratio in (0.9, 0.99, 0.998, 0.9999):
        x, y = 1.8, 1.8 * ratio
        r = _run(DEFAULT, x, y, 0.0, 1, 1)
        xc, yc = f.to_float(f.to_code(x)), f.to_float(f.to_code(y))
        assert not r.err[0]
        assert abs(f.to_float(r.x[0]) - math.sqrt(xc * xc - yc * yc)) <= 1.0 * f.lsb, ratio
        assert abs(f.to_float(r.z[0]) - math.atanh(yc / xc)) <= 1.0 * f.lsb, ratio
    # the largest ratio a code pair can have
    r = Cordic(DEFAULT).model(f.max_code, f.max_code - 1, 0, 1, 1)
    assert not r.err[0]
    want = math.atanh((f.max_code - 1) / f.max_code)
    assert abs(f.to_float(r.z[0]) - want) <= 1.0 * f.lsb


# ------------------------------------------------------------------ domain and err rules

def test_domain_errors():
    c, f = Cordic(DEFAULT), DEFAULT.fmt
    pi = f.to_code(math.pi)
    cases = [  # (x, y, z, mode, ori, err)
        (100, 50, pi, 0, 0, False), (100, 50, pi + ROT_Z_SLACK, 0, 0, False),
        (100, 50, -pi - ROT_Z_SLACK, 0, 0, False),
        (100, 50, pi + ROT_Z_SLACK + 1, 0, 0, True), (100, 50, -pi - ROT_Z_SLACK - 1, 0, 0, True),
        (0, 0, 0, 0, 1, True), (0, 1, 0, 0, 1, False), (-1, 0, 0, 0, 1, False),
        (100, 99, 0, 1, 1, False), (100, 100, 0, 1, 1, True), (100, -100, 0, 1, 1, True),
        (0, 0, 0, 1, 1, True), (-100, 10, 0, 1, 1, True),
        (100, 0, f.to_code(1.1), 1, 0, False), (100, 0, f.to_code(1.2), 1, 0, True),
    ]
    x, y, z, mode, ori, want = (np.array(v) for v in zip(*cases))
    r = c.model(x, y, z, mode, ori)
    assert r.err.tolist() == want.tolist()
    # a domain error gives all-zero outputs, never a half-computed value
    assert not r.x[want].any() and not r.y[want].any() and not r.z[want].any()


def test_saturation_sets_err_and_clamps():
    f = DEFAULT.fmt
    # |(7, 7)| = 9.9 > 8: the magnitude saturates
    r = _run(DEFAULT, 7.0, 7.0, 0.0, 0, 1)
    assert r.err[0] and r.x[0] == f.max_code
    # z + atan2 beyond +8
    r = _run(DEFAULT, -1.0, 0.1, 7.0, 0, 1)
    assert r.err[0] and r.z[0] == f.max_code
    # cosh(1.1) * 7 > 8
    r = _run(DEFAULT, 7.0, 0.0, 1.1, 1, 0)
    assert r.err[0] and r.x[0] == f.max_code
    # a rotation that stays in range has no err
    r = _run(DEFAULT, 5.0, 5.0, 0.78, 0, 0)
    assert not r.err[0] and abs(f.to_float(r.x[0])) < 0.1


def test_no_internal_wraparound_at_the_corners():
    c, f = Cordic(DEFAULT), DEFAULT.fmt
    e = [f.min_code, f.min_code + 1, -1, 0, 1, f.max_code]
    xs, ys, zs = np.meshgrid(e, e, e + [f.to_code(math.pi), -f.to_code(math.pi)])
    x, y, z = xs.ravel(), ys.ravel(), zs.ravel()
    for mode in (0, 1):
        for ori in (0, 1):
            r = c.model(x, y, z, mode, ori)
            assert not r.overflow[~r.err].any(), (mode, ori)


def test_tables_come_from_the_parameters():
    t = arctan_table(DEFAULT)
    assert len(t) == DEFAULT.iterations
    assert t[0] == round(math.pi / 4 * 2 ** (DEFAULT.frac + DEFAULT.guard_bits))
    h = arctanh_table(CoreConfig(iterations=15))
    assert len(h) == 14 + 2          # 1..14 with 4 and 13 repeated


def test_latency_formula():
    for cfg in (DEFAULT, WIDE, SMALL):
        c = Cordic(cfg)
        n_hyp = (cfg.iterations - 1) + sum(1 for k in (4, 13, 40) if k <= cfg.iterations - 1)
        assert c.latency == 7 + n_hyp   # in, pre, msr, scl, op, mul, out
        assert len(c.stage_registers()) == c.latency
        assert c.stage_registers()[-1] == ["x_out", "y_out", "z_out", "rdy", "err"]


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
