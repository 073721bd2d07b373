"""`make system`: the paper's software-versus-co-processor experiment on a simulated host.

``python -m ikcordic.tools.system [-o build/system] [--points 400] [--wait-states 3]
[--bus native,axil]``

PicoRV32 (RV32IM, no FPU) at the paper's 48 MHz runs, over the paper's circle followed
point to point (``ikcordic circle``, 400 poses),

(a) ``firmware/ik_soft.c``: the IK in software, the golden model's algorithm in C (double,
    libm): the paper's 17.6 ms;
(b) ``firmware/ik_coproc.c``: the IK through the co-processor with ``gen/ikcordic_regs.h``
    and README.md's host code: ``ikc_solve()`` polling (``ik_coproc``), the
    interrupt-driven ``ikc_start()``/``ikc_irq_handler()``/``ikc_finish()`` with PicoRV32's
    IRQ (``ik_coproc_irq``), and ``ikc_step()`` pipelined, the next pose written while the
    co-processor works (``ik_coproc_pipe``): the paper's 7.5 ms calculation period. Each on every bus of
    ``--bus``: ``native``, the CPU's own bus and a bridge with the paper's three wait states
    (``sim/system/system_top.v``); ``axil``, ``picorv32_axi`` and the AXI4-Lite wrapper
    ``ikcordic_axil`` behind ``sim/system/axil_decoder.v`` (``system_axil_top.v``).

Checks (any failure is exit 1 with the reason): every (b)'s output, written as ``ikcordic ik``
writes it, is byte-identical to ``ikcordic ik --model fixed --follow`` on the same CSV; (a)'s
joints are within 1e-9 rad of ``ikcordic ik --follow`` (float golden model) with the same
statuses; (a) on the host without the co-processor (used for speed) takes the same cycles
and gives the same joints as on the whole system (first poses); no host-bus rule is broken
(on the AXI system, those of the wrapper's inner native bus), no SLVERR; STATUS never shows
BUS_ERR; Start -> End is the co-processor's cycle count; the interrupt-driven driver is
woken by one interrupt per pose and reads STATUS once, the polling one never sees ``irq``.

Writes ``system.json`` and ``system.txt`` (the table), the CSVs and the simulation logs into
the output directory. Cycles are the CPU's cycle counter around one IK call; the breakdown of
(b)'s period comes from the bus trace of the testbench.
"""

from __future__ import annotations

import argparse
import functools
import json
import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

from ikcordic.coproc.regmap import FLOAT_INPUTS, Reg, StatusBit, status_of_word
from ikcordic.model.circle import circle_errors_mm
from ikcordic.model.fk import JOINT_COLUMNS, POSE_COLUMNS
from ikcordic.model.float_ik import Status, status_names
from ikcordic.paper import PAPER
from ikcordic.robot import N_JOINTS, Robot
from ikcordic.rtlsim import host_system as sysim
from ikcordic.rtlsim.run import locked
from ikcordic.rtlsim.solver import default_cache
from ikcordic.tools.csvio import read_table, write_table

__all__ = ["PAPER_SYSTEM", "FLOAT_TOL_RAD", "CROSS_CHECK_POSES", "SystemCheckError",
           "model_dir", "breakdown", "run_experiment", "run_programs", "format_table", "main"]

#: The paper's figures for this experiment (AT91M40800 at 48 MHz, three wait states; from
#: ikcordic.paper.PAPER): not measured here.
PAPER_SYSTEM = {**{k: PAPER[k] for k in ("clock_mhz", "wait_states", "software_ms", "period_ms")},
                "speedup": PAPER["software_ms"] / PAPER["period_ms"]}
FLOAT_TOL_RAD = 1e-9
#: Poses of (a) also run on the whole system to show that the host-only model is the same.
CROSS_CHECK_POSES = 3
@functools.cache
def io_addresses() -> tuple[frozenset, frozenset]:
    """Native addresses of the accesses that write the inputs and read the joints, in any
    API's format: the fixed-point registers and every part of the float registers that
    show them."""
    from ikcordic.coproc.top import describe
    rm = describe(Robot.load("paper")).regmap
    parts = rm.float_parts()

    def of(names):
        return frozenset({rm[n].addr for n in names}
                         | {a for a, (f, _) in parts.items() if f.of in names})
    return of(FLOAT_INPUTS), of([f"JOINT_Q{i + 1}" for i in range(N_JOINTS)])
