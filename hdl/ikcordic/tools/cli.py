"""The ``ikcordic`` command line: fk, ik, circle, generate.

Exit status: 0 on success (unreachable or singular rows are not errors: they get a status),
2 for bad input or usage (the message names file, row and column; no output file is left).
"""

from __future__ import annotations

import argparse
import math
import os
import sys
from collections import Counter
from pathlib import Path

import numpy as np

from ikcordic import __version__
from ikcordic.contract import add_config_arguments, config_from_args
from ikcordic.ik.fit import FitError
from ikcordic.ik.fkcheck import DIRECTION_RESIDUALS, POSITION_RESIDUALS, fk_bounds
from ikcordic.ik.ranges import RangeError
from ikcordic.ik.solvers import INPUT_PATHS
from ikcordic.model.circle import MAX_POINTS, circle_poses, max_radius
from ikcordic.model.fk import JOINT_COLUMNS, POSE_COLUMNS, fk, pose_to_vector, vector_to_pose
from ikcordic.branches import N_BRANCHES, HwLimitError, branch_label
from ikcordic.model.float_ik import branch_status, ik_branches, only_solutions, status_names
from ikcordic.model.float_ik import ik as float_ik
from ikcordic.robot import N_JOINTS, Robot, RobotError
from ikcordic.rtlsim.run import SIMULATORS, SimulationError
from ikcordic.tools.csvio import CsvError, Table, format_number, read_table, write_table
from ikcordic.tools.follow import follow_seeded

__all__ = ["main", "MODELS", "ik_output"]


class UsageError(ValueError):
    pass


class _Solver:
    """IK for the CLI: ``solve(p, R, current, follow) -> (q (N, 6) with NaN rows, status)``;
    ``solve_all`` adds every branch: (q, status, branch (N,), solutions (N, 8, 6) with NaN
    where a branch is no solution, branch statuses (N, 8))."""

    def __init__(self, robot, one, every):
        self.robot = robot
        self.one = one       # (p, R, current) -> (q, status), vectorised
        self.every = every   # (p, R, current) -> what solve_all returns

    def solve(self, p, R, current, follow):
        if not follow:
            return self.one(p, R, current)
        return follow_seeded(self.robot, self.one, p, R, current[:1])

    def solve_all(self, p, R, current, follow):
        if follow:       # each row's current joints as --follow has them, then all at once
            q, _ = self.solve(p, R, current, True)
            current = follow_currents(q, current[0])
        return self.every(p, R, current)


def follow_currents(q, q0) -> np.ndarray:
    """Row i's current joints under --follow: the last solved row's joints before it."""
    cur, last = np.empty_like(q), np.asarray(q0, dtype=np.float64)
    for i, qi in enumerate(q):
        cur[i] = last
        if np.isfinite(qi).all():
            last = qi
    return cur


def _float_solver(robot, args):
    def one(p, R, current):
        res = float_ik(robot, p, R, current)
        return res.q, res.status

    def every(p, R, current):
        res = float_ik(robot, p, R, current)
        br = ik_branches(robot, p, R, current)
        bst = branch_status(res.status, br.feasible, br.wrist_singular)
        return res.q, res.status, res.branch, only_solutions(br.q, bst), bst
    return _Solver(robot, one, every)




def _core_config(args):
    try:
        return config_from_args(args)
    except ValueError as e:
        raise UsageError(str(e)) from None


def _check_output(path, option: str = "-o") -> None:
    """Refuse an output path that cannot be written, before any work is done."""
    if path in (None, "-"):
        return
    target = Path(path)
    parent = target.parent if str(target.parent) else Path(".")
    if target.is_dir():
        raise UsageError(f"{option} {path}: is a directory; give the name of a file in it")
    if not parent.is_dir():
        what = "is not a directory" if parent.exists() else "does not exist"
        raise UsageError(f"{option} {path}: the directory {str(parent)!r} {what}; create it "
                         f"first or write elsewhere ('-' for stdout)")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise UsageError(f"{option} {path}: the directory {str(parent)!r} is not writable")


def _fixed_solver(robot, args):
    from ikcordic.ik.solvers import FixedSolver
    solver = FixedSolver(robot, _core_config(args))

    path = getattr(args, "input_path", "fixed")

    def one(p, R, current):
        res = solver.solve(p, R, current, path=path)
        return res.q, res.status

    def every(p, R, current):
        res = solver.solve(p, R, current, path=path)
        n = len(res.status)
        feasible = ~res.masks.get("out_of_limits", np.zeros((n, N_BRANCHES), bool))
        bst = branch_status(res.status, feasible, res.masks["wrist_singular"])
        return res.q, res.status, res.branch, only_solutions(res.solutions, bst), bst
    return _Solver(robot, one, every)


