"""`ikcordic ik --model rtl` gives byte-identical output to `--model fixed`, for any input."""

import numpy as np
import pytest

from ikcordic.model.circle import circle_poses
from ikcordic.model.fk import JOINT_COLUMNS, POSE_COLUMNS, fk, pose_to_vector
from ikcordic.robot import Robot
from ikcordic.tools.cli import main

from . import harness

ROBOT = Robot.load("paper")


def mixed_poses(path, rng):
    """Circle points, random poses, and every status: singular, unreachable, invalid."""
    p, R, q0 = circle_poses(ROBOT, points=16)
    q = rng.uniform(-np.pi, np.pi, (10, 6))
    q[0, 4] = 0.0                                   # wrist singular
    pr, Rr = fk(ROBOT, q)
    pr[1] *= 2.0                                    # unreachable
    Rr[2] *= 1.001                                  # not orthonormal: never sent
    pr[3, 2] = np.nan                               # invalid
    pr[4, 0] = 8.5                                  # does not fit Q3.12
    rows = np.concatenate([pose_to_vector(p[:8], R[:8]), pose_to_vector(pr, Rr),
                           pose_to_vector(p[8:], R[8:])])
    cur = np.concatenate([np.repeat(q0[None], 8, 0), q + 0.03, np.repeat(q0[None], 8, 0)])
    cur[5, 0] = 4.0                                 # current joint outside (-pi, pi]
    with open(path, "w") as f:
        f.write(",".join(POSE_COLUMNS + JOINT_COLUMNS + ("tag",)) + "\n")
        for i, (r, c) in enumerate(zip(rows, cur)):
            f.write(",".join(repr(float(x)) for x in list(r) + list(c)) + f",t{i}\n")
    return len(rows)


@pytest.mark.parametrize("follow", [False, True], ids=["rows", "follow"])
@pytest.mark.parametrize("sim", harness.SIMULATORS)
def test_rtl_output_is_byte_identical_to_fixed(tmp_path, sim, follow, monkeypatch):
    monkeypatch.setenv("IKCORDIC_CACHE", str(harness.BUILD_ROOT / "cli-cache"))
    n = mixed_poses(tmp_path / "in.csv", np.random.default_rng(5))
    flags = ["--follow"] if follow else []
    assert main(["ik", "--model", "fixed", "-q", *flags, "-o", str(tmp_path / "fixed.csv"),
                 str(tmp_path / "in.csv")]) == 0
    assert main(["ik", "--model", "rtl", "--sim", sim, "-q", *flags,
                 "-o", str(tmp_path / "rtl.csv"), str(tmp_path / "in.csv")]) == 0
    fixed = (tmp_path / "fixed.csv").read_bytes()
    assert (tmp_path / "rtl.csv").read_bytes() == fixed
    text = fixed.decode()
    # (following, the singular row is approached from another branch)
    for status in ("ok", "unreachable", "invalid") + (() if follow else ("wrist_singular",)):
        assert f",{status}\n" in text, status
    assert text.count("\n") == n + 1


@pytest.mark.parametrize("sim", harness.SIMULATORS)
@pytest.mark.parametrize("bus", ["axil", "wb"])
def test_rtl_over_a_wrapper_is_byte_identical_to_fixed(tmp_path, bus, sim, monkeypatch):
    """--bus axil / wb: the same poses through the AXI4-Lite or Wishbone wrapper, driven by
    cocotbext-axi / cocotbext-wishbone, give the same bytes as the bit-exact model."""
    monkeypatch.setenv("IKCORDIC_CACHE", str(harness.BUILD_ROOT / "cli-cache"))
    mixed_poses(tmp_path / "in.csv", np.random.default_rng(5))
    assert main(["ik", "--model", "fixed", "-q", "-o", str(tmp_path / "fixed.csv"),
                 str(tmp_path / "in.csv")]) == 0
    assert main(["ik", "--model", "rtl", "--sim", sim, "--bus", bus, "-q",
                 "-o", str(tmp_path / "rtl.csv"), str(tmp_path / "in.csv")]) == 0
    assert (tmp_path / "rtl.csv").read_bytes() == (tmp_path / "fixed.csv").read_bytes()


