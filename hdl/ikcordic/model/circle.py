"""The paper's circle experiment (its Figs. 10 and 11).

Start at FK of the initial joints (0, -131.30, 86.33, 180, -134.97, 0) degrees, keep that
orientation, and move the tool point along a horizontal circle of radius 0.4 m whose centre
lies 0.4 m from the start towards the base axis: the start is the point of the circle
farthest from the axis, where the arm is most stretched (theta3 = 86.33 deg is 3.67 deg from
the elbow-stretched singularity, so the two elbow branches are only 7.3 deg apart there).
"""

from __future__ import annotations

import numpy as np

from ..robot import Robot
from .fk import fk

__all__ = ["PAPER_INITIAL_JOINTS_DEG", "paper_initial_joints", "circle_poses"]

PAPER_INITIAL_JOINTS_DEG = (0.0, -131.30, 86.33, 180.0, -134.97, 0.0)


def paper_initial_joints() -> np.ndarray:
    return np.radians(PAPER_INITIAL_JOINTS_DEG)


def circle_poses(robot: Robot, points: int = 400, radius: float = 0.4, q0=None):
    """Poses along the circle: returns (p (N, 3), R (N, 3, 3), q0 (6,)).

    Point k is at angle 2 pi k / N (counter-clockwise seen from above); point 0 is the start.
    """
    if not isinstance(points, (int, np.integer)) or points < 1:
        raise ValueError(f"points must be a positive integer, got {points!r}")
    if not np.isfinite(radius) or radius <= 0:
        raise ValueError(f"radius must be a positive number of metres, got {radius!r}")
    q0 = paper_initial_joints() if q0 is None else np.asarray(q0, dtype=np.float64)
    p0, R0 = fk(robot, q0[None, :])
    p0, R0 = p0[0], R0[0]
    rxy = np.hypot(p0[0], p0[1])
    if rxy < 1e-9:
        raise ValueError("the start point lies on the base axis: no direction towards it")
    u = np.array([p0[0] / rxy, p0[1] / rxy, 0.0])   # from the centre out to the start
    v = np.array([-u[1], u[0], 0.0])                 # horizontal tangent
    centre = p0 - radius * u
    phi = 2 * np.pi * np.arange(points) / points
    p = centre + radius * (np.cos(phi)[:, None] * u + np.sin(phi)[:, None] * v)
    R = np.broadcast_to(R0, (points, 3, 3)).copy()
    return p, R, q0
