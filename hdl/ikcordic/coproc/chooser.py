"""The chooser: the branch rule of :mod:`ikcordic.branches` in hardware, a block of the CM.

The data flow computes every joint value's distance from the current joint on the arithmetic
core; the microcode marks each such result with the branches it belongs to (``dist_bm``).
As the result is written, the chooser raises each marked branch's largest distance so far
(``bmax<b>``, cleared at Start; distances are >= 0). When the microcode has run, the CM's
CHOOSE cycles compare the eight maxima in a registered tournament, the lower index winning a
tie and a branch out of its limits (sign of its ``out_of_limits`` mask value) never winning:
the result is the rule's choice, with no issue slot and no result write spent on it. The models
apply the same rule to the same distances (``ik.solvers.choose_branch``).
"""

from __future__ import annotations

import operator
from functools import reduce

from amaranth.hdl import Cat, Const, Module, Mux, Signal, signed
from amaranth.lib import wiring
from amaranth.lib.wiring import In, Out

from ikcordic.branches import N_BRANCHES

__all__ = ["GROUPS_PER_CYCLE", "CHOOSE_CYCLES", "Chooser"]


#: The tournament's group sizes per CHOOSE cycle (a register after each cycle): a group's
#: winner is found from every pairwise comparison in it, all side by side, so a cycle holds
#: one 16-bit compare whatever its group size (a compare tree would put two compares in a row
#: into one cycle, longer than the rest of the design's paths).
GROUPS_PER_CYCLE = (2, 4)
#: The CM's CHOOSE cycles.
CHOOSE_CYCLES = len(GROUPS_PER_CYCLE)


class Chooser(wiring.Component):
    """The chooser of ``inputs`` distance-writing unit outputs.

    In: ``dist[k]`` and ``mask[k]`` (a result and its branch mask, the microcode field),
    ``run`` (a RUN cycle: the results are valid), ``clear`` (Start), ``step`` (high in every
    CHOOSE cycle) and, with ``limits``, ``out_of_limits`` (per branch, high where it violates a
    joint limit). Out: ``feasible`` (the branches inside their limits) and what the
    tournament registers in the last CHOOSE cycle, ``index`` (the nearest feasible branch) and
    ``any`` (some branch is feasible). ``bmax``: each branch's largest distance so far."""

    def __init__(self, width: int, inputs: int = 1, limits: bool = True):
        self.width, self.limits = width, limits
        self.bmax = [Signal(signed(width), name=f"bmax{b}") for b in range(N_BRANCHES)]
        super().__init__({
            "run": In(1), "clear": In(1), "step": In(1),
            "dist": In(signed(width)).array(inputs), "mask": In(N_BRANCHES).array(inputs),
            **({"out_of_limits": In(N_BRANCHES)} if limits else {}),
            "feasible": Out(N_BRANCHES), "index": Out(range(N_BRANCHES)), "any": Out(1),
        })

    def elaborate(self, platform):
        m = Module()
        _running_max(m, self.bmax, self.run, list(zip(self.dist, self.mask)), self.clear)
        m.d.comb += self.feasible.eq(~self.out_of_limits if self.limits
                                     else Const((1 << N_BRANCHES) - 1, N_BRANCHES))
        _tournament(m, self)
        return m


def _running_max(m, bmax, run, distances, clear) -> None:
    """Each ``bmax[b]`` becomes the largest of itself and every result of ``distances``
    ((result, mask) pairs) whose mask marks branch b in a ``run`` cycle; 0 on ``clear``."""
    for b, reg in enumerate(bmax):
        # Later statements win, so a result is taken if it beats the register and no earlier
        # marked result beats it.
        (r0, bm0), rest = distances[0], distances[1:]
        with m.If(clear):
            m.d.sync += reg.eq(0)
        with m.Elif(run & bm0[b] & (r0 > reg)):
            m.d.sync += reg.eq(r0)
        for k, (rk, bmk) in enumerate(rest, 1):
            beats = [~bmj[b] | (rk >= rj) for rj, bmj in distances[:k]]
            with m.If(~clear & run & bmk[b] & (rk > reg) & Cat(*beats).all()):
                m.d.sync += reg.eq(rk)


def _tournament(m, ch: Chooser) -> None:
    """The registered tournament of ``ch.bmax`` and ``ch.feasible``: ``ch.index`` and
    ``ch.any`` are loaded in the last of CHOOSE_CYCLES cycles with ``ch.step`` high."""
    level = [(d, Const(b, range(N_BRANCHES)), ch.feasible[b]) for b, d in enumerate(ch.bmax)]
    for stage, size in enumerate(GROUPS_PER_CYCLE):
        level = [_group_winner(m, level[k:k + size]) for k in range(0, len(level), size)]
        if stage == CHOOSE_CYCLES - 1:
            break
        held = []            # the register between this CHOOSE cycle and the next
        for k, (d, i, f) in enumerate(level):
            rd = Signal(signed(ch.width), name=f"choose{stage}_d{k}")
            ri = Signal(range(N_BRANCHES), name=f"choose{stage}_i{k}")
            rf = Signal(name=f"choose{stage}_f{k}")
            with m.If(ch.step):
                m.d.sync += [rd.eq(d), ri.eq(i), rf.eq(f)]
            held.append((rd, ri, rf))
        level = held
    assert len(level) == 1, "GROUPS_PER_CYCLE must multiply to N_BRANCHES"
    _, index, any_ = level[0]
    with m.If(ch.step):
        m.d.sync += [ch.index.eq(index), ch.any.eq(any_)]


def _group_winner(m, group):
    """The winner of ``group`` ((distance, index, feasible), in index order): the feasible
    candidate nearer than every feasible one before it and no farther than every feasible
    one after it, so the lowest index wins a tie. (distance, index) of the winner (0 and 0 if
    none is feasible: the next group then takes it as not feasible) and whether any is."""
    wins = []
    for k, (dk, _, fk) in enumerate(group):
        beats = [~fj | (dk < dj) for dj, _, fj in group[:k]] + \
                [~fj | (dk <= dj) for dj, _, fj in group[k + 1:]]
        win = Signal(name=f"choose_win{len(wins)}")
        m.d.comb += win.eq(fk & Cat(*beats).all() if beats else fk)
        wins.append(win)
    # at most one win is high: AND-OR selects, one level (2:1 multiplexers in a row: one each)
    d = reduce(operator.or_, [Mux(win, dk, 0) for win, (dk, _, _) in zip(wins, group)])
    i = reduce(operator.or_, [Mux(win, ik, 0) for win, (_, ik, _) in zip(wins, group)])
    return d, i, Cat(*(f for _, _, f in group)).any()
