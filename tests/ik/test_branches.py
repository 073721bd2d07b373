"""All eight branches and the one branch rule: the bit-exact model (which the RTL equals bit for
bit) against the float golden model, with current joints drawn over the whole joint range,
every branch through FK, and joint limits on both sides of each edge."""

import numpy as np
import pytest

from ikcordic.branches import N_BRANCHES, HwLimitError, branch_bits, hw_limits
from ikcordic.contract import IK_BOUND, REGULAR
from ikcordic.cores.fixed import CoreConfig
from ikcordic.ik.solvers import FixedSolver
from ikcordic.model.fk import fk
from ikcordic.model.float_ik import ik, ik_branches, status_names, wrap_angle
from ikcordic.robot import Robot
from ikcordic.tools.accuracy import branch_agreement, branch_ties, regular_joints

from kinhelp import ROBOT, random_regular_joints

LSB = CoreConfig().fmt.lsb
SOLVER = FixedSolver(ROBOT)


def limited(**limits) -> Robot:
    toml = "[links]\nl1 = 0.45\nl2 = 1.0\nl3 = 0.9\nl4 = 0.18\n[limits]\n" + "".join(
        f"{k} = [{float(lo)!r}, {float(hi)!r}]\n" for k, (lo, hi) in limits.items())
    return Robot.from_toml(toml)


def regular_for_every_branch(rng, n):
    """Joints away from the contract's singular bands (``contract.REGULAR``) in all eight
    branches (|s5| of both elbows)."""
    q = regular_joints(ROBOT, CoreConfig().fmt, rng, 3 * n)
    br = ik_branches(ROBOT, *fk(ROBOT, q))
    s5 = np.abs(np.sin(br.q[:, :, 4]))
    return q[(s5 >= REGULAR.min_abs_s5).all(1)][:n]


def test_fixed_chooses_the_golden_branch_from_any_current_joints():
    """Current joints uniform over the joint range, not near the answer. The two models
    choose the same branch except where the golden model's two nearest branches are closer
    than the fixed-point error of the joints on that pose can resolve (a tie)."""
    r = branch_agreement(ROBOT, CoreConfig(), 20_000, seed=17)
    res, gold = r["res"], r["gold"]
    assert (gold.status == 0).all() and (res.status == 0).all()
    assert r["differ"] / r["poses"] < 0.002, r["differ"]
    assert r["differ_ties"] == r["differ"]
    assert r["branches_chosen"] == N_BRANCHES
    same = res.branch == gold.branch
    d = np.abs(wrap_angle(res.q[same] - gold.q[same]))
    assert np.percentile(d[:, :3].max(1), 99.9) < 0.02


def test_every_fixed_branch_round_trips_fk_within_the_contract():
    rng = np.random.default_rng(18)
    q = regular_for_every_branch(rng, 3000)
    p, R = fk(ROBOT, q)
    res = SOLVER.solve(p, R, q)
    assert (res.status == 0).all()
    sols = res.solutions.reshape(-1, 6)
    p2, R2 = fk(ROBOT, sols)
    e_p = np.abs(p2 - np.repeat(p, N_BRANCHES, 0)).max(1) / LSB
    e_r = np.abs(R2 - np.repeat(R, N_BRANCHES, 0)).max((1, 2)) / LSB
    assert e_p.max() <= IK_BOUND.position_max and e_p.mean() <= IK_BOUND.position_mean
    assert e_r.max() <= IK_BOUND.rotation_max and e_r.mean() <= IK_BOUND.rotation_mean
    # the eight are the golden model's eight, in the same order
    gold = ik_branches(ROBOT, p, R, q).q
    e_q = np.abs(wrap_angle(res.solutions - gold)).max((0, 1)) / LSB
    assert (e_q <= IK_BOUND.joint_max).all(), e_q
    # and they are eight different configurations: shoulder, elbow, wrist as the index says
    for b in range(N_BRANCHES):
        s, e, w = branch_bits(b)
        assert ((np.sin(gold[:, b, 4]) < 0) == bool(w)).all()
        assert ((np.cos(gold[:, b, 2]) < 0) == bool(e)).all()


@pytest.mark.parametrize("joint", range(6))
@pytest.mark.parametrize("side", ["lo", "hi"])
def test_limits_on_both_sides_of_each_edge(joint, side):
    """A limit 0.02 rad inside or outside the golden answer's joint (well beyond the
    fixed-point error): float and fixed both keep or both drop that branch, and choose the
    same branch."""
    rng = np.random.default_rng(100 + joint)
    q = regular_for_every_branch(rng, 40)
    q = q[np.abs(q[:, joint]) < np.pi - 0.1][:20]
    p, R = fk(ROBOT, q)
    free = ik_branches(ROBOT, p, R, q).q          # without limits: the branch that is q
    for i in range(len(q)):
        v = q[i, joint]
        target = int(np.argmin(np.abs(wrap_angle(free[i] - q[i])).max(1)))
        for outside in (False, True):
            edge = v + (0.02 if outside else -0.02) * (1 if side == "lo" else -1)
            lo, hi = (edge, np.pi) if side == "lo" else (-np.pi, edge)
            robot = limited(**{f"q{joint + 1}": (lo, hi)})
            gold = ik(robot, p[i:i + 1], R[i:i + 1], q[i:i + 1])
            br = ik_branches(robot, p[i:i + 1], R[i:i + 1], q[i:i + 1])
            res = FixedSolver(robot).solve(p[i:i + 1], R[i:i + 1], q[i:i + 1])
            fixed_out = res.masks["out_of_limits"][0]
            assert fixed_out[target] == outside == (not br.feasible[0, target]), (i, outside)
            assert (fixed_out == ~br.feasible[0]).all(), (i, fixed_out, br.feasible[0])
            assert status_names(res.status) == status_names(gold.status)
            # (the branches left can tie: e.g. all at distance pi, the shoulder flipped)
            assert res.branch[0] == gold.branch[0] or branch_ties(br, res)[0], (i, outside)


def test_no_branch_inside_the_limits_has_its_own_status():
    robot = limited(q2=(2.9, 3.1), q3=(2.9, 3.1))
    q = random_regular_joints(np.random.default_rng(3), 50)
    p, R = fk(ROBOT, q)
    gold = ik(robot, p, R, q)
    res = FixedSolver(robot).solve(p, R, q)
    assert set(status_names(gold.status)) == {"out_of_limits"}
    assert status_names(res.status) == status_names(gold.status)
    assert np.isnan(res.q).all() and (res.branch == -1).all()


def test_limits_the_hardware_cannot_serve_are_refused():
    with pytest.raises(HwLimitError, match="q2"):
        hw_limits(limited(q2=(-4.0, 1.0)))
    with pytest.raises(HwLimitError, match="q6"):
        FixedSolver(limited(q6=(0.0, 2 * np.pi)))
    one_sided = limited(q1=(-1.0, 1.0))
    assert hw_limits(one_sided)[0] == (-1.0, 1.0) and hw_limits(one_sided)[1] is None
