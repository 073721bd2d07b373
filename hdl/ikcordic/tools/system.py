"""`make system`: the paper's software-versus-co-processor experiment on a simulated host.

``python -m ikcordic.tools.system [-o build/system] [--points 400] [--wait-states 3]``

PicoRV32 (RV32IM, no FPU) at the paper's 48 MHz runs, over the paper's circle followed
point to point (``ikcordic circle``, 400 poses),

(a) ``firmware/ik_soft.c``: the IK in software, the golden model's algorithm in C (double,
    libm): the paper's 17.6 ms;
(b) ``firmware/ik_coproc.c``: the IK through the co-processor with ``gen/ikcordic_regs.h``
    and README.md's ``ikc_solve()``, polling, behind a bridge with the paper's three wait
    states: the paper's 7.5 ms calculation period.

Checks (any failure is exit 1 with the reason): (b)'s output, written as ``ikcordic ik``
writes it, is byte-identical to ``ikcordic ik --model fixed --follow`` on the same CSV; (a)'s
joints are within 1e-9 rad of ``ikcordic ik --follow`` (float golden model) with the same
statuses; (a) on the host without the co-processor (used for speed) takes the same cycles
and gives the same joints as on the whole system (first poses); no host-bus rule is broken;
STATUS never shows BUS_ERR; Start -> End is the co-processor's cycle count.

Writes ``system.json`` and ``system.txt`` (the table), the CSVs and the simulation logs into
the output directory. Cycles are the CPU's cycle counter around one IK call; the breakdown of
(b)'s period comes from the bus trace of the testbench.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from ikcordic.coproc.regmap import CURRENT_BASE, POSE_BASE, RESULT_BASE, Reg, StatusBit, \
    status_of_word
from ikcordic.model.fk import JOINT_COLUMNS, POSE_COLUMNS
from ikcordic.model.float_ik import Status, status_names
from ikcordic.robot import Robot
from ikcordic.simulate import system as sysim
from ikcordic.simulate.run import locked
from ikcordic.simulate.solver import default_cache
from ikcordic.tools.csvio import read_table, write_table

__all__ = ["PAPER_SYSTEM", "FLOAT_TOL_RAD", "CROSS_CHECK_POSES", "SystemCheckError",
           "model_dir", "breakdown", "run_experiment", "run_programs", "format_table", "main"]

#: The paper's figures (AT91M40800 at 48 MHz, three wait states): not measured here.
PAPER_SYSTEM = {"clock_mhz": 48.0, "wait_states": 3, "software_ms": 17.6, "period_ms": 7.5,
                "speedup": 17.6 / 7.5}
FLOAT_TOL_RAD = 1e-9
#: Poses of (a) also run on the whole system to show that the host-only model is the same.
CROSS_CHECK_POSES = 3
WRITES = set(range(POSE_BASE, POSE_BASE + 12)) | set(range(CURRENT_BASE, CURRENT_BASE + 6))
JOINT_READS = set(range(RESULT_BASE, RESULT_BASE + 6))
PARTS = ("writes", "computing", "reads", "driver")


class SystemCheckError(RuntimeError):
    """A check of the experiment failed."""


def say(msg: str) -> None:
    print(f"ikcordic system: {msg}", file=sys.stderr, flush=True)


def model_dir(coproc: bool, wait_states: int) -> Path:
    """Where the Verilator model is cached (shared by make system, make bench and the tests:
    ~/.cache/ikcordic/system or $IKCORDIC_CACHE/system)."""
    return default_cache().parent / "system" / (f"system-ws{wait_states}" if coproc else "host")


def _model(root: Path, coproc: bool, wait_states: int) -> Path:
    d = model_dir(coproc, wait_states)
    with locked(d):
        return sysim.build_model(root, d, wait_states=wait_states, coproc=coproc)


def breakdown(pose: sysim.Pose) -> dict | None:
    """Where one ikc_solve() call's cycles go, from its bus accesses: ``writes`` the 18 input
    writes and the Start write (CPU clocks with the access pending), ``computing`` from the
    end of the Start write to the end of the STATUS read that saw DONE or ERR (the host
    waiting, polls included), ``reads`` the joint reads, ``driver`` the rest (the C code:
    double <-> Q3.12 conversions, loops, call). None for a pose that was not started (a
    value did not fit the format)."""
    acc = pose.accesses
    starts = [i for i, a in enumerate(acc) if a.write and a.address == Reg.CONTROL]
    if not starts:
        return None
    if len(starts) != 1:
        raise SystemCheckError(f"pose {pose.index}: {len(starts)} writes of CONTROL in one call")
    s = starts[0]
    ends = [i for i, a in enumerate(acc) if i > s and not a.write and a.address == Reg.STATUS
            and a.data & (StatusBit.DONE.mask | StatusBit.ERR.mask)]
    if not ends:
        raise SystemCheckError(f"pose {pose.index}: no STATUS read saw DONE or ERR")
    e = ends[0]
    writes = sum(a.cycles for a in acc[:s + 1] if a.write and a.address in WRITES | {Reg.CONTROL})
    reads = sum(a.cycles for a in acc[e + 1:] if not a.write and a.address in JOINT_READS)
    computing = acc[e].ready - acc[s].ready
    end_edges = pose.done + pose.err
    out = {"writes": writes, "computing": computing, "reads": reads,
           "driver": pose.cycles - writes - computing - reads,
           "accesses": len(acc), "polls": sum(1 for a in acc[s + 1:e + 1]
                                              if a.address == Reg.STATUS),
           # the co-processor takes Start at the first edge of the strobe (edge valid + 1)
           "start_to_end": (end_edges[0] - (acc[s].valid + 1)) if end_edges else None}
    if out["driver"] < 0:
        raise SystemCheckError(f"pose {pose.index}: the bus accesses take more cycles "
                               f"({pose.cycles - out['driver']}) than the call ({pose.cycles})")
    return out


def _cli(*args) -> None:
    r = subprocess.run([sys.executable, "-m", "ikcordic", *args], capture_output=True, text=True)
    if r.returncode:
        raise SystemCheckError(f"ikcordic {' '.join(args)} failed: {r.stderr.strip()}")


def _stats(x) -> dict:
    x = np.asarray(x, dtype=float)
    return {"mean": float(x.mean()), "min": float(x.min()), "max": float(x.max())}


def _ee_errors_mm(robot, p, q):
    from ikcordic.tools.bench import circle_errors_mm
    e = circle_errors_mm(robot, p, q)
    ok = np.isfinite(e)
    return {"max_mm": float(e[ok].max()) if ok.any() else None,
            "mean_mm": float(e[ok].mean()) if ok.any() else None, "solved": int(ok.sum())}


def _float_reference(path: Path):
    """Joints (NaN rows where empty) and status names of an ``ikcordic ik`` output CSV."""
    ref = read_table(str(path), required=JOINT_COLUMNS + ("status",))
    q, present = ref.numbers(JOINT_COLUMNS, allow_empty_rows=True)
    q[~present] = np.nan
    return q, [row[ref.column_index("status")] for row in ref.rows]


def run_experiment(out: Path, points: int = 400, wait_states: int = 3, root: Path = Path("."),
                   progress: bool = True) -> dict:
    """Both programs over the paper's circle (``ikcordic circle --points``): see
    :func:`run_programs`."""
    out.mkdir(parents=True, exist_ok=True)
    circle = out / "circle.csv"
    _cli("circle", "--points", str(points), "-o", str(circle))
    doc = run_programs(circle, out, wait_states, root, progress=progress)
    doc["command"] = "make system" + ("" if points == 400 else
                                      f" SYSTEM_ARGS='--points {points}'")
    (out / "system.json").write_text(json.dumps(doc, indent=1) + "\n")
    (out / "system.txt").write_text(format_table(doc) + "\n")
    return doc


def run_programs(poses_csv: Path, out: Path, wait_states: int = 3, root: Path = Path("."),
                 host_alone: bool = True, progress: bool = True) -> dict:
    """Both programs over the poses of ``poses_csv`` (as ``ikcordic ik --follow`` reads it),
    the checks and the figures; returns the JSON document, whose ``checks`` say what failed
    (raises sysim.SystemSimError when a run fails). With ``host_alone``, (a) runs on the host
    without the co-processor (fast) and, for its first poses, on the whole system too."""
    tell = say if progress else (lambda msg: None)
    t_start = time.perf_counter()
    robot = Robot.load("paper")
    out.mkdir(parents=True, exist_ok=True)
    fixed_csv, float_csv = out / "fixed.csv", out / "float.csv"
    tell("the reference models (ikcordic ik --follow, float and --model fixed)")
    _cli("ik", "--model", "fixed", "--follow", "--quiet", str(poses_csv), "-o", str(fixed_csv))
    _cli("ik", "--follow", "--quiet", str(poses_csv), "-o", str(float_csv))
    table = read_table(str(poses_csv), required=POSE_COLUMNS, optional_groups=(JOINT_COLUMNS,))
    poses, _ = table.numbers(POSE_COLUMNS)
    q0 = np.zeros(6)                        # --follow starts from the first row's joints
    if table.column_index("q1") is not None:
        cur, present = table.numbers(JOINT_COLUMNS, allow_empty_rows=True, finite=True)
        q0 = cur[0] if present[0] else q0
    n = len(poses)
    links = (robot.l1, robot.l2, robot.l3, robot.l4)
    job = out / "job.hex"
    sysim.write_job(job, root, links, q0, poses)

    tell("firmware (riscv64-unknown-elf-gcc, picolibc)")
    images = sysim.build_firmware(root, out / "firmware")
    tell("Verilator model(s), cached")
    whole = _model(root, True, wait_states)
    problems = []
    if host_alone:
        host = _model(root, False, wait_states)
        tell(f"(a) software IK, {n} poses (on the host alone)")
        soft = sysim.run(host, images["ik_soft"], job, out / "ik_soft.log", program="ik_soft",
                         wait_states=wait_states, root=root, expect=n)
        k = min(CROSS_CHECK_POSES, n)
        job_k = out / "job_first.hex"
        sysim.write_job(job_k, root, links, q0, poses[:k])
        tell(f"(a) software IK, first {k} poses on the whole system (cross-check)")
        soft_k = sysim.run(whole, images["ik_soft"], job_k, out / "ik_soft_whole.log",
                           program="ik_soft", wait_states=wait_states, root=root, expect=k)
        same_host = (np.array_equal(soft_k.cycles, soft.cycles[:k])
                     and np.array_equal(soft_k.q, soft.q[:k], equal_nan=True))
        if not same_host:
            problems.append("(a) on the host alone differs from (a) on the whole system")
    else:
        tell(f"(a) software IK, {n} poses")
        soft = sysim.run(whole, images["ik_soft"], job, out / "ik_soft.log", program="ik_soft",
                         wait_states=wait_states, root=root, expect=n)
        same_host = None
    tell(f"(b) co-processor, {n} poses")
    cop = sysim.run(whole, images["ik_coproc"], job, out / "ik_coproc.log",
                    program="ik_coproc", wait_states=wait_states, root=root, expect=n)

    from ikcordic.tools.cli import ik_output
    # (b): the README's driver on the hardware against the bit-exact model, byte for byte.
    # ikc_solve() returns 0 for a pose it could not send: invalid, as --model fixed says.
    status_b = np.array([int(status_of_word(w)) if w else int(Status.INVALID)
                         for w in cop.status], dtype=np.int64)
    coproc_csv = out / "ik_coproc.csv"
    write_table(str(coproc_csv), *ik_output(table, cop.q, status_b))
    same_bytes = coproc_csv.read_bytes() == fixed_csv.read_bytes()
    if not same_bytes:
        problems.append(f"(b) {coproc_csv} differs from ikcordic ik --model fixed --follow "
                        f"({fixed_csv})")
    bus_err = int(np.count_nonzero(cop.status & StatusBit.BUS_ERR.mask))
    if bus_err:
        problems.append(f"(b) STATUS showed BUS_ERR on {bus_err} poses")
    # (a): the golden model in C against the golden model.
    write_table(str(out / "ik_soft.csv"), *ik_output(table, soft.q, soft.status))
    qf, status_f = _float_reference(float_csv)
    same_status = status_names(soft.status) == status_f
    solved_f, solved_a = np.isfinite(qf).all(1), np.isfinite(soft.q).all(1)
    both = solved_f & solved_a
    qa, qb = soft.q[both], qf[both]
    dq = np.abs(qa - qb)
    # The same angle either side of +-pi (one rounding apart) counts as the same, no 2 pi else.
    at_pi = (np.abs(qa) > np.pi - FLOAT_TOL_RAD) & (np.abs(qb) > np.pi - FLOAT_TOL_RAD)
    dq[at_pi] = np.abs(np.angle(np.exp(1j * (qa - qb))))[at_pi]
    max_dq = float(dq.max()) if dq.size else 0.0
    if not (same_status and np.array_equal(solved_f, solved_a)):
        problems.append("(a) statuses differ from the float golden model's")
    if not max_dq <= FLOAT_TOL_RAD:
        problems.append(f"(a) joints {max_dq:.3g} rad from the float golden model "
                        f"(allowed {FLOAT_TOL_RAD:g})")

    parts = [breakdown(p) for p in cop.poses]
    started = [b for b in parts if b is not None]
    solved_b = [b for b, p in zip(parts, cop.poses) if b is not None and p.done]
    s2e = sorted({b["start_to_end"] for b in started})
    from ikcordic.coproc.top import IKCoprocessor
    coproc_cycles = IKCoprocessor(robot).cycles
    if any(b["start_to_end"] != coproc_cycles for b in solved_b):
        problems.append(f"(b) Start -> End took {s2e} cycles, the co-processor's is "
                        f"{coproc_cycles}")

    mhz = PAPER_SYSTEM["clock_mhz"]
    a_cyc, b_cyc = soft.cycles.astype(float), cop.cycles.astype(float)
    p_xyz = poses[:, :3]
    nan = float("nan")
    doc = {
        "command": f"python -m ikcordic.tools.system on {poses_csv.name}",
        "points": n, "clock_mhz": mhz, "wait_states": wait_states,
        "cpu": "PicoRV32 (pythondata-cpu-picorv32 "
               + _version("pythondata-cpu-picorv32") + "): RV32IM, barrel shifter, "
               "single-cycle multiplier, 1-clock RAM", "compiler": _compiler(),
        "paper": {**PAPER_SYSTEM, "note": "the paper's AT91M40800 figures, not measured here"},
        "software": {
            "program": "firmware/ik_soft.c", "cycles": _stats(a_cyc),
            "ms": _stats(a_cyc / (mhz * 1e3)),
            "per_pose_cycles": soft.cycles.tolist(), "per_pose_status": status_names(soft.status),
            "max_rad_from_float_model": max_dq, "statuses_equal_float_model": same_status,
            "tool_point_error": _ee_errors_mm(robot, p_xyz, soft.q),
            "host_alone_equals_whole_system": same_host,
            "sim_seconds": soft.seconds, "edges": soft.edges},
        "coproc": {
            "program": "firmware/ik_coproc.c (README.md's ikc_solve())",
            "cycles": _stats(b_cyc), "us": _stats(b_cyc / mhz),
            "per_pose_cycles": cop.cycles.tolist(), "per_pose_status": status_names(status_b),
            "breakdown_cycles_mean": {k: float(np.mean([b[k] for b in started])) if started
                                      else nan for k in PARTS},
            "polls_mean": float(np.mean([b["polls"] for b in started])) if started else nan,
            "accesses_per_ik": sorted({b["accesses"] for b in started}),
            "start_to_end_cycles": s2e, "coproc_cycles": coproc_cycles,
            "per_pose_breakdown": {k: [b[k] if b else None for b in parts] for k in PARTS},
            "csv_identical_to_fixed_model": same_bytes, "bus_err_poses": bus_err,
            "bus_rule_violations": len(cop.violations),
            "tool_point_error": _ee_errors_mm(robot, p_xyz, cop.q),
            "sim_seconds": cop.seconds, "edges": cop.edges},
        "speedup": {"mean": float(a_cyc.mean() / b_cyc.mean()),
                    "paper": PAPER_SYSTEM["speedup"]},
        "checks": {"passed": not problems, "problems": problems},
    }
    doc["wall_seconds"] = time.perf_counter() - t_start
    return doc


def _version(pkg: str) -> str:
    import importlib.metadata
    try:
        return importlib.metadata.version(pkg)
    except importlib.metadata.PackageNotFoundError:
        return "?"


def _compiler() -> str:
    try:
        r = subprocess.run([sysim.CROSS_GCC, "--version"], capture_output=True, text=True)
        return (r.stdout.splitlines() or ["?"])[0] + ", -O2, picolibc"
    except OSError:
        return "?"


def format_table(d: dict) -> str:
    """The experiment as a text table (system.txt)."""
    mhz, a, b, pap = d["clock_mhz"], d["software"], d["coproc"], d["paper"]
    bd = b["breakdown_cycles_mean"]
    rows = [("quantity", "measured (mean; min..max)", "paper (AT91M40800)"),
            (f"(a) software IK, cycles per IK", f"{a['cycles']['mean']:,.0f}; "
             f"{a['cycles']['min']:,.0f}..{a['cycles']['max']:,.0f}",
             f"{pap['software_ms'] * mhz * 1e3:,.0f}"),
            (f"(a) software IK at {mhz:g} MHz", f"{a['ms']['mean']:.2f} ms",
             f"{pap['software_ms']} ms"),
            (f"(b) co-processor period incl. driver, cycles", f"{b['cycles']['mean']:,.0f}; "
             f"{b['cycles']['min']:,.0f}..{b['cycles']['max']:,.0f}",
             f"{pap['period_ms'] * mhz * 1e3:,.0f}"),
            (f"(b) period at {mhz:g} MHz, {d['wait_states']} wait states",
             f"{b['us']['mean']:.1f} us", f"{pap['period_ms']} ms"),
            ("speed-up (a) / (b)", f"{d['speedup']['mean']:.1f}x", f"{pap['speedup']:.1f}x")]
    total = b["cycles"]["mean"]
    names = {"writes": f"  pose + current joint writes, Start ({len(WRITES) + 1} accesses)",
             "computing": "  computing (Start write -> STATUS read with DONE, polls incl.)",
             "reads": f"  joint reads ({len(JOINT_READS)} accesses)",
             "driver": "  driver: C code, double <-> Q3.12 conversions"}
    for k in PARTS:
        rows.append((names[k], f"{bd[k]:,.0f} cycles ({100 * bd[k] / total:.1f} %)", ""))
    rows.append(("  Start -> End (bus trace)", f"{', '.join(map(str, b['start_to_end_cycles']))}"
                 f" cycles", f"co-processor: {b['coproc_cycles']}"))
    rows.append(("(a) joints vs float golden model", f"max {a['max_rad_from_float_model']:.1e} rad",
                 f"<= {FLOAT_TOL_RAD:g} rad"))
    rows.append(("(b) output vs ikcordic ik --model fixed --follow",
                 "byte-identical" if b["csv_identical_to_fixed_model"] else "DIFFERENT", ""))
    for key, label in (("software", "(a)"), ("coproc", "(b)")):
        e = d[key]["tool_point_error"]
        rows.append((f"{label} tool-point error max / mean", f"{e['max_mm']:.3g} / "
                     f"{e['mean_mm']:.3g} mm ({e['solved']}/{d['points']} solved)",
                     "< 3 mm" if key == "coproc" else ""))
    w = [max(len(r[i]) for r in rows) for i in range(3)]
    lines = ["  ".join(c.ljust(w[i]) for i, c in enumerate(r)).rstrip() for r in rows]
    lines.insert(1, "  ".join("-" * x for x in w))
    lines += ["", f"{d['points']} circle points followed point to point; {d['cpu']}; "
              f"{d['compiler']}; simulated {a['edges'] + b['edges']:,} clocks in "
              f"{a['sim_seconds'] + b['sim_seconds']:.0f} s (Verilator)",
              "checks: " + ("all passed" if d["checks"]["passed"]
                            else "FAILED: " + "; ".join(d["checks"]["problems"]))]
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m ikcordic.tools.system",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("-o", "--output", default="build/system", help="output directory")
    ap.add_argument("--points", type=int, default=400, help="circle points (default 400)")
    ap.add_argument("--wait-states", type=int, default=PAPER_SYSTEM["wait_states"],
                    help="the bridge's wait states (default 3, the paper's)")
    ap.add_argument("--root", default=".", help="the repository (firmware/, sim/, gen/)")
    a = ap.parse_args(argv)
    if not 1 <= a.points <= 1000:
        ap.error(f"--points {a.points}: use 1..1000 (the job area holds about 1300 poses)")
    if not 0 <= a.wait_states <= 7:
        ap.error(f"--wait-states {a.wait_states}: use 0..7 (the co-processor is tested for them)")
    try:
        doc = run_experiment(Path(a.output), a.points, a.wait_states, Path(a.root))
    except (SystemCheckError, sysim.SystemSimError) as e:
        print(f"ikcordic system: error: {e}", file=sys.stderr)
        return 1
    print(format_table(doc))
    print(f"\nwrote {Path(a.output) / 'system.json'} and system.txt")
    return 0 if doc["checks"]["passed"] else 1


if __name__ == "__main__":
    raise SystemExit(main())
