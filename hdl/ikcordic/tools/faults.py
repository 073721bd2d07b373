"""``make faults``: a fault-injection campaign on the generated co-processor.

    python -m ikcordic.tools.faults                       # FAULTS_N upsets, FAULTS_SEED
    python -m ikcordic.tools.faults --check               # the co-processor with the check
    python -m ikcordic.tools.faults -n 2000 --seed 3 -o build/faults.json

Each run is one computation (with ``--check``: to STATUS.CHECKED) of a random regular pose (``accuracy.regular_joints``; current
joints within 0.05 rad of the pose's) on the generated Verilog in Verilator, driven over the
native bus, with one fault (``rtlsim.cocotb_faults``):

- **single-event upsets**: one bit of one flip-flop, or one stored bit of the microcode ROM,
  flipped at a random cycle of the computation (ROM: in the cycle its word is read). The
  upsets are spread evenly over the five locations (``rtlsim.fault_sites.LOCATIONS``: the
  cores, the register file, the CM, the ROM, the rest of the IO), uniformly over the bits of
  each, so that each location's rate is measured with the same confidence;
- **stuck-at faults**: each bit of each core output (results, ``err``, ``rdy``) held at 0 and
  at 1 for the whole computation;
- a few fault-free control runs, which must give the bit-exact model's joints.

A run is **masked** (End, joints equal to the fault-free run's, i.e. the bit-exact model's),
**detected** (Err), **hang** (neither End nor Err in twice the computation's cycles: a host's
time-out sees it) or **silent wrong** (End with other joints: a wrong result that nothing
flags). With ``--check`` the host reads the joints at CHECKED, not at End. The report gives runs by location and outcome, the ERR_CODEs that detected them, each
silent wrong run's site with the tool-point distance and joint distance it caused, and the
diagnostic coverage, detected / (runs not masked). The plan is drawn from the seed alone: the
same seed and count give the same runs and the same table.

Exit status 1 if a control run is not masked or an injection did not take (the campaign's
own checks); with ``--no-silent`` also if any run is silent wrong.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ikcordic.coproc.regmap import CURRENT_BASE, POSE_BASE, ErrCode, StatusBit
from ikcordic.coproc.top import IKCoprocessor
from ikcordic.cores.fixed import CoreConfig
from ikcordic.cores.units import KINDS
from ikcordic.ik.equations import CURRENT_INPUTS, POSE_INPUTS
from ikcordic.ik.solvers import FixedSolver, fixed_inputs
from ikcordic.model.fk import fk
from ikcordic.model.float_ik import wrap_angle
from ikcordic.robot import Robot
from ikcordic.rtlsim.fault_sites import LOCATIONS, ROM_REGISTERS, design_sites
from ikcordic.rtlsim.run import SimulationError, run_module
from ikcordic.tools.accuracy import regular_joints

__all__ = ["OUTCOMES", "Campaign", "plan", "classify", "table", "run_campaign", "main"]

OUTCOMES = ("masked", "detected", "hang", "silent wrong")
STUCK = "core outputs (stuck-at)"
#: fault-free control runs per campaign (at least; one per 200 upsets)
CONTROLS = 4


@dataclass
class Campaign:
    robot: Robot
    cfg: CoreConfig
    n: int
    seed: int
    stuck: bool = True
    #: the design's Verilog (default: generated for robot, cfg and check)
    verilog: str | None = None
    #: a co-processor that checks its results (``coproc.top.describe``'s ``check``)
    check: bool = False

    def __post_init__(self):
        if self.n < 0:
            raise ValueError(f"the number of upsets must be >= 0, got {self.n}")
        from ikcordic.coproc.top import describe
        self.description = describe(self.robot, self.cfg, check=self.check)
        self.top = IKCoprocessor(self.robot, self.cfg, description=self.description)
        if self.verilog is None:
            from ikcordic.emit.generate import verilog_text
            self.verilog = verilog_text("ikcordic_top", self.cfg, self.robot,
                                        description=self.description)
        self.sites = design_sites(self.verilog, "ikcordic_top")


def _stuck_sites(c: Campaign):
    """(path, width) of every core output flip-flop: results, err, rdy."""
    outs = {}
    for kind in KINDS:
        for port in kind.results + ("rdy", "err"):
            outs[(kind.name, port)] = True
    return [(f.path, f.width) for f in c.sites.flops
            if len(f.path) == 2 and (f.path[0], f.path[1]) in outs]


def plan(c: Campaign) -> list[dict]:
    """The campaign's runs in order: controls first, then upsets, then stuck-at faults; each
    with its pose and current joints (codes), its fault and where it is."""
    rng = np.random.default_rng(c.seed)
    faults = [{"kind": "none", "location": "control"}
              for _ in range(max(CONTROLS, c.n // 200))]
    ucode = c.top.ucode
    by_loc = {loc: [f for f in c.sites.flops if f.location == loc] for loc in LOCATIONS}
    # cycle k lies between the k-th and the next rising edge after the Start edge; End (with
    # the check: CHECKED) is seen after edge cycles - 1 (+ check_cycles): no cycle after it
    cycles = c.top.cycles - 1 + c.top.check_cycles
    for k in range(c.n):
        loc = LOCATIONS[k % len(LOCATIONS)]
        if loc == "ROM":
            # word 0 is a constant of the CM (loaded outside RUN), so ROM words 1 .. T-1;
            # bit == word width is the word's parity bit
            word = int(rng.integers(1, len(ucode)))
            bit = int(rng.integers(0, ucode.layout.size + 1))
            parity = bit == ucode.layout.size
            reg = ROM_REGISTERS[1 if parity else 0]
            # read in cycle word - 1 of the first computation, or (a word of the check's
            # nodes, after the IK's) of the second, which begins after End's edge
            first = word < c.top.schedule.ik_length
            cycle = word - 1 if first else c.top.cycles - 1 + word - 1
            faults.append({"kind": "rom", "location": loc, "path": ["cm", reg],
                           "bit": 0 if parity else bit, "cycle": cycle,
                           "expect": ucode.parity(word) if parity else ucode.packed(word),
                           "site": f"ROM word {word} bit {bit}"})
            continue
        flops = by_loc[loc]
        weights = np.array([f.width for f in flops], dtype=float)
        f = flops[int(rng.choice(len(flops), p=weights / weights.sum()))]
        bit = int(rng.integers(0, f.width))
        faults.append({"kind": "seu", "location": loc, "path": list(f.path), "bit": bit,
                       "cycle": int(rng.integers(0, cycles)), "site": f"{f.name}[{bit}]"})
    if c.stuck:
        for path, width in _stuck_sites(c):
            for bit in range(width):
                for v in (0, 1):
                    faults.append({"kind": "stuck", "location": STUCK, "path": list(path),
                                   "bit": bit, "value": v,
                                   "site": f"{'.'.join(path)}[{bit}] stuck at {v}"})
    q = regular_joints(c.robot, c.cfg.fmt, rng, len(faults))
    cur = q + rng.uniform(-0.05, 0.05, q.shape)
    p, R = fk(c.robot, q)
    codes, valid = fixed_inputs(p, R, cur, c.cfg.fmt)
    if not valid.all():
        raise ValueError("a regular pose does not fit the format (the robot is too large)")
    pose = np.stack([codes[k] for k in POSE_INPUTS], 1)
    current = np.stack([codes[k] for k in CURRENT_INPUTS], 1)
    return [dict(f, pose=[int(x) for x in pose[i]], current=[int(x) for x in current[i]])
            for i, f in enumerate(faults)]


def _reference(c: Campaign, runs):
    """The fault-free joints (codes) of each run's pose: the bit-exact model's."""
    codes = {k: np.array([r["pose"][i] for r in runs], dtype=np.int64)
             for i, k in enumerate(POSE_INPUTS)}
    codes.update({k: np.array([r["current"][i] for r in runs], dtype=np.int64)
                  for i, k in enumerate(CURRENT_INPUTS)})
    res = FixedSolver(c.robot, c.cfg).solve_codes(codes, np.ones(len(runs), bool))
    if (res.status != 0).any():
        raise ValueError("the bit-exact model does not solve every regular pose of the plan")
    return c.cfg.fmt.to_code(res.q).astype(np.int64), res.q


def simulate(c: Campaign, runs, sim: str = "verilator", cache: Path | None = None,
             progress: bool = True, build: tuple[Path, Path] | None = None) -> list[dict]:
    """Run the plan in the simulator; one result row per run. ``build``: (Verilog file,
    build directory) of ``c.verilog`` to use instead of the cache's (the tests' build)."""
    if build is None:
        from ikcordic.rtlsim.solver import default_cache
        build = _source(c, sim, cache or default_cache())
    src, build_dir = build
    with tempfile.TemporaryDirectory(prefix="ikcordic-faults-") as tmp:
        out, job = Path(tmp) / "rows.jsonl", Path(tmp) / "job.json"
        job.write_text(json.dumps({
            "width": c.cfg.width, "pose_base": POSE_BASE, "current_base": CURRENT_BASE,
            "timeout": 2 * (c.top.cycles + c.top.check_cycles), "out": str(out),
            "check": c.check,
            "runs": [{"pose": r["pose"], "current": r["current"],
                      "fault": {k: r[k] for k in ("kind", "path", "bit", "cycle", "value",
                                                  "expect") if k in r}} for r in runs]}))
        if progress:
            print(f"make faults: {len(runs)} runs on {sim} ...", file=sys.stderr, flush=True)
        tests, failed, log = run_module(sim, src, "ikcordic_top",
                                        "ikcordic.rtlsim.cocotb_faults", build_dir,
                                        env={"IKCORDIC_FAULTS_JOB": str(job)},
                                        log_name="faults")
        rows = [json.loads(line) for line in open(out)] if out.is_file() else []
    if failed or len(rows) != len(runs):
        raise SimulationError(sim, f"the campaign stopped after {len(rows)} of {len(runs)} "
                              "runs", log)
    return rows


def _source(c: Campaign, sim: str, cache: Path) -> tuple[Path, Path]:
    """The campaign's Verilog in a cache directory named by its hash (one build each)."""
    import hashlib
    if sim == "ghdl":
        raise ValueError("the campaign runs on a Verilog simulator (the sites are Verilog's)")
    build_dir = cache / sim / hashlib.sha256(c.verilog.encode()).hexdigest()[:16]
    src = build_dir / "ikcordic_top.v"
    if not src.is_file():
        build_dir.mkdir(parents=True, exist_ok=True)
        tmp = src.with_suffix(".tmp")
        tmp.write_text(c.verilog)
        tmp.replace(src)
    return src, build_dir