PARTS = ("writes", "computing", "reads", "driver")
#: Program (b)'s drivers (sysim.DRIVERS): README.md's polling ikc_solve*(), its
#: interrupt-driven variant and the pipelined ikc_step*()
DRIVERS = tuple(sysim.DRIVERS)
DRIVER_LABEL = {"polling": "polling", "irq": "interrupt", "pipelined": "pipelined"}
#: Program (b)'s APIs (sysim.APIS): the README's function, and the input path the bit-exact
#: model is told (``ikcordic ik --model fixed --input-path``) so that it sees what the
#: hardware saw
API_FUNCTION = {"double": "ikc_solve()", "float": "ikc_solve_f()", "fixed": "ikc_solve_q()"}
#: ... and per driver
DRIVER_FUNCTIONS = {
    "polling": API_FUNCTION,
    "irq": dict.fromkeys(API_FUNCTION, "ikc_start(), ikc_irq_handler(), ikc_finish()"),
    "pipelined": {"double": "ikc_step()", "float": "ikc_step_f()", "fixed": "ikc_step_q()"}}
API_INPUT_PATH = {"double": "binary64", "float": "binary32", "fixed": "fixed"}
#: What no function of the README's driver may reach on a CPU without an FPU: libgcc's
#: soft-float routines and libm.
SOFT_FLOAT = re.compile(r"__(?:add|sub|mul|div|neg|fix|fixuns|float|floatun|extend|trunc|eq|ne|"
                        r"lt|le|gt|ge|unord|cmp)[a-z]*[sdt]f\d?|floor|ceil|round|trunc|sqrt|"
                        r"sin|cos|atan2?|fabs|fmod")
BUS_LABEL = {"native": "native bus + bridge", "axil": "AXI4-Lite"}


class SystemCheckError(RuntimeError):
    """A check of the experiment failed."""


def say(msg: str) -> None:
    print(f"ikcordic system: {msg}", file=sys.stderr, flush=True)


def model_dir(coproc: bool, wait_states: int, bus: str = "native") -> Path:
    """Where the Verilator model is cached (shared by make system, make bench and the tests:
    ~/.cache/ikcordic/system or $IKCORDIC_CACHE/system)."""
    if bus != "native":
        return default_cache().parent / "system" / f"system-{bus}"
    return default_cache().parent / "system" / (f"system-ws{wait_states}" if coproc else "host")


def _model(root: Path, coproc: bool, wait_states: int, bus: str = "native") -> Path:
    d = model_dir(coproc, wait_states, bus)
    with locked(d):
        return sysim.build_model(root, d, wait_states=wait_states, coproc=coproc, bus=bus)


def breakdown(pose: sysim.Pose) -> dict | None:
    """Where one IK's cycles go, from its bus accesses: ``writes`` the 18 input writes and the
    Start write (CPU clocks with the access pending), ``computing`` from the end of the Start
    write to the end of the STATUS read that saw DONE or ERR (the host waiting: polls, or the
    interrupt, its handler and the wake-up), ``reads`` the joint reads, ``driver`` the rest
    (the C code: double <-> Q3.12 conversions, loops, call). ``handler``: the index of the
    interrupt handler's IRQ_PENDING read after Start (None if there is none). None for a pose
    that was not started (a value did not fit the format)."""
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
    handler = next((i for i, a in enumerate(acc) if s < i < e and not a.write
                    and a.address == Reg.IRQ_PENDING), None)
    inputs, joints = io_addresses()
    writes = sum(a.cycles for a in acc[:s + 1] if a.write and a.address in inputs | {Reg.CONTROL})
    reads = sum(a.cycles for a in acc[e + 1:] if not a.write and a.address in joints)
    computing = acc[e].ready - acc[s].ready
    end_edges = pose.done + pose.err
    out = {"writes": writes, "computing": computing, "reads": reads,
           "driver": pose.cycles - writes - computing - reads,
           "accesses": len(acc), "polls": sum(1 for a in acc[s + 1:e + 1]
                                              if a.address == Reg.STATUS),
           "handler": handler,
           "irq_to_handler": (acc[handler].valid - pose.irq[0]) if handler is not None
           and pose.irq else None,
           # the co-processor takes Start at the first edge of the strobe
           "start_to_end": (end_edges[0] - acc[s].strobe_first) if end_edges else None}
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
                   progress: bool = True, buses: tuple = sysim.BUSES) -> dict:
    """The programs over the paper's circle (``ikcordic circle --points``): see
    :func:`run_programs`."""
    out.mkdir(parents=True, exist_ok=True)
    circle = out / "circle.csv"
    _cli("circle", "--points", str(points), "-o", str(circle))
    doc = run_programs(circle, out, wait_states, root, progress=progress, buses=buses)
    doc["command"] = "make system" + ("" if buses == sysim.BUSES else
                                      f" SYSTEM_BUS={','.join(buses)}") + (
        "" if points == 400 else f" SYSTEM_ARGS='--points {points}'")
    (out / "system.json").write_text(json.dumps(doc, indent=1) + "\n")
    (out / "system.txt").write_text(format_table(doc) + "\n")
    return doc


