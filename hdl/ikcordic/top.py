"""`ikcordic_top`: the co-processor of the paper's Fig. 8 (CM, IO, CORDIC core, arithmetic core).

Everything specific to the IK comes from the data-flow graph through the schedule: the
register file (one register per value), the microcode ROM, the write enables and the
register map. Nothing about the IK is written here.

Host bus (GAB/GDB), all signals active high and synchronous to ``clk``:

- an access is a pulse of ``cs & rd`` or ``cs & wr`` with ``gab`` (and ``gdb_w``) stable;
- in the first cycle of every access ``hold`` is high (the co-processor holds the host, as the
  paper's AT91M40800 ran with wait states); from the second cycle ``hold`` is low, a read's
  ``gdb_r`` is valid, and a write has taken effect (once per access, however long the host
  keeps the strobe);
- the host must drop the strobe between accesses.

``start`` (rising edge) or a write of CONTROL.START begins a computation; ``done`` is the
paper's End line (``end`` is a reserved word in Verilog and VHDL), ``err`` its Err line; both
are levels, cleared by the next Start. ``hold`` stands for the paper's wait signal
(``wait`` is reserved too).
"""

from __future__ import annotations

from amaranth.hdl import Const, Module, Mux, Signal, signed
from amaranth.lib import wiring
from amaranth.lib.wiring import In, Out

from . import __version__
from .arith import Arith
from .control import POLICY, microcode
from .cordic import Cordic
from .dataflow import const_codes
from .fixed import CoreConfig
from .ik_graph import CURRENT_INPUTS, POSE_INPUTS
from .model.graph_ik import fixed_graph
from .regs import (CONTROL_BITS, CURRENT_BASE, ID_MAGIC, NODE_ERR_BASE, POSE_BASE, RESULT_BASE,
                   STATUS_BITS, TERM_BASE, VALUE_BASE, build_register_map)
from .ranges import check_ranges
from .robot import Robot
from .schedule import schedule

__all__ = ["IKCoprocessor"]

ERR_UNREACHABLE, ERR_INTERNAL, ERR_INVALID = 1, 2, 3


def _version_word() -> int:
    major, minor = (int(x) for x in __version__.split(".")[:2])
    return (major << 8) | minor


