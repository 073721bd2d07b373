"""No traceback anywhere: every option of ``ik``, ``fk``, ``circle`` and ``generate`` refused
cleanly at 0, negative values, one past each accepted edge and absurdly large values.

A refusal is: exit status 2 (from ``main``'s return or argparse's SystemExit), a message on
stderr that names the option (argparse's also comes with a usage line), no traceback, no
exception escaping, and nothing written (no output file or directory, no temporary left
in ``tmp_path``). The edges come from :data:`ikcordic.contract.SPACE` and the circle's limits
from :mod:`ikcordic.model.circle`, so the tests follow the documented limits. The accepted
edges are run too (the bit-exact model only: no simulator, no synthesis).
"""

import math

import pytest

from ikcordic.contract import SPACE, accepted, default_config, max_iterations
from ikcordic.emit import generate as gen
from ikcordic.model import circle
from ikcordic.robot import Robot
from ikcordic.rtlsim import run as rtl_run
from ikcordic.rtlsim import solver as rtl_solver
from ikcordic.tools import cli
from ikcordic.tools.cli import main

# A numpy overflow or invalid-value warning is a crash that was not noticed.
pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")

HUGE = str(10 ** 12)
D = default_config()                     # the default width's configuration
W = D.width
MAX_ITER = max_iterations(D.width, D.frac, D.guard_bits)
MAX_JOBS = 2 * len(gen.CORES)
PAPER = Robot.load("paper")
MAX_RADIUS = circle.max_radius(PAPER)
QUOTED_MAX_RADIUS = circle.max_radius(PAPER, digits=3)    # the limit the messages quote
assert 0 < QUOTED_MAX_RADIUS <= MAX_RADIUS

#: option -> values that must be refused (at the default width for frac/iterations)
CONFIG_REFUSALS = {
    "--width": ["0", "-1", str(SPACE.min_width - 1), str(SPACE.max_width + 1), HUGE],
    "--frac": ["0", "-1", str(SPACE.min_frac - 1), str(W - 1 - SPACE.min_int_bits + 1), HUGE],
    "--iterations": ["0", "-1", str(W + SPACE.extra_iterations - 1), str(MAX_ITER + 1), HUGE],
    "--guard-bits": ["0", "-1", str(SPACE.min_guard_bits - 1), str(SPACE.max_guard_bits + 1),
                     HUGE],
}
CONFIG_CASES = [(opt, v) for opt, vals in CONFIG_REFUSALS.items() for v in vals]
# Not whole numbers at all: argparse's refusal.
CONFIG_CASES += [(opt, v) for opt in CONFIG_REFUSALS for v in ("1.5", "nan", "1e3", "x")]
# One past an edge at the widest word, where the edges differ from the default width's.
WIDE = [("--width", str(SPACE.max_width), "--frac", str(SPACE.max_width - 2)),
        ("--width", str(SPACE.max_width), "--iterations", str(SPACE.max_width)),
        ("--width", str(SPACE.max_width), "--iterations",
         str(max_iterations(SPACE.max_width, SPACE.max_width - 4, D.guard_bits) + 1))]


def config_argv(opt, value):
    return [f"{opt}={value}"]      # "=": negative values are values, not options


@pytest.fixture
def circle_csv(tmp_path):
    src = tmp_path / "poses.csv"
    assert main(["circle", "--points", "5", "-o", str(src)]) == 0
    return src


@pytest.fixture
def joints_csv(tmp_path):
    src = tmp_path / "joints.csv"
    src.write_text("q1,q2,q3,q4,q5,q6\n0,-1,0.5,0,1,0\n")
    return src


@pytest.fixture
def long_robot(tmp_path):
    """A robot whose IK values need more integer bits than Q3.12 has (fit.py refuses it)."""
    path = tmp_path / "long.toml"
    path.write_text('name = "long"\n[links]\nl1 = 0.5\nl2 = 3.0\nl3 = 3.0\nl4 = 0.2\n')
    return path


@pytest.fixture(autouse=True)
def no_simulation_no_synthesis(monkeypatch):
    """A refusal must come before any expensive work: reaching the simulator or the
    generator fails the test (the exception escapes main)."""
    def reached(what):
        def fail(*a, **k):
            raise AssertionError(f"{what} reached: the refusal came too late")
        return fail
    monkeypatch.setattr(rtl_run, "check_simulator", reached("the simulator check"))
    monkeypatch.setattr(rtl_solver.RtlSolver, "__init__", reached("RtlSolver"))
    monkeypatch.setattr(gen, "generate", reached("generate()"))
    real_circle_poses = cli.circle_poses

    def guarded(robot, points=400, radius=0.4, q0=None):
        if isinstance(points, int) and points > circle.MAX_POINTS:   # would eat memory
            raise AssertionError(f"circle_poses reached with {points} points")
        return real_circle_poses(robot, points=points, radius=radius, q0=q0)
    monkeypatch.setattr(cli, "circle_poses", guarded)