def _checked(robot, args, solver, p, R, current, q, status):
    """``ik --check``: the self-check's residuals of each row's joints (N, 9: the wrist
    centre's in metres, then n's and a's; NaN where no joints were written, so nothing was
    checked), and q, status with the rows whose check failed marked as the co-processor
    marks them (status fk_residual, no joints to use). The RTL's come from its VALUE_FK_E_*
    registers; the bit-exact model's from the check's own graph on the same input codes."""
    from ikcordic.ik.fkcheck import FkChecker
    from ikcordic.ik.solvers import fixed_inputs
    from ikcordic.model.float_ik import Status
    cfg, n = _core_config(args), len(q)
    fmt = cfg.fmt
    res = np.full((n, len(RESIDUAL_COLUMNS)), np.nan)
    if args.model == "rtl":         # the batch read them where the check ran
        for i, row in enumerate(solver.last_rows):
            if row.get("residuals") is not None:
                res[i] = fmt.to_float(np.array(row["residuals"]))
        return res, q, status
    checker = FkChecker(robot, cfg)
    solved = np.isfinite(q).all(1)
    codes, _ = fixed_inputs(p, R, current, fmt, getattr(args, "input_path", "fixed"))
    out = checker.fixed(codes, fmt.to_code(np.nan_to_num(q)))
    res[solved] = np.stack([fmt.to_float(out[k]) for k in RESIDUAL_COLUMNS], 1)[solved]
    failed = solved & out["failed"]
    q, status = q.copy(), np.asarray(status).copy()
    q[failed] = np.nan
    status[failed] |= int(Status.FK_RESIDUAL)
    return res, q, status


def _rtl_solver(robot, args):
    from ikcordic.ik.solvers import fixed_graph
    from ikcordic.rtlsim import run as rtl_run
    from ikcordic.rtlsim.solver import RtlSolver
    cfg = _core_config(args)
    # Refuse what the bit-exact model refuses (the robot does not fit the format) and a
    # missing simulator before any HDL is generated or simulated.
    fixed_graph(robot, cfg)
    rtl_run.check_simulator(args.sim)
    return RtlSolver(robot, cfg, sim=args.sim, wait_states=args.wait_states,
                     progress=not args.quiet, bus=args.bus, check=args.check)


#: --model name -> factory(robot, args) of an object with solve(p, R, current, follow)
MODELS = {"float": _float_solver, "fixed": _fixed_solver, "rtl": _rtl_solver}


def _with_columns(table: Table, names) -> tuple[list[str], list[int]]:
    """Header with ``names`` appended where absent; the index of each name in it."""
    header = list(table.header) + [n for n in names if n not in table.header]
    return header, [header.index(n) for n in names]


def _rows_with(table: Table, header, idx, values: list[list[str]]) -> list[list[str]]:
    out = []
    for row, vals in zip(table.rows, values):
        new = list(row) + [""] * (len(header) - len(row))
        for i, v in zip(idx, vals):
            new[i] = v
        out.append(new)
    return out


def ik_output(table: Table, q, status, residuals=None) -> tuple[list[str], list[list[str]]]:
    """The ``ik`` command's output table: the input rows with q1..q6 and status set (and
    with ``--check`` the residuals, :data:`RESIDUAL_COLUMNS`)."""
    extra = RESIDUAL_COLUMNS if residuals is not None else ()
    header, idx = _with_columns(table, JOINT_COLUMNS + ("status",) + extra)
    values = [[format_number(x) for x in qi] + [s] for qi, s in zip(q, status_names(status))]
    if residuals is not None:
        values = [v + [format_number(x) for x in r] for v, r in zip(values, residuals)]
    return header, _rows_with(table, header, idx, values)


#: ``ik --check``: the self-check's residuals of the joints (ik.fkcheck): the wrist centre's
#: (m, in frame 1), then n's and a's (in the frame after RotY(q4))
RESIDUAL_COLUMNS = POSITION_RESIDUALS + DIRECTION_RESIDUALS

#: ``ik --all``: the columns added to each of a pose's eight rows
ALL_COLUMNS = ("branch", "config") + JOINT_COLUMNS + ("status", "chosen")


