"""`ikcordic_top`: the co-processor of the paper's Fig. 8 (CM, IO, CORDIC core, arithmetic core).

The cores are the execution units of ``cores.units`` (default: one of each kind, as in the
paper); ``units=units(arith=2)`` builds a co-processor with two arithmetic cores.

Everything specific to the IK comes from the data-flow graph through the schedule: the
register file (registers shared by live range), the operand multiplexers, the microcode ROM,
the trace RAM's layout and the register map. Nothing about the IK is written here.

Host bus (GAB/GDB), all signals active high and synchronous to ``clk``:

- an access is a pulse of ``cs & rd`` or ``cs & wr`` with ``gab`` (and ``gdb_w``) stable;
- in the first cycle of every access ``hold`` is high (the co-processor holds the host, as the
  paper's AT91M40800 ran with wait states); from the second cycle ``hold`` is low, a read's
  ``gdb_r`` is valid, and a write has taken effect (once per access, however long the host
  keeps the strobe); a read of a float window's part (``coproc.floatwin``) keeps ``hold``
  high for ``floatwin.READ_WAIT`` cycles more, and its data is valid once ``hold`` is low;
- the host must drop the strobe between accesses;
- a read of a VALUE_*/TERM_* register of a produced value is answered by the trace RAM: its
  read port is enabled in the first cycle and ``gdb_r`` shows its output (through the bank OR
  and a multiplexer) from the second cycle on, holding it like a register would.

``start`` (rising edge) or a write of CONTROL.START begins a computation; ``done`` is the
paper's End line (``end`` is a reserved word in Verilog and VHDL), ``err`` its Err line; both
are levels, cleared by the next Start. ``hold`` stands for the paper's wait signal
(``wait`` is reserved too). ``irq``: high while an enabled event is pending (IRQ_ENABLE,
IRQ_PENDING; ``coproc.irq``).

Blocks (submodules, each a component connected by its signature): ``cm`` (``coproc.cm``,
with the chooser), ``io`` (``coproc.regfile``) on the local bus (``coproc.localbus``) between
them, ``interrupt`` (``coproc.irq``) and the cores, one per execution unit.

``adapter_ports=True`` adds what a bus adapter (``coproc.bridge``: the AXI4-Lite and Wishbone
wrappers) needs beyond the paper's bus: ``refuse`` (in, sampled with an access: refuse it as
misuse, e.g. missing byte lanes) and ``fault`` (out, valid once ``hold`` is low: the access
was refused and set BUS_ERR, to answer with a bus error).
"""

from __future__ import annotations

from dataclasses import dataclass

from amaranth.hdl import Module
from amaranth.lib import wiring
from amaranth.lib.wiring import connect, flipped

from ikcordic.coproc.chooser import CHOOSE_CYCLES
from ikcordic.coproc.cm import CM
from ikcordic.coproc.hostbus import ADAPTER, LINES, BusPins, HostBusSignature, bus_members
from ikcordic.coproc.irq import Irq
from ikcordic.coproc.localbus import LocalBus
from ikcordic.coproc.microcode import Microcode, microcode
from ikcordic.coproc.regfile import IO
from ikcordic.coproc.regmap import RegisterMap, build_register_map
from ikcordic.cores.fixed import CoreConfig
from ikcordic.cores.units import DEFAULT_UNITS, Unit
from ikcordic.ik.dataflow import const_codes
from ikcordic.ik.ranges import check_ranges
from ikcordic.ik.schedule import Schedule, schedule
from ikcordic.ik.solvers import fixed_graph
from ikcordic.robot import Robot

__all__ = ["Description", "describe", "IKCoprocessor"]


@dataclass(frozen=True)
class Description:
    """Everything a co-processor is made from, for one robot, configuration and set of
    units: built once (:func:`describe`) and shared by the top and its wrappers."""
    robot: Robot
    cfg: CoreConfig
    units: tuple[Unit, ...]
    graph: object            # ik.dataflow.Graph, fixed point
    ranges: object           # ik.ranges: every value's range, checked
    schedule: Schedule
    regmap: RegisterMap
    ucode: Microcode
    const_codes: dict
    #: the self-check: after End, the CM computes the same inputs again and compares
    check: bool = False