def run_cli(argv, capsys):
    try:
        rc = main([str(a) for a in argv])
    except SystemExit as e:        # argparse: usage errors exit 2
        rc = e.code
    out, err = capsys.readouterr()
    return rc, out, err


def assert_refused(argv, capsys, tmp_path, keep, *names):
    """Exit 2, each of ``names`` on stderr, no traceback, and ``tmp_path`` holds only
    ``keep`` (nothing written, no temporary left)."""
    rc, out, err = run_cli(argv, capsys)
    assert rc == 2, (rc, out, err)
    assert "Traceback" not in out + err, err
    assert err.strip(), "no message"
    for name in names:
        assert name in err, (name, err)
    if "usage:" not in err:        # our own refusals: one line that says error
        assert "error:" in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(p.name for p in keep), \
        "a file was written or a temporary left"
    return err


# --- ik: the configuration, for every model ------------------------------------------------

@pytest.mark.parametrize("model", ["fixed", "rtl", "float"])
@pytest.mark.parametrize("opt, value", CONFIG_CASES)
def test_ik_refuses_configuration(tmp_path, capsys, circle_csv, model, opt, value):
    out = tmp_path / "out.csv"
    assert_refused(["ik", "--model", model, *config_argv(opt, value), "-o", out, circle_csv],
                   capsys, tmp_path, [circle_csv], opt)


@pytest.mark.parametrize("model", ["fixed", "rtl"])
@pytest.mark.parametrize("argv", WIDE)
def test_ik_refuses_past_the_edges_of_the_widest_word(tmp_path, capsys, circle_csv, model,
                                                      argv):
    out = tmp_path / "out.csv"
    assert_refused(["ik", "--model", model, *argv, "-o", out, circle_csv], capsys, tmp_path,
                   [circle_csv], argv[2])


@pytest.mark.parametrize("model", ["fixed", "rtl"])
def test_ik_refuses_a_robot_that_does_not_fit(tmp_path, capsys, circle_csv, long_robot, model):
    """Accepted by the contract, refused for this robot (fit.py), before any simulation."""
    accepted(D.width, D.frac)
    out = tmp_path / "out.csv"
    err = assert_refused(["ik", "--model", model, "--robot", long_robot, "-o", out,
                          circle_csv], capsys, tmp_path, [circle_csv, long_robot],
                         "'long'", "integer bits")
    assert "--frac" in err or "--width" in err, err


@pytest.mark.parametrize("argv, name", [
    (["--wait-states=-1"], "--wait-states"), (["--wait-states", "8"], "--wait-states"),
    (["--wait-states", HUGE], "--wait-states"), (["--wait-states", "1.5"], "--wait-states"),
    (["--sim", "nosuch"], "--sim"), (["--sim", ""], "--sim"),
    (["--model", "nosuch"], "--model"),
])
def test_ik_refuses_rtl_options(tmp_path, capsys, circle_csv, argv, name):
    out = tmp_path / "out.csv"
    assert_refused(["ik", "--model", "rtl", *argv, "-o", out, circle_csv], capsys, tmp_path,
                   [circle_csv], name)


@pytest.mark.parametrize("argv, words", [
    (["--model", "float", "--check"], ("--check", "fixed or rtl")),
    (["--model", "fixed", "--check", "--all"], ("--check", "--all")),
])
def test_ik_refuses_check_where_it_has_no_meaning(tmp_path, capsys, circle_csv, argv, words):
    out = tmp_path / "out.csv"
    assert_refused(["ik", *argv, "-o", out, circle_csv], capsys, tmp_path, [circle_csv], *words)


def test_ik_rtl_without_simulator_is_refused_before_building(tmp_path, capsys, circle_csv,
                                                             monkeypatch):
    def missing(sim):
        raise rtl_run.SimulationError(sim, "'iverilog' is not on PATH")
    monkeypatch.setattr(rtl_run, "check_simulator", missing)
    out = tmp_path / "out.csv"
    assert_refused(["ik", "--model", "rtl", "-o", out, circle_csv], capsys, tmp_path,
                   [circle_csv], "icarus", "iverilog")


# --- ik: the accepted edges ----------------------------------------------------------------

