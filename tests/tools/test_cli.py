"""The ikcordic command line: round trips through files and stdin, and every bad-input case."""

import csv
import io
import subprocess
import sys

import numpy as np
import pytest

from ikcordic.model.fk import JOINT_COLUMNS, POSE_COLUMNS, fk
from ikcordic.model.float_ik import wrap_angle
from ikcordic.robot import Robot
from ikcordic.tools.cli import main

ROBOT = Robot.load("paper")


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def write_csv(path, header, rows):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(header)
        w.writerows(rows)
    return str(path)


def joints_file(tmp_path, q, extra=None):
    header = list(JOINT_COLUMNS) + (["tag"] if extra else [])
    rows = [[repr(float(x)) for x in r] + ([extra[i]] if extra else []) for i, r in enumerate(q)]
    return write_csv(tmp_path / "joints.csv", header, rows)


def test_fk_then_ik_round_trip_through_files(tmp_path):
    rng = np.random.default_rng(11)
    q = rng.uniform(-3, 3, (50, 6))
    q[:, 4] = np.clip(q[:, 4], 0.2, 2.9)   # away from the wrist singularity
    src = joints_file(tmp_path, q, extra=[f"row{i}" for i in range(50)])
    poses = tmp_path / "poses.csv"
    assert main(["fk", "-o", str(poses), src]) == 0
    out = tmp_path / "ik.csv"
    assert main(["ik", "-o", str(out), str(poses)]) == 0
    rows = read_csv(out)
    assert [r["tag"] for r in rows] == [f"row{i}" for i in range(50)]   # passed through
    assert all(r["status"] == "ok" for r in rows)
    q_out = np.array([[float(r[c]) for c in JOINT_COLUMNS] for r in rows])
    # Current joints = the joints we started from, so IK gives them back.
    assert np.abs(wrap_angle(q_out - q)).max() < 1e-9
    p, R = fk(ROBOT, q_out)
    pose_in = np.array([[float(r[c]) for c in POSE_COLUMNS] for r in rows])
    assert np.abs(p - pose_in[:, :3]).max() < 1e-9


def test_stdin_stdout_and_status_rows(monkeypatch, capsys):
    q = np.array([[0.1, -1.0, 0.5, 0.3, 0.9, 0.2]])
    p, R = fk(ROBOT, q)
    good = list(p[0]) + list(R[0].T.ravel())
    far = list(p[0] + [5, 0, 0]) + list(R[0].T.ravel())
    lines = [",".join(POSE_COLUMNS)] + [",".join(repr(float(x)) for x in r) for r in (good, far)]
    text = "\n".join(lines)
    monkeypatch.setattr(sys, "stdin", io.StringIO(text + "\n"))
    assert main(["ik", "-"]) == 0
    rows = list(csv.DictReader(io.StringIO(capsys.readouterr().out)))
    assert [r["status"] for r in rows] == ["ok", "unreachable"]
    assert all(rows[1][c] == "" for c in JOINT_COLUMNS)      # no joints for no solution


def test_circle_then_follow(tmp_path):
    poses = tmp_path / "circle.csv"
    assert main(["circle", "-o", str(poses), "--points", "40"]) == 0
    rows = read_csv(poses)
    assert len(rows) == 40 and rows[0]["q2"] != "" and rows[1]["q2"] == ""
    out = tmp_path / "joints.csv"
    assert main(["ik", "--follow", "-o", str(out), str(poses)]) == 0
    q = np.array([[float(r[c]) for c in JOINT_COLUMNS] for r in read_csv(out)])
    assert np.degrees(q[0, 1]) == pytest.approx(-131.30)
    # 40 points: the wrist swings up to ~0.8 rad per step near theta5 = -180 deg; a wrist
    # flip would be pi.
    assert np.abs(wrap_angle(np.diff(q, axis=0))).max() < 1.0


def test_model_choices():
    with pytest.raises(SystemExit):
        main(["ik", "--model", "bogus", "x.csv"])


def test_fixed_model_through_the_cli(tmp_path):
    poses = tmp_path / "circle.csv"
    main(["circle", "-o", str(poses), "--points", "20"])
    out = tmp_path / "fixed.csv"
    assert main(["ik", "--model", "fixed", "--follow", "-q", "-o", str(out), str(poses)]) == 0
    rows = read_csv(out)
    assert all(r["status"] == "ok" for r in rows)
    q = np.array([[float(r[c]) for c in JOINT_COLUMNS] for r in rows])
    assert np.all(q * 4096 == np.round(q * 4096))          # Q3.12 codes
    p, _ = fk(ROBOT, q)
    want = np.array([[float(r[c]) for c in ("px", "py", "pz")] for r in rows])
    assert np.linalg.norm(p - want, axis=1).max() < 1e-3   # within a millimetre


