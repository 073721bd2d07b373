"""What one computation of the co-processor ends with, as the host sees it: the CM's rules
written once in Python, from the bit-exact model's evaluation of the graph.

The rules (the RTL's CM in ``coproc.top`` implements them in hardware; the testbenches and the
bus model compare it with this): the first core ``err`` that a node's policy does not cover
stops the CM in the cycle the result is due (a CORDIC result before an arith one in the same
cycle): Err, ERR_CODE = unreachable or the node's code, no joints written, CYCLES up to that
cycle. Without one, the pose check is decided at the end: a non-rotation ends with Err and
ERR_CODE invalid; otherwise End, the singular flags, and the joints.
"""

from __future__ import annotations

from dataclasses import dataclass

from ikcordic.coproc.regmap import NODE_ERR_BASE, ErrCode, StatusBit, status_word
from ikcordic.model.float_ik import Status

__all__ = ["Outcome", "outcome", "first_stop"]


@dataclass
class Outcome:
    cycles: int                 # CYCLES at End/Err
    status: int                 # STATUS at the end (BUSY and BUS_ERR not included)
    err_code: int
    joints: list[int] | None    # codes; None when no joints are written
    stop_cycle: int | None      # the microcode cycle an err stopped the CM in (None: ran out)


def first_stop(top, errs: dict, row: int = 0) -> tuple[int, int] | None:
    """(cycle, node index) of the first uncovered core err of one evaluation, or None."""
    sched, graph = top.schedule, top.graph
    stop = None
    for i, n in enumerate(graph.nodes):
        if n.on_err != "covered" and errs[n.name][row]:
            key = (sched.ready(n), n.op.core != "cordic", i)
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
    if st & Status.INVALID:
        return Outcome(top.cycles, status_word(Status.INVALID), ErrCode.INVALID, None, None)
    joints = [int(res.values[graph.results[f"q{i}"]][row]) for i in range(1, 7)]
    return Outcome(top.cycles, status_word(st), ErrCode.NONE, joints, None)