def run_programs(poses_csv: Path, out: Path, wait_states: int = 3, root: Path = Path("."),
                 host_alone: bool = True, progress: bool = True,
                 buses: tuple = sysim.BUSES) -> dict:
    """The programs over the poses of ``poses_csv`` (as ``ikcordic ik --follow`` reads it):
    (a) on the native system, (b) polling and interrupt-driven on each of ``buses``; the
    checks and the figures. Returns the JSON document, whose ``checks`` say what failed
    (raises sysim.SystemSimError when a run fails). With ``host_alone``, (a) runs on the host
    without the co-processor (fast) and, for its first poses, on the whole system too."""
    if not buses or any(b not in sysim.BUSES for b in buses):
        raise SystemCheckError(f"buses {buses!r}: choose from {', '.join(sysim.BUSES)}")
    tell = say if progress else (lambda msg: None)
    t_start = time.perf_counter()
    robot = Robot.load("paper")
    out.mkdir(parents=True, exist_ok=True)
    float_csv = out / "float.csv"
    fixed_csv = {api: out / f"fixed-{path}.csv" for api, path in API_INPUT_PATH.items()}
    tell("the reference models (ikcordic ik --follow, float and --model fixed per input path)")
    for api, path in API_INPUT_PATH.items():
        _cli("ik", "--model", "fixed", "--input-path", path, "--follow", "--quiet",
             str(poses_csv), "-o", str(fixed_csv[api]))
    _cli("ik", "--follow", "--quiet", str(poses_csv), "-o", str(float_csv))
    table = read_table(str(poses_csv), required=POSE_COLUMNS, optional_groups=(JOINT_COLUMNS,))
    poses, _ = table.numbers(POSE_COLUMNS)
    q0 = np.zeros(N_JOINTS)                 # --follow starts from the first row's joints
    if table.column_index("q1") is not None:
        cur, present = table.numbers(JOINT_COLUMNS, allow_empty_rows=True, finite=True)
        q0 = cur[0] if present[0] else q0
    n = len(poses)
    links = (robot.l1, robot.l2, robot.l3, robot.l4)
    job = out / "job.hex"
    sysim.write_job(job, root, links, q0, poses)

    tell("firmware (riscv64-unknown-elf-gcc, picolibc)")
    images = sysim.build_firmware(root, out / "firmware")
    driver_functions = readme_functions(out / "firmware" / "ikc_host.inc")
    for api in sysim.APIS:
        for driver in DRIVERS:
            prog = sysim.coproc_program(api, driver)
            reached = soft_float_reached(out / "firmware" / "check" / f"{prog}.elf",
                                         driver_functions)
            if reached:
                raise SystemCheckError(f"{prog}: the README's driver reaches soft-float or "
                                       f"libm routines: {', '.join(sorted(reached))}")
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
    from ikcordic.coproc.top import IKCoprocessor
    coproc_cycles = IKCoprocessor(robot).cycles
    variants = []
    for bus in buses:
        model = whole if bus == "native" else _model(root, True, wait_states, bus)
        for api in sysim.APIS:
            for driver in DRIVERS:
                prog = sysim.coproc_program(api, driver)
                tell(f"(b) co-processor, {api}, {DRIVER_LABEL[driver]}, {BUS_LABEL[bus]}, "
                     f"{n} poses")
                r = sysim.run(model, images[prog], job, out / f"{prog}-{bus}.log",
                              program=prog, wait_states=wait_states, root=root, expect=n,
                              bus=bus)
                v, why = _coproc_variant(r, bus, api, driver, table, fixed_csv[api], out,
                                         robot, poses, coproc_cycles)
                variants.append(v)
                problems += why

    from ikcordic.tools.cli import ik_output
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

    mhz = PAPER_SYSTEM["clock_mhz"]
    a_cyc = soft.cycles.astype(float)
    for v in variants:
        v["speedup"] = float(a_cyc.mean() / v["cycles"]["mean"])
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
            "tool_point_error": _ee_errors_mm(robot, poses[:, :3], soft.q),
            "host_alone_equals_whole_system": same_host,
            "sim_seconds": soft.seconds, "edges": soft.edges},
        # the headline: the first variant (native bus, polling, when it ran); all of them
        "coproc": variants[0], "variants": variants,
        "speedup": {"mean": variants[0]["speedup"], "paper": PAPER_SYSTEM["speedup"]},
        "checks": {"passed": not problems, "problems": problems},
    }
    doc["wall_seconds"] = time.perf_counter() - t_start
    return doc