ACCEPTED = {
    "narrowest": ["--width", SPACE.min_width, "--frac", SPACE.min_frac,
                  "--iterations", SPACE.min_width + SPACE.extra_iterations,
                  "--guard-bits", SPACE.min_guard_bits],
    "widest_defaults": ["--width", SPACE.max_width],
    "widest_most": ["--width", SPACE.max_width, "--frac", SPACE.max_width - 1 - SPACE.min_int_bits,
                    "--iterations", max_iterations(SPACE.max_width,
                                                   SPACE.max_width - 1 - SPACE.min_int_bits,
                                                   SPACE.max_guard_bits),
                    "--guard-bits", SPACE.max_guard_bits],
    "default_width_edges": ["--iterations", MAX_ITER, "--frac", D.frac],
}


@pytest.mark.parametrize("case", sorted(ACCEPTED))
def test_ik_fixed_accepts_the_edges(tmp_path, capsys, circle_csv, case):
    argv = [str(a) for a in ACCEPTED[case]]
    opts = dict(zip(argv[::2], argv[1::2]))
    width = int(opts["--width"]) if "--width" in opts else W
    frac = int(opts.get("--frac", width - 4))
    accepted(width, frac, int(opts["--iterations"]) if "--iterations" in opts else None,
             int(opts["--guard-bits"]) if "--guard-bits" in opts else None)
    out = tmp_path / "out.csv"
    rc, _, err = run_cli(["ik", "--model", "fixed", *argv, "-o", out, circle_csv], capsys)
    assert rc == 0, err
    lines = out.read_text().splitlines()
    assert len(lines) == 6 and lines[0].endswith(",status")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.csv", "poses.csv"]


# --- fk / ik: files ------------------------------------------------------------------------

@pytest.mark.parametrize("cmd", ["fk", "ik"])
def test_missing_input_file(tmp_path, capsys, cmd):
    out = tmp_path / "out.csv"
    assert_refused([cmd, "-o", out, tmp_path / "nope.csv"], capsys, tmp_path, [],
                   "nope.csv", "no such file")


@pytest.mark.parametrize("cmd", ["fk", "ik"])
def test_input_is_a_directory(tmp_path, capsys, cmd):
    d = tmp_path / "d"
    d.mkdir()
    assert_refused([cmd, "-o", tmp_path / "out.csv", d], capsys, tmp_path, [d], str(d))


@pytest.mark.parametrize("cmd", ["fk", "ik", "circle"])
@pytest.mark.parametrize("where", ["missing_dir", "is_a_dir", "under_a_file"])
def test_output_that_cannot_be_written(tmp_path, capsys, circle_csv, joints_csv, cmd, where):
    keep = [circle_csv, joints_csv]
    if where == "missing_dir":
        out = tmp_path / "no" / "such" / "out.csv"
    elif where == "is_a_dir":
        out = tmp_path / "adir"
        out.mkdir()
        keep.append(out)
    else:
        out = joints_csv / "out.csv"
    src = {"fk": [joints_csv], "ik": [circle_csv], "circle": []}[cmd]
    assert_refused([cmd, "-o", out, *src], capsys, tmp_path, keep, "-o", str(out))
    if where == "is_a_dir":
        assert not any(out.iterdir())


# --- circle --------------------------------------------------------------------------------

@pytest.mark.parametrize("value", ["0", "-1", str(circle.MAX_POINTS + 1), str(10 ** 9), HUGE,
                                   "1.5", "nan", "x"])
def test_circle_refuses_points(tmp_path, capsys, value):
    assert_refused(["circle", f"--points={value}", "-o", tmp_path / "out.csv"], capsys,
                   tmp_path, [], "--points")


@pytest.mark.parametrize("value", ["0", "-0", "-1", "-1e-300", "nan", "inf", "-inf", "1e308",
                                   "1e309", repr(MAX_RADIUS * (1 + 1e-9)),
                                   "2", "x"])
def test_circle_refuses_radius(tmp_path, capsys, value):
    err = assert_refused(["circle", f"--radius={value}", "-o", tmp_path / "out.csv"], capsys,
                         tmp_path, [], "--radius")
    try:
        big = float(value) > MAX_RADIUS
    except ValueError:
        big = False
    if big and math.isfinite(float(value)):
        assert f"--radius {QUOTED_MAX_RADIUS:g} or less" in err, err


def test_circle_refuses_a_robot_that_cannot_reach_it(tmp_path, capsys):
    """A short arm: the default 0.4 m circle already leaves its reach."""
    robot = tmp_path / "short.toml"
    robot.write_text('name = "short"\n[links]\nl1 = 0.1\nl2 = 0.2\nl3 = 0.15\nl4 = 0.05\n')
    rmax = circle.max_radius(Robot.load(str(robot)))
    assert rmax < 0.4
    assert_refused(["circle", "--robot", robot, "-o", tmp_path / "out.csv"], capsys, tmp_path,
                   [robot], "--radius", "'short'")


