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
    ``ok`` (low: refused; ``code`` is then 0). Combinational.

    Only exponents from -(frac+1) to width-frac-1 can give a code other than 0 or a refusal:
    the top width+1 bits of the significand, shifted into place at frac+1 fractional bits
    (``t``, truncated), and whether anything below was lost (``sticky``), are enough to
    round half up: ``(t + 1) >> 1`` for a positive value, ``(!sticky - t) >> 1`` for a
    negative one."""

    def __init__(self, width: int, frac: int):
        self.width, self.frac = width, frac
        super().__init__({"raw": In(64), "single": In(1), "code": Out(signed(width)),
                          "ok": Out(1)})

    def elaborate(self, platform):
        m = Module()
        f, w, fr = BINARY64, self.width, self.frac
        raw = Signal(64, name="raw64")
        m.d.comb += raw.eq(Mux(self.single, _widen_hw(self.raw[:32]), self.raw))
        sign = raw[63]
        exp = raw[f.mant_bits:63]
        frac_field = raw[:f.mant_bits]
        special = exp == f.exp_max
        lo_e, hi_e = -(fr + 1), w - fr - 1             # unbiased exponents that matter
        big = exp > f.bias + hi_e
        small = exp < f.bias + lo_e                     # zero, subnormal or below half an LSB
        # significand's top w+1 bits (the leading 1 first) and the OR of the rest
        top = Cat(frac_field[f.mant_bits - w:], Const(1, 1))
        rest = frac_field[:f.mant_bits - w].any()
        # shift right by hi_e - e so that the leading 1 lands at bit e + fr + 1 (0..w)
        dist = Signal(range(w + 1), name="dist")
        m.d.comb += dist.eq(f.bias + hi_e - exp)
        t = Signal(w + 1, name="t")
        lost = Signal(name="lost")
        m.d.comb += [t.eq(_shift(top, dist, right=True)),
                     lost.eq(rest | Cat(*(top[j] & (dist > j) for j in range(w + 1))).any())]
        pos = Signal(signed(w + 2), name="pos")
        neg = Signal(signed(w + 2), name="neg")
        m.d.comb += [pos.eq((t + 1) >> 1), neg.eq((~lost - t).as_signed() >> 1)]
        value = Signal(signed(w + 2), name="rounded")
        m.d.comb += value.eq(Mux(small, 0, Mux(sign, neg, pos)))
        fits = (value >= -(1 << (w - 1))) & (value < (1 << (w - 1)))
        m.d.comb += self.ok.eq(~special & ~big & fits)
        m.d.comb += self.code.eq(Mux(self.ok, value[:w], 0))
        return m


class FromFixed(wiring.Component):
    """``code`` -> ``raw64`` (binary64) and ``raw32`` (binary32) of the same value.
    Combinational: a leading-one search and a shift."""

    def __init__(self, width: int, frac: int):
        if width > BINARY32.mant_bits + 1:
            raise ValueError(f"a {width}-bit code is not exact in binary32")
        self.width, self.frac = width, frac
        super().__init__({"code": In(signed(width)), "raw64": Out(64), "raw32": Out(32)})

    def elaborate(self, platform):
        m = Module()
        w, fr = self.width, self.frac
        sign = self.code[w - 1]
        mag = Signal(w, name="mag")
        m.d.comb += mag.eq(Mux(sign, -self.code, self.code))
        lead = Signal(range(w), name="lead")            # the leading 1's position
        for p in range(w):                               # the last assignment wins: highest
            with m.If(mag[p]):
                m.d.comb += lead.eq(p)
        shift = Signal(range(w), name="shift")
        norm = Signal(w, name="norm")                   # the leading 1 at the top bit
        m.d.comb += [shift.eq(w - 1 - lead), norm.eq(_shift(mag, shift, right=False))]
        below = norm[:w - 1]
        zero = mag == 0
        for ieee, out in ((BINARY32, self.raw32), (BINARY64, self.raw64)):
            e = Signal(ieee.exp_bits, name=f"exp{ieee.bits}")
            m.d.comb += e.eq(lead + (ieee.bias - fr))
            frac_bits = Cat(Const(0, ieee.mant_bits - (w - 1)), below)
            m.d.comb += out.eq(Mux(zero, 0, Cat(frac_bits, e, sign)))
        return m