def readme_functions(host_c: Path) -> set[str]:
    """The functions the README's C (the firmware's extract of it) defines."""
    return set(re.findall(r"^(?:static\s+)?(?:[A-Za-z_]\w*\s+)+\**(ikc_\w+)\s*\(",
                          host_c.read_text(), re.M))


def soft_float_reached(elf: Path, functions: set[str]) -> set[str]:
    """The soft-float and libm routines (SOFT_FLOAT) that those of ``functions`` in ``elf``
    (the -fno-inline build of a program, firmware/Makefile's check/) call, directly or
    through other functions: from the disassembly's calls."""
    objdump = sysim.CROSS_GCC.replace("gcc", "objdump")
    r = subprocess.run([objdump, "-d", str(elf)], capture_output=True, text=True)
    if r.returncode:
        raise SystemCheckError(f"{objdump} -d {elf}: {r.stderr.strip()}")
    calls: dict[str, set[str]] = {}
    fn = None
    for line in r.stdout.splitlines():
        head = re.match(r"^[0-9a-f]+ <([^>]+)>:$", line)
        if head:
            fn = head[1]
            calls[fn] = set()
            continue
        call = re.search(r"\bj(?:al)?r?\s+(?:[a-z0-9]+,)?\s*[0-9a-f]+ <([^>+]+)[>+]", line)
        if fn and call and call[1] != fn:
            calls[fn].add(call[1])
    roots = [f for f in calls if f in functions]
    if not roots:
        raise SystemCheckError(f"{elf.name}: none of the README's functions in the disassembly "
                               "(inlined? the driver is built with -fno-inline)")
    seen, todo = set(), list(roots)
    while todo:
        f = todo.pop()
        if f not in seen:
            seen.add(f)
            todo += calls.get(f, ())
    return {f for f in seen if SOFT_FLOAT.fullmatch(f)}