def ik_all_output(table: Table, branch, sols, bst) -> tuple[list[str], list[list[str]]]:
    """``ik --all``: eight rows per input row, one per branch (``branch`` 0..7 and ``config``
    s<shoulder>e<elbow>w<wrist>, see ``ikcordic.branches``), its joints (empty where the
    branch is no solution), its status and ``chosen`` (1 for the branch ``ik`` returns)."""
    header, idx = _with_columns(table, ALL_COLUMNS)
    rows = []
    for r in range(len(table.rows)):
        sub = Table(table.source, table.header, [table.rows[r]] * N_BRANCHES,
                    [table.lines[r]] * N_BRANCHES)
        values = [[str(b), branch_label(b)] + [format_number(x) for x in sols[r, b]]
                  + [status_names([bst[r, b]])[0], str(int(branch[r] == b))]
                  for b in range(N_BRANCHES)]
        rows += _rows_with(sub, header, idx, values)
    return header, rows


def cmd_fk(args) -> int:
    robot = Robot.load(args.robot)
    _check_output(args.output)
    table = read_table(args.input, required=JOINT_COLUMNS)
    q, _ = table.numbers(JOINT_COLUMNS, finite=True)
    p, R = fk(robot, q)
    v = pose_to_vector(p, R)
    header, idx = _with_columns(table, POSE_COLUMNS)
    rows = _rows_with(table, header, idx, [[format_number(x) for x in r] for r in v])
    write_table(args.output, header, rows)
    return 0


def cmd_ik(args) -> int:
    robot = Robot.load(args.robot)
    _check_output(args.output)
    cfg = _core_config(args)   # an impossible configuration is refused whatever the model
    if args.check and args.model == "float":
        raise UsageError("--check is for --model fixed or rtl: the co-processor's self-check "
                         "(the float model is what judges it)")
    if args.check and args.all:
        raise UsageError("--check with --all: the check is of the chosen branch's joints; "
                         "run ik --check and ik --all separately")
    solver = MODELS[args.model](robot, args)
    table = read_table(args.input, required=POSE_COLUMNS, optional_groups=(JOINT_COLUMNS,))
    pose, _ = table.numbers(POSE_COLUMNS)
    p, R = vector_to_pose(pose)
    n = len(table.rows)
    current = np.zeros((n, N_JOINTS))
    if table.column_index("q1") is not None:
        cur, present = table.numbers(JOINT_COLUMNS, allow_empty_rows=True, finite=True)
        current[present] = cur[present]
    if args.all:
        q, status, branch, sols, bst = solver.solve_all(p, R, current, args.follow)
        write_table(args.output, *ik_all_output(table, branch, sols, bst))
    else:
        q, status = solver.solve(p, R, current, args.follow)
        residuals = None
        if args.check:     # (the check reads the pose and the joints, not the current ones)
            residuals, q, status = _checked(robot, args, solver, p, R, current, q, status)
        write_table(args.output, *ik_output(table, q, status, residuals))
    names = status_names(status)
    if not args.quiet:
        counts = Counter(names)
        print(f"ikcordic ik: {n} rows: "
              + ", ".join(f"{v} {k}" for k, v in sorted(counts.items())), file=sys.stderr)
        if args.check:
            b = fk_bounds(robot)
            print(f"ikcordic ik --check: residual bounds {b.position * cfg.fmt.lsb * 1e3:.2f} mm "
                  f"(wrist centre), {b.direction * cfg.fmt.lsb:.4f} (n, a) per component",
                  file=sys.stderr)
    return 0


def _check_circle_args(robot, points: int, radius: float) -> None:
    if not 1 <= points <= MAX_POINTS:
        raise UsageError(f"--points {points} is outside 1..{MAX_POINTS}: use a number of "
                         f"points in that range (default: 400, as the paper)")
    if not math.isfinite(radius) or radius <= 0:
        raise UsageError(f"--radius {radius!r} is not a positive finite number of metres: "
                         f"use a radius above 0 (default: 0.4, as the paper)")
    try:
        rmax = max_radius(robot)
    except ValueError as e:
        raise UsageError(str(e)) from None
    if radius > rmax:
        raise UsageError(f"--radius {radius!r} takes the circle out of the reach of robot "
                         f"{robot.name!r} (the wrist centre would pass l2 + l3 = "
                         f"{robot.reach:g} m from the shoulder): use --radius "
                         f"{max_radius(robot, digits=3):g} or less")


def cmd_circle(args) -> int:
    robot = Robot.load(args.robot)
    _check_output(args.output)
    _check_circle_args(robot, args.points, args.radius)
    try:
        p, R, q0 = circle_poses(robot, points=args.points, radius=args.radius)
    except ValueError as e:
        raise UsageError(str(e)) from None
    v = pose_to_vector(p, R)
    rows = []
    for i, r in enumerate(v):
        joints = [format_number(x) for x in q0] if i == 0 else [""] * N_JOINTS
        rows.append([format_number(x) for x in r] + joints)
    write_table(args.output, list(POSE_COLUMNS + JOINT_COLUMNS), rows)
    return 0


