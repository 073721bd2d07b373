"""Robots that do not fit the format are refused, with what to change; the edge is sharp."""

import numpy as np
import pytest

from ikcordic.cores.fixed import Q3_12, Fixed
from ikcordic.emit import generate as gen
from ikcordic.ik.fit import FitError, bounds, check_fits
from ikcordic.ik.solvers import FixedSolver
from ikcordic.model.fk import fk
from ikcordic.robot import Robot
from ikcordic.tools.cli import main


def arm(l2, l3, l1=0.45, l4=0.18):
    return Robot(l1=l1, l2=l2, l3=l3, l4=l4, name="test")


def test_paper_robot_fits_q3_12():
    check_fits(Robot.load("paper"), Q3_12)


def test_edge_of_the_range():
    # H5/H6 reach (l2 + l3)^2 (checked with a 1 % + 16 LSB rounding margin): just inside and
    # just outside 8 in Q3.12.
    inside, outside = arm(1.40, 1.40), arm(1.42, 1.42)
    check_fits(inside, Q3_12)
    with pytest.raises(FitError, match=r"H5, H6.*needs 4 integer bits.*--frac 11 \(Q4\.11\)"):
        check_fits(outside, Q3_12)
    check_fits(outside, Fixed(16, 11))      # the suggested format works


def test_bounds_hold_on_reachable_poses_of_the_fixed_model():
    """The declared bounds are not violated by any value of the bit-exact model (sampled)."""
    robot = Robot.load("paper")
    solver = FixedSolver(robot)
    rng = np.random.default_rng(4)
    q = rng.uniform(-np.pi, np.pi, (20000, 6))
    p, R = fk(robot, q)
    res = solver.solve(p, R, q)
    b = bounds(robot)
    lsb = Q3_12.lsb
    for name in ("pwx", "pwy", "l1_minus_pwz"):
        assert np.abs(res.values[name] * lsb).max() <= b["wrist centre (pwx, pwy, pwz)"] + 16 * lsb
    for name in ("H5", "H6", "minus_H3_H4", "H3_g"):
        assert np.abs(res.values[name] * lsb).max() <= b["H5, H6 (<= (l2 + l3)^2)"] + 16 * lsb
    assert np.abs(res.values["H1"] * lsb).max() <= b["H1 = 2 l2 l3 s3"] + 16 * lsb


def test_generate_and_ik_refuse_a_robot_that_does_not_fit(tmp_path, capsys):
    f = tmp_path / "big.toml"
    f.write_text("[links]\nl1 = 0.5\nl2 = 1.6\nl3 = 1.5\nl4 = 0.2\n")
    out = tmp_path / "out"
    assert gen.run(_args(out, robot=str(f))) == 2
    err = capsys.readouterr().err
    assert "does not fit Q3.12" in err and "--frac 11" in err
    assert not out.exists()
    poses = tmp_path / "p.csv"
    main(["circle", "-o", str(poses), "--points", "2"])
    assert main(["ik", "--model", "fixed", "--robot", str(f), str(poses)]) == 2
    assert "does not fit" in capsys.readouterr().err
    # With the suggested format it is accepted.
    assert main(["ik", "--model", "fixed", "--robot", str(f), "--frac", "11", "-q",
                 "-o", str(tmp_path / "j.csv"), str(poses)]) == 0


def _args(out, robot):
    import argparse
    parser = argparse.ArgumentParser()
    gen.add_arguments(parser)
    return parser.parse_args(["-o", str(out), "--robot", robot, "--no-synth"])
