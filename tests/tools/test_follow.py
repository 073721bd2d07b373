"""--follow: the vectorised fixpoint equals the row-by-row loop, bit for bit."""

import numpy as np
import pytest

from ikcordic.ik.solvers import FixedSolver
from ikcordic.model.circle import circle_poses
from ikcordic.model.float_ik import ik, ik_branches
from ikcordic.robot import Robot
from ikcordic.tools import follow as follow_mod
from ikcordic.tools.follow import follow

ROBOT = Robot.load("paper")


def loop(one, p, R, q0):
    """The definition: one row at a time, the current joints carried from the last solution."""
    q = np.full((len(p), 6), np.nan)
    status = np.zeros(len(p), dtype=np.int64)
    current = np.asarray(q0, dtype=np.float64).reshape(1, 6)
    for i in range(len(p)):
        qi, si = one(p[i:i + 1], R[i:i + 1], current)
        q[i], status[i] = qi[0], si[0]
        if np.isfinite(qi[0]).all():
            current = qi.copy()
    return q, status


def path_with_trouble(points):
    """The paper's circle, with unreachable, invalid and wrist-singular rows mixed in, and a
    jump to a pose whose nearest branch depends on where the arm came from."""
    p, R, q0 = circle_poses(ROBOT, points=points)
    p, R = p.copy(), R.copy()
    p[5] *= 4                        # unreachable
    R[9] *= 1.05                     # not a rotation
    p[10, 0] = np.nan                # invalid
    R[14:16] = R[14:16][:, :, ::-1] * np.array([1, 1, -1])   # another orientation: a jump
    return p, R, q0


def as_pair(solve):
    return lambda p, R, c: (lambda r: (r.q, r.status))(solve(p, R, c))


def assert_same(a, b):
    assert np.array_equal(a[1], b[1])
    assert np.array_equal(a[0], b[0], equal_nan=True)


def seeds(p, R, q0):
    return ik_branches(ROBOT, p, R, q0).q


def counting(one):
    calls = []
    return (lambda *a: calls.append(len(a[0])) or one(*a)), calls


@pytest.mark.parametrize("with_seeds", [True, False], ids=["seeds", "no-seeds"])
def test_float_follow_equals_the_loop(with_seeds):
    p, R, q0 = path_with_trouble(300)
    one = as_pair(lambda a, b, c: ik(ROBOT, a, b, c))
    want = loop(one, p, R, q0)
    counted, calls = counting(one)
    got = follow(counted, p, R, q0, seeds(p, R, q0) if with_seeds else None)
    assert_same(got, want)
    assert (want[1] != 0).sum() >= 3 and np.isnan(want[0]).any()
    if with_seeds:
        assert len(calls) <= 20          # the table, and a few direct runs at the bad rows


def test_fixed_follow_equals_the_loop():
    solver = FixedSolver(ROBOT)
    p, R, q0 = path_with_trouble(60)
    one = as_pair(solver.solve)
    assert_same(follow(one, p, R, q0, seeds(p, R, q0)), loop(one, p, R, q0))


def toy(p, R, cur):
    """A solver whose every answer depends on the current joints (the worst case: one row
    settles per round); rows with p_x < 0 have no solution."""
    q = cur + p[:, :1]
    q[p[:, 0] < 0] = np.nan
    return q, np.isnan(q[:, 0]).astype(np.int64)


@pytest.mark.parametrize("window", [1, 7, 1024])
@pytest.mark.parametrize("with_seeds", [True, False], ids=["seeds", "no-seeds"])
def test_worst_case_and_windows(monkeypatch, window, with_seeds):
    monkeypatch.setattr(follow_mod, "WINDOW", window)
    rng = np.random.default_rng(3)
    p = rng.uniform(-0.3, 1.0, (50, 3))
    R = np.broadcast_to(np.eye(3), (50, 3, 3))
    q0 = rng.uniform(-1, 1, 6)
    guesses = rng.uniform(-1, 1, (50, 3, 6)) if with_seeds else None
    counted, calls = counting(toy)
    assert_same(follow(counted, p, R, q0, guesses), loop(toy, p, R, q0))
    assert len(calls) <= 50 + 2 * (50 // window + 1)      # never more calls than rows + table


def test_no_solution_anywhere_and_nan_start():
    p, R, q0 = circle_poses(ROBOT, points=10)
    one = as_pair(lambda a, b, c: ik(ROBOT, a, b, c))
    start = np.full(6, np.nan)
    got = follow(one, p, R, start, seeds(p, R, start))
    assert_same(got, loop(one, p, R, start))
    assert np.isnan(got[0]).all()
