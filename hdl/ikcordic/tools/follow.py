"""Point to point along a path (``ikcordic ik --follow``): each row's current joints are the
last solved row's joints before it (the first rows use ``q0``), so the branch follows the
arm instead of jumping.

That is a sequential recurrence, q_i = f(pose_i, q_{i-1}), but vectorised solvers pay per
call, not per pose, and f depends on the current joints almost only through the branch
choice. So, per window of rows, with ``seeds`` (a few guesses per row, e.g. the golden
model's eight branches):

1. C[i, k] = f(pose_i, seed_ik): the joints row i can end with (one call);
2. T[i, k] = f(pose_{i+1}, C[i, k]): row i+1's answer after each of them (one call);
3. a scan: when row i's answer equals some C[i, k] exactly, row i+1's answer is T[i, k];
   otherwise (a singular pose, whose answer depends on the current joints continuously, or
   a run of unsolved rows) the next rows are solved directly with the current joints held.

Every answer is f evaluated at exactly the current joints the row-by-row loop would use, so
the result is that loop's, bit for bit (tests/tools/test_follow.py), at two vectorised calls per
window instead of one call per row.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from ikcordic.model.float_ik import ik_branches
from ikcordic.robot import N_JOINTS, Robot

__all__ = ["follow", "follow_seeded", "WINDOW", "RUN"]

#: Rows per window (two calls of WINDOW x seeds poses each).
WINDOW = 1024
#: Rows solved together when the scan has no table entry (the current joints held).
RUN = 32

Solve = Callable[[np.ndarray, np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]


def follow(one: Solve, p, R, q0, seeds=None, progress: Callable[[int, int], None] | None = None):
    """``one(p, R, current) -> (q (N, 6) with NaN rows, status (N,))``, vectorised; ``q0`` the
    joints before the first row; ``seeds`` (N, K, 6) guesses of each row's joints, or None.
    Returns (q, status) as the row-by-row loop would."""
    p = np.atleast_2d(np.asarray(p, dtype=np.float64))
    R = np.asarray(R, dtype=np.float64).reshape(-1, 3, 3)
    current = np.asarray(q0, dtype=np.float64).reshape(N_JOINTS)
    n = len(p)
    q = np.full((n, N_JOINTS), np.nan)
    status = np.zeros(n, dtype=np.int64)
    for start in range(0, n, WINDOW):
        if progress:
            progress(start, n)
        w = slice(start, min(n, start + WINDOW))
        current = _window(one, p[w], R[w], current, None if seeds is None else seeds[w],
                       q[w], status[w])
    return q, status


def follow_seeded(robot: Robot, one: Solve, p, R, q0,
                  progress: Callable[[int, int], None] | None = None):
    """:func:`follow` with the golden model's eight branches of every row as the seeds."""
    q0 = np.asarray(q0, dtype=np.float64).reshape(1, N_JOINTS)
    return follow(one, p, R, q0, ik_branches(robot, p, R, q0).q, progress)


def _window(one: Solve, p, R, current, seeds, q, status):
    """Fill q, status of one window; returns the current joints after it."""
    m = len(p)
    table = None
    if seeds is not None and m > 1:
        k = seeds.shape[1]
        seeds = np.nan_to_num(np.asarray(seeds, dtype=np.float64))
        C, _ = one(np.repeat(p, k, 0), np.repeat(R, k, 0), seeds.reshape(-1, N_JOINTS))
        C = C.reshape(m, k, N_JOINTS)
        T, Ts = one(np.repeat(p[1:], k, 0), np.repeat(R[1:], k, 0),
                    C[:-1].reshape(-1, N_JOINTS))
        table = C, T.reshape(m - 1, k, N_JOINTS), Ts.reshape(m - 1, k)
    i = 0
    while i < m:
        if table is not None and i > 0:
            C, T, Ts = table
            hit = np.nonzero((C[i - 1] == current).all(1))[0]
            if len(hit):
                q[i], status[i] = T[i - 1, hit[0]], Ts[i - 1, hit[0]]
                if np.isfinite(q[i]).all():
                    current = q[i].copy()
                i += 1
                continue
        # No table entry: solve the next rows with the current joints held; they are right
        # up to and including the first one that has a solution.
        j = min(m, i + RUN)
        qs, ss = one(p[i:j], R[i:j], np.repeat(current[None], j - i, 0))
        solved = np.nonzero(np.isfinite(qs).all(1))[0]
        take = solved[0] + 1 if len(solved) else j - i
        q[i:i + take], status[i:i + take] = qs[:take], ss[:take]
        if len(solved):
            current = qs[solved[0]].copy()
        i += take
    return current
