"""pytest entry point: the co-processor's end-to-end cocotb tests on every simulator."""

import pytest

from . import harness

# Poses per run (each is a full bus transaction sequence plus the computation).
VECTORS = {"icarus": 40, "verilator": 200, "ghdl": 16}


@pytest.mark.parametrize("sim", harness.SIMULATORS)
def test_top(sim):
    harness.run_cocotb("ikcordic_top", sim, harness.CONFIGS["default"], "cocotb_top",
                       vectors=VECTORS.get(sim, 40))


def test_top_with_two_arith_units_on_verilator():
    """The co-processor with a second arithmetic core (``cores.units.units(arith=2)``, one more
    entry in the execution-unit table): every register bit-exact with the model, CYCLES its
    own schedule's."""
    harness.run_cocotb("ikcordic_top", "verilator", harness.CONFIGS["default"], "cocotb_top",
                       vectors=60, unit_counts={"arith": 2})


def test_top_with_the_check_on_verilator():
    """The co-processor with the self-check (``describe(..., check=True)``): the same poses,
    every register bit-exact with the model after the check, STATUS with CHECKED where the
    joints were written (sim/cocotb_check.py tests the check's own rules)."""
    harness.run_cocotb("ikcordic_top", "verilator", harness.CONFIGS["default"], "cocotb_top",
                       vectors=24, check=True, testcase="top_random_poses")


def test_top_18_bit_on_icarus():
    """The documented 18-bit configuration (default_config(18): Q3.14, 20 iterations, 5 guard
    bits; one MULT18X18 operand width) builds and is bit-exact too."""
    cfg = harness.CONFIGS["w18"]
    assert (cfg.width, cfg.frac, cfg.iterations, cfg.guard_bits) == (18, 14, 20, 5)
    harness.run_cocotb("ikcordic_top", "icarus", cfg, "cocotb_top", vectors=24)


# The paper robot's extremes (computed at collection: one IKCoprocessor per width tried).
TOP_EXTREMES = harness.top_extremes("paper")


@pytest.mark.parametrize("cfg_name", list(TOP_EXTREMES))
def test_top_extremes(cfg_name):
    """The paper robot's co-processor at the edges of what it accepts (harness.top_extremes:
    the narrowest width whose format its IK values fit, at the minimum fraction bits,
    iterations and guard bits; and 28-bit Q3.24): every register bit-exact with the model,
    on one fast simulator."""
    harness.run_cocotb("ikcordic_top", harness.EXTREMES_SIM, TOP_EXTREMES[cfg_name],
                       "cocotb_top", vectors=24)


def test_pose_check_tolerance():
    """The graph's pose check (bit-exact model, which the co-processor matches): no rotation
    rounded to Q3.12 is refused; every rotation with one entry off by >= 13 LSB
    (sqrt(3) (tolerance + 3 LSB of rounding)) and every reflection is, unless a core's err
    stopped the computation first (then it is unreachable or an error, never solved)."""
    import numpy as np

    from ikcordic.ik.solvers import ORTHO_TOL_LSB, FixedSolver
    from ikcordic.model.fk import fk
    from ikcordic.model.float_ik import Status
    from ikcordic.robot import Robot
    robot = Robot.load("paper")
    solver = FixedSolver(robot)
    lsb = solver.cfg.fmt.lsb
    rng = np.random.default_rng(3)
    n = 20000
    q = rng.uniform(-np.pi, np.pi, (n, 6))
    p, R = fk(robot, q)
    ok = solver.solve(p, R, q)
    assert not (ok.status & Status.INVALID).any()
    assert max(int(np.abs(ok.values[k]).max()) for k in
               ("chk_nn", "chk_oo", "chk_no", "chk_ax", "chk_ay", "chk_az")) < ORTHO_TOL_LSB
    bad = R.copy()
    i, j = rng.integers(0, 3, n), rng.integers(0, 3, n)
    bad[np.arange(n), i, j] += rng.choice([-1, 1], n) * rng.uniform(13, 200, n) * lsb
    refl = R.copy()
    refl[:, :, 2] *= -1
    for Rb in (bad, refl):
        st = solver.solve(p, Rb, q).status
        assert ((st & (Status.INVALID | Status.UNREACHABLE | Status.ERROR)) != 0).all()
        assert (st & Status.INVALID).mean() > 0.8
