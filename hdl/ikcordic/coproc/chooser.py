"""The chooser: the branch rule of :mod:`ikcordic.branches` in hardware, beside the CM.

The data flow computes every joint value's distance from the current joint on the arithmetic
core; the microcode marks each such result with the branches it belongs to (``dist_bm``).
As the result is written, the chooser raises each marked branch's largest distance so far
(``bmax<b>``, cleared at Start; distances are >= 0). When the microcode has run, the CM's
CHOOSE cycles compare the eight maxima in a registered tree, the lower index winning a tie
and a branch out of its limits (sign of its ``out_of_limits`` mask value) never winning: the
result is the rule's choice, with no issue slot and no result write spent on it. The models
apply the same rule to the same distances (``ik.solvers.choose_branch``).
"""

from __future__ import annotations

from amaranth.hdl import Cat, Const, Mux, Signal, signed

from ikcordic.branches import N_BRANCHES

__all__ = ["Chooser", "add_chooser"]


#: Levels of the compare tree per CHOOSE cycle (a register after each group): one 16-bit
#: compare and multiplexer level is about 6 ns on ECP5-6, so no cycle has more than two.
LEVELS_PER_CYCLE = (1, 2)
#: The CM's CHOOSE cycles.
CHOOSE_CYCLES = len(LEVELS_PER_CYCLE)


class Chooser:
    """The chooser's state: ``bmax`` (per branch), the branches inside their limits
    (``feasible``), and what the tree registers in the last CHOOSE cycle: ``index`` (the
    nearest feasible branch) and ``any`` (some branch is feasible). ``step``: drive high in
    every CHOOSE cycle."""

    def __init__(self, width: int):
        self.bmax = [Signal(signed(width), name=f"bmax{b}") for b in range(N_BRANCHES)]
        self.feasible = Signal(N_BRANCHES, name="feasible")
        self.index = Signal(range(N_BRANCHES), name="chosen")
        self.any = Signal(name="feasible_any")
        self.step = Signal(name="choose_step")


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
    for stage, levels in enumerate(LEVELS_PER_CYCLE):
        for _ in range(levels):
            nxt = []
            for (da, ia, fa), (db, ib, fb) in zip(level[0::2], level[1::2]):
                take_b = fb & (~fa | (db < da))
                nxt.append((Mux(take_b, db, da), Mux(take_b, ib, ia), fa | fb))
            level = nxt
        if stage == len(LEVELS_PER_CYCLE) - 1:
            break
        held = []            # the register between this CHOOSE cycle and the next
        for k, (d, i, f) in enumerate(level):
            rd = Signal(signed(w), name=f"choose{stage}_d{k}")
            ri = Signal(range(N_BRANCHES), name=f"choose{stage}_i{k}")
            rf = Signal(name=f"choose{stage}_f{k}")
            with m.If(ch.step):
                m.d.sync += [rd.eq(d), ri.eq(i), rf.eq(f)]
            held.append((rd, ri, rf))
        level = held
    assert len(level) == 1, "LEVELS_PER_CYCLE must cover log2(N_BRANCHES) levels"
    _, index, any_ = level[0]
    with m.If(ch.step):
        m.d.sync += [ch.index.eq(index), ch.any.eq(any_)]
    return ch