def _coproc_variant(r: sysim.Run, bus: str, api: str, driver: str, table, fixed_csv: Path,
                    out: Path, robot, poses, coproc_cycles: int) -> tuple[dict, list]:
    """One run of program (b): its checks (problems) and figures."""
    from ikcordic.tools.cli import ik_output
    name = f"(b) {api}, {DRIVER_LABEL[driver]}, {BUS_LABEL[bus]}"
    problems = []
    # The README's driver on the hardware against the bit-exact model, byte for byte.
    # A STATUS word of 0 is a pose the driver could not send: invalid, as --model fixed says.
    status = np.array([int(status_of_word(w)) if w else int(Status.INVALID) for w in r.status],
                      dtype=np.int64)
    csv = out / f"{sysim.coproc_program(api, driver)}-{bus}.csv"
    write_table(str(csv), *ik_output(table, r.q, status))
    same_bytes = csv.read_bytes() == fixed_csv.read_bytes()
    if not same_bytes:
        problems.append(f"{name}: {csv} differs from ikcordic ik --model fixed --input-path "
                        f"{API_INPUT_PATH[api]} --follow ({fixed_csv})")
    bus_err = int(np.count_nonzero(r.status & StatusBit.BUS_ERR.mask))
    if bus_err:
        problems.append(f"{name}: STATUS showed BUS_ERR on {bus_err} poses")
    parts = [breakdown(p) for p in r.poses]
    started = [b for b in parts if b is not None]
    solved = [b for b, p in zip(parts, r.poses) if b is not None and p.done]
    s2e = sorted({b["start_to_end"] for b in started if b["start_to_end"] is not None})
    if any(b["start_to_end"] != coproc_cycles for b in solved):
        problems.append(f"{name}: Start -> End took {s2e} cycles, the co-processor's is "
                        f"{coproc_cycles}")
    # The interrupt did the waking: one irq per started pose, handled (IRQ_PENDING read) and
    # one STATUS read after it; the polling driver never enables it.
    irqs = [len(p.irq) for p, b in zip(r.poses, parts) if b is not None]
    if driver == "irq":
        if irqs != [1] * len(started) or any(b["handler"] is None for b in started):
            problems.append(f"{name}: not one handled interrupt per started pose")
        if any(b["polls"] != 1 for b in started):
            problems.append(f"{name}: STATUS read more than once after Start (polling?)")
    elif any(irqs):
        problems.append(f"{name}: the irq line rose, but this driver does not enable it")
    nan = float("nan")
    cyc = r.cycles.astype(float)
    mhz = PAPER_SYSTEM["clock_mhz"]
    handler = [b["irq_to_handler"] for b in started if b.get("irq_to_handler") is not None]
    return {
        "program": f"firmware/ik_coproc.c as {sysim.coproc_program(api, driver)} "
                   f"(README.md's {DRIVER_FUNCTIONS[driver][api]})",
        "bus": bus, "api": api, "driver": driver, "label": name,
        "cycles": _stats(cyc), "us": _stats(cyc / mhz),
        "per_pose_cycles": r.cycles.tolist(), "per_pose_status": status_names(status),
        "breakdown_cycles_mean": {k: float(np.mean([b[k] for b in started])) if started
                                  else nan for k in PARTS},
        "polls_mean": float(np.mean([b["polls"] for b in started])) if started else nan,
        "irq_to_handler_cycles_mean": float(np.mean(handler)) if handler else None,
        "accesses_per_ik": sorted({b["accesses"] for b in started}),
        "start_to_end_cycles": s2e, "coproc_cycles": coproc_cycles,
        "per_pose_breakdown": {k: [b[k] if b else None for b in parts] for k in PARTS},
        "csv_identical_to_fixed_model": same_bytes, "bus_err_poses": bus_err,
        "bus_rule_violations": len(r.violations),
        "tool_point_error": _ee_errors_mm(robot, poses[:, :3], r.q),
        "sim_seconds": r.seconds, "edges": r.edges}, problems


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
    mhz, a, pap = d["clock_mhz"], d["software"], d["paper"]
    rows = [("quantity", "measured (mean; min..max)", "paper (AT91M40800)"),
            ("(a) software IK, cycles per IK", f"{a['cycles']['mean']:,.0f}; "
             f"{a['cycles']['min']:,.0f}..{a['cycles']['max']:,.0f}",
             f"{pap['software_ms'] * mhz * 1e3:,.0f}"),
            (f"(a) software IK at {mhz:g} MHz (native bus)", f"{a['ms']['mean']:.2f} ms",
             f"{pap['software_ms']} ms")]
    for b in d["variants"]:
        bd, total = b["breakdown_cycles_mean"], b["cycles"]["mean"]
        wait = (f"{b['polls_mean']:.1f} polls" if b["driver"] != "irq" else
                f"irq -> handler {b['irq_to_handler_cycles_mean']:.0f} cycles")
        rows += [(f"{b['label']}: period incl. driver, cycles",
                  f"{total:,.0f}; {b['cycles']['min']:,.0f}..{b['cycles']['max']:,.0f}",
                  f"{pap['period_ms'] * mhz * 1e3:,.0f}"),
                 (f"  period at {mhz:g} MHz, speed-up (a) / (b)",
                  f"{b['us']['mean']:.1f} us, {b['speedup']:.1f}x",
                  f"{pap['period_ms']} ms, {pap['speedup']:.1f}x"),
                 ("  writes / computing / reads / driver",
                  " / ".join(f"{bd[k]:,.0f}" for k in PARTS)
                  + f" cycles (driver {100 * bd['driver'] / total:.1f} %)", ""),
                 ("  Start -> End; waiting", f"{', '.join(map(str, b['start_to_end_cycles']))}"
                  f" cycles; {wait}", f"co-processor: {b['coproc_cycles']}"),
                 ("  output vs ikcordic ik --model fixed --follow",
                  "byte-identical" if b["csv_identical_to_fixed_model"] else "DIFFERENT", "")]
    rows.append(("(a) joints vs float golden model", f"max {a['max_rad_from_float_model']:.1e} rad",
                 f"<= {FLOAT_TOL_RAD:g} rad"))
    for key, label in (("software", "(a)"), ("coproc", "(b)")):
        e = d[key]["tool_point_error"]
        rows.append((f"{label} tool-point error max / mean", f"{e['max_mm']:.3g} / "
                     f"{e['mean_mm']:.3g} mm ({e['solved']}/{d['points']} solved)",
                     "< 3 mm" if key == "coproc" else ""))
    w = [max(len(r[i]) for r in rows) for i in range(3)]
    lines = ["  ".join(c.ljust(w[i]) for i, c in enumerate(r)).rstrip() for r in rows]
    lines.insert(1, "  ".join("-" * x for x in w))
    runs = [a] + d["variants"]
    lines += ["", f"{d['points']} circle points followed point to point; {d['cpu']}; "
              f"{d['compiler']}; simulated {sum(r['edges'] for r in runs):,} clocks in "
              f"{sum(r['sim_seconds'] for r in runs):.0f} s (Verilator)",
              "computing: Start write -> STATUS read with DONE (polls, or interrupt, handler "
              "and wake-up); driver: the C code (loops, calls; the co-processor converts "
              "the floats)",
              "checks: " + ("all passed" if d["checks"]["passed"]
                            else "FAILED: " + "; ".join(d["checks"]["problems"]))]
    return "\n".join(lines)


