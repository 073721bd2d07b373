"""Shared helpers of the kinematics tests."""

import numpy as np

from ikcordic.model.fk import fk
from ikcordic.model.float_ik import ik_branches
from ikcordic.robot import Robot

ROBOT = Robot.load("paper")


def pose_error(robot, q, p, R):
    p2, R2 = fk(robot, q)
    return np.maximum(np.abs(p2 - p).max(1), np.abs(R2 - R).max((1, 2)))


def random_regular_joints(rng, n, robot=ROBOT):
    """Uniform joints, kept away from the singular bands (|s5|, |c3| and the wrist centre's
    distance from the base axis) so that the branches are well separated."""
    out = []
    while sum(len(o) for o in out) < n:
        q = rng.uniform(-np.pi, np.pi, (2 * n, 6))
        br = ik_branches(robot, *fk(robot, q), q)
        pw = np.stack([br.terms["pwx"][:, 0], br.terms["pwy"][:, 0]], 1)
        keep = ((np.abs(np.sin(q[:, 4])) > 0.01) & (np.abs(np.cos(q[:, 2])) > 0.1)
                & (np.hypot(*pw.T) > 0.01))
        out.append(q[keep])
    return np.concatenate(out)[:n]