def describe(robot: Robot, cfg: CoreConfig = CoreConfig(),
             units: tuple[Unit, ...] = DEFAULT_UNITS, check: bool = False) -> Description:
    """Raises ValueError (RobotError, range errors) for a robot or configuration the design
    cannot serve. ``check``: the co-processor checks its results (STATUS.CHECKED)."""
    graph = fixed_graph(robot, cfg, check)   # refuses robots that do not fit
    ranges = check_ranges(graph, robot, cfg.fmt)
    latency = {u.name: u.kind.component(cfg).latency for u in units}
    sched = schedule(graph, latency, units)
    regmap = build_register_map(sched, cfg, robot.constants_checksum())
    return Description(robot, cfg, tuple(units), graph, ranges, sched, regmap,
                       microcode(sched), const_codes(graph, cfg.fmt), check)


class IKCoprocessor(wiring.Component):
    """The IK co-processor for one robot and one core configuration (``description``: one
    :func:`describe` made already, for the same robot, configuration and units)."""

    def __init__(self, robot: Robot, cfg: CoreConfig = CoreConfig(), *,
                 adapter_ports: bool = False, units: tuple[Unit, ...] = DEFAULT_UNITS,
                 description: Description | None = None, check: bool = False):
        d = description or describe(robot, cfg, units, check)
        if (d.robot, d.cfg, d.units) != (robot, cfg, tuple(units)):
            raise ValueError("IKCoprocessor: the description is of another robot, "
                             "configuration or set of units")
        self.description = d
        self.robot, self.cfg = robot, cfg
        # Also used as a descriptor (schedule, register map) without being elaborated.
        self._MustUse__silence = True
        #: unit name -> its core (the submodule of that name)
        self.cores = {u.name: u.kind.component(cfg) for u in units}
        self.graph, self.ranges, self.schedule = d.graph, d.ranges, d.schedule
        self.regmap, self.ucode, self.const_codes = d.regmap, d.ucode, d.const_codes
        self.check = d.check
        self.adapter_ports = adapter_ports
        #: the host bus (``coproc.hostbus``), with a bus adapter's lines if ``adapter_ports``
        self.bus_signature = HostBusSignature(self.regmap.addr_bits, self.regmap.bus_width,
                                              adapter_ports)
        rows = self.regmap.trace_rows
        trace_base = min(rows.values())
        #: between the CM and the IO
        self.local_signature = LocalBus(cfg.width, self.schedule.file_size,
                                        self.ucode.write_ports, trace_base,
                                        trace_base + len(rows), check=self.check)
        super().__init__({**bus_members(self.regmap.addr_bits, self.regmap.bus_width),
                          **LINES, **(ADAPTER if adapter_ports else {})})

    @property
    def cycles(self) -> int:
        """Clock cycles from the Start edge to ``done``: latch + microcode (its first cycle
        loads the first operands; with the check, up to the IK's last write) + choose +
        finish."""
        return 1 + self.schedule.ik_length + CHOOSE_CYCLES + 1

    @property
    def check_cycles(self) -> int:
        """Clock cycles from ``done`` to STATUS.CHECKED (0 without the check): the whole
        microcode again (the IK and the forward-kinematics check's nodes after it), choose,
        finish."""
        return len(self.ucode) + CHOOSE_CYCLES + 1 if self.check else 0

    def elaborate(self, platform):
        m = Module()
        for name, core in self.cores.items():
            m.submodules[name] = core
        m.submodules.cm = cm = CM(self.ucode, self.graph, self.schedule.registers,
                                  self.const_codes, self.local_signature, self.cores,
                                  check=self.check, ik_length=self.schedule.ik_length)
        m.submodules.io = io = IO(
            self.regmap, self.local_signature, graph=self.graph, cfg=self.cfg,
            const_codes=self.const_codes, robot_crc=self.robot.constants_checksum(),
            registers=self.schedule.registers, writers=self.ucode.writers,
            adapter=self.adapter_ports, check=self.check)
        m.submodules.interrupt = irq = Irq()
        for name, core in self.cores.items():
            connect(m, getattr(cm, name), core)
        connect(m, cm.local, io.local)
        connect(m, io.irq, irq.regs)
        connect(m, flipped(BusPins(self, self.bus_signature)), io.bus)
        status = cm.local.status
        m.d.comb += [io.start.eq(self.start), self.done.eq(status.done),
                     self.err.eq(status.err), irq.done.eq(status.done), irq.err.eq(status.err),
                     irq.checked.eq(status.checked & ~status.busy), self.irq.eq(irq.irq)]
        return m
