"""`ikcordic ik --model rtl`: the generated co-processor in an HDL simulator, driven over its
host bus by a cocotb host, one pose after the other.

``bus``: ``native`` (the top, ``ikcordic.rtlsim.bus.HostBus`` with wait states) or a
wrapper, ``axil`` / ``wb`` (``ikcordic.rtlsim.std_bus``: third-party bus models). ``check``:
the design with the self-check (``generate --check``); the host waits for CHECKED or Err
after End, takes only checked joints, and reads the residuals (VALUE_FK_E_*) of each row the
check ran on (``last_rows``).

The host side does what a real host does before writing a pose: it refuses poses that are
not finite or do not fit the register format (status ``invalid``, never sent); everything
else, a rotation that is not a rotation included (STATUS.INVALID), is decided by the
hardware and read back from STATUS and JOINT_Qn.
Inputs go in exactly as :func:`ikcordic.ik.solvers.fixed_inputs` codes them, so for any
input the result equals the bit-exact model's (`--model fixed`).
"""

from __future__ import annotations

import hashlib
import json
import os
import sys
import tempfile
import threading
from pathlib import Path

import numpy as np

from ikcordic.coproc.regmap import status_of_word
from ikcordic.cores.fixed import CoreConfig
from ikcordic.ik.equations import CURRENT_INPUTS, POSE_INPUTS
from ikcordic.ik.fkcheck import DIRECTION_RESIDUALS, POSITION_RESIDUALS
from ikcordic.ik.solvers import fixed_inputs
from ikcordic.branches import N_BRANCHES
from ikcordic.model.float_ik import Status, branch_status, only_solutions
from ikcordic.robot import N_JOINTS, Robot
from ikcordic.rtlsim.run import SimulationError, run_module

__all__ = ["RtlSolver", "SimulationError", "default_cache", "DESIGNS"]

#: --bus -> the generated design it simulates
DESIGNS = {"native": "ikcordic_top", "axil": "ikcordic_axil", "wb": "ikcordic_wb"}


def default_cache() -> Path:
    root = os.environ.get("IKCORDIC_CACHE") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "ikcordic")
    return Path(root) / "rtl"


def _status_of(row: dict) -> int:
    return int(status_of_word(row["status"])) if row["sent"] else int(Status.INVALID)