def classify(c: Campaign, runs, rows) -> list[dict]:
    """Each run's outcome, with what it caused when it is silent wrong."""
    ref, q_ref = _reference(c, runs)
    fmt, out = c.cfg.fmt, []
    for i, (run, row) in enumerate(zip(runs, rows)):
        rec = {k: run[k] for k in ("kind", "location", "site", "cycle") if k in run}
        if row.get("inject_error"):
            rec["outcome"] = "inject error"
            rec["error"] = row["inject_error"]
        elif row["ended"] is None:
            rec["outcome"] = "hang"
        elif row["status"] & StatusBit.ERR.mask:
            rec["outcome"] = "detected"
            rec["err_code"] = int(row["err_code"])
        elif row["joints"] is not None and np.array_equal(row["joints"], ref[i]):
            rec["outcome"] = "masked"
        else:
            rec["outcome"] = "silent wrong"
            if row["joints"] is not None:
                q = fmt.to_float(np.array(row["joints"], dtype=np.int64))
                p, R = fk(c.robot, q[None])
                p0, R0 = fk(c.robot, q_ref[i][None])
                cosang = np.clip((np.trace(R[0].T @ R0[0]) - 1) / 2, -1, 1)
                rec.update(tool_mm=float(np.linalg.norm(p[0] - p0[0]) * 1e3),
                           rot_deg=float(np.degrees(np.arccos(cosang))),
                           joint_rad=float(np.abs(wrap_angle(q - q_ref[i])).max()))
        out.append(rec)
    return out


