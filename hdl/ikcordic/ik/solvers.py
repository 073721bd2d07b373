"""IK by evaluating the data-flow graph (`ikcordic.ik.equations`): poses in, joints and status out.

The same wrapper serves every evaluator of the graph (float, and the bit-exact chain of the
cores' models that the RTL equals bit for bit), so statuses are derived in one place:

- ``invalid``: NaN/inf (and, for the float evaluation, a rotation that fails the golden
  model's ``pose_valid``), or the graph's own pose check (flag ``invalid_pose``: the rotation
  is not a rotation within the graph's tolerance), when no core raised err before; the
  co-processor makes the same check, so the bit-exact model and the RTL agree;
- ``unreachable``: a node with ``on_err="unreachable"`` raised err (no joints);
- ``error``: a node with ``on_err="fail"`` raised err (an input outside a core's domain or an
  overflow the generator's checks should have excluded): no joints;
- ``out_of_limits``: every branch is outside the joint limits (no joints);
- ``shoulder_singular``: the graph's flag value is negative; ``wrist_singular``: the chosen
  branch's mask value is.

The branch is chosen by the rule of :mod:`ikcordic.branches` from the graph's distances
(:func:`choose_branch`), as the co-processor's chooser does.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ikcordic.branches import N_BRANCHES, choose
from ikcordic.cores.fixed import CoreConfig
from ikcordic.cores.units import KINDS
from ikcordic.ik.dataflow import Graph, eval_fixed, eval_float
from ikcordic.ik.equations import CURRENT_INPUTS, POSE_INPUTS, build_ik_graph
from ikcordic.model.fk import pose_to_vector
from ikcordic.model.float_ik import (
    SHOULDER_SINGULAR_TOL,
    WRIST_SINGULAR_TOL,
    FAILED,
    Status,
    pose_valid,
    wrap_angle,
)
from ikcordic.robot import N_JOINTS, Robot

__all__ = ["GraphIKResult", "choose_branch", "solve_float", "solve_fixed", "fixed_graph", "graph_inputs",
           "fixed_inputs", "joint_codes", "statuses", "FixedSolver", "FIXED_TOL_LSB",
           "ORTHO_TOL_LSB"]

#: In fixed point the singular tolerances are at least this many LSB: the magnitudes tested
#: (|s5| after two rotations and a vectoring, the wrist centre's radius) carry a few LSB of
#: rounding, so a smaller band would miss the singularity it is meant to catch.
FIXED_TOL_LSB = 4
#: Tolerance of the pose check in fixed point, in LSB of the format, for each of |n.n - 1|,
#: |o.o - 1|, |n.o| and the components of |a - n x o| (see ``ik.equations``). Measured: a true
#: rotation rounded to Q3.12 gives at most 3 LSB (1e6 random rotations), so 4 LSB never
#: refuses one and refuses anything off by more than 4 LSB (1e-3 in Q3.12) in a residual.
ORTHO_TOL_LSB = 4


@dataclass
class GraphIKResult:
    q: np.ndarray                 # (N, 6); NaN rows where there is no solution
    status: np.ndarray            # (N,) Status flags
    values: dict                  # every graph value by name, (N,)
    errs: dict                    # CORDIC node name -> (N,) bool
    failed_node: np.ndarray       # (N,) index of the first "fail" node that raised err, or -1
    branch: np.ndarray = None     # (N,) the chosen branch, -1 where there is no solution
    solutions: np.ndarray = None  # (N, 8, 6) every branch's joints (NaN: no solution)
    masks: dict = None            # mask name -> (N, 8) bool (value < 0)


def choose_branch(graph: Graph, values) -> tuple[np.ndarray, np.ndarray, dict]:
    """(branch, feasible (N, 8), masks) of one evaluation by the branch rule: the largest
    joint distance per branch, the nearest feasible branch, the lowest index on a tie. Works
    on codes and on floats alike (the comparisons are exact either way)."""
    masks = {k: np.stack([np.asarray(values[v]) < 0 for v in vs], axis=1)
             for k, vs in graph.masks.items()}
    dist = np.stack([np.max([values[d] for d in ds], axis=0) for ds in graph.distances])
    n = dist.shape[1]
    feasible = ~masks["out_of_limits"] if "out_of_limits" in masks else np.ones((n, N_BRANCHES),
                                                                              bool)
    dist = np.where(feasible.T, dist.astype(np.float64), np.inf)
    return choose(dist), feasible, masks


def graph_inputs(p, R, current) -> dict[str, np.ndarray]:
    v = pose_to_vector(p, R)
    current = np.broadcast_to(np.asarray(current, dtype=np.float64), (len(v), N_JOINTS))
    d = {k: v[:, i] for i, k in enumerate(POSE_INPUTS)}
    d.update({k: wrap_angle(current[:, i]) for i, k in enumerate(CURRENT_INPUTS)})
    return d


def statuses(graph: Graph, values, errs, valid) -> tuple[np.ndarray, np.ndarray, np.ndarray,
                                                        np.ndarray, dict]:
    """(status flags, failed node index or -1, solved mask, chosen branch, masks) from one
    evaluation."""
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
    branch, feasible, masks = choose_branch(graph, values)
    status = np.zeros(n, dtype=np.int64)
    # The co-processor stops at the first core err; the pose check is read at the end.
    stopped = unreachable | (failed >= 0)
    bad_pose = ~stopped & (values[graph.flags["invalid_pose"]] < 0)
    limits = valid & ~stopped & ~bad_pose & ~feasible.any(1)
    status |= np.where(~valid | (valid & bad_pose), int(Status.INVALID), 0)
    status |= np.where(valid & unreachable, int(Status.UNREACHABLE), 0)
    status |= np.where(valid & ~unreachable & (failed >= 0), int(Status.ERROR), 0)
    status |= np.where(limits, int(Status.OUT_OF_LIMITS), 0)
    solved = (status & FAILED) == 0
    rows = np.arange(n)
    status |= np.where(solved & (values[graph.flags["shoulder_singular"]] < 0),
                       int(Status.SHOULDER_SINGULAR), 0)
    status |= np.where(solved & masks["wrist_singular"][rows, branch],
                       int(Status.WRIST_SINGULAR), 0)
    return status, failed, solved, np.where(solved, branch, -1), masks


def solve_float(robot: Robot, p, R, current=None, graph: Graph | None = None) -> GraphIKResult:
    graph = graph or build_ik_graph(robot)
    p, R, cur, valid = _prepare(p, R, current)
    values, errs = eval_float(graph, graph_inputs(p, R, cur))
    return _result(graph, values, errs, valid)


def fixed_graph(robot: Robot, cfg: CoreConfig, check: bool = False) -> Graph:
    """The IK graph with the singular tolerances widened to FIXED_TOL_LSB of ``cfg``; with
    ``check``, also the forward-kinematics check of the joints in ``fkcheck.FK_INPUTS``
    (bounds :func:`ikcordic.ik.fkcheck.fk_bounds`).

    Raises :class:`ikcordic.ik.fit.FitError` if the robot's values do not fit the format (its
    results would otherwise saturate, which the data flow would report as unreachable), and
    :class:`ikcordic.ik.ranges.RangeError` if the interval analysis finds a node that can
    overflow.
    """
    from ikcordic.ik.fit import check_fits
    from ikcordic.ik.ranges import check_ranges
    check_fits(robot, cfg.fmt)
    tol = FIXED_TOL_LSB * cfg.fmt.lsb
    fk_tol = None
    if check:
        from ikcordic.ik.fkcheck import fk_bounds
        b = fk_bounds(robot)
        fk_tol = (b.position * cfg.fmt.lsb, b.direction * cfg.fmt.lsb)
    graph = build_ik_graph(robot, shoulder_tol=max(SHOULDER_SINGULAR_TOL, tol),
                           wrist_tol=max(WRIST_SINGULAR_TOL, tol),
                           ortho_tol=ORTHO_TOL_LSB * cfg.fmt.lsb, fk_tol=fk_tol)
    check_ranges(graph, robot, cfg.fmt)
    return graph


def _prepare(p, R, current):
    p = np.atleast_2d(np.asarray(p, dtype=np.float64))
    R = np.asarray(R, dtype=np.float64).reshape(-1, 3, 3)
    current = np.zeros((len(p), N_JOINTS)) if current is None else current
    cur = np.broadcast_to(np.asarray(current, dtype=np.float64), (len(p), N_JOINTS))
    valid = pose_valid(p, R, cur)
    p = np.where(valid[:, None], p, 0.0)
    R = np.where(valid[:, None, None], R, np.eye(3))
    return p, R, np.where(valid[:, None], cur, 0.0), valid


def _result(graph, values, errs, valid, to_float=None) -> GraphIKResult:
    status, failed, solved, branch, masks = statuses(graph, values, errs, valid)
    sol = np.stack([np.stack([values[v] for v in q], axis=1) for q in graph.solutions], axis=1)
    sol = sol.astype(np.float64) if to_float is None else to_float(sol)
    sol = np.where(solved[:, None, None], sol, np.nan)
    q = sol[np.arange(len(valid)), np.maximum(branch, 0)]
    return GraphIKResult(q=q, status=status, values=values, errs=errs, failed_node=failed,
                         branch=branch, solutions=sol, masks=masks)


def joint_codes(q, fmt) -> np.ndarray:
    """Angles -> codes for the co-processor: quantised, and wrapped by twice the code of pi
    into (-pi, pi] only where the code lies outside [-pi, pi] (the CORDIC's domain), so that
    joints read back from the hardware go in again unchanged."""
    P = int(fmt.to_code(np.pi))
    c = fmt.to_code(np.clip(np.asarray(q, dtype=np.float64), -1e6, 1e6))
    return np.where(np.abs(c) > P, np.mod(c + P - 1, 2 * P) - P + 1, c)


#: How a host gives the co-processor its inputs: "fixed" (it rounds them to the format
#: itself, as ``ikc_to_fixed`` does), or "binary32"/"binary64" through the float windows (the
#: hardware rounds the value exactly; a binary32 is the double rounded to float first).
INPUT_PATHS = ("fixed", "binary32", "binary64")


def fixed_inputs(p, R, current, fmt, path: str = "fixed"
                 ) -> tuple[dict[str, np.ndarray], np.ndarray]:
    """Codes of the graph's inputs and the mask of poses that can be sent at all: finite and
    representable in ``fmt``. Rows outside the mask hold zeros. Whether the rotation is a
    rotation is the graph's (the co-processor's) check, not the host's. ``path``: one of
    :data:`INPUT_PATHS`."""
    if path != "fixed":
        return _window_inputs(p, R, current, fmt, path)
    p = np.atleast_2d(np.asarray(p, dtype=np.float64))
    R = np.asarray(R, dtype=np.float64).reshape(-1, 3, 3)
    current = np.zeros((len(p), N_JOINTS)) if current is None else current
    cur = np.broadcast_to(np.asarray(current, dtype=np.float64), (len(p), N_JOINTS))
    valid = np.isfinite(p).all(1) & np.isfinite(R).all((1, 2)) & np.isfinite(cur).all(1)
    p = np.where(valid[:, None], p, 0.0)
    R = np.where(valid[:, None, None], R, 0.0)
    cur = np.where(valid[:, None], cur, 0.0)
    v = pose_to_vector(p, R)
    for i in range(12):
        valid &= ~fmt.overflows(v[:, i])
    codes = {k: np.where(valid, fmt.to_code(np.where(valid, v[:, i], 0.0)), 0)
             for i, k in enumerate(POSE_INPUTS)}
    codes.update({k: np.where(valid, joint_codes(cur[:, i], fmt), 0)
                  for i, k in enumerate(CURRENT_INPUTS)})
    return codes, valid


def _window_inputs(p, R, current, fmt, path: str):
    """:func:`fixed_inputs` through a float window: each value's code as the co-processor
    converts it (``coproc.floatio.to_code``; a refused value makes the pose invalid)."""
    from ikcordic.coproc.floatio import BINARY32, BINARY64, to_code
    if path not in INPUT_PATHS:
        raise ValueError(f"input path {path!r}: one of {', '.join(INPUT_PATHS)}")
    ieee = BINARY32 if path == "binary32" else BINARY64
    p = np.atleast_2d(np.asarray(p, dtype=np.float64))
    R = np.asarray(R, dtype=np.float64).reshape(-1, 3, 3)
    current = np.zeros((len(p), N_JOINTS)) if current is None else current
    cur = np.broadcast_to(np.asarray(current, dtype=np.float64), (len(p), N_JOINTS))
    v = np.concatenate([pose_to_vector(np.nan_to_num(p), np.nan_to_num(R)), cur], axis=1)
    finite = np.isfinite(p).all(1) & np.isfinite(R).all((1, 2)) & np.isfinite(cur).all(1)
    with np.errstate(over="ignore"):
        bits = (v.astype(np.float32).view(np.uint32) if ieee is BINARY32
                else v.view(np.uint64))
    codes = np.zeros(v.shape, dtype=np.int64)
    valid = finite.copy()
    for (r, k), b in np.ndenumerate(bits):
        c = to_code(int(b), ieee, fmt.width, fmt.frac)
        if c is None:
            valid[r] = False
        else:
            codes[r, k] = c
    codes[~valid] = 0
    names = list(POSE_INPUTS) + list(CURRENT_INPUTS)
    return {k: codes[:, i] for i, k in enumerate(names)}, valid


class FixedSolver:
    """Bit-exact IK for one robot and configuration (graph and core models built once);
    ``check``: the graph of a co-processor with the self-check (its forward-kinematics check,
    ``ik.fkcheck``)."""

    def __init__(self, robot: Robot, cfg: CoreConfig | None = None, check: bool = False):
        self.robot, self.cfg, self.check = robot, cfg or CoreConfig(), check
        self.graph = fixed_graph(robot, self.cfg, check)
        self.cores = {k.name: k.component(self.cfg) for k in KINDS}

    def solve_codes(self, codes, valid, stages=False, fk_joints=None) -> GraphIKResult:
        """With the check, as the co-processor computes: the first computation with
        ``fk_joints`` (N, 6 codes: the JOINT_Q registers at Start; default 0) in the check's
        inputs, then, where it wrote joints, the second with those joints: ``values`` are the
        second's there (what the trace holds after the check), and ``fk_failed`` says where
        their forward kinematics is off the pose by more than its bound."""
        if not self.check:
            return self._evaluate(codes, valid, stages)
        from ikcordic.ik.fkcheck import FK_INPUTS
        n = len(valid)
        first = np.zeros((n, len(FK_INPUTS)), np.int64) if fk_joints is None \
            else np.asarray(fk_joints, dtype=np.int64).reshape(n, len(FK_INPUTS))
        res = self._evaluate({**codes, **dict(zip(FK_INPUTS, first.T))}, valid, stages)
        solved = ~np.isnan(res.q).any(1)
        joints = np.where(solved[:, None], self.cfg.fmt.to_code(np.nan_to_num(res.q)), first)
        again = self._evaluate({**codes, **dict(zip(FK_INPUTS, joints.astype(np.int64).T))},
                               valid, stages)
        for k, v in again.values.items():
            res.values[k] = np.where(solved, v, res.values[k])
        res.fk_failed = solved & (res.values[self.graph.flags["fk_residual"]] < 0)
        res.status = np.where(res.fk_failed, res.status | Status.FK_RESIDUAL, res.status)
        return res

    def _evaluate(self, codes, valid, stages) -> GraphIKResult:
        values, errs, node_stages = eval_fixed(self.graph, self.cores, codes, stages)
        res = _result(self.graph, values, errs, valid, self.cfg.fmt.to_float)
        res.stages = node_stages
        res.fk_failed = np.zeros(len(valid), bool)
        return res

    def solve(self, p, R, current=None, stages=False, path: str = "fixed",
              fk_joints=None) -> GraphIKResult:
        """A pose that is invalid or does not fit the format is ``invalid`` (it cannot be
        written to the co-processor's registers). ``values`` holds codes. ``path``: how the
        inputs reach it (:data:`INPUT_PATHS`); ``fk_joints``: see :meth:`solve_codes`."""
        codes, valid = fixed_inputs(p, R, current, self.cfg.fmt, path)
        return self.solve_codes(codes, valid, stages, fk_joints)


def solve_fixed(robot: Robot, p, R, current=None, cfg: CoreConfig | None = None,
                graph: Graph | None = None, stages: bool = False) -> GraphIKResult:
    """Bit-exact IK: the graph evaluated through the cores' ``model()``s (see FixedSolver)."""
    solver = FixedSolver(robot, cfg)
    if graph is not None:
        solver.graph = graph
    return solver.solve(p, R, current, stages)