class RtlSolver:
    def __init__(self, robot: Robot, cfg: CoreConfig | None = None, sim: str = "icarus",
                 cache: Path | None = None, wait_states: int = 3, progress: bool = True,
                 bus: str = "native", check: bool = False):
        if bus not in DESIGNS:
            raise ValueError(f"unknown bus {bus!r}; known: {', '.join(DESIGNS)}")
        self.robot, self.cfg, self.sim, self.bus = robot, cfg or CoreConfig(), sim, bus
        self.design = DESIGNS[bus]
        self.cache = Path(cache) if cache else default_cache()
        self.wait_states, self.progress = wait_states, progress
        self.check = check
        self._description = None
        self.last_rows: list[dict] = []

    @property
    def description(self):
        """The co-processor's (``coproc.top.describe``), made once."""
        if self._description is None:
            from ikcordic.coproc.top import describe
            self._description = describe(self.robot, self.cfg, check=self.check)
        return self._description

    def _source(self) -> tuple[Path, Path]:
        """The design's HDL for this robot and configuration (Verilog; VHDL for GHDL), in a
        cache directory named by its hash, so that each design is built once."""
        from ikcordic.emit.generate import verilog_text, vhdl_text
        text = verilog_text(self.design, self.cfg, self.robot, description=self.description)
        digest = hashlib.sha256(text.encode()).hexdigest()[:16]
        build_dir = self.cache / self.sim / digest
        src = build_dir / (f"{self.design}.vhd" if self.sim == "ghdl" else f"{self.design}.v")
        if not src.is_file():
            build_dir.mkdir(parents=True, exist_ok=True)
            if self.sim == "ghdl":
                text = vhdl_text(self.design, text, self.cfg)
            tmp = src.with_suffix(".tmp")
            tmp.write_text(text)
            tmp.replace(src)
        return src, build_dir

    def solve(self, p, R, current, follow: bool = False) -> tuple[np.ndarray, np.ndarray]:
        return self._run(p, R, current, follow, every=False)[:2]

    def solve_all(self, p, R, current, follow: bool = False):
        """(q, status, branch, solutions (N, 8, 6), branch statuses (N, 8)), from JOINT_Qn,
        SOL_CHOSEN, SOL_B<b>_Q<n>, SOL_VALID and SOL_SINGULAR (the CLI's ``ik --all``)."""
        q, status, rows = self._run(p, R, current, follow, every=True)
        n, fmt = len(rows), self.cfg.fmt
        sols = np.full((n, N_BRANCHES, N_JOINTS), np.nan)
        branch = np.full(n, -1)
        feasible = np.zeros((n, N_BRANCHES), bool)
        singular = np.zeros((n, N_BRANCHES), bool)
        bits = lambda word: [(word >> b) & 1 == 1 for b in range(N_BRANCHES)]  # noqa: E731
        for i, r in enumerate(rows):
            if r.get("solutions") is not None:
                sols[i] = fmt.to_float(np.array(r["solutions"]))
                branch[i] = r["branch"]
                feasible[i], singular[i] = bits(r["sol_valid"]), bits(r["sol_singular"])
        bst = branch_status(status, feasible, singular)
        return q, status, branch, only_solutions(sols, bst), bst

    def _run(self, p, R, current, follow: bool, every: bool):
        fmt = self.cfg.fmt
        codes, send = fixed_inputs(p, R, current, fmt)
        n = len(send)
        src, build_dir = self._source()
        with tempfile.TemporaryDirectory(prefix="ikcordic-rtl-") as tmp:
            out = Path(tmp) / "rows.jsonl"
            job = Path(tmp) / "job.json"
            regmap = self.description.regmap
            residuals = [regmap[f"VALUE_{k.upper()}"].addr for k in
                         POSITION_RESIDUALS + DIRECTION_RESIDUALS] if self.check else []
            job.write_text(json.dumps({
                "check": self.check, "residuals": residuals,
                "bus": self.bus, "bus_width": regmap.bus_width,
                "signed": sorted(r.addr for r in regmap.registers if r.signed),
                "width": self.cfg.width, "wait_states": self.wait_states, "follow": follow,
                "poses": np.stack([codes[k] for k in POSE_INPUTS], 1).tolist(),
                "current": np.stack([codes[k] for k in CURRENT_INPUTS], 1).tolist(),
                "send": send.tolist(), "all": every, "out": str(out)}))
            result: dict = {}

            def work():
                try:
                    result["r"] = run_module(self.sim, src, self.design,
                                             "ikcordic.rtlsim.cocotb_batch", build_dir,
                                             env={"IKCORDIC_RTL_JOB": str(job)},
                                             log_name="rtl_batch")
                except BaseException as e:   # handed to the caller's thread
                    result["e"] = e

            t = threading.Thread(target=work, daemon=True)
            t.start()
            shown = -1
            while t.is_alive():
                t.join(0.5)
                if self.progress and out.is_file():
                    done = sum(1 for _ in open(out))
                    step = max(1, n // 10)
                    if done // step != shown and done < n:
                        shown = done // step
                        print(f"ikcordic ik --model rtl ({self.sim}): {done}/{n} poses",
                              file=sys.stderr, flush=True)
            if "e" in result:
                raise result["e"]
            tests, failed, log = result["r"]
            rows = [json.loads(line) for line in open(out)] if out.is_file() else []
        if failed or len(rows) != n:
            raise SimulationError(self.sim, f"the simulated host stopped after {len(rows)} of "
                                  f"{n} poses", log)
        self.last_rows = rows
        status = np.array([_status_of(r) for r in rows], dtype=np.int64)
        q = np.full((n, N_JOINTS), np.nan)
        for i, r in enumerate(rows):
            if r["sent"] and r["joints"] is not None:
                q[i] = fmt.to_float(np.array(r["joints"]))
        return q, status, rows