def _err_name(code: int) -> str:
    try:
        return ErrCode(code).name
    except ValueError:
        return "NODE" if code >= 16 else f"{code:#x}"


def summary(records) -> dict:
    locs = [x for x in ("control",) + LOCATIONS + (STUCK,)
            if any(r["location"] == x for r in records)]
    counts = {loc: {o: 0 for o in OUTCOMES} for loc in locs}
    codes = {loc: {} for loc in locs}
    for r in records:
        if r["outcome"] in OUTCOMES:
            counts[r["location"]][r["outcome"]] += 1
        if r["outcome"] == "detected":
            name = _err_name(r["err_code"])
            codes[r["location"]][name] = codes[r["location"]].get(name, 0) + 1
    upsets = [r for r in records if r["kind"] in ("seu", "rom")]
    bad = [r for r in upsets if r["outcome"] != "masked"]
    det = sum(r["outcome"] == "detected" for r in bad)
    return {"counts": counts, "err_codes": codes, "upsets": len(upsets),
            "silent_wrong": sum(r["outcome"] == "silent wrong" for r in records),
            "coverage": det / len(bad) if bad else math.nan,
            "failures": [r for r in records
                         if r["outcome"] == "inject error"
                         or (r["location"] == "control" and r["outcome"] != "masked")]}


def table(s: dict) -> str:
    """The campaign's table: runs by location and outcome, with the ERR_CODEs."""
    lines = ["| location | runs | " + " | ".join(OUTCOMES) + " | detected by (ERR_CODE) |",
             "|---|---:|" + "---:|" * len(OUTCOMES) + "---|"]
    total = {o: 0 for o in OUTCOMES}
    for loc, c in s["counts"].items():
        codes = ", ".join(f"{k} {v}" for k, v in sorted(s["err_codes"][loc].items(),
                                                        key=lambda kv: -kv[1]))
        lines.append(f"| {loc} | {sum(c.values())} | " +
                     " | ".join(str(c[o]) for o in OUTCOMES) + f" | {codes} |")
        if loc != "control":
            for o in OUTCOMES:
                total[o] += c[o]
    lines.append(f"| **all faults** | {sum(total.values())} | " +
                 " | ".join(str(total[o]) for o in OUTCOMES) + " | |")
    return "\n".join(lines)