def test_check_residuals_are_the_self_checks_and_judged_by_the_float_model(tmp_path):
    """``ik --model fixed --check``: the residual columns are what the co-processor with the
    check computes (the two-pass bit-exact model's second computation, FixedSolver(check=True):
    another path to the same numbers), the float model's residuals of the same joints are
    within a few LSB of them, and all are inside their bounds."""
    from ikcordic.ik.fkcheck import FkChecker, fk_bounds
    from ikcordic.ik.solvers import FixedSolver
    from ikcordic.tools.cli import RESIDUAL_COLUMNS
    poses = tmp_path / "circle.csv"
    main(["circle", "-o", str(poses), "--points", "40"])
    out = tmp_path / "checked.csv"
    assert main(["ik", "--model", "fixed", "--check", "-q", "-o", str(out), str(poses)]) == 0
    rows = read_csv(out)
    assert all(r["status"] == "ok" for r in rows)
    got = np.array([[float(r[c]) for c in RESIDUAL_COLUMNS] for r in rows])
    pose = np.array([[float(r[c]) for c in POSE_COLUMNS] for r in rows])
    from ikcordic.model.fk import vector_to_pose
    p, R = vector_to_pose(pose)
    solver = FixedSolver(ROBOT, check=True)
    res = solver.solve(p, R, np.zeros((len(rows), 6)))
    lsb = solver.cfg.fmt.lsb
    two_pass = np.stack([res.values[k] for k in RESIDUAL_COLUMNS], 1) * lsb
    assert np.array_equal(got, two_pass)
    q = np.array([[float(r[c]) for c in JOINT_COLUMNS] for r in rows])
    judge = FkChecker(ROBOT).float(p, R, q)
    fl = np.stack([judge[k] for k in RESIDUAL_COLUMNS], 1)
    assert np.abs(got - fl).max() <= 12 * lsb, np.abs(got - fl).max() / lsb
    b = fk_bounds(ROBOT)
    assert np.abs(got[:, :3]).max() < b.position * lsb
    assert np.abs(got[:, 3:]).max() < b.direction * lsb
    assert np.abs(got).max() > 0                     # the columns are not blank zeros


def test_check_marks_joints_off_the_pose(tmp_path):
    """Joints whose forward kinematics is off the pose by more than the bound (a joint 2^9
    LSB off, as a fault would leave it): status fk_residual and no joints, the residuals
    shown; the rows without joints have no residuals."""
    from ikcordic.tools.cli import _checked, build_parser
    from ikcordic.ik.solvers import FixedSolver
    from ikcordic.model.float_ik import FAILED, Status
    args = build_parser().parse_args(["ik", "--model", "fixed", "--check", "x.csv"])
    rng = np.random.default_rng(4)
    q0 = rng.uniform(-2.5, 2.5, (6, 6))
    q0[:, 4] = np.clip(q0[:, 4], 0.4, 2.5)          # away from the wrist singularity
    p, R = fk(ROBOT, q0)
    p[5] *= 3.0                                      # out of reach: no joints
    cur = q0 + 0.01
    res = FixedSolver(ROBOT).solve(p, R, cur)
    q, status = res.q, res.status
    assert not (status[:5] & FAILED).any() and status[5] == Status.UNREACHABLE
    wrong = q.copy()
    wrong[2, 0] += 512 * 2.0 ** -12
    resid, q_out, st_out = _checked(ROBOT, args, None, p, R, cur, wrong, status)
    assert st_out[2] & int(Status.FK_RESIDUAL) and np.isnan(q_out[2]).all()
    assert np.isfinite(resid[2]).all() and np.abs(resid[2, :3]).max() > 0.05
    others = [0, 1, 3, 4]
    assert not (st_out[others] & int(Status.FK_RESIDUAL)).any()
    assert np.array_equal(q_out[others], q[others])
    assert np.isnan(resid[5]).all() and np.isnan(q_out[5]).all()


def test_bad_core_configuration_is_refused(tmp_path, capsys):
    poses = tmp_path / "circle.csv"
    main(["circle", "-o", str(poses), "--points", "3"])
    out = tmp_path / "x.csv"
    assert main(["ik", "--model", "fixed", "--frac", "15", "-o", str(out), str(poses)]) == 2
    assert "--frac" in capsys.readouterr().err and not out.exists()


POSE_HEADER = ",".join(POSE_COLUMNS)
GOOD = ",".join(["1.0", "0.0", "0.0", "1", "0", "0", "0", "1", "0", "0", "0", "1"])

