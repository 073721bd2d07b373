"""The eight IK branches and the rule that chooses one: written once, used by the float golden
model (``model.float_ik``) and by the data-flow graph (``ik.equations``, whose operations the
bit-exact model evaluates and the co-processor runs).

Branch index ``b = 4 * shoulder + 2 * elbow + wrist``, each bit a configuration:

- shoulder 1: theta1 + pi (the wrist centre behind the base axis, r < 0);
- elbow 1: c3 < 0;
- wrist 1: sin theta5 < 0 (theta4 + pi, -theta5, theta6 + pi).

The rule: among the feasible branches (reachable and, for joints with limits, inside them),
the one nearest the current joints by the largest joint distance, max_j d_j, where d_j is
|wrap(q_j - cur_j)| for a joint without limits and |q_j - cur_j| for a joint with limits
(which cannot pass through the wrap); on a tie the lowest index.
"""

from __future__ import annotations

import math

import numpy as np

from ikcordic.robot import N_JOINTS


__all__ = ["N_BRANCHES", "branch_index", "branch_bits", "branch_label", "bounded",
           "joint_distance", "choose", "hw_limits", "HwLimitError"]

N_BRANCHES = 8


def branch_index(shoulder: int, elbow: int, wrist: int) -> int:
    return 4 * shoulder + 2 * elbow + wrist


def branch_bits(b: int) -> tuple[int, int, int]:
    """(shoulder, elbow, wrist) of branch index ``b``."""
    return (b >> 2) & 1, (b >> 1) & 1, b & 1


def branch_label(b: int) -> str:
    """A branch as the CLI's ``branch`` column explains it, e.g. ``5 = s1 e0 w1``."""
    s, e, w = branch_bits(b)
    return f"s{s}e{e}w{w}"


def bounded(limits, j: int) -> bool:
    """Joint j has a finite limit (its distance is then not wrapped)."""
    return limits is not None and bool(np.isfinite(limits[j]).any())


def joint_distance(v, cur, is_bounded: bool):
    """d_j of the rule, vectorised. Without limits the 2 pi-wrapped |v - cur|, computed as
    min(|v - cur|, 2 pi - |v - cur|) for v and ``cur`` in [-pi, pi] (wrap ``cur`` first)."""
    d = np.abs(np.subtract(v, cur))
    return d if is_bounded else np.minimum(d, 2 * np.pi - d, out=d)


def choose(dist) -> np.ndarray:
    """The rule's choice from (8, N) distances (inf where infeasible): the first minimum."""
    return np.argmin(dist, axis=0)


class HwLimitError(ValueError):
    """Joint limits the co-processor cannot serve; the message says which and why."""


def hw_limits(robot) -> list[tuple[float, float] | None]:
    """The robot's joint limits as the co-processor compiles them: per joint None (no
    limits) or (lo, hi) with -pi <= lo < hi <= pi. The co-processor's joints are in
    (-pi, pi], so a limit outside [-pi, pi] (or only one side) would need a representative
    q + 2 pi k it does not compute: refused with the joint named."""
    out: list[tuple[float, float] | None] = []
    for j in range(N_JOINTS):
        if not bounded(robot.limits, j):
            out.append(None)
            continue
        lo, hi = (float(x) for x in robot.limits[j])
        if not (-math.pi <= lo < hi <= math.pi):
            raise HwLimitError(
                f"joint limit q{j + 1} = [{lo}, {hi}]: the co-processor serves limits with both "
                "ends in [-pi, pi] only (its joints are in (-pi, pi]); a joint that turns "
                "further should have no limit in the robot file")
        out.append((lo, hi))
    return out
