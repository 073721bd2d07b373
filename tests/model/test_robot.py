import numpy as np
import pytest

from ikcordic.robot import Robot, RobotError


def test_builtin_paper_robot():
    r = Robot.load("paper")
    assert (r.l1, r.l2, r.l3, r.l4) == (0.45, 1.00, 0.90, 0.18)
    assert r.limits is None and r.name == "paper"
    assert r.dh[2][0] == -r.l2 and r.dh[3][2] == r.l3 and r.dh[5][2] == r.l4


def test_robot_file_with_limits(tmp_path):
    f = tmp_path / "arm.toml"
    f.write_text('name = "arm"\n[links]\nl1 = 0.3\nl2 = 0.8\nl3 = 0.7\nl4 = 0.1\n'
                 "[limits]\nq2 = [-3.0, 0.5]\n")
    r = Robot.load(f)
    assert r.name == "arm" and r.l3 == 0.7
    assert r.limits[1].tolist() == [-3.0, 0.5]
    assert np.isinf(r.limits[0]).all()


@pytest.mark.parametrize("text, fragment", [
    ("[links]\nl1=1\nl2=1\nl3=1\n", "missing ['l4']"),
    ("[links]\nl1=1\nl2=1\nl3=1\nl4=1\nl5=2\n", "unknown ['l5']"),
    ("[links]\nl1=1\nl2=0\nl3=1\nl4=1\n", "positive"),
    ("[links]\nl1=1\nl2=1\nl3=1\nl4=-1\n", "l4"),
    ('[links]\nl1=1\nl2="a"\nl3=1\nl4=1\n', "l2"),
    ("[links]\nl1=1\nl2=1\nl3=1\nl4=1\n[limits]\nq7=[0,1]\n", "q7"),
    ("[links]\nl1=1\nl2=1\nl3=1\nl4=1\n[limits]\nq1=[1,0]\n", "lo < hi"),
    ("[links]\nl1=1\nl2=1\nl3=1\nl4=1\n[limits]\nq1=[0]\n", "limits.q1"),
    ("[links]\nl1=1\nl2=1\nl3=1\nl4=1\n[limits]\nq1=[0, nan]\n", "limits.q1"),
    ("links = 3\n", "[links]"),
    ("[link]\nl1=1\n", "unknown key"),
    ("[links\n", "not valid TOML"),
])
def test_bad_robot_files_name_the_file_and_field(tmp_path, text, fragment):
    f = tmp_path / "bad.toml"
    f.write_text(text)
    with pytest.raises(RobotError) as e:
        Robot.load(f)
    assert str(f) in str(e.value) and fragment in str(e.value)


def test_checksum_changes_with_the_links():
    a = Robot.load("paper")
    b = Robot(l1=a.l1, l2=a.l2, l3=a.l3 + 1e-6, l4=a.l4)
    assert a.constants_checksum() != b.constants_checksum()