BAD_INPUTS = {
    "missing_column": ("px,py,pz\n1,2,3\n", "column 'nx'"),
    "non_numeric": (f"{POSE_HEADER}\n{GOOD}\n{GOOD.replace('0.0', 'abc', 1)}\n",
                    "row 3, column 'py'"),
    "empty_cell": (f"{POSE_HEADER}\n{GOOD.replace('1.0', '', 1)}\n", "row 2, column 'px'"),
    "ragged_row": (f"{POSE_HEADER}\n{GOOD}\n{GOOD},7\n", "row 3"),
    "short_row": (f"{POSE_HEADER}\n{GOOD.rsplit(',', 1)[0]}\n", "row 2"),
    "empty_file": ("", "empty file"),
    "duplicate_column": (f"{POSE_HEADER},px\n{GOOD},1\n", "column 'px'"),
    "partial_joints": (f"{POSE_HEADER},q1,q2\n{GOOD},0,0\n", "column 'q3'"),
    "partial_joint_row": (f"{POSE_HEADER},{','.join(JOINT_COLUMNS)}\n{GOOD},0,0,,0,0,0\n",
                          "row 2, column 'q3'"),
    "nan_joint": (f"{POSE_HEADER},{','.join(JOINT_COLUMNS)}\n{GOOD},0,nan,0,0,0,0\n",
                  "row 2, column 'q2'"),
    "bad_quote": (f'{POSE_HEADER}\n"1.0,0\n', "not valid CSV"),
}


@pytest.mark.parametrize("case", sorted(BAD_INPUTS))
def test_bad_input_exits_2_names_the_place_and_writes_nothing(tmp_path, capsys, case):
    text, where = BAD_INPUTS[case]
    src = tmp_path / "in.csv"
    src.write_text(text)
    out = tmp_path / "out.csv"
    assert main(["ik", "-o", str(out), str(src)]) == 2
    err = capsys.readouterr().err
    assert str(src) in err and where in err, err
    assert not out.exists()
    assert list(tmp_path.iterdir()) == [src]     # no temporary file left behind either


def test_fk_bad_input(tmp_path, capsys):
    src = write_csv(tmp_path / "j.csv", JOINT_COLUMNS, [["0", "0", "x", "0", "0", "0"]])
    out = tmp_path / "out.csv"
    assert main(["fk", "-o", str(out), src]) == 2
    assert "row 2, column 'q3'" in capsys.readouterr().err and not out.exists()
    src = write_csv(tmp_path / "j.csv", JOINT_COLUMNS, [["0", "0", "inf", "0", "0", "0"]])
    assert main(["fk", "-o", str(out), src]) == 2
    assert "not a finite number" in capsys.readouterr().err and not out.exists()


def test_missing_file_and_bad_robot(tmp_path, capsys):
    assert main(["ik", str(tmp_path / "nope.csv")]) == 2
    assert "no such file" in capsys.readouterr().err
    robot = tmp_path / "arm.toml"
    robot.write_text("[links]\nl1 = 0.4\nl2 = 1.0\nl3 = 0.9\n")
    src = write_csv(tmp_path / "j.csv", JOINT_COLUMNS, [["0"] * 6])
    assert main(["fk", "--robot", str(robot), src]) == 2
    err = capsys.readouterr().err
    assert str(robot) in err and "l4" in err
    assert main(["fk", "--robot", "nosuchrobot", src]) == 2
    assert "built-in robots: paper" in capsys.readouterr().err


def test_output_into_missing_directory_is_an_error(tmp_path, capsys):
    src = write_csv(tmp_path / "j.csv", JOINT_COLUMNS, [["0"] * 6])
    assert main(["fk", "-o", str(tmp_path / "no" / "such" / "dir.csv"), src]) == 2
    assert "error" in capsys.readouterr().err


def test_bad_circle_parameters(capsys):
    assert main(["circle", "--points", "0"]) == 2
    assert "points" in capsys.readouterr().err
    assert main(["circle", "--radius", "-1"]) == 2
    assert "radius" in capsys.readouterr().err


def test_python_dash_m_entry_point(tmp_path):
    src = write_csv(tmp_path / "j.csv", JOINT_COLUMNS, [["0", "-1", "0.5", "0", "1", "0"]])
    r = subprocess.run([sys.executable, "-m", "ikcordic", "fk", src], capture_output=True,
                       text=True, check=True)
    rows = list(csv.DictReader(io.StringIO(r.stdout)))
    assert set(POSE_COLUMNS) <= set(rows[0]) and float(rows[0]["az"]) != 0
