"""Interval analysis of the IK graph: sound on sampled poses, refuses at the edge, names the node."""

import json

import numpy as np
import pytest

from ikcordic.cores.fixed import Q3_12, CoreConfig, Fixed
from ikcordic.ik.equations import build_ik_graph
from ikcordic.ik.ranges import RangeError, analyse, check_ranges, ranges_json
from ikcordic.ik.solvers import FixedSolver
from ikcordic.model.fk import fk
from ikcordic.robot import Robot

ROBOT = Robot.load("paper")


def scaled(s):
    return Robot(l1=0.45, l2=1.0 * s, l3=0.9 * s, l4=0.18, name=f"x{s}")


def test_every_value_of_the_bit_exact_model_stays_in_its_range():
    """Sampled check of soundness: 20 000 reachable poses (with their current joints) through
    the bit-exact model; no value leaves its analysed range by more than rounding."""
    solver = FixedSolver(ROBOT)
    ranges = analyse(solver.graph, ROBOT)
    rng = np.random.default_rng(12)
    q = rng.uniform(-np.pi, np.pi, (20000, 6))
    p, R = fk(ROBOT, q)
    res = solver.solve(p, R, q + rng.uniform(-0.1, 0.1, q.shape))
    lsb = Q3_12.lsb
    checked = 0
    for name, r in ranges.items():
        v = res.values[name] * lsb
        assert v.min() >= r["lo"] - 8 * lsb and v.max() <= r["hi"] + 8 * lsb, (name, r)
        checked += 1
    assert checked > 80


def test_refusal_at_the_edge_names_the_node():
    check_ranges(build_ik_graph(scaled(1.48)), scaled(1.48), Q3_12)      # just fits
    with pytest.raises(RangeError, match=r"H5 \(node H5\) reaches .* needs 4 integer bits"):
        check_ranges(build_ik_graph(scaled(1.50)), scaled(1.50), Q3_12)
    check_ranges(build_ik_graph(scaled(1.50)), scaled(1.50), Fixed(16, 11))  # one more bit


def test_ranges_json_reports_bits_per_value():
    res = check_ranges(build_ik_graph(ROBOT), ROBOT, Q3_12)
    doc = json.loads(ranges_json(res, Q3_12))
    assert doc["format"] == "Q3.12"
    h6 = doc["values"]["H6"]
    assert h6["int_bits"] <= 3 and h6["fits"] and h6["hi"] <= (ROBOT.l2 + ROBOT.l3) ** 2 + 1e-12
    assert all(v["fits"] or v["on_err"] != "fail" for v in doc["values"].values())


def test_the_co_processor_refuses_a_robot_that_can_overflow():
    from ikcordic.coproc.top import IKCoprocessor
    from ikcordic.ik.fit import FitError
    with pytest.raises((RangeError, FitError)):
        IKCoprocessor(scaled(1.5), CoreConfig())
