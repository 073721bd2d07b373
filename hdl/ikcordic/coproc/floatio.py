"""IEEE-754 binary32 and binary64 in and out of the fixed-point registers: the conversions of
the IO's float windows, as a bit-exact model (Python integers) and as combinational blocks.

In (:func:`to_code`, :class:`ToFixed`): the value the bits stand for, rounded to the format
as every rounding in the project is, half up (``floor(v * 2^frac + 1/2)``), exactly (no
intermediate rounding: a binary64 is rounded once). Refused (``None``; the block's ``ok``
low), never saturated: NaN, ±infinity and any value whose rounded code is outside the
format. Subnormals, ±0.0 and every value too small to reach half an LSB give code 0, as
rounding them does.

Out (:func:`from_code`, :class:`FromFixed`): exact, since every code of up to 24 bits is a
binary32 (and a binary64); code 0 gives +0.0.

The hardware converts a binary64; a binary32 is widened to binary64 first, which is exact
(:func:`widen`), so both formats round the same way through one block.
"""

from __future__ import annotations

from dataclasses import dataclass

from amaranth.hdl import Cat, Const, Module, Mux, Signal, signed
from amaranth.lib import wiring
from amaranth.lib.wiring import In, Out

__all__ = ["IEEEFormat", "BINARY32", "BINARY64", "FORMATS", "to_code", "from_code", "widen",
           "ToFixed", "FromFixed"]


@dataclass(frozen=True)
class IEEEFormat:
    """An IEEE-754 binary interchange format."""
    name: str
    exp_bits: int
    mant_bits: int          # the stored fraction bits (the leading 1 is implicit)

    @property
    def bits(self) -> int:
        return 1 + self.exp_bits + self.mant_bits

    @property
    def bias(self) -> int:
        return (1 << (self.exp_bits - 1)) - 1

    @property
    def exp_max(self) -> int:
        """The exponent field of infinities and NaNs."""
        return (1 << self.exp_bits) - 1

    def fields(self, bits: int) -> tuple[int, int, int]:
        """(sign, exponent field, fraction field) of a pattern."""
        return (bits >> (self.bits - 1) & 1, bits >> self.mant_bits & self.exp_max,
                bits & ((1 << self.mant_bits) - 1))


BINARY32 = IEEEFormat("binary32", 8, 23)
BINARY64 = IEEEFormat("binary64", 11, 52)
FORMATS = (BINARY32, BINARY64)


def to_code(bits: int, ieee: IEEEFormat, width: int, frac: int) -> int | None:
    """The code of the value ``bits`` stands for in Q(width-frac-1).frac, or None."""
    s, e, m = ieee.fields(bits)
    if e == ieee.exp_max:
        return None                                  # infinity or NaN
    n, k = (m, 1 - ieee.bias - ieee.mant_bits) if e == 0 else \
        (m | 1 << ieee.mant_bits, e - ieee.bias - ieee.mant_bits)
    n = -n if s else n
    sh = k + frac                                    # v * 2^frac = n * 2^sh
    code = n << sh if sh >= 0 else (n + (1 << (-sh - 1))) >> -sh
    return code if -(1 << (width - 1)) <= code < 1 << (width - 1) else None


def from_code(code: int, ieee: IEEEFormat, frac: int) -> int:
    """The pattern of ``code * 2^-frac`` (exact)."""
    if code == 0:
        return 0
    mag = abs(code)
    p = mag.bit_length() - 1
    e = p - frac + ieee.bias
    m = (mag << (ieee.mant_bits - p)) & ((1 << ieee.mant_bits) - 1)
    return (code < 0) << (ieee.bits - 1) | e << ieee.mant_bits | m


def widen(bits32: int) -> int:
    """A binary32 as the binary64 of the same value (NaN stays NaN; subnormals become the
    binary64 zero exponent: their code is 0 either way)."""
    s, e, m = BINARY32.fields(bits32)
    e64 = 0 if e == 0 else BINARY64.exp_max if e == BINARY32.exp_max else \
        e - BINARY32.bias + BINARY64.bias
    return s << 63 | e64 << BINARY64.mant_bits | m << (BINARY64.mant_bits - BINARY32.mant_bits)


