"""The IK data-flow graph, evaluated in float64, against the golden closed-form model."""

import numpy as np
import pytest

from ikcordic.ik.dataflow import GraphBuilder, Op
from ikcordic.ik.equations import build_ik_graph
from ikcordic.ik.solvers import solve_float
from ikcordic.model.circle import circle_poses
from ikcordic.model.fk import fk
from ikcordic.model.float_ik import TERM_NAMES, Status, ik, ik_branches, status_names, wrap_angle

from kinhelp import ROBOT, pose_error, random_regular_joints

GRAPH = build_ik_graph(ROBOT)


def test_graph_agrees_with_golden_model_to_1e9():
    rng = np.random.default_rng(42)
    q = random_regular_joints(rng, 50_000)
    p, R = fk(ROBOT, q)
    current = q + rng.uniform(-0.05, 0.05, q.shape)
    gold = ik(ROBOT, p, R, current)
    res = solve_float(ROBOT, p, R, current, GRAPH)
    assert (res.status == gold.status).all()
    assert (res.branch == gold.branch).all()
    assert np.abs(wrap_angle(res.q - gold.q)).max() <= 1e-9
    # every one of the eight branches, and the terms (of branch 0: the graph's H names)
    br = ik_branches(ROBOT, p, R, current)
    assert np.abs(wrap_angle(res.solutions - br.q)).max() <= 1e-9
    gold_terms = br.terms_of(np.zeros(len(p), dtype=int))
    for name in TERM_NAMES:   # the H1..H8 names mean the same in both
        assert np.abs(res.values[GRAPH.terms[name]] - gold_terms[name]).max() <= 1e-9, name


def test_graph_chooses_the_golden_branch_from_any_current_joints():
    """The one branch rule: with current joints anywhere in the joint range (not near the
    answer), the float graph chooses exactly the golden model's branch."""
    rng = np.random.default_rng(43)
    q = random_regular_joints(rng, 20_000)
    p, R = fk(ROBOT, q)
    current = rng.uniform(-np.pi, np.pi, q.shape)
    gold = ik(ROBOT, p, R, current)
    res = solve_float(ROBOT, p, R, current, GRAPH)
    assert (res.branch == gold.branch).all()
    assert len(set(gold.branch.tolist())) == 8
    assert np.abs(wrap_angle(res.q - gold.q)).max() <= 1e-9


@pytest.mark.parametrize("branch", range(8))
def test_graph_follows_the_current_joints_into_every_branch(branch):
    rng = np.random.default_rng(branch)
    q = random_regular_joints(rng, 5000)
    p, R = fk(ROBOT, q)
    from ikcordic.model.float_ik import ik_branches
    target = ik_branches(ROBOT, p, R).q[:, branch]
    res = solve_float(ROBOT, p, R, target + rng.uniform(-0.05, 0.05, q.shape), GRAPH)
    assert np.abs(wrap_angle(res.q - target)).max() <= 1e-9


def test_graph_on_the_circle_tracks_the_golden_model():
    p, R, q0 = circle_poses(ROBOT)
    here_g, here_f = q0[None], q0[None]
    for i in range(len(p)):
        g = ik(ROBOT, p[i:i + 1], R[i:i + 1], here_g)
        f = solve_float(ROBOT, p[i:i + 1], R[i:i + 1], here_f, GRAPH)
        assert f.status[0] == g.status[0] == Status.OK
        assert np.abs(wrap_angle(f.q - g.q)).max() <= 1e-9, i
        here_g, here_f = g.q, f.q


def test_graph_statuses_match_golden_on_bad_and_singular_poses():
    q = np.array([[0.3, -1.0, 0.6, 0.4, 0.0, -0.2],       # wrist singular (theta5 = 0)
                  [0.3, -1.0, 0.6, 0.4, np.pi, -0.2],     # wrist singular (theta5 = pi)
                  [0.3, -1.0, 0.6, 0.4, 0.7, -0.2],       # regular
                  [0.3, -1.0, 0.6, 0.4, 0.7, -0.2],       # made unreachable below
                  [0.3, -1.0, 0.6, 0.4, 0.7, -0.2]])      # made invalid below
    p, R = fk(ROBOT, q)
    p[3] += [4, 0, 0]
    R[4] *= 1.01
    current = q.copy()
    current[:2, 3] = 2.0    # the singular rows keep this theta4
    gold = ik(ROBOT, p, R, current)
    res = solve_float(ROBOT, p, R, current, GRAPH)
    assert status_names(res.status) == status_names(gold.status) == [
        "wrist_singular", "wrist_singular", "ok", "unreachable", "invalid"]
    assert np.allclose(res.q[:3], gold.q[:3], atol=1e-9, equal_nan=True)
    assert (res.q[:2, 3] == 2.0).all()
    assert pose_error(ROBOT, res.q[:3], p[:3], R[:3]).max() <= 1e-9
    assert np.isnan(res.q[3:]).all()


def test_shoulder_singular_keeps_current_theta1():
    q = np.array([[0.2, -1.2, 0.0, 0.5, 0.8, 0.1]])
    q[0, 2] = q[0, 1] - np.arcsin(ROBOT.l2 * np.cos(q[0, 1]) / ROBOT.l3)   # pw on the axis
    p, R = fk(ROBOT, q)
    current = q.copy()
    current[0, 0] = -1.1
    res = solve_float(ROBOT, p, R, current, GRAPH)
    gold = ik(ROBOT, p, R, current)
    assert status_names(res.status) == status_names(gold.status) == ["shoulder_singular"]
    assert res.q[0, 0] == pytest.approx(-1.1)
    assert pose_error(ROBOT, res.q, p, R)[0] <= 1e-6


def test_op_count_and_critical_path_are_reported():
    c = GRAPH.op_count()
    assert c["total"] == c["cordic"] + c["arith"] and c["cordic"] >= 10
    cycles, path = GRAPH.critical_path({"cordic": 20, "arith": 3})
    assert path[-1] in {n.name for n in GRAPH.nodes}
    # The bound is at least the longest chain of CORDIC ops the IK needs: theta1 or H1 -> theta3
    # or theta2 -> psi -> frame 3 -> |s5| -> theta5 contains at least 4 CORDIC passes.
    assert cycles >= 4 * 20


def test_builder_refuses_broken_graphs():
    g = GraphBuilder()
    g.input("a")
    g.arith(Op.ADD, "b", "a", "nope")
    with pytest.raises(ValueError, match="not defined"):
        g.build()
    g = GraphBuilder()
    g.input("a")
    g.arith(Op.NEG, "a", "a")
    with pytest.raises(ValueError, match="defined twice"):
        g.build()
