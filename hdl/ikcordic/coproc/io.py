"""IO (paper Fig. 8): the host-visible registers, the register file and the host bus decode.

The register map (:mod:`ikcordic.coproc.regmap`) drives the decode: every register it lists
as readable is on the read multiplexer, every "rw" one is writable, anything else sets
BUS_ERR. Bus timing (``ikcordic.coproc.top`` has the full rules): the first cycle of an access
raises ``hold``; a read's data and a write's effect follow on the next edge.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from amaranth.hdl import Const, Mux, Signal, signed

from ikcordic.coproc.regmap import ID_MAGIC, ControlBit, Reg, StatusBit, version_word
from ikcordic.ik.equations import CURRENT_INPUTS, POSE_INPUTS

__all__ = ["IO", "add_host_bus", "mux_tree"]

_FLAGS = ("SHOULDER_SINGULAR", "WRIST_SINGULAR", "UNREACHABLE", "INVALID")


@dataclass
class IO:
    """The IO module's state: what the CM writes and the host reads."""
    width: int
    host: dict = field(init=False)         # pose and current joints as written by the host
    joints: list = field(init=False)       # JOINT_Qn, written at End
    file: list = field(init=False)         # the register file: one register per graph value
    busy: Signal = field(default_factory=lambda: Signal(name="busy"))
    done: Signal = field(default_factory=lambda: Signal(name="done_flag"))
    err: Signal = field(default_factory=lambda: Signal(name="err_flag"))
    bus_err: Signal = field(default_factory=lambda: Signal(name="bus_err"))
    err_code: Signal = field(default_factory=lambda: Signal(16, name="err_code"))
    cycles: Signal = field(default_factory=lambda: Signal(16, name="cycles"))
    write_start: Signal = field(default_factory=lambda: Signal(name="write_start"))
    flags: dict = field(init=False)

    @classmethod
    def for_top(cls, top) -> "IO":
        w = top.cfg.width
        io = cls(w)
        io.host = {n: Signal(signed(w), name=f"h_{n}") for n in POSE_INPUTS + CURRENT_INPUTS}
        io.joints = [Signal(signed(w), name=f"joint_q{i + 1}") for i in range(6)]
        io.flags = {k: Signal(name=f"flag_{k.lower()}") for k in _FLAGS}
        io.file = [None] * len(top.schedule.registers)
        for name, i in top.schedule.registers.items():
            io.file[i] = (Const(top.const_codes[name], signed(w)) if name in top.const_codes
                          else Signal(signed(w), name=f"v_{name}"))
        return io

    def read(self, sel):
        """The register file at index ``sel`` (a core operand)."""
        return mux_tree(self.file, sel, self.width)

    def status(self):
        src = {StatusBit.BUSY: self.busy, StatusBit.DONE: self.done, StatusBit.ERR: self.err,
               StatusBit.BUS_ERR: self.bus_err,
               **{StatusBit[k]: fl for k, fl in self.flags.items()}}
        return sum(v << b for b, v in src.items())


def _sources(top, io) -> dict:
    """Register name (as in the register map) -> the signal or constant behind it."""
    cfg, regs, graph = top.cfg, top.schedule.registers, top.graph
    status = Signal(16, name="status")
    src = {Reg.ID.name: Const(ID_MAGIC, 16), Reg.VERSION.name: Const(version_word(), 16),
           Reg.CONFIG.name: Const((cfg.width << 8) | cfg.frac, 16),
           Reg.ROBOT_CRC.name: Const(top.robot.constants_checksum(), 16),
           Reg.STATUS.name: status, Reg.ERR_CODE.name: io.err_code,
           Reg.CYCLES.name: io.cycles}
    src.update({f"POSE_{n.upper()}": io.host[n] for n in POSE_INPUTS})
    src.update({f"CURRENT_Q{i + 1}": io.host[n] for i, n in enumerate(CURRENT_INPUTS)})
    src.update({f"JOINT_Q{i + 1}": j for i, j in enumerate(io.joints)})
    src.update({f"TERM_{t.upper()}": io.file[regs[v]] for t, v in graph.terms.items()})
    src.update({f"VALUE_{v.upper()}": io.file[i] for v, i in regs.items()})
    return src, status


def add_host_bus(m, top, io, start_req) -> None:
    """The host bus (GAB/GDB, cs/rd/wr, hold) decoding the register map."""
    strobe = top.cs & (top.rd | top.wr)
    acked, first = Signal(name="bus_acked"), Signal(name="bus_first")
    m.d.sync += acked.eq(strobe)
    m.d.comb += [first.eq(strobe & ~acked), top.hold.eq(first)]

    src, status = _sources(top, io)
    m.d.comb += status.eq(io.status())
    registers = top.regmap.registers
    readable = {r.addr: src[r.name] for r in registers if r.access in ("ro", "rw")}
    writable = {r.addr: src[r.name] for r in registers if r.access == "rw"}

    with m.If(first & top.rd):
        with m.Switch(top.gab):
            for addr, v in readable.items():
                with m.Case(addr):
                    m.d.sync += top.gdb_r.eq(v.as_unsigned() if v.shape().signed else v)
            with m.Default():
                m.d.sync += [top.gdb_r.eq(0), io.bus_err.eq(1)]
    with m.If(first & top.wr & ~top.rd):
        with m.Switch(top.gab):
            for addr, reg in writable.items():
                with m.Case(addr):
                    m.d.sync += reg.eq(top.gdb_w[:io.width])
            with m.Case(Reg.CONTROL):
                m.d.comb += io.write_start.eq(top.gdb_w[ControlBit.START])
                with m.If(top.gdb_w[ControlBit.CLEAR]):
                    m.d.sync += io.bus_err.eq(0)
            with m.Default():
                m.d.sync += io.bus_err.eq(1)
    # Start while busy is ignored and flagged (after the bus writes, so it wins).
    with m.If(start_req & io.busy):
        m.d.sync += io.bus_err.eq(1)


def mux_tree(values, sel, width):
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
