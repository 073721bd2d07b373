"""The IEEE-754 conversions of the float windows: the model (``coproc.floatio``) against exact
rational arithmetic and NumPy's own conversions, and the blocks (amaranth.sim) bit-exact
against the model.

Inputs: every exponent field of both formats with both signs and edge and random fractions;
the format's edges (each code's rounding boundaries, ±2^k beyond the format); the refusals
(NaN, ±infinity); subnormals and -0.0 (code 0)."""

import math
import random
import struct
from fractions import Fraction

import numpy as np
import pytest
from amaranth.sim import Simulator

from ikcordic.coproc.floatio import (
    BINARY32,
    BINARY64,
    FORMATS,
    FromFixed,
    ToFixed,
    from_code,
    to_code,
    widen,
)

CONFIGS = [(16, 12), (18, 14), (12, 8)]


def _value(bits: int, ieee) -> float:
    return struct.unpack("<f" if ieee is BINARY32 else "<d",
                         struct.pack("<I" if ieee is BINARY32 else "<Q", bits))[0]


def _bits(v: float, ieee) -> int:
    return struct.unpack("<I" if ieee is BINARY32 else "<Q",
                         struct.pack("<f" if ieee is BINARY32 else "<d", v))[0]


def judge(bits: int, ieee, width: int, frac: int):
    """Exact: floor(v * 2^frac + 1/2) in rationals, None outside the format or not finite."""
    v = _value(bits, ieee)
    if not math.isfinite(v):
        return None
    c = math.floor(Fraction(v) * 2 ** frac + Fraction(1, 2))
    return c if -2 ** (width - 1) <= c < 2 ** (width - 1) else None


def inputs(ieee, width: int, frac: int, rng: random.Random, per_exponent: int = 4):
    """Every exponent field, both signs, fractions 0, 1, all ones, the top bit and random;
    the rounding boundaries of codes at the format's edges and around 0; ±2^k."""
    out = []
    top = (1 << ieee.mant_bits) - 1
    for e in range(ieee.exp_max + 1):
        for s in (0, 1):
            for m in [0, 1, top, 1 << (ieee.mant_bits - 1)] + \
                     [rng.getrandbits(ieee.mant_bits) for _ in range(per_exponent)]:
                out.append(s << (ieee.bits - 1) | e << ieee.mant_bits | m)
    lsb = 2.0 ** -frac
    edge_codes = [-(1 << (width - 1)), (1 << (width - 1)) - 1, 0, 1, -1, 2, -2]
    for c in edge_codes:
        for off in (-0.5, 0.5):                   # the boundaries k ± 1/2 LSB ...
            v = (c + off) * lsb
            b = _bits(v, ieee)
            out += [b, b + 1, b - 1]              # ... and the patterns beside them
    for k in range(-frac - 4, width - frac + 3):   # ±2^k, inside and beyond the format
        out += [_bits(2.0 ** k, ieee), _bits(-2.0 ** k, ieee)]
    return [b & ((1 << ieee.bits) - 1) for b in out]


@pytest.mark.parametrize("width, frac", CONFIGS)
@pytest.mark.parametrize("ieee", FORMATS, ids=lambda f: f.name)
def test_to_code_is_exact_rounding(ieee, width, frac):
    rng = random.Random(width * 100 + ieee.bits)
    values = inputs(ieee, width, frac, rng)
    refused = accepted = 0
    for b in values:
        want = judge(b, ieee, width, frac)
        assert to_code(b, ieee, width, frac) == want, hex(b)
        refused += want is None
        accepted += want is not None
    assert refused > 100 and accepted > 100


def test_refusals_and_zeros():
    w, f = 16, 12
    for ieee in FORMATS:
        quiet = ieee.exp_max << ieee.mant_bits | 1 << (ieee.mant_bits - 1)
        signalling = ieee.exp_max << ieee.mant_bits | 1
        inf = ieee.exp_max << ieee.mant_bits
        neg = 1 << (ieee.bits - 1)
        for b in (quiet, signalling, inf, inf | neg, quiet | neg):
            assert to_code(b, ieee, w, f) is None
        assert to_code(_bits(8.0, ieee), ieee, w, f) is None         # 32768 LSB: beyond
        assert to_code(_bits(-8.0, ieee), ieee, w, f) == -32768      # the format's minimum
        assert to_code(_bits(-0.0, ieee), ieee, w, f) == 0
        assert to_code(1, ieee, w, f) == 0 and to_code(1 | neg, ieee, w, f) == 0  # subnormal
        # half up: +1/2 LSB rounds to 1, -1/2 LSB to 0
        assert to_code(_bits(2.0 ** -13, ieee), ieee, w, f) == 1
        assert to_code(_bits(-2.0 ** -13, ieee), ieee, w, f) == 0