def _widen_hw(raw32):
    """:func:`widen` as logic."""
    f32, f64 = BINARY32, BINARY64
    e = raw32[f32.mant_bits:f32.mant_bits + f32.exp_bits]
    e64 = Mux(e == 0, 0, Mux(e == f32.exp_max, f64.exp_max, e + (f64.bias - f32.bias)))
    return Cat(Const(0, f64.mant_bits - f32.mant_bits), raw32[:f32.mant_bits],
               e64[:f64.exp_bits], raw32[f32.bits - 1])


def _shift(value, amount, right: bool):
    """``value`` shifted by ``amount`` (a signal), as ``len(value)`` bits: a barrel shifter
    written out, one 2:1 multiplexer rank per bit of the amount (a ``$shl``/``$shr`` cell
    instead lets Yosys share it with other shifters, which costs more than it saves here)."""
    n = len(value)
    out = value
    for i in range(len(amount)):
        k = 1 << i
        moved = (Cat(out[k:], Const(0, k)) if right else Cat(Const(0, k), out[:n - k])) \
            if k < n else Const(0, n)
        out = Mux(amount[i], moved[:n], out)
    return out


class ToFixed(wiring.Component):
    """``raw`` (a binary64, or with ``single`` a binary32 in its low 32 bits) -> ``code`` and
    ``ok`` (low: refused; ``code`` is then 0), :attr:`LATENCY` cycles later: a pipeline of
    three register ranks (one input per cycle), each rank a few logic levels deep (the whole
    conversion in one cycle is the longest path of the co-processor by far).

    Only exponents from -(frac+1) to width-frac-1 can give a code other than 0 or a refusal:
    the top width+1 bits of the significand, shifted into place at frac+1 fractional bits
    (``t``, truncated), and whether anything below was lost (``lost``), are enough to round
    half up: ``(t + 1) >> 1`` for a positive value, ``(!lost - t) >> 1`` for a negative one.
    Rank 1: the fields, the exponent's class and the shift distance; rank 2: the shift and
    ``lost``; rank 3: the rounding and the range check."""

    LATENCY = 3

    def __init__(self, width: int, frac: int):
        self.width, self.frac = width, frac
        super().__init__({"raw": In(64), "single": In(1), "code": Out(signed(width)),
                          "ok": Out(1)})

    def elaborate(self, platform):
        m = Module()
        f, w, fr = BINARY64, self.width, self.frac
        raw = Signal(64, name="raw64")
        m.d.comb += raw.eq(Mux(self.single, _widen_hw(self.raw[:32]), self.raw))
        exp = raw[f.mant_bits:63]
        frac_field = raw[:f.mant_bits]
        lo_e, hi_e = -(fr + 1), w - fr - 1             # unbiased exponents that matter
        # rank 1
        sign1, special1, big1, small1 = (Signal(name=n) for n in ("sign", "special", "big",
                                                                   "small"))
        top1 = Signal(w + 1, name="top")     # the significand's top w+1 bits, the leading 1 first
        rest1 = Signal(name="rest")          # the OR of the bits below them
        dist1 = Signal(range(w + 1), name="dist")   # the leading 1 to bit e + fr + 1 (0..w)
        m.d.sync += [sign1.eq(raw[63]), special1.eq(exp == f.exp_max),
                     big1.eq(exp > f.bias + hi_e),
                     small1.eq(exp < f.bias + lo_e),      # zero, subnormal, below half an LSB
                     top1.eq(Cat(frac_field[f.mant_bits - w:], Const(1, 1))),
                     rest1.eq(frac_field[:f.mant_bits - w].any()),
                     dist1.eq(f.bias + hi_e - exp)]
        # rank 2
        sign2, special2, big2, small2 = (Signal(name=f"{n}2") for n in ("sign", "special",
                                                                         "big", "small"))
        t2, lost2 = Signal(w + 1, name="t"), Signal(name="lost")
        m.d.sync += [sign2.eq(sign1), special2.eq(special1), big2.eq(big1), small2.eq(small1),
                     t2.eq(_shift(top1, dist1, right=True)),
                     lost2.eq(rest1 | Cat(*(top1[j] & (dist1 > j) for j in range(w + 1))).any())]
        # rank 3
        pos = Signal(signed(w + 2), name="pos")
        neg = Signal(signed(w + 2), name="neg")
        m.d.comb += [pos.eq((t2 + 1) >> 1), neg.eq((~lost2 - t2).as_signed() >> 1)]
        value = Signal(signed(w + 2), name="rounded")
        m.d.comb += value.eq(Mux(small2, 0, Mux(sign2, neg, pos)))
        fits = (value >= -(1 << (w - 1))) & (value < (1 << (w - 1)))
        ok = ~special2 & ~big2 & fits
        m.d.sync += [self.ok.eq(ok), self.code.eq(Mux(ok, value[:w], 0))]
        return m


