"""Multiplexers that map well: a balanced tree of 2:1 multiplexers instead of a case
statement (which Yosys turns into a one-hot decoded AND-OR of many levels)."""

from __future__ import annotations

from amaranth.hdl import Const, Mux, signed

__all__ = ["mux_tree"]


def mux_tree(values, sel, width):
    """values[sel] as a balanced tree of 2:1 multiplexers on the bits of sel (0 beyond the
    end). An Array index becomes a one-hot decoded AND-OR that Yosys maps to a 20-level
    LUT/MUXF chain here; the tree is log2(len) levels of 2:1 muxes, which pack into LUT4s and
    MUXF5s."""
    level = list(values)
    for bit in range(len(sel)):
        if len(level) == 1:
            break
        if len(level) % 2:
            level.append(Const(0, signed(width)))
        level = [Mux(sel[bit], level[i + 1], level[i]) for i in range(0, len(level), 2)]
    assert len(level) == 1, "select narrower than the register file"
    return level[0]
