"""A small Python model of `ikcordic_top` as the host sees it: the register file behind the
bus, STATUS / ERR_CODE / CYCLES / JOINT_Qn, the End and Err lines, BUS_ERR and the CM's
state machine (IDLE -> RUN -> FINISH -> IDLE), edge by edge. The fuzz test
(sim/cocotb_fuzz.py) checks the RTL against it.

Time is counted in rising clock edges. ``at(r)`` gives the state a bus read sampled at edge
``r`` sees (the registers as they were after edge ``r - 1``). A computation started at edge
``k`` keeps BUSY up to and including edge ``end = k + cycles - 1`` (the FINISH edge, or the
edge on which an err stops the CM), with CYCLES counting ``r - k`` meanwhile; what it ends
with comes from the bit-exact model (:class:`ikcordic.ik.solvers.FixedSolver` through
the data-flow graph) and the CM's rules (:func:`ikcordic.coproc.outcome.outcome`).

Also here: :class:`OutputWatch`, the every-cycle X/U monitor of the output ports.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ikcordic.coproc.outcome import Outcome, outcome
from ikcordic.coproc.regmap import (
    CURRENT_BASE,
    ID_MAGIC,
    POSE_BASE,
    RESULT_BASE,
    TERM_BASE,
    VALUE_BASE,
    ControlBit,
    Reg,
    StatusBit,
    version_word,
)
from ikcordic.coproc.top import IKCoprocessor
from ikcordic.ik.equations import CURRENT_INPUTS, POSE_INPUTS
from ikcordic.ik.solvers import FixedSolver
from ikcordic.simulate.bus import raw_bits

INPUTS = POSE_INPUTS + CURRENT_INPUTS


def bit(name: str) -> int:
    return StatusBit[name].mask


@dataclass
class _Run:
    start: int      # edge of the Start
    end: int        # last BUSY edge
    out: Outcome


@dataclass
class BusModel:
    top: IKCoprocessor
    solver: FixedSolver
    host: dict = field(default_factory=dict)
    joints: list = field(default_factory=lambda: [0] * 6)
    bus_err: int = 0
    run: _Run | None = None
    last: Outcome | None = None    # the finished computation whose results are visible
    computations: dict = field(default_factory=dict)

    def __post_init__(self):
        self.width = self.top.cfg.width
        self.mask = (1 << self.width) - 1
        self.bus_mask = (1 << self.top.regmap.bus_width) - 1
        self.reset()
        rm = self.top.regmap
        self.readable = {r.addr for r in rm.registers if r.access != "wo"}
        self.writable = {r.addr for r in rm.registers if r.access == "rw"}
        self.debug = {a for a in self.readable if a >= TERM_BASE}   # TERM_*, VALUE_*
        cfg = self.top.cfg
        self.consts = {Reg.ID: ID_MAGIC, Reg.VERSION: version_word(),
                       Reg.CONFIG: (cfg.width << 8) | cfg.frac,
                       Reg.ROBOT_CRC: self.top.robot.constants_checksum()}

    def reset(self):
        self.host = {k: 0 for k in INPUTS}
        self.joints = [0] * 6
        self.bus_err = 0
        self.run = None
        self.last = None

    def _settle(self, r: int):
        """Apply a computation that has ended before the state edge ``r`` reads."""
        if self.run is not None and r > self.run.end:
            self.last = self.run.out
            if self.last.joints is not None:
                self.joints = list(self.last.joints)
            self.run = None

    def busy(self, r: int) -> bool:
        self._settle(r)
        return self.run is not None and self.run.start < r

    def lines(self, r: int) -> tuple[int, int]:
        """(done, err) as seen after edge r - 1."""
        if self.busy(r) or self.last is None:
            return 0, 0
        return int(bool(self.last.status & bit("DONE"))), int(bool(self.last.status & bit("ERR")))

    def status(self, r: int) -> int:
        s = self.bus_err * bit("BUS_ERR")
        if self.busy(r):
            return s | bit("BUSY")
        return s | (self.last.status if self.last else 0)

    # --- events at an edge ------------------------------------------------------------------
    def start(self, k: int):
        """A Start request (pin edge or CONTROL.START) at edge k."""
        if self.busy(k) or (self.run is not None and self.run.start == k):
            self.bus_err = 1
            return
        codes = {n: self.host[n] for n in INPUTS}
        key = tuple(codes.values())
        out = self.computations.get(key)
        if out is None:
            res = self.solver.solve_codes({k: np.array([v]) for k, v in codes.items()},
                                          np.array([True]))
            out = self.computations[key] = outcome(self.top, res)
        self.run = _Run(k, k + out.cycles - 1, out)

    def read(self, r: int, addr: int) -> int | None:
        """Expected read data at edge r (None: not predicted, a debug register)."""
        self._settle(r)
        if addr not in self.readable:
            self.bus_err = 1
            return 0
        if addr in self.consts:
            return self.consts[addr]
        if addr == Reg.STATUS:
            return self.status(r)
        if addr == Reg.ERR_CODE:
            return 0 if self.busy(r) or self.last is None else self.last.err_code
        if addr == Reg.CYCLES:
            if self.busy(r):
                return r - self.run.start
            return self.last.cycles if self.last else 0
        if POSE_BASE <= addr < POSE_BASE + len(POSE_INPUTS):
            return self.host[POSE_INPUTS[addr - POSE_BASE]] & self.mask
        if CURRENT_BASE <= addr < CURRENT_BASE + len(CURRENT_INPUTS):
            return self.host[CURRENT_INPUTS[addr - CURRENT_BASE]] & self.mask
        if RESULT_BASE <= addr < RESULT_BASE + 6:
            return self.joints[addr - RESULT_BASE] & self.mask
        return None

    def write(self, e: int, addr: int, data: int):
        """A write access at edge e (after a Start at the same edge, which it cannot affect)."""
        data &= self.bus_mask
        if addr in self.writable:
            v = data & self.mask
            v -= (1 << self.width) if v >> (self.width - 1) else 0
            names = POSE_INPUTS if addr < CURRENT_BASE else CURRENT_INPUTS
            base = POSE_BASE if addr < CURRENT_BASE else CURRENT_BASE
            self.host[names[addr - base]] = v
        elif addr == Reg.CONTROL:
            if data & ControlBit.CLEAR.mask:
                self.bus_err = 0
            if data & ControlBit.START.mask:
                self.start(e)        # Start while busy sets BUS_ERR after CLEAR: it wins
        else:
            self.bus_err = 1


class OutputWatch:
    """Every output port, every cycle: only 0 and 1 (no X/Z from Icarus or Verilator, no
    U/X/Z from GHDL). Started after the first reset release."""

    PORTS = ("gdb_r", "hold", "done", "err")

    def __init__(self, dut):
        import cocotb

        self.dut, self.bad, self.cycles = dut, [], 0
        cocotb.start_soon(self._run())

    async def _run(self):
        from cocotb.triggers import ReadOnly, RisingEdge

        while True:
            await RisingEdge(self.dut.clk)
            await ReadOnly()
            self.cycles += 1
            for name in self.PORTS:
                v = raw_bits(getattr(self.dut, name))
                if set(v) - {"0", "1"} and len(self.bad) < 5:
                    self.bad.append(f"cycle {self.cycles}: {name} = {v}")


__all__ = ["BusModel", "Outcome", "OutputWatch", "bit", "VALUE_BASE"]