def _add_common(sp, *, robot=True, output=True):
    if robot:
        sp.add_argument("--robot", default="paper",
                        help="built-in robot name or a robot TOML file (default: paper)")
    if output:
        sp.add_argument("-o", "--output", default=None,
                        help="output CSV file ('-' or omitted: stdout)")


def _paper_max_radius() -> float:
    return max_radius(Robot.load("paper"), digits=3)


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(
        prog="ikcordic",
        description="CORDIC inverse-kinematics co-processor generator and its golden models.")
    ap.add_argument("--version", action="version", version=f"ikcordic {__version__}")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")

    sp = sub.add_parser("fk", help="forward kinematics: joints CSV (q1..q6) -> poses")
    _add_common(sp)
    sp.add_argument("input", metavar="JOINTS.csv", help="CSV with q1..q6 in radians ('-': stdin)")
    sp.set_defaults(func=cmd_fk)

    sp = sub.add_parser("ik", help="inverse kinematics: poses CSV -> joints and status")
    _add_common(sp)
    sp.add_argument("--model", choices=sorted(MODELS), default="float",
                    help="float (golden), fixed (bit-exact), rtl (simulated hardware)")
    sp.add_argument("--all", action="store_true",
                    help="all eight solutions per pose: eight rows each, with columns branch "
                         "(0..7), config (s<shoulder>e<elbow>w<wrist>), q1..q6, status, "
                         "chosen (1: the branch returned without --all)")
    sp.add_argument("--follow", action="store_true",
                    help="each row's solution becomes the next row's current joints")
    sp.add_argument("--sim", choices=SIMULATORS, default=SIMULATORS[0],
                    help=f"simulator for --model rtl (default: {SIMULATORS[0]}; ghdl runs the VHDL)")
    sp.add_argument("--wait-states", type=int, default=3, choices=range(8), metavar="0..7",
                    help="host-bus wait states for --model rtl (default: 3, as the paper)")
    sp.add_argument("--bus", choices=("native", "axil", "wb"), default="native",
                    help="for --model rtl: the co-processor's own host bus (default), or "
                         "its AXI4-Lite or Wishbone wrapper driven by cocotbext-axi / "
                         "cocotbext-wishbone"),
    sp.add_argument("--input-path", choices=INPUT_PATHS, default="fixed",
                    help="for --model fixed: how the host hands over the inputs: fixed (it "
                         "rounds them to the format itself; default), binary32 or binary64 "
                         "(through the float windows: the co-processor rounds them)")
    sp.add_argument("--check", action="store_true",
                    help="for --model fixed/rtl: the co-processor with the self-check "
                         "(generate --check): columns fk_e_r, fk_e_y, fk_e_z (wrist centre, m) "
                         "and fk_e_n1..fk_e_a3 (n, a), the forward kinematics of each row's "
                         "joints against its pose; status fk_residual where one is over its "
                         "bound (no joints)")
    sp.add_argument("-q", "--quiet", action="store_true", help="no progress or summary")
    add_config_arguments(sp, "for --model fixed/rtl")
    sp.add_argument("input", metavar="POSES.csv",
                    help="CSV with px..az (and optional current joints q1..q6); '-': stdin")
    sp.set_defaults(func=cmd_ik)

    sp = sub.add_parser("circle", help="the paper's circle experiment as a poses CSV")
    _add_common(sp)
    sp.add_argument("--points", type=int, default=400, metavar="N",
                    help=f"points on the circle, 1..{MAX_POINTS} (default: 400)")
    sp.add_argument("--radius", type=float, default=0.4, metavar="M",
                    help="metres, above 0 and small enough that the robot reaches the whole "
                         f"circle (paper robot: up to {_paper_max_radius():g}; default: 0.4)")
    sp.set_defaults(func=cmd_circle)

    from ikcordic.emit import generate
    sp = sub.add_parser("generate", help="emit the HDL, register map and reports")
    generate.add_arguments(sp)
    sp.set_defaults(func=generate.run)
    return ap


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        return args.func(args)
    except (CsvError, RobotError, UsageError, SimulationError, FitError, RangeError,
            HwLimitError) as e:
        print(f"ikcordic {args.command}: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        print(f"ikcordic {args.command}: error: {e.filename or ''}: {e.strerror or e}",
              file=sys.stderr)
        return 2
