"""The forward-kinematics check (ikcordic.ik.fkcheck): its residuals judged by the D-H forward
kinematics (model/fk.py, matrices, not the graph), its bit-exact evaluation within the
contract's bound on every regular pose, and the bound on both sides."""

import numpy as np
import pytest

from ikcordic.cores.fixed import CoreConfig
from ikcordic.ik.fkcheck import DIRECTION_RESIDUALS, POSITION_RESIDUALS, FkChecker
from ikcordic.ik.ranges import check_ranges
from ikcordic.ik.solvers import FixedSolver, fixed_inputs
from ikcordic.model.fk import fk
from ikcordic.model.float_ik import wrap_angle
from ikcordic.robot import Robot
from ikcordic.tools.accuracy import regular_joints

ROBOT = Robot.load("paper")
CFG = CoreConfig()
LSB = CFG.fmt.lsb


@pytest.fixture(scope="module")
def checker():
    return FkChecker(ROBOT, CFG)


def _rot(axis, t):
    c, s = np.cos(t), np.sin(t)
    o, z = np.ones_like(t), np.zeros_like(t)
    m = {"x": [[o, z, z], [z, c, -s], [z, s, c]], "y": [[c, z, s], [z, o, z], [-s, z, c]],
         "z": [[c, -s, z], [s, c, z], [z, z, o]]}[axis]
    return np.moveaxis(np.array(m), (0, 1), (-2, -1))


def _judge(p, R, q):
    """The residuals from matrices: the commanded wrist centre minus the joints' (from the
    D-H FK), turned by -q1; n and a minus the joints', turned into the frame after RotY(q4)."""
    pq, Rq = fk(ROBOT, q)
    l4 = ROBOT.l4
    dw = (p - l4 * R[:, :, 2]) - (pq - l4 * Rq[:, :, 2])
    e_w = np.einsum("nij,nj->ni", _rot("z", -q[:, 0]), dw)
    M = (_rot("y", -q[:, 3]) @ _rot("z", q[:, 1] - q[:, 2]) @ _rot("x", np.full(len(q), -np.pi / 2))
         @ _rot("z", -q[:, 0]))
    flip = np.array([1.0, 1.0, -1.0])          # the graph's third components are of -z
    e_n = np.einsum("nij,nj->ni", M, R[:, :, 0] - Rq[:, :, 0]) * flip
    e_a = np.einsum("nij,nj->ni", M, R[:, :, 2] - Rq[:, :, 2]) * flip
    return dict(zip(POSITION_RESIDUALS + DIRECTION_RESIDUALS,
                    np.concatenate([e_w, e_n, e_a], 1).T))


def test_float_residuals_are_the_forward_kinematics_difference(checker):
    rng = np.random.default_rng(2)
    q = rng.uniform(-np.pi, np.pi, (3000, 6))
    p, R = fk(ROBOT, q)
    for scale in (0.0, 0.01, 0.3):
        qp = wrap_angle(q + scale * rng.standard_normal(q.shape))
        got, want = checker.float(p, R, qp), _judge(p, R, qp)
        for k in want:
            assert np.abs(got[k] - want[k]).max() < 1e-9, (scale, k)
        assert got["failed"].any() == (scale > 0)


def _solved(n, seed):
    rng = np.random.default_rng(seed)
    q = regular_joints(ROBOT, CFG.fmt, rng, n)
    p, R = fk(ROBOT, q)
    cur = q + rng.uniform(-0.05, 0.05, q.shape)
    res = FixedSolver(ROBOT, CFG).solve(p, R, cur)
    assert (res.status == 0).all()
    codes, _ = fixed_inputs(p, R, cur, CFG.fmt)
    return p, R, codes, CFG.fmt.to_code(res.q).astype(np.int64), res.q


def test_every_regular_solution_passes_and_within_the_bound(checker):
    """No false alarm: the bit-exact IK's joints of 10 000 regular poses, checked bit-exactly;
    the largest residual is far inside the bound (the bound is the contract's worst case)."""
    p, R, codes, jc, _ = _solved(10000, 4)
    got = checker.fixed(codes, jc)
    assert not got["failed"].any()
    pos = max(np.abs(got[k]).max() for k in POSITION_RESIDUALS)
    dirs = max(np.abs(got[k]).max() for k in DIRECTION_RESIDUALS)
    assert pos <= checker.bounds.position and dirs <= checker.bounds.direction
    assert pos < checker.bounds.position / 2 and dirs < checker.bounds.direction / 2


def test_the_bound_on_both_sides(checker):
    """A joint moved so that the judge's residual exceeds the bound by the check's own
    arithmetic error (a few LSB) is flagged bit-exactly; moved to well inside it, it is not."""
    p, R, codes, jc, q = _solved(1500, 5)
    judge = _judge(p, R, q)
    assert max(np.abs(v).max() for v in judge.values()) < 12 * LSB     # the IK's own error
    rng = np.random.default_rng(6)
    bound = np.array([checker.bounds.position] * 3 + [checker.bounds.direction] * 6) * LSB
    for joint in range(6):
        flagged = not_flagged = 0
        for delta in rng.uniform(0.0005, 0.05, 16) * rng.choice([-1, 1], 16):
            qp = q.copy()
            qp[:, joint] = wrap_angle(qp[:, joint] + delta)
            e = np.abs(np.stack(list(_judge(p, R, qp).values()), 1)) / bound    # (n, 9)
            worst = e.max(1)
            jp = CFG.fmt.to_code(qp).astype(np.int64)
            got = checker.fixed(codes, jp)["failed"]
            over = worst > 1 + 24 * LSB / bound.min()
            under = worst < 0.5
            assert got[over].all(), (joint, delta)
            assert not got[under].any(), (joint, delta)
            flagged += over.sum()
            not_flagged += under.sum()
        assert flagged > 0 and not_flagged > 0, joint


def test_the_check_cannot_overflow(checker):
    """Interval analysis of every node (any pose the format holds, any joints): nothing that
    must not saturate can, and every residual's magnitude fits with room to spare."""
    res = check_ranges(checker.graph, ROBOT, CFG.fmt, geometric=False)
    for k in POSITION_RESIDUALS + DIRECTION_RESIDUALS:
        assert res[k]["fits"], (k, res[k])