def silent_table(records, limit: int = 20) -> str:
    bad = sorted((r for r in records if r["outcome"] == "silent wrong"),
                 key=lambda r: -r.get("tool_mm", math.inf))
    if not bad:
        return "No silent wrong run."
    lines = ["| site | cycle | tool point off (mm) | orientation off (°) | largest joint "
             "difference (rad) |", "|---|---:|---:|---:|---:|"]
    for r in bad[:limit]:
        lines.append(f"| {r['site']} | {r.get('cycle', '-')} | {r.get('tool_mm', math.nan):.1f} "
                     f"| {r.get('rot_deg', math.nan):.1f} | {r.get('joint_rad', math.nan):.3f} |")
    if len(bad) > limit:
        lines.append(f"| ({len(bad) - limit} more) | | | | |")
    return "\n".join(lines)


def run_campaign(robot: Robot, cfg: CoreConfig, n: int, seed: int, sim: str = "verilator",
                 stuck: bool = True, cache: Path | None = None, progress: bool = True,
                 verilog: str | None = None, build: tuple[Path, Path] | None = None,
                 check: bool = False):
    """Plan, simulate and classify: (campaign, per-run records, :func:`summary`)."""
    c = Campaign(robot, cfg, n, seed, stuck, verilog, check)
    runs = plan(c)
    rows = simulate(c, runs, sim, cache, progress, build)
    records = classify(c, runs, rows)
    return c, records, summary(records)


def report(s: dict, records, seed: int, stuck: bool, check: bool = False) -> str:
    """The campaign's results in markdown (the table, the coverage, the worst silent runs)."""
    head = (f"`make faults` (seed {seed}, {s['upsets']} upsets"
            f"{', every stuck-at fault of the core outputs' if stuck else ''}; ikcordic_top "
            f"{'with' if check else 'without'} the self-check, in Verilator):")
    cov = (f"Diagnostic coverage of the upsets (detected / not masked): "
           f"**{100 * s['coverage']:.1f} %**; silent wrong runs: **{s['silent_wrong']}** "
           f"({sum(r['outcome'] == 'silent wrong' for r in records if r['kind'] != 'stuck')}"
           " of them upsets).")
    return "\n\n".join([head, table(s), cov, "The silent wrong runs that moved the tool point "
                         "furthest:", silent_table(records, 10)]) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m ikcordic.tools.faults",
                                 description="fault-injection campaign on the co-processor")
    ap.add_argument("-n", type=int, default=os.environ.get("FAULTS_N", "10000"),
                    help="single-event upsets (default FAULTS_N or 10000)")
    ap.add_argument("--seed", type=int, default=os.environ.get("FAULTS_SEED", "1"),
                    help="the plan's seed (default FAULTS_SEED or 1)")
    ap.add_argument("--no-stuck", action="store_true", help="no stuck-at runs")
    ap.add_argument("--check", action="store_true",
                    help="the co-processor with the self-check (the host waits for CHECKED)")
    ap.add_argument("--sim", default="verilator")
    ap.add_argument("-o", "--output", type=Path, help="write every run's record as JSON")
    ap.add_argument("--no-silent", action="store_true",
                    help="exit 1 if any run is silent wrong")
    ap.add_argument("--write-docs", action="store_true",
                    help="also rewrite the results section of docs/faults.md")
    args = ap.parse_args(argv)
    try:
        c, records, s = run_campaign(Robot.load("paper"), CoreConfig(), args.n, args.seed,
                                     args.sim, not args.no_stuck, check=args.check)
    except (ValueError, SimulationError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    text = report(s, records, args.seed, not args.no_stuck, args.check)
    print(text)
    if args.output:
        args.output.parent.mkdir(parents=True, exist_ok=True)
        tmp = args.output.with_suffix(".tmp")
        tmp.write_text(json.dumps({"seed": args.seed, "n": args.n, "summary": {
            k: v for k, v in s.items() if k != "failures"}, "runs": records}, indent=1))
        tmp.replace(args.output)
    for f in s["failures"]:
        print(f"error: campaign check failed: {f}", file=sys.stderr)
    if s["failures"]:
        return 1
    if args.write_docs:
        from ikcordic.emit.docsections import write_sections
        section = "faults-check-results" if args.check else "faults-results"
        for path in write_sections(Path("."), {section: text}):
            print(f"wrote {path}")
    return 1 if args.no_silent and s["silent_wrong"] else 0


if __name__ == "__main__":
    sys.exit(main())
