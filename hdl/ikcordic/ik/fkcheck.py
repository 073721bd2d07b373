"""The forward-kinematics check of a solution, as a data-flow graph on the co-processor's own
operations: how far the joints ``q`` put the arm from the commanded pose, and whether that
is more than the accuracy contract allows.

The residuals are taken where they cost the fewest CORDIC passes (a residual vector's length
does not depend on the frame it is measured in):

- **Wrist centre, in frame 1** (the base frame turned by q1): the commanded wrist centre
  ``pw = p - l4 a`` rotated by -q1 gives ``(r_c, y_c, pwz)``; the joints give
  ``r = -l2 c2 + l3 sin(psi)``, ``0``, ``z = l1 + l2 s2 + l3 cos(psi)`` (psi = q2 - q3, the
  wrist centre of docs/kinematics.md). Residuals ``r_c - r``, ``y_c``, ``pwz - z``.
- **n and a, in the frame after RotY(q4)**: the commanded n and a brought there by
  RotZ(-q1), RotX(-90 deg), RotZ(psi), RotY(-q4) (three CORDIC rotations each; the RotX is a
  permutation), against what the joints give there, ``RotZ(q5) RotY(q6) e_x =
  (c5 c6, s5 c6, -s6)`` and ``RotZ(q5) e_y = (-s5, c5, 0)``. Six residuals (the third
  component of each is of -z: the last CORDIC rotation gives -z). Together with the
  wrist centre they pin all six joints: n and a fix the orientation, and so q4..q6 once q1..q3
  are fixed by the wrist centre.

Each residual's magnitude is compared with its bound as the pose check does (``CNEG(e, e)``
is |e|, ``tol - |e|`` the margin, ``SEL`` folds the margins): ``fk_margin`` is negative iff
some residual exceeds its bound. :func:`fk_bounds` derives the bounds from the accuracy
contract; tests/ik/test_fkcheck.py tests them on both sides.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ikcordic.contract import CORDIC_BOUND, IK_BOUND
from ikcordic.ik.dataflow import Graph, GraphBuilder, Op, eval_fixed, eval_float
from ikcordic.ik.inputs import POSE_INPUTS
from ikcordic.robot import N_JOINTS, Robot

__all__ = ["FK_INPUTS", "POSITION_RESIDUALS", "DIRECTION_RESIDUALS", "FkBounds", "fk_bounds",
           "add_fk_check", "fk_check_graph", "FkChecker"]

#: The joints the check takes (on the co-processor: the JOINT_Q registers it wrote).
FK_INPUTS = tuple(f"fk_q{i + 1}" for i in range(N_JOINTS))
#: the residuals' value names: wrist centre in frame 1, then n and a after RotY(q4)
POSITION_RESIDUALS = ("fk_e_r", "fk_e_y", "fk_e_z")
DIRECTION_RESIDUALS = ("fk_e_n1", "fk_e_n2", "fk_e_n3", "fk_e_a1", "fk_e_a2", "fk_e_a3")


@dataclass(frozen=True)
class FkBounds:
    """The largest residual a solution within the accuracy contract can show, per component,
    in LSB of the format: ``position`` (wrist centre, m) and ``direction`` (n, a)."""
    position: float
    direction: float


def fk_bounds(robot: Robot) -> FkBounds:
    """The bounds from the accuracy contract (:data:`contract.IK_BOUND`, scaled for the
    robot, and :data:`contract.CORDIC_BOUND` per CORDIC pass), in LSB:

    - the solution's own error: its tool point within ``P`` = IK_BOUND.position_max of the
      pose per component and its rotation entries within ``R`` = IK_BOUND.rotation_max, so
      its wrist centre within ``P + l4 R`` per component; turned by q1 a component can take
      up to sqrt(2) times that. Its n and a are within sqrt(3) R in length, so is each
      component in any frame;
    - the check's own arithmetic: each CORDIC rotation adds at most ``b`` =
      CORDIC_BOUND.max_lsb to each output (2 sqrt(2) b to the vector's length), a rounded
      multiply-add half an LSB, a constant half an LSB: the commanded wrist centre 1 LSB
      per component (sqrt(2) after its rotation by -q1) plus b, the joints' side 2 b + 1
      (r: two rotations; z: two and l1); the commanded n or a sqrt(3)/2 (its entries'
      rounding) + 3 * 2 sqrt(2) b, the joints' side for n 2 b + 2 sqrt(2) b (c6, s6, then
      the rotation by q5), for a b.
    """
    s = IK_BOUND.scale(robot)
    P, R, b = IK_BOUND.position_max * s, IK_BOUND.rotation_max * s, CORDIC_BOUND.max_lsb
    r2, r3 = math.sqrt(2), math.sqrt(3)
    position = r2 * (P + robot.l4 * R) + (r2 * 1.0 + b) + (2 * b + 1.0)
    direction = r3 * R + (r3 / 2 + 3 * 2 * r2 * b) + (2 * b + 2 * r2 * b)
    return FkBounds(position, direction)


def add_fk_check(g: GraphBuilder, robot: Robot, pose: dict, q: tuple, pw: tuple,
                 tol_position: float, tol_direction: float, on_err: str = "covered") -> str:
    """Add the check's nodes to ``g``: ``pose`` maps POSE_INPUTS to value names, ``q`` the
    six joints' value names, ``pw`` the commanded wrist centre's (pwx, pwy, pwz) value names;
    tolerances in the format's units. Returns the margin's value name (``fk_margin``)."""
    A, first = g.arith, len(g.nodes)
    zero, one = g.const("zero", 0.0), g.const("one", 1.0)
    k_l1, k_l2, k_l3 = g.const("l1", robot.l1), g.const("l2", robot.l2), g.const("l3", robot.l3)
    k_tp = g.const("fk_tol_position", tol_position)
    k_td = g.const("fk_tol_direction", tol_direction)
    kw = dict(on_err=on_err)
    q1, q2, q3, q4, q5, q6 = q
    mq1 = A(Op.NEG, "fk_minus_q1", q1)
    mq4 = A(Op.NEG, "fk_minus_q4", q4)
    psi = A(Op.ASUB, "fk_psi", q2, q3)
    # wrist centre in frame 1
    r_c, y_c = g.crot(pw[0], pw[1], mq1, ("fk_pw1_r", "fk_e_y"), **kw)
    l2c2, l2s2 = g.crot(k_l2, zero, q2, ("fk_l2_c2", "fk_l2_s2"), **kw)
    l3cp, l3sp = g.crot(k_l3, zero, psi, ("fk_l3_cpsi", "fk_l3_spsi"), **kw)
    r = A(Op.SUB, "fk_r", l3sp, l2c2)
    z = A(Op.ADD, "fk_z", A(Op.ADD, "fk_l1_l2s2", k_l1, l2s2), l3cp)
    e_r = A(Op.SUB, "fk_e_r", r_c, r)
    e_z = A(Op.SUB, "fk_e_z", pw[2], z)
    # the joints' n and a after RotY(q4)
    c6, s6 = g.crot(one, zero, q6, ("fk_c6", "fk_s6"), **kw)
    c5c6, s5c6 = g.crot(c6, zero, q5, ("fk_c5c6", "fk_s5c6"), **kw)
    ms5, c5 = g.crot(zero, one, q5, ("fk_minus_s5", "fk_c5"), **kw)
    errs = {"fk_e_r": e_r, "fk_e_y": y_c, "fk_e_z": e_z}
    for v, want in (("n", (c5c6, s5c6, s6)), ("a", (ms5, c5, None))):
        vx, vy, vz = (pose[f"{v}{c}"] for c in "xyz")
        v1x, v1y = g.crot(vx, vy, mq1, (f"fk_{v}1x", f"fk_{v}1y"), **kw)
        v2x, v2y = g.crot(v1x, vz, psi, (f"fk_{v}2x", f"fk_{v}2y"), **kw)
        # RotY(-q4) of (v2x, v2y, -v1y): (x', -z') = CROT(v2x, v1y, -q4)
        # (a's third component is a residual itself: the joints' is 0)
        v3x, mv3z = g.crot(v2x, v1y, mq4,
                           (f"fk_{v}3x", "fk_e_a3" if v == "a" else f"fk_{v}3z_neg"), **kw)
        got = (v3x, v2y, mv3z)
        for k in range(3):
            name = f"fk_e_{v}{k + 1}"
            errs[name] = got[k] if want[k] is None else A(Op.SUB, name, got[k], want[k])
    # only the residuals and the margin are traced (VALUE_FK_E_*, VALUE_FK_MARGIN)
    g.untraced.update(o for n in g.nodes[first:] for o in n.outs if o is not None)
    assert set(errs) == set(POSITION_RESIDUALS + DIRECTION_RESIDUALS)
    assert all(errs[k] == k for k in errs)          # each residual is the value of its name
    margin = None
    for name, e in errs.items():
        tol = k_tp if name in POSITION_RESIDUALS else k_td
        m = A(Op.SUB, f"{name}_margin", tol, A(Op.CNEG, f"{name}_abs", e, e))
        margin = m if margin is None else A(Op.SEL, f"fk_margin_{name}", margin, m, m)
    out = A(Op.SEL, "fk_margin", margin, margin, margin)
    g.untraced.difference_update(list(errs) + [out])
    return out


def fk_check_graph(robot: Robot, tol_position: float, tol_direction: float) -> Graph:
    """The check alone: inputs the pose (POSE_INPUTS) and the joints (FK_INPUTS); the
    commanded wrist centre computed as the IK computes it (eq. 1)."""
    g = GraphBuilder()
    pose = dict(zip(POSE_INPUTS, g.input(*POSE_INPUTS)))
    q = g.input(*FK_INPUTS)
    k_ml4 = g.const("minus_l4", -robot.l4)
    pw = tuple(g.arith(Op.MAC, f"pw{c}", k_ml4, pose[f"a{c}"], pose[f"p{c}"]) for c in "xyz")
    margin = add_fk_check(g, robot, pose, q, pw, tol_position, tol_direction)
    g.flags["fk_residual"] = margin
    return g.build()


class FkChecker:
    """The check for one robot and configuration, bit-exact (through the cores' models, as
    the co-processor computes it) and in float (the same graph with the true functions)."""

    def __init__(self, robot: Robot, cfg=None):
        from ikcordic.cores.fixed import CoreConfig
        from ikcordic.cores.units import KINDS
        self.robot, self.cfg = robot, cfg or CoreConfig()
        self.bounds = fk_bounds(robot)
        lsb = self.cfg.fmt.lsb
        self.graph = fk_check_graph(robot, self.bounds.position * lsb,
                                    self.bounds.direction * lsb)
        self.cores = {k.name: k.component(self.cfg) for k in KINDS}

    def fixed(self, pose_codes: dict, joint_codes: np.ndarray) -> dict:
        """Residuals (codes, by name) and ``failed`` (bool per pose) of joints (N, 6) codes."""
        inputs = dict(pose_codes)
        inputs.update({k: np.asarray(joint_codes)[:, i] for i, k in enumerate(FK_INPUTS)})
        val, _, _ = eval_fixed(self.graph, self.cores, inputs)
        out = {k: val[k] for k in POSITION_RESIDUALS + DIRECTION_RESIDUALS}
        out["failed"] = val["fk_margin"] < 0
        return out

    def float(self, p, R, q) -> dict:
        """Residuals (float) of joints q (N, 6) for poses p (N, 3), R (N, 3, 3). The joints
        are wrapped into (-pi, pi] first: a joint's code can lie up to the rotation's slack
        (``cores.cordic_plan.ROT_Z_SLACK``) past pi, which the core turns by and the float
        rotation's domain refuses; it is the same turn."""
        from ikcordic.angles import wrap_angle
        from ikcordic.model.fk import pose_to_vector
        v = pose_to_vector(np.atleast_2d(p), np.asarray(R).reshape(-1, 3, 3))
        inputs = {k: v[:, i] for i, k in enumerate(POSE_INPUTS)}
        q = wrap_angle(np.asarray(q, dtype=float))
        inputs.update({k: q[:, i] for i, k in enumerate(FK_INPUTS)})
        val, _ = eval_float(self.graph, inputs)
        out = {k: val[k] for k in POSITION_RESIDUALS + DIRECTION_RESIDUALS}
        out["failed"] = val["fk_margin"] < 0
        return out
