"""IK-Geo (PyPI ik-geo, Rust, subproblem decomposition) as a second independent judge of the
float golden model's eight branches (ikcordic.model.ikgeo): its FK first, then every exact
IK-Geo solution matched by one of our branches and each of ours by one of IK-Geo's, to
1e-9 rad (2 pi-wrapped), on random reachable regular poses; singular ones are counted."""

import dataclasses

import numpy as np
import pytest

from ikcordic.model import ikgeo
from ikcordic.model.fk import fk
from ikcordic.robot import Robot
from ikcordic.tools.accuracy import scaled_robot

try:
    import ik_geo  # noqa: F401
except ImportError as exc:   # a test dependency: missing, this fails instead of skipping
    pytest.fail(f"ik-geo is missing ({exc}): it is a test dependency, install it with "
                ".venv/bin/python -m pip install -e '.[test]' (make test does)", pytrace=False)

POSES = 400
# Every robot shipped in hdl/ikcordic/robots/, and two other geometries of the same family:
# the contract's half-size paper arm, and one with no tool offset and no base height
# (l1 = l4 = 0, upper arm shorter than the forearm).
ROBOTS = ikgeo.repo_robots() + [
    scaled_robot(Robot.load("paper"), 0.5),
    Robot(l1=0.0, l2=0.6, l3=1.1, l4=0.0, name="l1=l4=0")]


@pytest.mark.parametrize("robot", ROBOTS, ids=lambda r: r.name)
def test_ikgeo_fk_equals_ours(robot):
    rng = np.random.default_rng(5)
    q = rng.uniform(-2 * np.pi, 2 * np.pi, (500, 6))
    for kind in ikgeo.KINDS:
        assert ikgeo.fk_error(ikgeo.solver(robot, kind), robot, q) <= 1e-12, kind


@pytest.mark.parametrize("kind", ikgeo.KINDS)
@pytest.mark.parametrize("robot", ROBOTS, ids=lambda r: r.name)
def test_every_ikgeo_solution_is_one_of_our_branches(robot, kind, record_property):
    r = ikgeo.compare(robot, POSES, seed=11, kind=kind)
    record_property("ikgeo", r)
    print(r)
    assert r["regular"] >= 0.8 * POSES          # the singular bands are thin
    assert r["regular"] + r["singular"] == POSES
    # Regular poses: all eight solutions exact, each matched both ways.
    assert r["ik_geo_solutions"] == 8 * r["regular"], r
    assert r["least_squares"] == 0, r
    assert r["unmatched_ik_geo"] == 0 and r["unmatched_ours"] == 0, r
    assert r["worst_rad"] <= 1e-9, r
    # Singular poses are reported, not skipped: IK-Geo's solutions still round-trip.
    assert r["singular_worst_fk"] <= 1e-9, r


def test_the_comparison_catches_a_wrong_branch(monkeypatch):
    """A golden model with one joint of one branch off by 1e-6 rad must be caught."""
    real = ikgeo.ik_branches

    def mutated(*a, **k):
        br = real(*a, **k)
        br.wrist[2, 1] += 1e-6               # theta6 of arm configuration 1, sigma = +1
        return br
    monkeypatch.setattr(ikgeo, "ik_branches", mutated)
    r = ikgeo.compare(ROBOTS[0], 50, seed=3)
    assert r["unmatched_ik_geo"] > 0 and r["unmatched_ours"] > 0


def test_the_comparison_catches_wrong_offsets():
    """IK-Geo built from a different arm (l3 off by 1 mm) disagrees: the judge is not blind."""
    robot = ROBOTS[0]
    other = dataclasses.replace(robot, l3=robot.l3 + 1e-3)
    g = ikgeo.solver(other)
    q = np.random.default_rng(2).uniform(-np.pi, np.pi, (20, 6))
    assert ikgeo.fk_error(g, robot, q) > 1e-4
    exact, _ = ikgeo.solve(g, robot, *fk(robot, q))
    ours = ikgeo.ik_branches(robot, *fk(robot, q), q).q
    d = [np.abs(ikgeo.wrap_angle(s[:, None] - o[None])).max(2).min() for s, o in zip(exact, ours)
         if len(s)]
    assert min(d) > 1e-6


def test_not_a_spherical_wrist_is_refused(monkeypatch):
    robot = ROBOTS[0]
    dh = list(robot.dh)
    dh[4] = (0.05, dh[4][1], 0.0)           # a4 = 5 cm: axes 4, 5, 6 no longer meet
    monkeypatch.setattr(Robot, "dh", property(lambda self: tuple(dh)))
    with pytest.raises(ikgeo.IKGeoError, match="not a spherical wrist"):
        ikgeo.poe(robot)
    with pytest.raises(ikgeo.IKGeoError, match="decomposition"):
        ikgeo.solver(Robot.load("paper"), "gen_six_dof")


def test_cli_prints_the_figures(capsys):
    assert ikgeo.main(["--poses", "40"]) == 0
    out = capsys.readouterr().out
    assert "unmatched IK-Geo 0, ours 0" in out and "singular" in out
    assert ikgeo.main(["--poses", "0"]) == 2