def _n(x: float) -> str:
    """A count as the docs write it (a thin gap every three digits)."""
    return f"{x:,.0f}".replace(",", " ")


def _span(c: dict) -> str:
    return f"{_n(c['mean'])}; {_n(c['min'])}..{_n(c['max'])}"


def markdown_results(docs: list[dict]) -> str:
    """docs/system.md's results: the table of every program and the breakdown of (b)."""
    d = docs[0]
    mhz, a, pap = d["clock_mhz"], d["software"], d["paper"]
    rows = ["| quantity | measured (mean; min..max) | paper (AT91M40800) |", "|---|---|---|",
            f"| (a) software IK, cycles per IK | {_span(a['cycles'])} | "
            f"{_n(pap['software_ms'] * mhz * 1e3)} |",
            f"| (a) software IK at {mhz:g} MHz | **{a['ms']['mean']:.2f} ms** | "
            f"{pap['software_ms']} ms |"]
    for v in d["variants"]:
        rows += [f"| {v['label']}: period incl. driver, cycles | {_span(v['cycles'])} | "
                 f"{_n(pap['period_ms'] * mhz * 1e3)} |",
                 f"| — period at {mhz:g} MHz; speed-up (a) / (b), against the paper's | "
                 f"**{v['us']['mean']:.1f} µs; {v['speedup']:.0f}×**, "
                 f"{v['speedup'] / pap['speedup']:.0f}× the paper's | "
                 f"{pap['period_ms']} ms; {pap['speedup']:.1f}× |"]
    s2e = sorted({c for v in d["variants"] for c in v["start_to_end_cycles"]})
    ok = all(v["csv_identical_to_fixed_model"] for v in d["variants"])
    ea, eb = a["tool_point_error"], d["coproc"]["tool_point_error"]
    rows += [f"| Start → End (bus trace), every variant | {', '.join(map(str, s2e))} cycles "
             f"(the computations that ended; {d['coproc']['coproc_cycles']} for a solved "
             f"pose) | co-processor: {d['coproc']['coproc_cycles']} |",
             f"| (a) joints vs float golden model | max {a['max_rad_from_float_model']:.1e} rad "
             f"| ≤ {FLOAT_TOL_RAD:g} rad |",
             "| (b) output vs `ikcordic ik --model fixed --input-path <its API's> --follow`, "
             f"every variant | {'byte-identical' if ok else 'DIFFERENT'} | |",
             f"| (a) / (b) tool-point error max / mean | {ea['max_mm']:.2g} / "
             f"{ea['mean_mm']:.2g} mm; {eb['max_mm']:.3g} / {eb['mean_mm']:.3g} mm | < 3 mm |",
             "", "Where (b)'s period goes (cycles per IK, mean; from the bus trace):", "",
             "| (b) | writes (inputs + Start) | computing (Start → STATUS read with DONE) | "
             "joint reads | driver (C) | waiting |", "|---|---|---|---|---|---|"]
    for v in d["variants"]:
        bd, total = v["breakdown_cycles_mean"], v["cycles"]["mean"]
        wait = (f"{v['polls_mean']:.1f} STATUS polls" if v["driver"] != "irq" else
                f"one interrupt; irq → handler {v['irq_to_handler_cycles_mean']:.0f} cycles")
        rows.append(f"| {v['label'].removeprefix('(b) ')} | {_n(bd['writes'])} | "
                    f"{_n(bd['computing'])} | {_n(bd['reads'])} | {_n(bd['driver'])} "
                    f"({100 * bd['driver'] / total:.1f} %) | {wait} |")
    return "\n".join(rows) + "\n"


