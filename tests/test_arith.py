"""Fast tests of the arithmetic core: model vs real arithmetic, saturation, and amaranth.sim."""

import numpy as np
import pytest
from amaranth.sim import Simulator

from ikcordic.arith import Arith, Op, arith_reference
from ikcordic.fixed import CoreConfig, Fixed

CONFIGS = [CoreConfig(), CoreConfig(fmt=Fixed(18, 14)), CoreConfig(fmt=Fixed(8, 4))]


def _vectors(fmt: Fixed, n: int, seed: int):
    """Random codes plus every pairing of the edge codes, for every op."""
    rng = np.random.default_rng(seed)
    edges = np.array([fmt.min_code, fmt.min_code + 1, -1, 0, 1, fmt.max_code - 1, fmt.max_code,
                      1 << fmt.frac, -(1 << fmt.frac)], dtype=np.int64)
    ea, eb, ec = (g.ravel() for g in np.meshgrid(edges, edges, edges))
    ra, rb, rc = (rng.integers(fmt.min_code, fmt.max_code + 1, n) for _ in range(3))
    a, b, c = np.concatenate([ea, ra]), np.concatenate([eb, rb]), np.concatenate([ec, rc])
    ops = np.array([o.value for o in Op])
    op = np.repeat(ops, len(a))
    return op, np.tile(a, len(ops)), np.tile(b, len(ops)), np.tile(c, len(ops))


@pytest.mark.parametrize("cfg", CONFIGS, ids=lambda c: c.fmt.name)
def test_model_is_the_rounded_real_result(cfg):
    """Stated tolerance: every result is within 1/2 LSB of the real one, or saturated with err.

    Put differently, the model is the real result rounded once (half up) and saturated, which
    ``Fixed.to_code`` computes independently from the float reference.
    """
    fmt = cfg.fmt
    op, a, b, c = _vectors(fmt, 20000, seed=1)
    # ASUB wraps by twice the code of pi, not by 2 pi (which no format holds exactly): it
    # has its own test in codes.
    keep = op != Op.ASUB.value
    op, a, b, c = op[keep], a[keep], b[keep], c[keep]
    res = Arith(cfg).model(op, a, b, c)
    ref = arith_reference(op, fmt.to_float(a), fmt.to_float(b), fmt.to_float(c))
    over = fmt.overflows(ref)
    np.testing.assert_array_equal(res.err.astype(bool), over)
    np.testing.assert_array_equal(res.r, fmt.to_code(ref))
    in_range = ~over
    assert np.max(np.abs(fmt.to_float(res.r[in_range]) - ref[in_range])) <= fmt.lsb / 2
    # Add, sub and negate are exact when they do not saturate.
    exact = in_range & np.isin(op, [Op.ADD.value, Op.SUB.value, Op.NEG.value])
    np.testing.assert_array_equal(fmt.to_float(res.r[exact]), ref[exact])


def test_saturation_cases():
    cfg = CoreConfig()
    fmt = cfg.fmt
    arith = Arith(cfg)
    lo, hi = fmt.min_code, fmt.max_code
    one = 1 << fmt.frac
    cases = [  # (op, a, b, c, expected code, expected err)
        (Op.NEG, lo, 0, 0, hi, 1),          # -(-8) does not exist in Q3.12
        (Op.NEG, hi, 0, 0, -hi, 0),
        (Op.ADD, hi, 1, 0, hi, 1),
        (Op.SUB, lo, 1, 0, lo, 1),
        (Op.ADD, hi, lo, 0, -1, 0),
        (Op.MUL, lo, lo, 0, hi, 1),         # (-8)^2 = 64
        (Op.MUL, lo, one, 0, lo, 0),        # -8 * 1 is exact
        (Op.MUL, 1, 1, 0, 0, 0),            # 2^-24 rounds to 0
        (Op.MUL, 1 << 6, 1 << 5, 0, 1, 0),  # exactly half an LSB rounds up
        (Op.MUL, -(1 << 6), 1 << 5, 0, 0, 0),  # -1/2 LSB rounds up to 0
        (Op.MAC, 2 * one, 2 * one, hi, hi, 1),
        (Op.MAC, 2 * one, 2 * one, -4 * one, 0, 0),  # 4 - 4: no intermediate overflow
        (Op.MAC, 1 << 6, 1 << 5, 0, 1, 0),
        (Op.CNEG, 5, 0, 0, 5, 0),           # c = 0 counts as non-negative
        (Op.CNEG, 5, 0, -1, -5, 0),
        (Op.CNEG, lo, 0, -1, hi, 1),        # -(-8) saturates
        (Op.SEL, 5, 7, 0, 5, 0),
        (Op.SEL, 5, 7, -1, 7, 0),
        (Op.ASUB, 0, 0, 0, 0, 0),
    ]
    op, a, b, c, want, werr = (np.array([int(getattr(x, "value", x)) for x in col])
                               for col in zip(*cases))
    res = arith.model(op, a, b, c)
    np.testing.assert_array_equal(res.r, want)
    np.testing.assert_array_equal(res.err, werr)
    # Codes outside Op: result 0 with err, never a silent value.
    bad = arith.model(np.array([8, 11, 15]), np.array([1, 2, 3]), 1, 1)
    np.testing.assert_array_equal(bad.r, 0)
    np.testing.assert_array_equal(bad.err, 1)