def test_circle_api_refuses_too(tmp_path):
    for kw in ({"points": 0}, {"points": circle.MAX_POINTS + 1}, {"points": 2.0},
               {"radius": 0.0}, {"radius": math.nan}, {"radius": MAX_RADIUS * 1.01}):
        with pytest.raises(ValueError):
            circle.circle_poses(PAPER, **kw)


@pytest.mark.parametrize("argv, rows", [
    (["--points", "1"], 1),
    (["--points", str(circle.MAX_POINTS), "--radius", "0.1"], circle.MAX_POINTS),
    (["--points", "40", "--radius", f"{QUOTED_MAX_RADIUS:g}"], 40),
    (["--points", "40", "--radius", repr(MAX_RADIUS)], 40),
    (["--points", "3", "--radius", "1e-9"], 3),
])
def test_circle_accepts_the_edges_and_every_pose_is_reachable(tmp_path, capsys, argv, rows):
    from ikcordic.model.fk import POSE_COLUMNS, vector_to_pose
    from ikcordic.model.float_ik import ik, status_names
    from ikcordic.tools.csvio import read_table
    out = tmp_path / "out.csv"
    rc, _, err = run_cli(["circle", *argv, "-o", out], capsys)
    assert rc == 0, err
    if rows > 1000:                # only count the rows of the big one (reading it is slow)
        with open(out) as fh:
            assert sum(1 for _ in fh) == rows + 1
        return
    table = read_table(str(out), required=POSE_COLUMNS)
    assert len(table.rows) == rows
    p, R = vector_to_pose(table.numbers(POSE_COLUMNS)[0])
    assert "unreachable" not in status_names(ik(PAPER, p, R).status)


# --- generate ------------------------------------------------------------------------------

@pytest.mark.parametrize("opt, value", CONFIG_CASES + [
    ("--jobs", v) for v in ("0", "-1", str(MAX_JOBS + 1), HUGE, "1.5", "x")])
def test_generate_refuses_before_any_work(tmp_path, capsys, opt, value):
    out = tmp_path / "gen"
    assert_refused(["generate", *config_argv(opt, value), "--no-synth", "-o", out], capsys,
                   tmp_path, [], opt)


@pytest.mark.parametrize("argv", WIDE)
def test_generate_refuses_past_the_edges_of_the_widest_word(tmp_path, capsys, argv):
    assert_refused(["generate", *argv, "-o", tmp_path / "gen"], capsys, tmp_path, [], argv[2])


def test_generate_refuses_a_robot_that_does_not_fit(tmp_path, capsys, long_robot):
    assert_refused(["generate", "--robot", long_robot, "-o", tmp_path / "gen"], capsys,
                   tmp_path, [long_robot], "'long'", "integer bits")


def test_generate_refuses_a_missing_robot(tmp_path, capsys):
    assert_refused(["generate", "--robot", tmp_path / "nope.toml", "-o", tmp_path / "gen"],
                   capsys, tmp_path, [], "nope.toml")


@pytest.mark.parametrize("where", ["is_a_file", "under_a_file"])
def test_generate_refuses_an_output_directory_it_cannot_make(tmp_path, capsys, where):
    f = tmp_path / "afile"
    f.write_text("x")
    out = f if where == "is_a_file" else f / "sub" / "gen"
    assert_refused(["generate", "-o", out], capsys, tmp_path, [f], "--out-dir", str(out))
    assert f.read_text() == "x"


@pytest.mark.parametrize("jobs", ["1", str(MAX_JOBS)])
def test_generate_accepts_the_jobs_edges(tmp_path, capsys, monkeypatch, jobs):
    """Accepted options reach generate() (stubbed here: no synthesis in this file)."""
    seen = {}

    def fake(out_dir, cfg, robot, *, synth, jobs, top=None, progress=None):   # top: run()'s
        seen.update(out_dir=out_dir, cfg=cfg, jobs=jobs, synth=synth)
        return []
    monkeypatch.setattr(gen, "generate", fake)
    rc, _, err = run_cli(["generate", "-j", jobs, "--no-synth", "-o", tmp_path / "gen"], capsys)
    assert rc == 0, err
    assert seen["jobs"] == int(jobs) and seen["cfg"] == D and not seen["synth"]


@pytest.mark.parametrize("cmd", ["fk", "ik", "circle"])
def test_missing_robot(tmp_path, capsys, circle_csv, joints_csv, cmd):
    src = {"fk": [joints_csv], "ik": [circle_csv], "circle": []}[cmd]
    assert_refused([cmd, "--robot", tmp_path / "nope.toml", "-o", tmp_path / "out.csv", *src],
                   capsys, tmp_path, [circle_csv, joints_csv], "nope.toml", "no such file")