class FromFixed(wiring.Component):
    """``code`` -> ``raw64`` (binary64) and ``raw32`` (binary32) of the same value,
    :attr:`LATENCY` cycles later (one input per cycle): the magnitude normalised in
    log2(width) ranks and registered, then the fields packed (the two halves of the path
    from the register read to the window's part; in one cycle it was the longest path of the
    wrappers)."""

    LATENCY = 1

    def __init__(self, width: int, frac: int, single: bool = True):
        """``single``: give ``raw32`` too (only for codes binary32 holds exactly)."""
        if single and width > BINARY32.mant_bits + 1:
            raise ValueError(f"a {width}-bit code is not exact in binary32")
        self.width, self.frac, self.single = width, frac, single
        super().__init__({"code": In(signed(width)), "raw64": Out(64), "raw32": Out(32)})

    def elaborate(self, platform):
        m = Module()
        w, fr = self.width, self.frac
        mag = Signal(w, name="mag")
        m.d.comb += mag.eq(Mux(self.code[w - 1], -self.code, self.code))
        # normalise in log2(w) ranks: shift left by k where the top k bits are 0, for k =
        # 8, 4, 2, 1 (at 16 bits); the shifts taken add up to w - 1 - the leading 1's position
        norm, shifts = mag, []
        k = 1 << ((w - 1).bit_length() - 1)
        while k:
            zero = Signal(name=f"top{k}_zero")
            m.d.comb += zero.eq(~norm[w - k:].any())
            shifted = Signal(w, name=f"norm{k}")
            m.d.comb += shifted.eq(Mux(zero, Cat(Const(0, k), norm[:w - k]), norm))
            norm, k = shifted, k >> 1
            shifts.append(zero)
        # the register rank
        sign, is_zero = Signal(name="sign"), Signal(name="is_zero")
        below = Signal(w - 1, name="below")             # the bits below the leading 1
        shift = Signal(range(w), name="shift")
        m.d.sync += [sign.eq(self.code[w - 1]), is_zero.eq(mag == 0),
                     below.eq(norm[:w - 1]), shift.eq(Cat(*reversed(shifts)))]
        lead = Signal(range(w), name="lead")            # the leading 1's position
        m.d.comb += lead.eq(w - 1 - shift)
        for ieee, out in ((BINARY32, self.raw32), (BINARY64, self.raw64))[
                0 if self.single else 1:]:
            e = Signal(ieee.exp_bits, name=f"exp{ieee.bits}")
            m.d.comb += e.eq(lead + (ieee.bias - fr))
            frac_bits = Cat(Const(0, ieee.mant_bits - (w - 1)), below)
            m.d.comb += out.eq(Mux(is_zero, 0, Cat(frac_bits, e, sign)))
        return m