def test_latency_and_stage_registers_agree_with_model():
    arith = Arith(CoreConfig())
    regs = arith.stage_registers()
    assert len(regs) == arith.latency == 4
    assert regs[-1] == ["r_out", "rdy", "err"]  # the last rank is the output ports
    names = [n for depth in regs for n in depth]
    assert len(names) == len(set(names))
    res = arith.model(np.array([0]), np.array([1]), np.array([2]), np.array([3]))
    assert set(res.stages) == set(names)


def test_wide_formats_are_refused():
    with pytest.raises(ValueError, match="width"):
        Arith(CoreConfig(fmt=Fixed(31, 12)))


def test_amaranth_sim_bit_exact_small_config():
    """8-bit core in amaranth.sim against model(): random ops, ce stalls, gaps, one sclr."""
    cfg = CoreConfig(fmt=Fixed(8, 4))
    fmt = cfg.fmt
    dut = Arith(cfg)
    rng = np.random.default_rng(7)
    n = 600
    op = rng.integers(0, 10, n)  # includes the undefined codes 8, 9
    a, b, c = (rng.integers(fmt.min_code, fmt.max_code + 1, n) for _ in range(3))
    want = dut.model(op, a, b, c)
    cycles = 4 * n
    ce = rng.random(cycles) < 0.8
    nd = rng.random(cycles) < 0.7
    sclr_at = {cycles // 3, 2 * cycles // 3}  # one with ce high, one with ce low
    ce[cycles // 3], ce[2 * cycles // 3] = True, False
    got, expected = [], []

    async def tb(ctx):
        i = 0
        shadow = [None] * dut.latency  # sample index per depth; the last depth is the output
        for t in range(cycles):
            offer = bool(nd[t]) and i < n
            sclr = t in sclr_at
            ctx.set(dut.ce, int(ce[t]))
            ctx.set(dut.sclr, int(sclr))
            ctx.set(dut.nd, int(offer))
            if offer:
                ctx.set(dut.op.as_value(), int(op[i]))
                ctx.set(dut.a_in, int(a[i]))
                ctx.set(dut.b_in, int(b[i]))
                ctx.set(dut.c_in, int(c[i]))
            await ctx.tick()
            if sclr:  # clears whether or not ce is high
                shadow = [None] * dut.latency
            elif ce[t]:
                shadow = [i if offer else None] + shadow[:-1]
            if offer and ce[t]:
                i += 1
            out = shadow[-1]
            assert ctx.get(dut.rdy) == (out is not None), t
            if out is None:
                assert ctx.get(dut.err) == 0, t
            elif ce[t] and not sclr:  # the sample has just reached the output
                got.append((ctx.get(dut.r_out), ctx.get(dut.err)))
                expected.append((int(want.r[out]), int(want.err[out])))

    sim = Simulator(dut)
    sim.add_clock(1e-6)
    sim.add_testbench(tb)
    sim.run()
    assert len(got) > n // 3
    assert got == expected


def test_asub_wraps_angle_differences_into_the_half_open_interval():
    cfg = CoreConfig()
    fmt, arith = cfg.fmt, Arith(cfg)
    P = int(fmt.to_code(np.pi))
    rng = np.random.default_rng(3)
    a = rng.integers(-P + 1, P + 1, 5000)
    b = rng.integers(-P + 1, P + 1, 5000)
    a[:4], b[:4] = [P, -P + 1, P, 0], [-P + 1, P, P, P]
    res = arith.model(np.full(a.size, Op.ASUB.value), a, b, 0)
    assert not res.err.any()
    assert ((res.r > -P) & (res.r <= P)).all()
    assert (((res.r - (a - b)) % (2 * P)) == 0).all()     # a - b modulo the 2 pi code
    # Inputs outside (-pi, pi] that one wrap cannot fix are an error, not a silent value.
    res = arith.model(np.array([Op.ASUB.value] * 2), np.array([fmt.max_code, 0]),
                      np.array([fmt.min_code, 0]), 0)
    assert res.err.tolist() == [1, 0] and res.r[0] == 0
