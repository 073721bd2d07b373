"""Forward kinematics from the modified (Craig) D-H table, vectorised over N joint vectors.

Each link transform is ``T_{i-1,i} = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(theta_i) TransZ(d_i)``,
composed generically from ``Robot.dh``: this file knows nothing of the closed-form IK, so it
can judge it.
"""

from __future__ import annotations

import numpy as np

from ikcordic.robot import N_JOINTS, Robot

__all__ = ["fk", "fk_matrix", "link_transforms", "pose_to_vector", "vector_to_pose",
           "POSE_COLUMNS", "JOINT_COLUMNS"]

#: CSV/column order of a pose: position, then the n, o, a columns of the rotation matrix.
POSE_COLUMNS = ("px", "py", "pz", "nx", "ny", "nz", "ox", "oy", "oz", "ax", "ay", "az")
JOINT_COLUMNS = tuple(f"q{i + 1}" for i in range(N_JOINTS))


def _mdh(a: float, alpha: float, d: float, theta: np.ndarray) -> np.ndarray:
    ct, st = np.cos(theta), np.sin(theta)
    ca, sa = np.cos(alpha), np.sin(alpha)
    n = theta.shape[0]
    T = np.zeros((n, 4, 4))
    T[:, 0, 0], T[:, 0, 1], T[:, 0, 3] = ct, -st, a
    T[:, 1, 0], T[:, 1, 1], T[:, 1, 2], T[:, 1, 3] = st * ca, ct * ca, -sa, -sa * d
    T[:, 2, 0], T[:, 2, 1], T[:, 2, 2], T[:, 2, 3] = st * sa, ct * sa, ca, ca * d
    T[:, 3, 3] = 1.0
    return T


def link_transforms(robot: Robot, q) -> list[np.ndarray]:
    """The six (N, 4, 4) link transforms T_{i-1,i}."""
    q = np.atleast_2d(np.asarray(q, dtype=np.float64))
    if q.shape[-1] != N_JOINTS:
        raise ValueError(f"joint vectors need {N_JOINTS} angles, got shape {q.shape}")
    return [_mdh(a, al, d, q[:, i]) for i, (a, al, d) in enumerate(robot.dh)]


def fk_matrix(robot: Robot, q) -> np.ndarray:
    """Base-to-tool homogeneous transforms, shape (N, 4, 4)."""
    Ts = link_transforms(robot, q)
    T = Ts[0]
    for Ti in Ts[1:]:
        T = T @ Ti
    return T


def fk(robot: Robot, q) -> tuple[np.ndarray, np.ndarray]:
    """Tool position p (N, 3) and rotation R = [n o a] (N, 3, 3) for joints q (N, 6)."""
    T = fk_matrix(robot, q)
    return T[:, :3, 3].copy(), T[:, :3, :3].copy()


def pose_to_vector(p: np.ndarray, R: np.ndarray) -> np.ndarray:
    """(p, R) -> (N, 12) in POSE_COLUMNS order."""
    return np.concatenate([p, R[:, :, 0], R[:, :, 1], R[:, :, 2]], axis=1)


def vector_to_pose(v) -> tuple[np.ndarray, np.ndarray]:
    """(N, 12) in POSE_COLUMNS order -> (p, R)."""
    v = np.atleast_2d(np.asarray(v, dtype=np.float64))
    if v.shape[-1] != 12:
        raise ValueError(f"a pose has 12 columns {POSE_COLUMNS}, got shape {v.shape}")
    p = v[:, 0:3]
    R = np.stack([v[:, 3:6], v[:, 6:9], v[:, 9:12]], axis=2)
    return p.copy(), R