class IKCoprocessor(wiring.Component):
    """The IK co-processor for one robot and one core configuration."""

    def __init__(self, robot: Robot, cfg: CoreConfig = CoreConfig()):
        self.robot, self.cfg = robot, cfg
        # Also used as a descriptor (schedule, register map) without being elaborated.
        self._MustUse__silence = True
        self.cordic = Cordic(cfg)
        self.arith = Arith(cfg)
        self.graph = fixed_graph(robot, cfg)          # refuses robots that do not fit
        self.ranges = check_ranges(self.graph, robot, cfg.fmt)
        self.schedule = schedule(self.graph, {"cordic": self.cordic.latency,
                                              "arith": self.arith.latency})
        self.regmap = build_register_map(self.schedule, cfg, robot.constants_checksum())
        self.ucode = microcode(self.schedule)
        self.const_codes = const_codes(self.graph, cfg.fmt)
        bw, ab = self.regmap.bus_width, self.regmap.addr_bits
        super().__init__({
            "gab": In(ab), "gdb_w": In(bw), "gdb_r": Out(bw),
            "cs": In(1), "rd": In(1), "wr": In(1), "hold": Out(1),
            "start": In(1), "done": Out(1), "err": Out(1),
        })

    @property
    def cycles(self) -> int:
        """Clock cycles from the Start edge to ``done``: latch + microcode + finish."""
        return 1 + len(self.ucode) + 1

    def elaborate(self, platform):
        m = Module()
        cfg, w = self.cfg, self.cfg.width
        m.submodules.cordic = cordic = self.cordic
        m.submodules.arith = arith = self.arith
        regs, graph, ucode = self.schedule.registers, self.graph, self.ucode

        # --- IO: host-visible registers -----------------------------------------------------
        host = {name: Signal(signed(w), name=f"h_{name}") for name in POSE_INPUTS + CURRENT_INPUTS}
        joints = [Signal(signed(w), name=f"joint_q{i + 1}") for i in range(6)]
        busy, done, err = Signal(), Signal(), Signal()
        flags = {k: Signal(name=f"flag_{k.lower()}") for k in
                 ("SHOULDER_SINGULAR", "WRIST_SINGULAR", "UNREACHABLE", "INVALID")}
        bus_err = Signal()
        err_code = Signal(16)
        cycles = Signal(16)
        m.d.comb += [self.done.eq(done), self.err.eq(err)]

        # --- IO: register file, one register per data-flow value -----------------------------
        file = [None] * len(regs)
        for name, i in regs.items():
            if name in self.const_codes:
                file[i] = Const(self.const_codes[name], signed(w))
            else:
                file[i] = Signal(signed(w), name=f"v_{name}")
        read = lambda sel: _mux_tree(file, sel, w)

        # --- CM: microcode sequencer ---------------------------------------------------------
        T = len(ucode)
        word = Signal(ucode.layout)
        t = Signal(range(T + 1))
        run = Signal()
        flush = Signal()
        rom_addr = Signal(range(T + 1))
        with m.Switch(rom_addr):   # registered case ROM (maps to block RAM or LUTs)
            for i, wd in enumerate(ucode.words):
                with m.Case(i):
                    m.d.sync += word.eq(ucode.layout.const(wd))
            with m.Default():
                m.d.sync += word.eq(0)

        # Cores: operands from the register file, controlled by the current word.
        m.d.comb += [
            cordic.ce.eq(1), arith.ce.eq(1),
            cordic.sclr.eq(flush), arith.sclr.eq(flush),
            cordic.nd.eq(run & word.c_nd), cordic.mode.eq(word.c_mode), cordic.ori.eq(word.c_ori),
            cordic.x_in.eq(read(word.c_x)), cordic.y_in.eq(read(word.c_y)),
            cordic.z_in.eq(read(word.c_z)),
            arith.nd.eq(run & word.a_nd), arith.op.eq(word.a_op),
            arith.a_in.eq(read(word.a_a)), arith.b_in.eq(read(word.a_b)),
            arith.c_in.eq(read(word.a_c)),
        ]
        # Results: each value's register is written from a fixed core output in a fixed cycle.
        ports = {"x_out": cordic.x_out, "y_out": cordic.y_out, "z_out": cordic.z_out,
                 "r_out": arith.r_out}
        for cyc, port, idx in ucode.writes:
            with m.If(run & (t == cyc)):
                m.d.sync += file[idx].eq(ports[port])

        # Error checks on the results due in this cycle.
        covered = POLICY["covered"]
        c_bad = word.c_due & cordic.err & (word.c_pol != covered)
        a_bad = word.a_due & arith.err & (word.a_pol != covered)
        out_of_step = (word.c_due != cordic.rdy) | (word.a_due != arith.rdy)

        start_prev = Signal()
        start_req = Signal()
        m.d.sync += start_prev.eq(self.start)
        write_start = Signal()
        m.d.comb += start_req.eq((self.start & ~start_prev) | write_start)

        m.d.sync += flush.eq(0)
        with m.FSM(name="cm"):
            with m.State("IDLE"):
                m.d.comb += rom_addr.eq(0)
                with m.If(start_req):
                    m.d.sync += [busy.eq(1), done.eq(0), err.eq(0), err_code.eq(0),
                                 cycles.eq(1), t.eq(0)]
                    m.d.sync += [f.eq(0) for f in flags.values()]
                    for name in POSE_INPUTS + CURRENT_INPUTS:   # latch the inputs
                        m.d.sync += file[regs[name]].eq(host[name])
                    m.next = "RUN"
            with m.State("RUN"):
                m.d.comb += [run.eq(1), rom_addr.eq(t + 1)]
                m.d.sync += [t.eq(t + 1), cycles.eq(cycles + 1)]
                with m.If(out_of_step):
                    m.d.sync += [err_code.eq(ERR_INTERNAL), err.eq(1), busy.eq(0), flush.eq(1)]
                    m.next = "IDLE"
                with m.Elif(c_bad | a_bad):
                    pol = Mux(c_bad, word.c_pol, word.a_pol)
                    node = Mux(c_bad, word.c_node, word.a_node)
                    unreachable = pol == POLICY["unreachable"]
                    m.d.sync += [err.eq(1), busy.eq(0), flush.eq(1),
                                 flags["UNREACHABLE"].eq(unreachable),
                                 err_code.eq(Mux(unreachable, ERR_UNREACHABLE,
                                                         NODE_ERR_BASE + node))]
                    m.next = "IDLE"
                with m.Elif(t == T - 1):
                    m.next = "FINISH"
            with m.State("FINISH"):
                m.d.sync += [busy.eq(0), cycles.eq(cycles + 1)]
                # The pose check (graph flag invalid_pose) is decided here, at the end: a
                # non-rotation ends with Err and writes no joints.
                with m.If(file[regs[graph.flags["invalid_pose"]]][w - 1]):
                    m.d.sync += [err.eq(1), err_code.eq(ERR_INVALID), flags["INVALID"].eq(1)]
                with m.Else():
                    m.d.sync += done.eq(1)
                    for i in range(6):
                        m.d.sync += joints[i].eq(file[regs[graph.results[f"q{i + 1}"]]])
                    for k, fl in (("SHOULDER_SINGULAR", "shoulder_singular"),
                                  ("WRIST_SINGULAR", "wrist_singular")):
                        m.d.sync += flags[k].eq(file[regs[graph.flags[fl]]][w - 1])
                m.next = "IDLE"

        # --- IO: host bus ------------------------------------------------------------------------
        strobe = self.cs & (self.rd | self.wr)
        acked = Signal()
        first = Signal()
        m.d.sync += acked.eq(strobe)
        m.d.comb += [first.eq(strobe & ~acked), self.hold.eq(first)]

        status = Signal(16)
        m.d.comb += status.eq(
            (busy << STATUS_BITS["BUSY"][0]) | (done << STATUS_BITS["DONE"][0])
            | (err << STATUS_BITS["ERR"][0]) | (bus_err << STATUS_BITS["BUS_ERR"][0])
            | sum(fl << STATUS_BITS[k][0] for k, fl in flags.items()))
        readable = {
            0x00: Const(ID_MAGIC, 16), 0x01: Const(_version_word(), 16),
            0x02: Const((cfg.width << 8) | cfg.frac, 16),
            0x03: Const(self.robot.constants_checksum(), 16),
            0x05: status, 0x06: err_code, 0x07: cycles,
        }
        for i, name in enumerate(POSE_INPUTS):
            readable[POSE_BASE + i] = host[name]
        for i, name in enumerate(CURRENT_INPUTS):
            readable[CURRENT_BASE + i] = host[name]
        for i in range(6):
            readable[RESULT_BASE + i] = joints[i]
        for i, value in enumerate(graph.terms.values()):
            readable[TERM_BASE + i] = file[regs[value]]
        for name, i in regs.items():
            readable[VALUE_BASE + i] = file[i]
        writable = {POSE_BASE + i: host[n] for i, n in enumerate(POSE_INPUTS)}
        writable.update({CURRENT_BASE + i: host[n] for i, n in enumerate(CURRENT_INPUTS)})

        with m.If(first & self.rd):
            with m.Switch(self.gab):
                for addr, v in readable.items():
                    with m.Case(addr):
                        m.d.sync += self.gdb_r.eq(v.as_unsigned() if v.shape().signed else v)
                with m.Default():
                    m.d.sync += [self.gdb_r.eq(0), bus_err.eq(1)]
        with m.If(first & self.wr & ~self.rd):
            with m.Switch(self.gab):
                for addr, reg in writable.items():
                    with m.Case(addr):
                        m.d.sync += reg.eq(self.gdb_w[:w])
                with m.Case(0x04):
                    m.d.comb += write_start.eq(self.gdb_w[CONTROL_BITS["START"][0]])
                    with m.If(self.gdb_w[CONTROL_BITS["CLEAR"][0]]):
                        m.d.sync += bus_err.eq(0)
                with m.Default():
                    m.d.sync += bus_err.eq(1)
        # Start while busy is ignored and flagged (after the bus writes, so it wins).
        with m.If(start_req & busy):
            m.d.sync += bus_err.eq(1)
        return m


def _mux_tree(values, sel, width):
    """values[sel] as a balanced tree of 2:1 multiplexers on the bits of sel (0 beyond the
    end). An Array index becomes a one-hot decoded AND-OR that Yosys maps to a 20-level
    LUT/MUXF chain here; the tree is log2(len) levels of 2:1 muxes, which pack into LUT4s and
    MUXF5s."""
    level = list(values)
    for bit in range(len(sel)):
        if len(level) == 1:
            break
        if len(level) % 2:
            level.append(Const(0, signed(width)))
        level = [Mux(sel[bit], level[i + 1], level[i]) for i in range(0, len(level), 2)]
    assert len(level) == 1, "select narrower than the register file"
    return level[0]

