"""IO (paper Fig. 8): the host-visible registers, the register file, the trace RAM and the
host bus decode.

The register map (:mod:`ikcordic.coproc.regmap`) drives the decode: every register it lists
as readable is on the read multiplexer or, for the values the CM produces (VALUE_* and the
TERM_* and SOL_B* that name them), read from the trace RAM; every "rw" one is writable, anything else
sets BUS_ERR. Bus timing (``ikcordic.coproc.top`` has the full rules): the first cycle of an
access raises ``hold``; a read's data and a write's effect follow on the next edge (a trace
read is the block RAM's registered read, enabled only in that first cycle, so its data holds
for the rest of the access).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from amaranth.hdl import Const, Mux, Signal, signed, unsigned
from amaranth.lib.memory import Memory

from ikcordic.coproc.regmap import (
    ID_MAGIC,
    VALUE_BASE,
    ControlBit,
    IrqBit,
    Reg,
    StatusBit,
    config_word,
    version_word,
)
from ikcordic.branches import N_BRANCHES
from ikcordic.ik.equations import CURRENT_INPUTS, POSE_INPUTS
from ikcordic.robot import N_JOINTS

__all__ = ["IO", "register_sources", "trace_reads", "add_host_bus", "mux_tree"]

_FLAGS = ("SHOULDER_SINGULAR", "WRIST_SINGULAR", "UNREACHABLE", "INVALID", "OUT_OF_LIMITS")
#: The per-branch registers written at End (SOL_CHOSEN and the masks).
_SOL = ("SOL_CHOSEN", "SOL_VALID", "SOL_SINGULAR", "SOL_LIMITS")


@dataclass
class IO:
    """The IO module's state: what the CM writes and the host reads."""
    width: int
    host: dict = field(init=False)         # pose and current joints as written by the host
    joints: list = field(init=False)       # JOINT_Qn, written at End
    file: list = field(init=False)         # the register file, shared by live range
    inputs: dict = field(init=False)       # the inputs as latched at Start (VALUE_* readback)
    trace: dict = field(init=False)        # core output -> its bank of the trace RAM
    trace_row: Signal = field(init=False)  # the trace row the next result goes to
    trace_base: int = 0                    # the first trace row (VALUE_* index)
    busy: Signal = field(default_factory=lambda: Signal(name="busy"))
    done: Signal = field(default_factory=lambda: Signal(name="done_flag"))
    err: Signal = field(default_factory=lambda: Signal(name="err_flag"))
    bus_err: Signal = field(default_factory=lambda: Signal(name="bus_err"))
    err_code: Signal = field(default_factory=lambda: Signal(16, name="err_code"))
    cycles: Signal = field(default_factory=lambda: Signal(16, name="cycles"))
    write_start: Signal = field(default_factory=lambda: Signal(name="write_start"))
    # the last access was refused (it set BUS_ERR): a bus adapter's error response
    fault: Signal = field(default_factory=lambda: Signal(name="bus_fault"))
    irq_enable: Signal = field(default_factory=lambda: Signal(len(IrqBit), name="irq_enable"))
    irq_pending: Signal = field(default_factory=lambda: Signal(len(IrqBit), name="irq_pending"))
    irq_clear: Signal = field(default_factory=lambda: Signal(len(IrqBit), name="irq_clear"))
    flags: dict = field(init=False)
    sol: dict = field(init=False)          # SOL_CHOSEN and the SOL_* masks, written at End

    @classmethod
    def build(cls, width: int, file_size: int, trace_rows: dict[str, int],
              write_ports) -> "IO":
        """The state for a register file of ``file_size`` registers and a trace RAM holding
        ``trace_rows`` (value -> row), a bank per unit output of ``write_ports``."""
        w = width
        io = cls(w)
        io.host = {n: Signal(signed(w), name=f"h_{n}") for n in POSE_INPUTS + CURRENT_INPUTS}
        io.joints = [Signal(signed(w), name=f"joint_q{i + 1}") for i in range(N_JOINTS)]
        io.flags = {k: Signal(name=f"flag_{k.lower()}") for k in _FLAGS}
        io.sol = {k: Signal(range(N_BRANCHES) if k == "SOL_CHOSEN" else N_BRANCHES,
                            name=k.lower()) for k in _SOL}
        io.file = [Signal(signed(w), name=f"rf{i}") for i in range(file_size)]
        io.inputs = {n: Signal(signed(w), name=f"v_{n}") for n in POSE_INPUTS + CURRENT_INPUTS}
        io.trace_base = min(trace_rows.values())
        depth = io.trace_base + len(trace_rows)
        io.trace_row = Signal(range(depth + 1), name="trace_row")
        io.trace = {p: Memory(shape=unsigned(w), depth=depth, init=[])
                    for p in write_ports}
        return io

    def status(self):
        src = {StatusBit.BUSY: self.busy, StatusBit.DONE: self.done, StatusBit.ERR: self.err,
               StatusBit.BUS_ERR: self.bus_err,
               **{StatusBit[k]: fl for k, fl in self.flags.items()}}
        return sum(v << b for b, v in src.items())


