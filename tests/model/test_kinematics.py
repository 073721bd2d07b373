"""Golden kinematics: FK against an independent oracle, IK by round trip, branches, statuses."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ikcordic.model.circle import circle_poses
from ikcordic.model.fk import fk
from ikcordic.model.float_ik import (
    SHOULDER_SINGULAR_TOL,
    WRIST_SINGULAR_TOL,
    Status,
    ik,
    ik_branches,
    status_from_names,
    status_names,
    wrap_angle,
)
from ikcordic.robot import Robot

from kinhelp import pose_error, random_regular_joints

ROBOT = Robot.load("paper")


def test_fk_matches_roboticstoolbox_oracle():
    # A test dependency (pyproject.toml [test]): missing, this fails instead of skipping.
    try:
        import roboticstoolbox as rtb
    except ImportError as exc:
        pytest.fail(f"roboticstoolbox is missing ({exc}): it is a test dependency, install it "
                    f"with .venv/bin/python -m pip install -e '.[test]' (make test does)",
                    pytrace=False)
    links = [rtb.RevoluteMDH(a=a, alpha=al, d=d) for a, al, d in ROBOT.dh]
    oracle = rtb.DHRobot(links)
    rng = np.random.default_rng(7)
    q = rng.uniform(-2 * np.pi, 2 * np.pi, (2000, 6))
    T_ref = np.array(oracle.fkine(q).A)
    p, R = fk(ROBOT, q)
    assert np.abs(p - T_ref[:, :3, 3]).max() <= 1e-12
    assert np.abs(R - T_ref[:, :3, :3]).max() <= 1e-12


def test_round_trip_100k_poses_and_branch_choice():
    rng = np.random.default_rng(2024)
    q = random_regular_joints(rng, 100_000)
    p, R = fk(ROBOT, q)
    current = q + rng.uniform(-0.05, 0.05, q.shape)
    res = ik(ROBOT, p, R, current)
    assert np.all(res.status == Status.OK)
    assert pose_error(ROBOT, res.q, p, R).max() <= 1e-9
    # The perturbed current joints pick out the very joints we started from (mod 2 pi).
    assert np.abs(wrap_angle(res.q - q)).max() <= 1e-7


def test_all_eight_branches_round_trip_and_are_distinct():
    rng = np.random.default_rng(3)
    q = random_regular_joints(rng, 5000)
    p, R = fk(ROBOT, q)
    br = ik_branches(ROBOT, p, R, q)
    assert br.feasible.all()
    for b in range(8):
        assert pose_error(ROBOT, br.q[:, b], p, R).max() <= 1e-9, f"branch {b}"
    # Pairwise distinct (the joints differ by clearly more than round-off).
    for b in range(8):
        for c in range(b + 1, 8):
            d = np.abs(wrap_angle(br.q[:, b] - br.q[:, c])).max(1)
            assert d.min() > 0.1, (b, c)
    # One branch is the original.
    d = np.abs(wrap_angle(br.q - q[:, None, :])).max(2)
    assert (d.min(1) < 1e-7).all()


def test_branches_merge_at_singularities_and_vanish_beyond_reach():
    q = np.array([[0.3, -1.0, np.pi / 2, 0.4, 0.7, -0.2],    # elbow stretched: c3 = 0
                  [0.3, -1.0, 0.6, 0.4, 0.0, -0.2]])         # wrist singular: theta5 = 0
    p, R = fk(ROBOT, q)
    br = ik_branches(ROBOT, p, R, q)
    distinct = lambda qs: len({tuple(np.round(wrap_angle(x), 6)) for x in qs})
    assert distinct(br.q[0]) == 4   # elbow pairs coincide
    # Wrist singular: the branches whose arm leaves the wrist axes aligned (the original arm
    # configuration, and the shoulder+elbow flip with the same forearm direction) come in
    # pairs whose wrist flips coincide.
    sing = br.wrist_singular[1]
    assert sing.sum() == 4 and (sing[0::2] == sing[1::2]).all()
    arm = np.abs(wrap_angle(br.q[1, :, :3] - q[1, :3])).max(1) < 1e-9
    assert (sing[arm]).all()
    assert distinct(br.q[1]) == 6
    # Beyond reach: no branch at all.
    p_far = p[:1] + np.array([[3.0, 0, 0]])
    br = ik_branches(ROBOT, p_far, R[:1])
    assert not br.feasible.any() and not br.reachable.any()
    res = ik(ROBOT, p_far, R[:1])
    assert status_names(res.status) == ["unreachable"] and np.isnan(res.q).all()


def test_printed_equations_differ_as_documented():
    """docs/kinematics.md: printed eq. (3) gives 90 deg - theta3; printed eq. (4)'s ratio
    is right but its quadrant is pi off; printed H8 has the wrong sign of s_{2-3} n_z."""
    rng = np.random.default_rng(5)
    q = random_regular_joints(rng, 2000)
    q[:, 2] = rng.uniform(0.1, np.pi / 2 - 0.1, len(q))   # 0 < theta3 < 90 deg
    p, R = fk(ROBOT, q)
    res = ik(ROBOT, p, R, q)
    t = res.terms
    k = 2 * ROBOT.l2 * ROBOT.l3
    printed_t3 = np.arctan(np.sqrt(k ** 2 - t["H1"] ** 2) / t["H1"])
    assert np.allclose(printed_t3, np.pi / 2 - res.q[:, 2], atol=1e-9)
    assert np.allclose(np.tan(res.q[:, 1]), t["H5"] / t["H6"], rtol=1e-6, atol=1e-9)
    printed_t2 = np.arctan2(t["H5"], t["H6"])       # eq. (4) read with atan2
    assert np.allclose(np.abs(wrap_angle(printed_t2 - res.q[:, 1])), np.pi, atol=1e-9)
    psi = res.q[:, 1] - res.q[:, 2]
    printed_H8 = np.cos(psi) * t["H7"] + np.sin(psi) * R[:, 2, 0]
    assert np.abs(printed_H8 - t["H8"]).max() > 0.1


def test_limits_wrap_and_exclude():
    lim = {"q1": [0.0, 2 * np.pi], "q4": [-0.5, 0.5]}
    toml = "[links]\nl1=0.45\nl2=1.0\nl3=0.9\nl4=0.18\n[limits]\n" + "\n".join(
        f"{k} = [{v[0]!r}, {v[1]!r}]" for k, v in lim.items())
    robot = Robot.from_toml(toml)
    q = np.array([[-1.0, -1.0, 0.6, 0.2, 0.7, 0.1]])
    p, R = fk(robot, q)
    res = ik(robot, p, R, q + [2 * np.pi, 0, 0, 0, 0, 0])
    assert res.status[0] == Status.OK
    assert res.q[0, 0] == pytest.approx(2 * np.pi - 1.0, abs=1e-9)   # wrapped into [0, 2pi]
    assert pose_error(robot, res.q, p, R)[0] <= 1e-9
    # theta4 = 2.0 is outside [-0.5, 0.5]; its wrist flip 2.0 - pi = -1.14 is too: no solution.
    q_bad = np.array([[-1.0, -1.0, 0.6, 2.0, 0.7, 0.1]])
    res = ik(robot, *fk(robot, q_bad), q_bad)
    assert status_names(res.status) == ["out_of_limits"]


def _mixed_poses(n, seed):
    """Regular poses plus every kind of special case, with current joints nearby."""
    rng = np.random.default_rng(seed)
    q = rng.uniform(-np.pi, np.pi, (n, 6))
    q[: n // 8, 4] = 0.0                          # wrist singular
    q[n // 8: n // 4, 4] = np.pi
    q[n // 4: n // 3, 2] = np.pi / 2              # elbow stretched: branches merge
    q[n // 3: n // 2, :] = np.round(q[n // 3: n // 2] / (np.pi / 2)) * (np.pi / 2)   # axes
    p, R = fk(ROBOT, q)
    cur = q + rng.uniform(-0.3, 0.3, q.shape)
    cur[-n // 8:] = rng.uniform(-np.pi, np.pi, (n // 8, 6))     # far from every branch
    return p, R, cur


def test_chosen_branch_is_the_nearest_of_all_eight():
    # ik() gets the wrist flips' distances from identities; recompute them directly from
    # the expanded joints of every branch.
    p, R, cur = _mixed_poses(40_000, seed=11)
    br = ik_branches(ROBOT, p, R, cur)
    res = ik(ROBOT, p, R, cur)
    d_all = np.abs(wrap_angle(br.q - cur[:, None, :])).max(2)
    d_all = np.where(br.feasible, d_all, np.inf)
    solved = res.solved
    assert solved.mean() > 0.99
    d_res = np.abs(wrap_angle(res.q[solved] - cur[solved])).max(1)
    assert np.abs(d_res - d_all[solved].min(1)).max() <= 1e-12
    assert np.array_equal(br.q[solved, res.branch[solved]], res.q[solved])
    assert pose_error(ROBOT, res.q[solved], p[solved], R[solved]).max() <= 1e-6


def test_wide_limits_give_the_same_answer_as_no_limits():
    # Joints with limits take another code path (limits applied per value, plain distances).
    toml = "[links]\nl1=0.45\nl2=1.0\nl3=0.9\nl4=0.18\n[limits]\n" + "\n".join(
        f"q{j} = [-100.0, 100.0]" for j in range(1, 7))
    wide = Robot.from_toml(toml)
    p, R, cur = _mixed_poses(20_000, seed=12)
    a, b = ik(ROBOT, p, R, cur), ik(wide, p, R, cur)
    assert np.array_equal(a.status, b.status)
    s = a.solved
    assert np.abs(wrap_angle(a.q[s] - b.q[s])).max() <= 1e-12
    assert np.abs(b.q[s] - cur[s]).max() <= np.pi + 1e-12      # nearest representative
    regular = slice(10_000, 17_500)         # no merged branches there, so no exact ties
    assert np.array_equal(a.branch[regular], b.branch[regular])


def test_circle_is_solved_on_one_branch_and_tracks_the_path():
    p, R, q0 = circle_poses(ROBOT)
    assert len(p) == 400
    assert np.allclose(p[0], fk(ROBOT, q0[None])[0][0], atol=1e-15)
    assert np.ptp(p[:, 2]) < 1e-15                                    # horizontal
    centre = p.mean(0)
    assert np.allclose(np.linalg.norm(p - centre, axis=1), 0.4, atol=1e-12)
    qs, branches, current = [], [], q0[None]
    for i in range(len(p)):
        r = ik(ROBOT, p[i:i + 1], R[i:i + 1], current)
        assert r.status[0] == Status.OK, i
        qs.append(r.q[0])
        branches.append(r.branch[0])
        current = r.q
    qs = np.array(qs)
    assert np.abs(wrap_angle(qs[0] - q0)).max() < 1e-9
    assert len(set(branches)) == 1                 # no branch flip from point to point
    assert (qs[:, 2] < np.pi / 2).all()            # the start's elbow branch (86.33 deg)
    steps = np.abs(wrap_angle(np.diff(qs, axis=0)))
    assert steps[:, :3].max() < 0.02               # the arm moves smoothly
    # theta5 passes within 4 deg of -180 deg (a wrist singularity), where theta4 and theta6
    # swing fast but stay continuous; an elbow or wrist flip would be >= 0.13 rad.
    assert steps.max() < 0.12
    p2, _ = fk(ROBOT, qs)
    assert np.abs(p2 - p).max() <= 1e-9


# --- status rules, property-based -------------------------------------------------------------

joints = st.lists(st.floats(-np.pi, np.pi), min_size=6, max_size=6).map(np.array)


@settings(max_examples=200, deadline=None)
@given(q=joints, bad=st.sampled_from(["nan_p", "inf_R", "scaled", "sheared", "mirrored"]))
def test_invalid_poses_get_invalid_status_and_no_joints(q, bad):
    p, R = fk(ROBOT, q[None])
    if bad == "nan_p":
        p[0, 1] = np.nan
    elif bad == "inf_R":
        R[0, 2, 2] = np.inf
    elif bad == "scaled":
        R *= 1.001
    elif bad == "sheared":
        R[0, :, 1] += 1e-3 * R[0, :, 0]
    else:
        R[0, :, 2] *= -1
    res = ik(ROBOT, p, R, q[None])
    assert status_names(res.status) == ["invalid"]
    assert np.isnan(res.q).all()


@settings(max_examples=200, deadline=None)
@given(q=joints, t5=st.sampled_from([0.0, np.pi]), tiny=st.floats(0, WRIST_SINGULAR_TOL / 10),
       cur4=st.floats(-np.pi, np.pi))
def test_wrist_singular_keeps_current_theta4(q, t5, tiny, cur4):
    q = q.copy()
    q[4] = t5 + tiny
    p, R = fk(ROBOT, q[None])
    # With the true joints as current ones, the true arm branch is chosen and flagged.
    res = ik(ROBOT, p, R, q[None])
    assert res.status[0] & Status.WRIST_SINGULAR
    assert res.q[0, 3] == q[3] or abs(wrap_angle(res.q[0, 3] - q[3])) < 1e-15
    assert pose_error(ROBOT, res.q, p, R)[0] <= 1e-6
    # Whatever the current theta4, every wrist-singular branch keeps it and still reaches the pose.
    current = q.copy()
    current[3] = cur4
    br = ik_branches(ROBOT, p, R, current[None])
    sing = br.wrist_singular[0]
    assert sing.sum() >= 2
    assert np.allclose(wrap_angle(br.q[0, sing, 3] - cur4), 0, atol=1e-15)
    assert pose_error(ROBOT, br.q[0, sing], np.repeat(p, sing.sum(), 0),
                      np.repeat(R, sing.sum(), 0)).max() <= 1e-6


@settings(max_examples=200, deadline=None)
@given(q=joints, cur1=st.floats(-np.pi, np.pi))
def test_shoulder_singular_keeps_current_theta1(q, cur1):
    # Put the wrist centre on the base axis: r = -l2 c2 + l3 sin(q2 - q3) = 0.
    q = q.copy()
    s = np.clip(ROBOT.l2 * np.cos(q[1]) / ROBOT.l3, -1, 1)
    q[2] = q[1] - np.arcsin(s)
    p, R = fk(ROBOT, q[None])
    br = ik_branches(ROBOT, p, R)
    if np.hypot(br.terms["pwx"][0, 0], br.terms["pwy"][0, 0]) >= SHOULDER_SINGULAR_TOL:
        return   # clipped: l2 |c2| > l3 has no on-axis solution for this q2
    current = q.copy()
    current[0] = cur1
    res = ik(ROBOT, p, R, current[None])
    assert res.status[0] & Status.SHOULDER_SINGULAR
    assert abs(wrap_angle(res.q[0, 0] - cur1)) < 1e-12
    assert pose_error(ROBOT, res.q, p, R)[0] <= 1e-6


@settings(max_examples=200, deadline=None)
@given(q=joints, scale=st.floats(1.01, 3.0))
def test_unreachable_when_the_wrist_centre_is_out_of_reach(q, scale):
    p, R = fk(ROBOT, q[None])
    pw = p - ROBOT.l4 * R[:, :, 2]
    shoulder = np.array([0, 0, ROBOT.l1])
    d = np.linalg.norm(pw - shoulder)
    # Move the wrist centre radially to scale * (l2 + l3) from the shoulder.
    u = (pw - shoulder) / d if d > 1e-6 else np.array([[1.0, 0, 0]])
    p_far = shoulder + u * scale * ROBOT.reach + ROBOT.l4 * R[:, :, 2]
    res = ik(ROBOT, p_far, R, q[None])
    assert status_names(res.status) == ["unreachable"]
    assert np.isnan(res.q).all()


def test_status_names_round_trip():
    flags = np.array([0, 1, 2, 3, 4, 8])
    names = status_names(flags)
    assert names[0] == "ok" and names[3] == "shoulder_singular+wrist_singular"
    assert (status_from_names(names) == flags).all()


def test_batch_never_raises_on_a_mix():
    q = np.zeros((4, 6))
    p, R = fk(ROBOT, q)
    p[1] = np.nan
    p[2] += 10
    R[3] *= 2
    res = ik(ROBOT, p, R)
    assert status_names(res.status)[1:] == ["invalid", "unreachable", "invalid"]
    assert np.isfinite(res.q[0]).all()
