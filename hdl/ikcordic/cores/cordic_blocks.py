"""Hardware building blocks of the CORDIC's ranks (Amaranth): one adder for a +- (b + rounding
bit), rounding and saturation, a priority encoder, a LUT table."""

from __future__ import annotations

from amaranth.hdl import C, Cat, Mux, Signal, Value

__all__ = ["hw_round_shift", "is_neg", "add_sub", "hw_saturate", "msb", "table"]


def hw_round_shift(v, n: int):
    """Hardware form of :func:`ikcordic.cores.fixed.round_shift`: add half an LSB, shift right."""
    return v if n <= 0 else (v + (1 << (n - 1))) >> n


def is_neg(v):
    """``v < 0`` as the sign bit (Yosys maps a compare with 0 to a carry chain)."""
    return v[-1]


def _signed(v):
    """``v`` as a signed value of the same numeric value (one more bit if it was unsigned)."""
    v = Value.cast(v)
    return v if v.shape().signed else Cat(v, C(0, 1)).as_signed()


def add_sub(a, b, sub, rnd=0):
    """a + (b + rnd), or a - (b + rnd) if ``sub``, as one adder: b inverted by ``sub`` and
    ``rnd ^ sub`` as the carry in (the extra low bit 1 + cin carries it). ``rnd`` is the
    rounding bit of a shifted b, so x +- round_shift(y, s) costs one carry chain, not three."""
    a, b = _signed(a), _signed(b)
    ext_a = Cat(C(1, 1), a).as_signed()
    ext_b = Cat(Value.cast(rnd) ^ sub, b ^ Mux(sub, -1, 0)).as_signed()
    return (ext_a + ext_b) >> 1


def hw_saturate(v, width: int):
    """Hardware form of :func:`ikcordic.cores.fixed.saturate`: (clamped value, overflow bit)."""
    lo, hi = -(1 << (width - 1)), (1 << (width - 1)) - 1
    over = (v > hi) | (v < lo)
    return Mux(v > hi, hi, Mux(v < lo, lo, v)), over


def msb(m, v, name: str):
    """(any bit set, msb position) of the unsigned ``v``: a priority encoder as a balanced
    tree (log2 levels of 2:1 muxes, no adder): the msb position of the upper half if it has a
    one (with that half's weight as one more bit), else of the lower half. The bit length is
    position + 1 if any bit is set, else 0."""
    def tree(bits):                 # -> (any bit set, msb position) of bits[0 .. n-1]
        if len(bits) == 1:
            return bits[0], C(0, 1)
        half = 1 << ((len(bits) - 1).bit_length() - 1)
        lo_any, lo_pos = tree(bits[:half])
        hi_any, hi_pos = tree(bits[half:])
        width = half.bit_length()
        return lo_any | hi_any, Mux(hi_any, hi_pos | half, lo_pos)[:width]
    v = Value.cast(v)
    any_, pos = tree([v[i] for i in range(len(v))])
    a, p = Signal(name=f"{name}_any"), Signal(range(len(v)), name=f"{name}_pos")
    m.d.comb += [a.eq(any_), p.eq(pos)]
    return a, p


def table(m, index, f, shape, name: str):
    """A Signal of ``shape`` that is ``f(index)`` for every value of the unsigned ``index``
    (a LUT function of its bits, not arithmetic on them)."""
    out = Signal(shape, name=name)
    with m.Switch(index):
        for v in range(1 << len(index)):
            with m.Case(v):
                m.d.comb += out.eq(f(v))
    return out