def test_widen_keeps_the_value():
    rng = random.Random(3)
    for b in inputs(BINARY32, 16, 12, rng):
        v32, v64 = _value(b, BINARY32), _value(widen(b), BINARY64)
        if BINARY32.fields(b)[1] == 0 and b & 0x7FFFFFFF:    # subnormal: tiny either way
            assert BINARY64.fields(widen(b))[1] == 0
            assert to_code(widen(b), BINARY64, 16, 12) == to_code(b, BINARY32, 16, 12) == 0
        else:
            assert (math.isnan(v32) and math.isnan(v64)) or v32 == v64, hex(b)


@pytest.mark.parametrize("width, frac", CONFIGS)
def test_from_code_is_numpys_conversion(width, frac):
    codes = np.arange(-(1 << (width - 1)), 1 << (width - 1), dtype=np.int64)
    f32 = (codes.astype(np.float64) * 2.0 ** -frac).astype(np.float32).view(np.uint32)
    f64 = (codes.astype(np.float64) * 2.0 ** -frac).view(np.uint64)
    for c, b32, b64 in zip(codes.tolist(), f32.tolist(), f64.tolist()):
        assert from_code(c, BINARY32, frac) == b32 and from_code(c, BINARY64, frac) == b64, c
        assert to_code(b32, BINARY32, width, frac) == c   # and back


@pytest.mark.parametrize("width, frac", CONFIGS)
def test_to_fixed_block_is_the_model(width, frac):
    rng = random.Random(width)
    cases = [(ieee, b) for ieee in FORMATS
             for b in inputs(ieee, width, frac, rng, per_exponent=1 if ieee is BINARY64 else 3)]
    dut = ToFixed(width, frac)
    sim = Simulator(dut)
    sim.add_clock(1e-6)
    got = []

    async def tb(ctx):
        # one input per cycle; each result ToFixed.LATENCY cycles after its input
        for k in range(len(cases) + ToFixed.LATENCY - 1):
            if k < len(cases):
                ieee, b = cases[k]
                # a binary32 arrives in the low half; the high half is whatever the bus held
                ctx.set(dut.raw, b | (rng.getrandbits(32) << 32 if ieee is BINARY32 else 0))
                ctx.set(dut.single, int(ieee is BINARY32))
            await ctx.tick()
            if k + 1 >= ToFixed.LATENCY:
                got.append((ctx.get(dut.ok), ctx.get(dut.code)))

    sim.add_testbench(tb)
    sim.run()
    assert len(got) == len(cases)
    for (ieee, b), (ok, code) in zip(cases, got):
        want = to_code(b, ieee, width, frac)
        assert (bool(ok), code if ok else None) == (want is not None, want), (ieee.name, hex(b))
        assert ok or code == 0


@pytest.mark.parametrize("width, frac", CONFIGS)
def test_from_fixed_block_is_the_model(width, frac):
    codes = list(range(-(1 << (width - 1)), 1 << (width - 1)))
    if width > 12:
        codes = codes[::5] + [-(1 << (width - 1)), (1 << (width - 1)) - 1, -1, 0, 1]
    dut = FromFixed(width, frac)
    sim = Simulator(dut)
    sim.add_clock(1e-6)
    got = []

    async def tb(ctx):
        # one code per cycle; each pattern FromFixed.LATENCY cycles after its code
        for k in range(len(codes) + FromFixed.LATENCY):
            if k < len(codes):
                ctx.set(dut.code, codes[k])
            if k >= FromFixed.LATENCY:
                got.append((ctx.get(dut.raw32), ctx.get(dut.raw64)))
            await ctx.tick()

    sim.add_testbench(tb)
    sim.run()
    assert len(got) == len(codes)
    for c, raws in zip(codes, got):
        assert raws == (from_code(c, BINARY32, frac), from_code(c, BINARY64, frac)), c


def test_from_fixed_refuses_codes_binary32_cannot_hold():
    with pytest.raises(ValueError, match="not exact in binary32"):
        FromFixed(25, 12)
    FromFixed(28, 20, single=False)          # binary64 alone: exact


def test_wide_formats_have_no_binary32_window():
    from ikcordic.coproc.top import describe
    from ikcordic.cores.fixed import CoreConfig
    from ikcordic.robot import Robot
    from ikcordic.contract import accepted
    wide = describe(Robot.load("paper"), accepted(28)).regmap
    assert {f.format for f in wide.floats} == {"binary64"}
    assert {f.format for f in describe(Robot.load("paper"), CoreConfig()).regmap.floats} \
        == {"binary32", "binary64"}
