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
