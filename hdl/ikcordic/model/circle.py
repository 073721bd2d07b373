"""The paper's circle experiment (its Figs. 10 and 11).

Start at FK of the initial joints (0, -131.30, 86.33, 180, -134.97, 0) degrees, keep that
orientation, and move the tool point along a horizontal circle of radius 0.4 m whose centre
lies 0.4 m from the start towards the base axis: the start is the point of the circle
farthest from the axis, where the arm is most stretched (theta3 = 86.33 deg is 3.67 deg from
the elbow-stretched singularity, so the two elbow branches are only 7.3 deg apart there).

Limits: 1..:data:`MAX_POINTS` points (the poses of 100 000 points take ~10 MB; more only
makes files nobody reads), and a radius whose whole circle the robot reaches
(:func:`max_radius`): the orientation is fixed, so the wrist centre moves on a circle of
the same radius, which must stay within l2 + l3 of the shoulder (and no closer than
|l2 - l3|).
"""

from __future__ import annotations

import math

import numpy as np

from ikcordic.model.fk import fk
from ikcordic.robot import Robot

__all__ = ["PAPER_INITIAL_JOINTS_DEG", "MAX_POINTS", "paper_initial_joints", "circle_poses",
           "max_radius", "check_circle", "circle_errors_mm"]

PAPER_INITIAL_JOINTS_DEG = (0.0, -131.30, 86.33, 180.0, -134.97, 0.0)
MAX_POINTS = 100_000


def paper_initial_joints() -> np.ndarray:
    return np.radians(PAPER_INITIAL_JOINTS_DEG)


def _start(robot: Robot, q0):
    """q0, the start pose (p0, R0) and the unit vectors u (centre -> start) and v (tangent)."""
    q0 = paper_initial_joints() if q0 is None else np.asarray(q0, dtype=np.float64)
    p0, R0 = fk(robot, q0[None, :])
    p0, R0 = p0[0], R0[0]
    rxy = math.hypot(p0[0], p0[1])
    if rxy < 1e-9:
        raise ValueError("the start point lies on the base axis: no direction towards it")
    u = np.array([p0[0] / rxy, p0[1] / rxy, 0.0])   # from the centre out to the start
    v = np.array([-u[1], u[0], 0.0])                 # horizontal tangent
    return q0, p0, R0, u, v


def _wrist_distances(robot: Robot, p0, R0, u, radius: float) -> tuple[float, float]:
    """Smallest and largest distance of the wrist centre from the shoulder over the whole
    (continuous) circle. The wrist centre moves on a horizontal circle of the same radius
    around pw0 - radius u, at the fixed height difference h from the shoulder."""
    pw0 = p0 - robot.l4 * R0[:, 2]
    h = robot.l1 - pw0[2]
    c = math.hypot(pw0[0] - radius * u[0], pw0[1] - radius * u[1])
    return math.hypot(abs(c - radius), h), math.hypot(c + radius, h)


def max_radius(robot: Robot, q0=None, digits: int | None = None) -> float:
    """The largest radius whose circle keeps the wrist centre within l2 + l3 of the
    shoulder (the largest distance grows with the radius, so bisection finds it); with
    ``digits``, rounded down to that many significant digits (a limit to quote)."""
    r = _max_radius(robot, q0)
    if digits is None or r <= 0:
        return r
    scale = 10.0 ** (digits - 1 - math.floor(math.log10(r)))
    return math.floor(r * scale) / scale


def _max_radius(robot: Robot, q0) -> float:
    _, p0, R0, u, _ = _start(robot, q0)
    pw0 = p0 - robot.l4 * R0[:, 2]
    lo, hi = 0.0, (robot.reach + math.hypot(pw0[0], pw0[1])) / 2 + 1.0
    for _ in range(100):
        mid = (lo + hi) / 2
        if _wrist_distances(robot, p0, R0, u, mid)[1] <= robot.reach:
            lo = mid
        else:
            hi = mid
    return lo


def check_circle(robot: Robot, points, radius, q0=None) -> None:
    """Raise ValueError unless ``points`` and ``radius`` give a circle of reachable poses;
    the message names the parameter, its limit and what to use instead."""
    if isinstance(points, bool) or not isinstance(points, (int, np.integer)):
        raise ValueError(f"points takes a whole number, got {points!r}")
    if not 1 <= points <= MAX_POINTS:
        raise ValueError(f"points {points} is outside 1..{MAX_POINTS}: use a number of points "
                         f"in that range (400 is the paper's)")
    try:
        radius = float(radius)
    except (TypeError, ValueError):
        raise ValueError(f"radius takes a number of metres, got {radius!r}") from None
    if not math.isfinite(radius) or radius <= 0:
        raise ValueError(f"radius {radius!r} is not a positive finite number of metres: use "
                         f"a radius above 0 (0.4 is the paper's)")
    _, p0, R0, u, _ = _start(robot, q0)
    near, far = _wrist_distances(robot, p0, R0, u, radius)
    if far > robot.reach:
        raise ValueError(
            f"radius {radius!r} m leaves the reach of robot {robot.name!r}: the wrist centre "
            f"would come {far:.4g} m from the shoulder, beyond l2 + l3 = {robot.reach:.4g} m; "
            f"use a radius of {max_radius(robot, q0, digits=3):g} m or less")
    inner = abs(robot.l2 - robot.l3)
    if near < inner:
        raise ValueError(
            f"radius {radius!r} m takes the wrist centre to {near:.4g} m from the shoulder of "
            f"robot {robot.name!r}, closer than |l2 - l3| = {inner:.4g} m, which it cannot "
            f"reach; use a different radius")


def circle_poses(robot: Robot, points: int = 400, radius: float = 0.4, q0=None):
    """Poses along the circle: returns (p (N, 3), R (N, 3, 3), q0 (6,)).

    Point k is at angle 2 pi k / N (counter-clockwise seen from above); point 0 is the start.
    Raises ValueError (see :func:`check_circle`) for a number of points outside
    1..MAX_POINTS or a radius whose circle the robot does not reach.
    """
    check_circle(robot, points, radius, q0)
    q0, p0, R0, u, v = _start(robot, q0)
    centre = p0 - radius * u
    phi = 2 * np.pi * np.arange(points) / points
    p = centre + radius * (np.cos(phi)[:, None] * u + np.sin(phi)[:, None] * v)
    R = np.broadcast_to(R0, (points, 3, 3)).copy()
    return p, R, q0


def circle_errors_mm(robot: Robot, p, q) -> np.ndarray:
    """Tool-point error |FK(q) - p| in mm per row (NaN where there is no solution)."""
    ok = np.all(np.isfinite(q), axis=1)
    err = np.full(len(p), np.nan)
    if ok.any():
        pa, _ = fk(robot, q[ok])
        err[ok] = 1e3 * np.linalg.norm(pa - p[ok], axis=1)
    return err
