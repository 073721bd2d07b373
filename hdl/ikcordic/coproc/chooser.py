"""The chooser: the branch rule of :mod:`ikcordic.branches` in hardware, beside the CM.

The data flow computes every joint value's distance from the current joint on the arithmetic
core; the microcode marks each such result with the branches it belongs to (``dist_bm``).
As the result is written, the chooser raises each marked branch's largest distance so far
(``bmax<b>``, cleared at Start; distances are >= 0). When the microcode has run, one cycle
(the CM's CHOOSE state) compares the eight maxima in a tree, the lower index winning a tie and
a branch out of its limits (sign of its ``out_of_limits`` mask value) never winning: the
result is the rule's choice, with no issue slot and no result write spent on it. The models
apply the same rule to the same distances (``ik.solvers.choose_branch``).
"""

from __future__ import annotations

from amaranth.hdl import Cat, Const, Mux, Signal, signed

from ikcordic.branches import N_BRANCHES

__all__ = ["Chooser", "add_chooser"]


class Chooser:
    """The chooser's state: ``bmax`` (per branch), and what the tree computes from it:
    ``index`` (the nearest feasible branch) and ``any`` (some branch is feasible)."""

    def __init__(self, width: int):
        self.bmax = [Signal(signed(width), name=f"bmax{b}") for b in range(N_BRANCHES)]
        self.feasible = Signal(N_BRANCHES, name="feasible")
        self.index = Signal(range(N_BRANCHES), name="choose_index")
        self.any = Signal(name="choose_any")


def add_chooser(m, top, io, word, run, r_out, clear) -> Chooser:
    """``r_out``: the arithmetic core's result; ``clear``: Start."""
    ch = Chooser(top.cfg.width)
    for b, reg in enumerate(ch.bmax):
        with m.If(clear):
            m.d.sync += reg.eq(0)
        with m.Elif(run & word.dist_bm[b] & (r_out > reg)):
            m.d.sync += reg.eq(r_out)
    graph, regs, w = top.graph, top.schedule.registers, top.cfg.width
    out = graph.masks.get("out_of_limits")
    m.d.comb += ch.feasible.eq(Const((1 << N_BRANCHES) - 1, N_BRANCHES) if out is None
                               else ~Cat(*(io.file[regs[v]][w - 1] for v in out)))
    # (distance, index, feasible) pairwise: b replaces a only if feasible and strictly nearer
    # (or a is not feasible), so the lowest index wins a tie.
    level = [(d, Const(b, range(N_BRANCHES)), ch.feasible[b]) for b, d in enumerate(ch.bmax)]
    while len(level) > 1:
        nxt = []
        for (da, ia, fa), (db, ib, fb) in zip(level[0::2], level[1::2]):
            take_b = fb & (~fa | (db < da))
            nxt.append((Mux(take_b, db, da), Mux(take_b, ib, ia), fa | fb))
        level = nxt
    _, index, any_ = level[0]
    m.d.comb += [ch.index.eq(index), ch.any.eq(any_)]
    return ch
