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
  keeps the strobe);
- the host must drop the strobe between accesses;
- a read of a VALUE_*/TERM_* register of a produced value is answered by the trace RAM: its
  read port is enabled in the first cycle and ``gdb_r`` shows its output (through the bank OR
  and a multiplexer) from the second cycle on, holding it like a register would.

``start`` (rising edge) or a write of CONTROL.START begins a computation; ``done`` is the
paper's End line (``end`` is a reserved word in Verilog and VHDL), ``err`` its Err line; both
are levels, cleared by the next Start. ``hold`` stands for the paper's wait signal
(``wait`` is reserved too). ``irq``: high while an enabled event is pending (IRQ_ENABLE,
IRQ_PENDING; ``coproc.irq``).

``adapter_ports=True`` adds what a bus adapter (``coproc.bridge``: the AXI4-Lite and Wishbone
wrappers) needs beyond the paper's bus: ``refuse`` (in, sampled with an access: refuse it as
misuse, e.g. missing byte lanes) and ``fault`` (out, valid once ``hold`` is low: the access
was refused and set BUS_ERR, to answer with a bus error).
"""

from __future__ import annotations

from amaranth.hdl import Module
from amaranth.lib import wiring

from ikcordic.coproc.chooser import CHOOSE_CYCLES
from ikcordic.coproc.cm import add_cm
from ikcordic.coproc.hostbus import ADAPTER, LINES, BusPins, HostBusSignature, bus_members
from ikcordic.coproc.irq import add_irq
from ikcordic.coproc.microcode import microcode
from ikcordic.coproc.regfile import IO, add_host_bus, register_sources, trace_reads
from ikcordic.coproc.regmap import build_register_map
from ikcordic.cores.fixed import CoreConfig
from ikcordic.cores.units import DEFAULT_UNITS, Unit
from ikcordic.ik.dataflow import const_codes
from ikcordic.ik.ranges import check_ranges
from ikcordic.ik.schedule import schedule
from ikcordic.ik.solvers import fixed_graph
from ikcordic.robot import Robot

__all__ = ["IKCoprocessor"]


class IKCoprocessor(wiring.Component):
    """The IK co-processor for one robot and one core configuration."""

    def __init__(self, robot: Robot, cfg: CoreConfig = CoreConfig(), *,
                 adapter_ports: bool = False, units: tuple[Unit, ...] = DEFAULT_UNITS):
        self.robot, self.cfg = robot, cfg
        # Also used as a descriptor (schedule, register map) without being elaborated.
        self._MustUse__silence = True
        #: unit name -> its core (the submodule of that name)
        self.cores = {u.name: u.kind.component(cfg) for u in units}
        self.graph = fixed_graph(robot, cfg)          # refuses robots that do not fit
        self.ranges = check_ranges(self.graph, robot, cfg.fmt)
        self.schedule = schedule(self.graph, {n: c.latency for n, c in self.cores.items()},
                                 units)
        self.regmap = build_register_map(self.schedule, cfg, robot.constants_checksum())
        self.ucode = microcode(self.schedule)
        self.const_codes = const_codes(self.graph, cfg.fmt)
        self.adapter_ports = adapter_ports
        #: the host bus (``coproc.hostbus``), with a bus adapter's lines if ``adapter_ports``
        self.bus_signature = HostBusSignature(self.regmap.addr_bits, self.regmap.bus_width,
                                              adapter_ports)
        super().__init__({**bus_members(self.regmap.addr_bits, self.regmap.bus_width),
                          **LINES, **(ADAPTER if adapter_ports else {})})

    @property
    def cycles(self) -> int:
        """Clock cycles from the Start edge to ``done``: latch + microcode (its first cycle
        loads the first operands) + choose + finish."""
        return 1 + len(self.ucode) + CHOOSE_CYCLES + 1

    def elaborate(self, platform):
        m = Module()
        for name, core in self.cores.items():
            m.submodules[name] = core
        io = IO.build(self.cfg.width, self.schedule.file_size, self.regmap.trace_rows,
                      self.ucode.write_ports)
        m.d.comb += [self.done.eq(io.done), self.err.eq(io.err)]
        start_req = add_cm(m, self, io)
        sources = register_sources(io, self.cfg, self.graph, self.const_codes,
                                   self.robot.constants_checksum())
        add_host_bus(m, BusPins(self, self.bus_signature), io, self.regmap, sources,
                     trace_reads(self.regmap, self.graph), start_req,
                     self.refuse if self.adapter_ports else None)
        m.d.comb += self.irq.eq(add_irq(m, io))
        if self.adapter_ports:
            m.d.comb += self.fault.eq(io.fault)
        return m
