"""A small Python model of `ikcordic_top` as the host sees it: the registers behind the bus
(STATUS / ERR_CODE / CYCLES / JOINT_Qn, the VALUE_* and TERM_* debug registers: latched
inputs, constants and the trace RAM), the End and Err lines, BUS_ERR and the CM's state
machine (IDLE -> RUN -> FINISH -> IDLE), edge by edge. The fuzz test
(sim/cocotb_fuzz.py) checks the RTL against it.

Time is counted in rising clock edges. ``at(r)`` gives the state a bus read sampled at edge
``r`` sees (the registers as they were after edge ``r - 1``). A computation started at edge
``k`` keeps BUSY up to and including edge ``end = k + cycles - 1`` (the FINISH edge, or the
edge on which an err stops the CM), with CYCLES counting ``r - k`` meanwhile; what it ends
with comes from the bit-exact model (:class:`ikcordic.ik.solvers.FixedSolver` through
the data-flow graph) and the CM's rules (:func:`ikcordic.coproc.outcome.outcome`).
The interrupt: the End or Err of a computation that ends at edge ``end`` sets its IRQ_PENDING
bit at edge ``end + 1``; a write of 1 at edge ``e`` clears what was set before ``e``; ``irq``
is the OR of the enabled pending bits. ``refused`` tells whether the last access set BUS_ERR
(what the AXI4-Lite and Wishbone wrappers answer with an error response).

Also here: :class:`OutputWatch`, the every-cycle X/U monitor of the output ports.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ikcordic.coproc.floatio import from_code, to_code
from ikcordic.coproc.floatwin import WRITE_WAIT
from ikcordic.coproc.outcome import Outcome, outcome, refused_outcome
from ikcordic.coproc.regmap import (
    CURRENT_BASE,
    FLOAT_INPUTS,
    ID_MAGIC,
    POSE_BASE,
    RESULT_BASE,
    SOL_BASE,
    SOL_STRIDE,
    TERM_BASE,
    VALUE_BASE,
    ControlBit,
    IrqBit,
    Reg,
    StatusBit,
    config_word,
    version_word,
)
from ikcordic.coproc.top import IKCoprocessor
from ikcordic.ik.equations import CURRENT_INPUTS, POSE_INPUTS
from ikcordic.ik.solvers import FixedSolver
from ikcordic.rtlsim.bus import raw_bits
from ikcordic.robot import N_JOINTS

#: The per-branch registers written at End (with the joints).
SOL_REGS = (Reg.SOL_CHOSEN, Reg.SOL_VALID, Reg.SOL_SINGULAR, Reg.SOL_LIMITS)

INPUTS = POSE_INPUTS + CURRENT_INPUTS


def bit(name: str) -> int:
    return StatusBit[name].mask


@dataclass
class _Run:
    start: int      # edge of the Start
    end: int        # last BUSY edge
    out: Outcome
    values: dict    # produced value -> its code in this computation


@dataclass
class BusModel:
    top: IKCoprocessor
    solver: FixedSolver
    host: dict = field(default_factory=dict)
    joints: list = field(default_factory=lambda: [0] * N_JOINTS)
    bus_err: int = 0
    run: _Run | None = None
    last: Outcome | None = None    # the finished computation whose results are visible
    computations: dict = field(default_factory=dict)
    #: the VALUE_* debug registers: inputs as latched (before and after the last Start), the
    #: trace RAM's rows (None: not predicted, after a reset that cut a computation short)
    latched: dict = field(default_factory=dict)
    latched_before: dict = field(default_factory=dict)
    latch_edge: int = -1
    trace: dict = field(default_factory=dict)
    irq_enable: int = 0
    pending: dict = field(default_factory=dict)   # IrqBit -> edges it was set at, not cleared
    refused: bool = False                         # the last access set BUS_ERR
    #: the float windows: the parts written so far (pattern, the next part's address), and
    #: per input whether it holds a refused value
    held: int = 0
    expect: int | None = None
    conv_edge: int = -1        # the edge a conversion's result is written at
    bad: dict = field(default_factory=dict)

    def __post_init__(self):
        self.width = self.top.cfg.width
        self.mask = (1 << self.width) - 1
        self.bus_mask = (1 << self.top.regmap.bus_width) - 1
        self.reset()
        rm = self.top.regmap
        self.readable = {r.addr for r in rm.registers if r.readable}
        self.float_parts = rm.float_parts()
        self.input_of = {rm[n].addr: INPUTS[i] for i, n in enumerate(FLOAT_INPUTS)}
        self.inputs = {r.addr for r in rm.registers if r.access == "rw"} - {Reg.IRQ_ENABLE}
        # debug registers: address -> the value it reads
        self.debug = {r.addr: r.name[len("VALUE_"):].lower() for r in rm.registers
                      if r.name.startswith("VALUE_")}
        names = {n.upper(): n for n in rm.values}
        self.debug = {a: names[v.upper()] for a, v in self.debug.items()}
        self.debug.update({TERM_BASE + i: v for i, v in enumerate(self.top.graph.terms.values())})
        self.debug.update({SOL_BASE + SOL_STRIDE * b + i: v
                           for b, q in enumerate(self.top.graph.solutions) for i, v in enumerate(q)})
        self.trace = {v: 0 for v in rm.trace_rows}          # block RAM: 0 at power-up
        self.write_cycle = {o: self.top.schedule.ready(n) for n in self.top.graph.nodes
                            for o in n.outs if o is not None}
        cfg = self.top.cfg
        self.consts = {Reg.ID: ID_MAGIC, Reg.VERSION: version_word(),
                       Reg.CONFIG: config_word(cfg),
                       Reg.ROBOT_CRC: self.top.robot.constants_checksum()}

    def reset(self):
        self.host = {k: 0 for k in INPUTS}
        self.joints = [0] * N_JOINTS
        self.sol = {r: 0 for r in SOL_REGS}
        self.bus_err = 0
        if self.run is not None:        # cut short (or ended unseen): rows not predicted
            self.trace = dict.fromkeys(self.trace)
        self.run = None
        self.last = None
        self.latched = dict(self.host)
        self.latched_before = dict(self.host)
        self.latch_edge = -1
        self.irq_enable = 0
        self.pending = {b: [] for b in IrqBit}
        self.held, self.expect = 0, None
        self.bad = {k: False for k in INPUTS}

    def _settle(self, r: int):
        """Apply a computation that has ended before the state edge ``r`` reads."""
        if self.run is not None and r > self.run.end:
            self.last = self.run.out
            if self.last.joints is not None:
                self.joints = list(self.last.joints)
                self.sol = {Reg[k]: v for k, v in self.last.sol.items()}
            stop = self.last.stop_cycle
            for v, code in self.run.values.items():
                if stop is None or self.write_cycle[v] <= stop:
                    self.trace[v] = code
            event = IrqBit.DONE if self.last.status & bit("DONE") else IrqBit.ERR
            self.pending[event].append(self.run.end + 1)
            self.run = None

    def irq_pending(self, r: int) -> int:
        """IRQ_PENDING as a read at edge r sees it."""
        self._settle(r)
        return sum(b.mask for b, edges in self.pending.items() if any(e < r for e in edges))

    def irq(self, r: int) -> int:
        """The irq line after edge r - 1."""
        return int(bool(self.irq_pending(r) & self.irq_enable))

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
    def start(self, k: int) -> bool:
        """A Start request (pin edge or CONTROL.START) at edge k; False: refused (busy). One
        in the two cycles of a float window's conversion is taken after them."""
        if self.conv_edge - 1 <= k <= self.conv_edge:
            k = self.conv_edge + 1
        if self.busy(k) or (self.run is not None and self.run.start == k):
            self.bus_err = 1
            return False
        refused = [i for i, n in enumerate(INPUTS) if self.bad[n]]
        if refused:         # Err a cycle later, nothing latched
            out = refused_outcome(refused[0])
            self.run = _Run(k, k + out.cycles - 1, out, {})
            return True
        codes = {n: self.host[n] for n in INPUTS}
        key = tuple(codes.values())
        if key not in self.computations:
            res = self.solver.solve_codes({k: np.array([v]) for k, v in codes.items()},
                                          np.array([True]))
            self.computations[key] = (outcome(self.top, res),
                                      {v: int(res.values[v][0]) for v in self.trace})
        out, values = self.computations[key]
        self.run = _Run(k, k + out.cycles - 1, out, values)
        self.latched_before, self.latched, self.latch_edge = self.latched, codes, k
        return True

    def read(self, r: int, addr: int, refuse: bool = False) -> int | None:
        """Expected read data at edge r (None: not predicted, a debug register). ``refuse``:
        a bus adapter refused the access."""
        self._settle(r)
        if addr in self.float_parts and not refuse:
            self.refused = False
            return self._float_read(r, addr)
        self.refused = refuse or addr not in self.readable
        if self.refused:
            self.bus_err = 1
            return 0
        if addr in self.consts:
            return self.consts[addr]
        if addr == Reg.STATUS:
            return self.status(r)
        if addr == Reg.ERR_CODE:
            return 0 if self.busy(r) or self.last is None else self.last.err_code
        if addr == Reg.IRQ_ENABLE:
            return self.irq_enable
        if addr == Reg.IRQ_PENDING:
            return self.irq_pending(r)
        if addr == Reg.CYCLES:
            if self.busy(r):
                return r - self.run.start
            return self.last.cycles if self.last else 0
        if POSE_BASE <= addr < POSE_BASE + len(POSE_INPUTS):
            return self.host[POSE_INPUTS[addr - POSE_BASE]] & self.mask
        if CURRENT_BASE <= addr < CURRENT_BASE + len(CURRENT_INPUTS):
            return self.host[CURRENT_INPUTS[addr - CURRENT_BASE]] & self.mask
        if RESULT_BASE <= addr < RESULT_BASE + N_JOINTS:
            return self.joints[addr - RESULT_BASE] & self.mask
        if addr in self.sol:
            return self.sol[addr]
        return self._debug(r, self.debug[addr])

    def _float_read(self, r: int, addr: int) -> int | None:
        """A part of a float register: the fixed-point register it shows, converted."""
        f, k = self.float_parts[addr]
        code = self.read(r, self.top.regmap[f.of].addr)
        self.refused = False
        if code is None:
            return None
        code -= (1 << self.width) if code >> (self.width - 1) else 0
        return from_code(code, f.ieee, self.top.cfg.frac) >> (16 * k) & 0xFFFF

    def _float_write(self, e: int, addr: int, data: int):
        f, k = self.float_parts[addr]
        if f.access != "rw" or (k and self.expect != addr):
            self.refused, self.bus_err, self.expect = True, 1, None
            return
        self.held = (self.held if k else 0) & ~(0xFFFF << (16 * k)) | (data & 0xFFFF) << (16 * k)
        self.expect = addr + 1 if k + 1 < f.parts else None
        if k + 1 == f.parts:
            self.conv_edge = e + 1 + WRITE_WAIT
            name = self.input_of[self.top.regmap[f.of].addr]
            code = to_code(self.held, f.ieee, self.width, self.top.cfg.frac)
            self.bad[name] = code is None
            if code is not None:
                self.host[name] = code

    def _debug(self, r: int, value: str) -> int | None:
        """A VALUE_*/TERM_* read: the latched input, the constant, or the trace row (None
        while a computation runs: it may be writing that row)."""
        if value in self.latched:
            latched = self.latched if r > self.latch_edge else self.latched_before
            return latched[value] & self.mask
        if value in self.top.const_codes:
            return self.top.const_codes[value] & self.mask
        if self.run is not None and self.run.start < r:
            return None
        code = self.trace[value]
        return None if code is None else code & self.mask

    def write(self, e: int, addr: int, data: int, refuse: bool = False):
        """A write access at edge e (after a Start at the same edge, which it cannot affect).
        ``refuse``: a bus adapter refused it (missing byte lanes)."""
        data &= self.bus_mask
        self._settle(e)
        self.refused = False
        if refuse:
            self.refused, self.bus_err = True, 1
        elif addr == Reg.IRQ_ENABLE:
            self.irq_enable = data & ((1 << len(IrqBit)) - 1)
        elif addr == Reg.IRQ_PENDING:
            for b in IrqBit:
                if data & b.mask:
                    self.pending[b] = [s for s in self.pending[b] if s >= e]
        elif addr in self.float_parts:
            self._float_write(e, addr, data)
        elif addr in self.inputs:
            v = data & self.mask
            v -= (1 << self.width) if v >> (self.width - 1) else 0
            names = POSE_INPUTS if addr < CURRENT_BASE else CURRENT_INPUTS
            base = POSE_BASE if addr < CURRENT_BASE else CURRENT_BASE
            self.host[names[addr - base]] = v
            self.bad[names[addr - base]] = False
        elif addr == Reg.CONTROL:
            if data & ControlBit.CLEAR.mask:
                self.bus_err = 0
            if data & ControlBit.START.mask:
                # Start while busy sets BUS_ERR after CLEAR: it wins
                self.refused = not self.start(e)
        else:
            self.refused, self.bus_err = True, 1


class OutputWatch:
    """Every output port, every cycle: only 0 and 1 (no X/Z from Icarus or Verilator, no
    U/X/Z from GHDL). Started after the first reset release."""

    PORTS = ("gdb_r", "hold", "done", "err", "irq")

    def __init__(self, dut, ports=None):
        import cocotb

        self.dut, self.bad, self.cycles = dut, [], 0
        self.ports = ports or self.PORTS
        cocotb.start_soon(self._run())

    async def _run(self):
        from cocotb.triggers import ReadOnly, RisingEdge

        while True:
            await RisingEdge(self.dut.clk)
            await ReadOnly()
            self.cycles += 1
            for name in self.ports:
                v = raw_bits(getattr(self.dut, name))
                if set(v) - {"0", "1"} and len(self.bad) < 5:
                    self.bad.append(f"cycle {self.cycles}: {name} = {v}")


__all__ = ["BusModel", "Outcome", "OutputWatch", "bit", "VALUE_BASE"]