def markdown_summary(docs: list[dict]) -> str:
    """README.md's summary of the same run: the period of each API on each bus."""
    d = docs[0]
    mhz, a, pap = d["clock_mhz"], d["software"], d["paper"]
    rows = [f"| per IK, {mhz:g} MHz | PicoRV32 here | speed-up over (a) | the paper (AT91M40800) |",
            "|---|---|---|---|",
            f"| (a) software IK | {_n(a['cycles']['mean'])} cycles = **{a['ms']['mean']:.2f} "
            f"ms** | | {pap['software_ms']} ms |"]
    for v in d["variants"]:
        rows.append(f"| {v['label']} | {_n(v['cycles']['mean'])} cycles = "
                    f"**{v['us']['mean']:.1f} µs** | {v['speedup']:.0f}× | "
                    + (f"{pap['period_ms']} ms ({pap['speedup']:.1f}×)" if v is d["variants"][0]
                       else "") + " |")
    return "\n".join(rows) + "\n"


def write_docs(doc: dict, root: Path = Path(".")) -> list[Path]:
    """Rewrite the sections of docs/system.md and README.md made from this run."""
    from ikcordic.emit.docsections import write_results
    return (write_results(root, "system-results", [doc], markdown_results, "system")
            + write_results(root, "system-summary", [doc], markdown_summary, "system"))


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m ikcordic.tools.system",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("-o", "--output", default="build/system", help="output directory")
    ap.add_argument("--points", type=int, default=400, help="circle points (default 400)")
    ap.add_argument("--wait-states", type=int, default=PAPER_SYSTEM["wait_states"],
                    help="the bridge's wait states (default 3, the paper's)")
    ap.add_argument("--bus", default=",".join(sysim.BUSES),
                    help="the co-processor's bus(es) for (b), comma-separated: native (the "
                         "bridge to the paper's bus), axil (picorv32_axi + ikcordic_axil); "
                         "default both")
    ap.add_argument("--root", default=".", help="the repository (firmware/, sim/, gen/)")
    ap.add_argument("--write-docs", action="store_true",
                    help="also rewrite the results in docs/system.md and README.md")
    a = ap.parse_args(argv)
    buses = tuple(dict.fromkeys(b.strip() for b in a.bus.split(",") if b.strip()))
    if not buses or any(b not in sysim.BUSES for b in buses):
        ap.error(f"--bus {a.bus!r}: a comma-separated list of {', '.join(sysim.BUSES)}")
    if not 1 <= a.points <= 1000:
        ap.error(f"--points {a.points}: use 1..1000 (the job area holds about 1300 poses)")
    if not 0 <= a.wait_states <= 7:
        ap.error(f"--wait-states {a.wait_states}: use 0..7 (the co-processor is tested for them)")
    try:
        doc = run_experiment(Path(a.output), a.points, a.wait_states, Path(a.root),
                             buses=buses)
    except (SystemCheckError, sysim.SystemSimError) as e:
        print(f"ikcordic system: error: {e}", file=sys.stderr)
        return 1
    print(format_table(doc))
    print(f"\nwrote {Path(a.output) / 'system.json'} and system.txt")
    if a.write_docs and doc["checks"]["passed"]:
        for path in write_docs(doc, Path(a.root)):
            print(f"wrote {path}")
    return 0 if doc["checks"]["passed"] else 1


if __name__ == "__main__":
    raise SystemExit(main())
