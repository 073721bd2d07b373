"""The interrupt: IRQ_PENDING latches the rising edges of the End and Err lines and of
STATUS.CHECKED, IRQ_ENABLE selects which of them raise ``irq`` (the bits are :class:`ikcordic.coproc.regmap.IrqBit`; the
rules are documented with the register map).

An edge, not the level, sets a pending bit, so that clearing it acknowledges this event while
DONE/ERR stay readable in STATUS until the next Start.
"""

from __future__ import annotations

from amaranth.hdl import Cat, Module, Signal
from amaranth.lib import wiring
from amaranth.lib.wiring import In, Out

from ikcordic.coproc.regmap import IrqBit

__all__ = ["IrqRegisters", "Irq"]


class IrqRegisters(wiring.Signature):
    """IRQ_ENABLE and IRQ_PENDING as the register decode (the IO) sees them: ``enable`` (the
    register), ``clear`` (a write's bits, for one cycle) out; ``pending`` in."""

    def __init__(self):
        n = len(IrqBit)
        super().__init__({"enable": Out(n), "clear": Out(n), "pending": In(n)})


class Irq(wiring.Component):
    """``done``, ``err``: the End and Err lines; ``checked``: STATUS.CHECKED; ``irq``: high
    while an enabled event is pending."""

    def __init__(self):
        super().__init__({"regs": In(IrqRegisters()), "done": In(1), "err": In(1),
                          "checked": In(1), "irq": Out(1)})

    def elaborate(self, platform):
        m = Module()
        lines = {IrqBit.DONE: self.done, IrqBit.ERR: self.err, IrqBit.CHECKED: self.checked}
        now = Cat(*(lines[b] for b in sorted(IrqBit)))
        pending = self.regs.pending
        before = Signal.like(pending, name="lines_before")
        m.d.sync += before.eq(now)
        # A write of 1 clears; an event in the same cycle is kept (it wins).
        m.d.sync += pending.eq((pending & ~self.regs.clear) | (now & ~before))
        m.d.comb += self.irq.eq((pending & self.regs.enable).any())
        return m
