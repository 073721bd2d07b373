"""The IK's inputs by name, in register order: the pose (the tool point, then the n, o, a
columns of its rotation) and the current joints (``ik.equations`` builds the graph on them;
``ik.fkcheck`` reads the pose too)."""

from ikcordic.robot import N_JOINTS

__all__ = ["POSE_INPUTS", "CURRENT_INPUTS"]

POSE_INPUTS = ("px", "py", "pz", "nx", "ny", "nz", "ox", "oy", "oz", "ax", "ay", "az")
CURRENT_INPUTS = tuple(f"cur{i + 1}" for i in range(N_JOINTS))
