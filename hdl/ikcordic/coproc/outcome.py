"""What one computation of the co-processor ends with, as the host sees it: the CM's rules
written once in Python, from the bit-exact model's evaluation of the graph.

The rules (the RTL's CM in ``coproc.cm`` implements them in hardware; the testbenches and the
bus model compare it with this): the first core ``err`` that a node's policy does not cover
stops the CM in the cycle the result is due (the first unit of the table before the others
in the same cycle): Err, ERR_CODE = unreachable or the node's code, no joints written,
CYCLES up to that cycle. Without one, the pose check and the joint limits are decided at the
end: a non-rotation ends with Err and ERR_CODE invalid, no branch inside the limits with Err
and ERR_CODE out of limits; otherwise End, the singular flags, the chosen branch's joints and
the per-branch registers (SOL_CHOSEN, SOL_VALID, SOL_SINGULAR, SOL_LIMITS), and on a
co-processor with the check, STATUS.CHECKED ``top.check_cycles`` cycles after End (BUSY
until then; the second computation always gives the same bits without a fault), or Err
with ERR_CODE FK_RESIDUAL and DONE cleared where the joints' forward kinematics is off the
pose by more than its bound (``res.fk_failed``). Before all that,
a Start while an input holds a value a float window refused ends at once
(:func:`refused_outcome`).
"""

from __future__ import annotations

from dataclasses import dataclass

from ikcordic.branches import N_BRANCHES
from ikcordic.coproc.regmap import (
    INPUT_ERR_BASE,
    NODE_ERR_BASE,
    ErrCode,
    StatusBit,
    status_word,
)
from ikcordic.model.float_ik import Status

__all__ = ["Outcome", "outcome", "refused_outcome", "first_stop"]


@dataclass
class Outcome:
    cycles: int                 # CYCLES at End/Err
    status: int                 # STATUS at the end (BUSY and BUS_ERR not included)
    err_code: int
    joints: list[int] | None    # codes; None when no joints are written
    stop_cycle: int | None      # the microcode cycle an err stopped the CM in (None: ran out)
    #: SOL_CHOSEN, SOL_VALID, SOL_SINGULAR, SOL_LIMITS as written at End (None: not written)
    sol: dict | None = None
    #: cycles from End to STATUS.CHECKED (0: no check follows); ``status`` is the final one
    check_cycles: int = 0


def refused_outcome(index: int) -> Outcome:
    """A Start refused because input ``index`` (``regmap.FLOAT_INPUTS`` order) holds a value a
    float window refused: Err one cycle after the Start (CYCLES 2), no computation, nothing
    latched, no joints."""
    return Outcome(2, StatusBit.ERR.mask | StatusBit.INPUT_REFUSED.mask, INPUT_ERR_BASE + index,
                   None, -1)


def first_stop(top, errs: dict, row: int = 0) -> tuple[int, int] | None:
    """(cycle, node index) of the first uncovered core err of one evaluation, or None."""
    sched, graph = top.schedule, top.graph
    order = {u.name: k for k, u in enumerate(sched.units)}
    stop = None
    for i, n in enumerate(graph.nodes):
        if n.on_err != "covered" and errs[n.name][row]:
            key = (sched.ready(n), order[sched.unit[n.name]], i)
            if stop is None or key < stop:
                stop = key
    return None if stop is None else (stop[0], stop[2])


def outcome(top, res, row: int = 0) -> Outcome:
    """The end of the computation whose fixed-model evaluation is ``res`` (a
    ``ik.solvers.GraphIKResult`` in codes) on the co-processor ``top``."""
    graph = top.graph
    stop = first_stop(top, res.errs, row)
    if stop is not None:
        cycle, node = stop
        if graph.nodes[node].on_err == "unreachable":
            return Outcome(1 + cycle + 1, status_word(Status.UNREACHABLE),
                           ErrCode.UNREACHABLE, None, cycle)
        return Outcome(1 + cycle + 1, StatusBit.ERR.mask, NODE_ERR_BASE + node, None, cycle)
    st = int(res.status[row])
    # with the check the first computation ends after the IK's last word (the check's nodes
    # after it are not issued)
    ran_out = top.schedule.ik_length - 1 if top.check else None
    if st & Status.INVALID:
        return Outcome(top.cycles, status_word(Status.INVALID), ErrCode.INVALID, None, ran_out)
    if st & Status.OUT_OF_LIMITS:
        return Outcome(top.cycles, status_word(Status.OUT_OF_LIMITS), ErrCode.OUT_OF_LIMITS,
                       None, ran_out)
    b = int(res.branch[row])
    joints = [int(res.values[v][row]) for v in graph.solutions[b]]
    bits = lambda mask: sum(int(x) << i for i, x in enumerate(mask))  # noqa: E731
    out = res.masks.get("out_of_limits")
    limits = 0 if out is None else bits(out[row])
    singular = bits(res.masks["wrist_singular"][row])
    sol = {"SOL_CHOSEN": b, "SOL_VALID": ((1 << N_BRANCHES) - 1) & ~limits,
           "SOL_SINGULAR": singular, "SOL_LIMITS": limits}
    if top.check and res.fk_failed[row]:      # the joints' forward kinematics is off
        return Outcome(top.cycles, status_word(st | Status.FK_RESIDUAL), ErrCode.FK_RESIDUAL,
                       joints, None, sol, top.check_cycles)
    checked = StatusBit.CHECKED.mask if top.check else 0
    return Outcome(top.cycles, status_word(st) | checked, ErrCode.NONE, joints, None, sol,
                   top.check_cycles)
