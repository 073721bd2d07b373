"""Logic that maps well: a balanced tree of 2:1 multiplexers instead of a case statement
(which Yosys turns into a one-hot decoded AND-OR of many levels), and comparisons with a
constant as AND-OR logic instead of a carry chain."""

from __future__ import annotations

from amaranth.hdl import Cat, Const, Mux, signed

__all__ = ["below", "mux_tree"]


def mux_tree(values, sel, width):
    """values[sel] as a balanced tree of 2:1 multiplexers on the bits of sel (a sel beyond
    the end gives 0 or one of the values: the callers' selects stay in range). An Array
    index becomes a one-hot decoded AND-OR that Yosys maps to a 20-level LUT/MUXF chain
    here; the tree is log2(len) levels of 2:1 muxes, which pack into LUT4s and MUXF5s."""
    level = list(values)
    for bit in range(len(sel)):
        if len(level) == 1:
            break
        if len(level) % 2:
            level.append(Const(0, signed(width)))
        level = [Mux(sel[bit], level[i + 1], level[i]) for i in range(0, len(level), 2)]
    assert len(level) == 1, "select narrower than the register file"
    return level[0]


def below(x, n: int):
    """``x < n`` for a constant ``n``, as the OR over the 1 bits i of n of "x's bits above i
    equal n's and x's bit i is 0": a few LUTs, where Yosys makes ``x < n`` a subtraction on
    the carry chain (on ECP5 a CCU2C chain, with its routing in and out of the chain)."""
    if n <= 0:
        return Const(0, 1)
    if n >= 1 << len(x):
        return Const(1, 1)
    terms = [~x[i] & (x[i + 1:] == n >> (i + 1)) if i + 1 < len(x) else ~x[i]
             for i in range(len(x)) if n >> i & 1]
    return Cat(*terms).any()