def register_sources(io: IO, cfg, graph, const_codes: dict[str, int], robot_crc: int):
    """Register name (as in the register map) -> the signal or constant behind it, and the
    STATUS word's signal (driven by the host bus)."""
    status = Signal(16, name="status")
    src = {Reg.ID.name: Const(ID_MAGIC, 16), Reg.VERSION.name: Const(version_word(), 16),
           Reg.CONFIG.name: Const(config_word(cfg), 16),
           Reg.ROBOT_CRC.name: Const(robot_crc, 16),
           Reg.STATUS.name: status, Reg.ERR_CODE.name: io.err_code,
           Reg.CYCLES.name: io.cycles, Reg.IRQ_ENABLE.name: io.irq_enable,
           Reg.IRQ_PENDING.name: io.irq_pending}
    src.update({f"POSE_{n.upper()}": io.host[n] for n in POSE_INPUTS})
    src.update({f"CURRENT_Q{i + 1}": io.host[n] for i, n in enumerate(CURRENT_INPUTS)})
    src.update({f"JOINT_Q{i + 1}": j for i, j in enumerate(io.joints)})
    src.update(io.sol)
    src.update({f"VALUE_{n.upper()}": r for n, r in io.inputs.items()})
    src.update({f"VALUE_{c.upper()}": Const(const_codes[c], signed(cfg.width))
                for c in graph.consts})
    src.update({f"TERM_{t.upper()}": src[f"VALUE_{v.upper()}"] for t, v in graph.terms.items()
                if f"VALUE_{v.upper()}" in src})
    return src, status


def trace_reads(regmap, graph) -> dict[int, int]:
    """Host address -> trace row, for the registers read from the trace RAM."""
    rows = regmap.trace_rows
    reads = {}
    for r in regmap.registers:
        if r.name.startswith("VALUE_") and r.addr - VALUE_BASE in rows.values():
            reads[r.addr] = r.addr - VALUE_BASE
    for t, v in graph.terms.items():
        if v in rows:
            reads[regmap[f"TERM_{t.upper()}"].addr] = rows[v]
    for b, q in enumerate(graph.solutions):
        for i, v in enumerate(q):
            reads[regmap[f"SOL_B{b}_Q{i + 1}"].addr] = rows[v]
    return reads


