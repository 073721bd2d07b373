"""IK by evaluating the data-flow graph (`ikcordic.ik_graph`): poses in, joints and status out.

The same wrapper serves every evaluator of the graph (float now; the bit-exact chain of the
cores' models and the RTL later), so statuses are derived in one place:

- ``invalid``: NaN/inf or a rotation that is not orthonormal (checked here, as the golden model);
- ``unreachable``: a node with ``on_err="unreachable"`` raised err (no joints);
- any node with ``on_err="fail"`` that raised err: also no joints (an internal error);
- ``shoulder_singular`` / ``wrist_singular``: the graph's flag values are negative.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..dataflow import Graph, eval_fixed, eval_float
from ..fixed import CoreConfig
from ..ik_graph import CURRENT_INPUTS, POSE_INPUTS, build_ik_graph
from ..robot import Robot
from .fk import pose_to_vector
from .float_ik import SHOULDER_SINGULAR_TOL, WRIST_SINGULAR_TOL, Status, pose_valid, wrap_angle

__all__ = ["GraphIKResult", "solve_float", "solve_fixed", "fixed_graph", "graph_inputs",
           "statuses", "FIXED_TOL_LSB"]

#: In fixed point the singular tolerances are at least this many LSB: the magnitudes tested
#: (|s5| after two rotations and a vectoring, the wrist centre's radius) carry a few LSB of
#: rounding, so a smaller band would miss the singularity it is meant to catch.
FIXED_TOL_LSB = 4


@dataclass
class GraphIKResult:
    q: np.ndarray                 # (N, 6); NaN rows where there is no solution
    status: np.ndarray            # (N,) Status flags
    values: dict                  # every graph value by name, (N,)
    errs: dict                    # CORDIC node name -> (N,) bool
    failed_node: np.ndarray       # (N,) index of the first "fail" node that raised err, or -1


def graph_inputs(p, R, current) -> dict[str, np.ndarray]:
    v = pose_to_vector(p, R)
    current = np.broadcast_to(np.asarray(current, dtype=np.float64), (len(v), 6))
    d = {k: v[:, i] for i, k in enumerate(POSE_INPUTS)}
    d.update({k: wrap_angle(current[:, i]) for i, k in enumerate(CURRENT_INPUTS)})
    return d


def statuses(graph: Graph, values, errs, valid) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(status flags, failed node index or -1, solved mask) from one evaluation."""
    n = len(valid)
    unreachable = np.zeros(n, bool)
    failed = np.full(n, -1)
    for i, node in enumerate(graph.nodes):
        e = errs.get(node.name)
        if e is None:
            continue
        if node.on_err == "unreachable":
            unreachable |= e
        elif node.on_err == "fail":
            failed = np.where((failed < 0) & e, i, failed)
    solved = valid & ~unreachable & (failed < 0)
    status = np.zeros(n, dtype=np.int64)
    status |= np.where(~valid, int(Status.INVALID), 0)
    status |= np.where(valid & unreachable, int(Status.UNREACHABLE), 0)
    for flag, bit in (("shoulder_singular", Status.SHOULDER_SINGULAR),
                      ("wrist_singular", Status.WRIST_SINGULAR)):
        status |= np.where(solved & (values[graph.flags[flag]] < 0), int(bit), 0)
    return status, failed, solved


def solve_float(robot: Robot, p, R, current=None, graph: Graph | None = None) -> GraphIKResult:
    graph = graph or build_ik_graph(robot)
    p, R, cur, valid = _prepare(p, R, current)
    values, errs = eval_float(graph, graph_inputs(p, R, cur))
    return _result(graph, values, errs, valid)


def fixed_graph(robot: Robot, cfg: CoreConfig) -> Graph:
    """The IK graph with the singular tolerances widened to FIXED_TOL_LSB of ``cfg``."""
    tol = FIXED_TOL_LSB * cfg.fmt.lsb
    return build_ik_graph(robot, shoulder_tol=max(SHOULDER_SINGULAR_TOL, tol),
                          wrist_tol=max(WRIST_SINGULAR_TOL, tol))


def _prepare(p, R, current):
    p = np.atleast_2d(np.asarray(p, dtype=np.float64))
    R = np.asarray(R, dtype=np.float64).reshape(-1, 3, 3)
    current = np.zeros((len(p), 6)) if current is None else current
    cur = np.broadcast_to(np.asarray(current, dtype=np.float64), (len(p), 6))
    valid = pose_valid(p, R, cur)
    p = np.where(valid[:, None], p, 0.0)
    R = np.where(valid[:, None, None], R, np.eye(3))
    return p, R, np.where(valid[:, None], cur, 0.0), valid


def _result(graph, values, errs, valid, to_float=None) -> GraphIKResult:
    status, failed, solved = statuses(graph, values, errs, valid)
    q = np.stack([values[graph.results[f"q{i}"]] for i in range(1, 7)], axis=1)
    q = q.astype(np.float64) if to_float is None else to_float(q)
    q = np.where(solved[:, None], q, np.nan)
    return GraphIKResult(q=q, status=status, values=values, errs=errs, failed_node=failed)


def solve_fixed(robot: Robot, p, R, current=None, cfg: CoreConfig | None = None,
                graph: Graph | None = None, stages: bool = False) -> GraphIKResult:
    """Bit-exact IK: the graph evaluated through the cores' ``model()``s.

    A pose whose numbers do not fit the format is ``invalid`` (it cannot be written to the
    co-processor's registers). ``values`` holds codes.
    """
    from ..arith import Arith
    from ..cordic import Cordic

    cfg = cfg or CoreConfig()
    fmt = cfg.fmt
    graph = graph or fixed_graph(robot, cfg)
    p, R, cur, valid = _prepare(p, R, current)
    inputs = graph_inputs(p, R, cur)
    fits = np.ones(len(p), bool)
    for v in inputs.values():
        fits &= ~fmt.overflows(v)
    valid &= fits
    codes = {k: np.where(valid, fmt.to_code(v), 0) for k, v in inputs.items()}
    values, errs, node_stages = eval_fixed(graph, Cordic(cfg), Arith(cfg), codes, stages)
    res = _result(graph, values, errs, valid, fmt.to_float)
    res.stages = node_stages
    return res
