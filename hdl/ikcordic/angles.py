"""Angles: the one wrap into (-pi, pi], shared by the golden model, the graph's float
evaluation and the arithmetic core's float reference (its ASUB does the same in codes)."""

import numpy as np

__all__ = ["wrap_angle"]


def wrap_angle(x):
    """x wrapped into (-pi, pi] (float64, vectorised)."""
    return np.pi - np.mod(np.pi - np.asarray(x, dtype=np.float64), 2 * np.pi)