def add_host_bus(m, bus, io: IO, regmap, sources, reads: dict[int, int], start_req,
                 refuse=None) -> None:
    """The host bus (``bus``: the pins of ``coproc.hostbus.bus_members``: GAB/GDB, cs/rd/wr,
    hold) decoding ``regmap``; ``sources``: :func:`register_sources`; ``reads``:
    :func:`trace_reads`. ``refuse`` (a bus adapter's input, sampled with the access): refuse
    this access as the map refuses misuse (no effect, a read returns 0, BUS_ERR).
    ``io.fault`` tells, once ``hold`` is low, whether the access was refused."""
    refuse = Const(0) if refuse is None else refuse
    strobe = bus.cs & (bus.rd | bus.wr)
    acked, first = Signal(name="bus_acked"), Signal(name="bus_first")
    m.d.sync += acked.eq(strobe)
    m.d.comb += [first.eq(strobe & ~acked), bus.hold.eq(first)]

    src, status = sources
    m.d.comb += status.eq(io.status())
    registers = regmap.registers
    trace_reads = reads
    readable = {r.addr: src[r.name] for r in registers
                if r.readable and r.addr not in trace_reads}
    writable = {r.addr: src[r.name] for r in registers if r.access == "rw"}
    clears = {r.addr: {Reg.IRQ_PENDING.name: io.irq_clear}[r.name]
              for r in registers if r.access == "rw1c"}

    # The trace banks, read at one row (the OR: a bank's rows of other banks stay 0).
    bw = regmap.bus_width
    gdb_reg = Signal(bw, name="gdb_reg")           # the read data of the other registers
    from_trace = Signal(name="gdb_from_trace")     # the access being answered reads the trace
    ram_addr = Signal(range(io.trace_base + len(regmap.trace_rows)), name="trace_raddr")
    ram_en = Signal(name="trace_ren")
    m.d.comb += ram_addr.eq(bus.gab - VALUE_BASE)
    trace_data = Const(0, bw)
    for port, mem in io.trace.items():
        m.submodules[f"trace_{port}"] = mem
        rp = mem.read_port(transparent_for=())
        m.d.comb += [rp.addr.eq(ram_addr), rp.en.eq(ram_en)]
        trace_data = trace_data | rp.data
    m.d.comb += bus.gdb_r.eq(Mux(from_trace, trace_data, gdb_reg))

    with m.If(first):
        m.d.sync += io.fault.eq(0)
    with m.If(first & refuse):
        m.d.sync += [gdb_reg.eq(0), from_trace.eq(0), io.bus_err.eq(1), io.fault.eq(1)]
    with m.If(first & bus.rd & ~refuse):
        m.d.sync += from_trace.eq(0)
        with m.Switch(bus.gab):
            for addr, v in readable.items():
                with m.Case(addr):
                    m.d.sync += gdb_reg.eq(v.as_unsigned() if v.shape().signed else v)
            direct = [a for a, row in trace_reads.items() if a - VALUE_BASE == row]
            with m.Case(*direct):                  # VALUE_*: the row is the address
                m.d.comb += ram_en.eq(1)
                m.d.sync += from_trace.eq(1)
            for addr, row in trace_reads.items():
                if addr not in direct:      # TERM_*, SOL_B*: the row of the value it names
                    with m.Case(addr):
                        m.d.comb += [ram_en.eq(1), ram_addr.eq(row)]
                        m.d.sync += from_trace.eq(1)
            with m.Default():
                m.d.sync += [gdb_reg.eq(0), io.bus_err.eq(1), io.fault.eq(1)]
    with m.If(first & bus.wr & ~bus.rd & ~refuse):
        with m.Switch(bus.gab):
            for addr, reg in writable.items():
                with m.Case(addr):
                    m.d.sync += reg.eq(bus.gdb_w[:io.width])
            for addr, clear in clears.items():
                with m.Case(addr):
                    m.d.comb += clear.eq(bus.gdb_w[:len(clear)])
            with m.Case(Reg.CONTROL):
                m.d.comb += io.write_start.eq(bus.gdb_w[ControlBit.START])
                with m.If(bus.gdb_w[ControlBit.CLEAR]):
                    m.d.sync += io.bus_err.eq(0)
            with m.Default():
                m.d.sync += [io.bus_err.eq(1), io.fault.eq(1)]
    # Start while busy is ignored and flagged (after the bus writes, so it wins).
    with m.If(start_req & io.busy):
        m.d.sync += io.bus_err.eq(1)
    with m.If(io.write_start & io.busy):
        m.d.sync += io.fault.eq(1)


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
