"""The interrupt: IRQ_PENDING latches the rising edges of the End and Err lines, IRQ_ENABLE
selects which of them raise ``irq`` (the bits are :class:`ikcordic.coproc.regmap.IrqBit`; the
rules are documented with the register map).

An edge, not the level, sets a pending bit, so that clearing it acknowledges this event while
DONE/ERR stay readable in STATUS until the next Start.
"""

from __future__ import annotations

from amaranth.hdl import Cat, Signal

from ikcordic.coproc.regmap import IrqBit

__all__ = ["add_irq"]


def add_irq(m, io):
    """The pending bits of ``io`` (an ``IO``) and the level of ``irq``: returned."""
    lines = {IrqBit.DONE: io.done, IrqBit.ERR: io.err}
    now = Cat(*(lines[b] for b in sorted(IrqBit)))
    before = Signal.like(io.irq_pending, name="irq_lines_before")
    m.d.sync += before.eq(now)
    # A write of 1 clears; an event in the same cycle is kept (it wins).
    m.d.sync += io.irq_pending.eq((io.irq_pending & ~io.irq_clear) | (now & ~before))
    return (io.irq_pending & io.irq_enable).any()