def test_rtl_with_the_check_is_byte_identical_to_fixed(tmp_path, monkeypatch):
    """``ik --check``: the co-processor built with the self-check, its host waiting for
    CHECKED and reading VALUE_FK_E_* (the residuals) for each row, gives the bit-exact
    model's bytes (residual columns included) over every status (Icarus)."""
    monkeypatch.setenv("IKCORDIC_CACHE", str(harness.BUILD_ROOT / "cli-cache"))
    mixed_poses(tmp_path / "in.csv", np.random.default_rng(5))
    assert main(["ik", "--model", "fixed", "--check", "-q", "-o", str(tmp_path / "fixed.csv"),
                 str(tmp_path / "in.csv")]) == 0
    assert main(["ik", "--model", "rtl", "--check", "--sim", "icarus", "-q",
                 "-o", str(tmp_path / "rtl.csv"), str(tmp_path / "in.csv")]) == 0
    fixed = (tmp_path / "fixed.csv").read_bytes()
    assert (tmp_path / "rtl.csv").read_bytes() == fixed
    header = fixed.decode().splitlines()[0]
    assert header.endswith(",fk_e_r,fk_e_y,fk_e_z,fk_e_n1,fk_e_n2,fk_e_n3,fk_e_a1,fk_e_a2,fk_e_a3")


def test_missing_simulator_is_a_clear_error(tmp_path, monkeypatch, capsys):
    mixed_poses(tmp_path / "in.csv", np.random.default_rng(1))
    monkeypatch.setenv("PATH", str(tmp_path))     # no iverilog on PATH
    out = tmp_path / "out.csv"
    assert main(["ik", "--model", "rtl", "--sim", "icarus", "-o", str(out),
                 str(tmp_path / "in.csv")]) == 2
    err = capsys.readouterr().err
    assert "icarus" in err and "iverilog" in err and not out.exists()


def test_a_simulator_that_fails_to_build_names_itself_and_its_log(tmp_path, monkeypatch, capsys):
    import ikcordic.emit.generate as generate

    monkeypatch.setenv("IKCORDIC_CACHE", str(tmp_path / "cache"))
    monkeypatch.setattr(generate, "verilog_text",
                        lambda *a, **k: "module ikcordic_top(input clk); syntax error here\n")
    mixed_poses(tmp_path / "in.csv", np.random.default_rng(2))
    out = tmp_path / "out.csv"
    assert main(["ik", "--model", "rtl", "--sim", "icarus", "-o", str(out),
                 str(tmp_path / "in.csv")]) == 2
    err = capsys.readouterr().err
    assert "icarus" in err and "build.log" in err and not out.exists()
    assert "Traceback" not in err


LIMITED = """name = "limited"
[links]
l1 = 0.45
l2 = 1.00
l3 = 0.90
l4 = 0.18
[limits]
q2 = [-2.5, 1.0]
q5 = [-2.0, 2.0]
"""


@pytest.mark.parametrize("sim", ["verilator", "ghdl"])
def test_all_branches_with_joint_limits_rtl_equals_fixed(tmp_path, sim, monkeypatch):
    """``ik --all`` on a robot with joint limits (compiled into the design): every branch's
    joints, status and the chosen one from SOL_B*, SOL_VALID, SOL_SINGULAR, SOL_CHOSEN give
    the bit-exact model's bytes; one pose has no branch inside the limits."""
    monkeypatch.setenv("IKCORDIC_CACHE", str(harness.BUILD_ROOT / "cli-cache"))
    (tmp_path / "limited.toml").write_text(LIMITED)
    robot = Robot.from_toml(LIMITED)
    rng = np.random.default_rng(9)
    q = rng.uniform(-np.pi, np.pi, (10, 6))
    q[0, 4] = 0.0                                   # wrist singular
    q[1] = [0.3, 2.8, 2.9, 0.1, 2.5, 0.2]           # q2 = 2.8 outside, and so are the others
    p, R = fk(robot, q)
    cur = rng.uniform(-np.pi, np.pi, q.shape)       # anywhere, not near the answer
    with open(tmp_path / "in.csv", "w") as f:
        f.write(",".join(POSE_COLUMNS + JOINT_COLUMNS) + "\n")
        for r, c in zip(pose_to_vector(p, R), cur):
            f.write(",".join(repr(float(x)) for x in list(r) + list(c)) + "\n")
    common = ["ik", "--all", "--robot", str(tmp_path / "limited.toml"), "-q"]
    assert main([*common, "--model", "fixed", "-o", str(tmp_path / "fixed.csv"),
                 str(tmp_path / "in.csv")]) == 0
    assert main([*common, "--model", "rtl", "--sim", sim, "-o", str(tmp_path / "rtl.csv"),
                 str(tmp_path / "in.csv")]) == 0
    text = (tmp_path / "fixed.csv").read_text()
    assert (tmp_path / "rtl.csv").read_text() == text
    assert text.count("\n") == 8 * len(q) + 1
    for status in (",ok,", ",out_of_limits,", ",wrist_singular,"):
        assert status in text, status
