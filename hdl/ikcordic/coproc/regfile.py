"""IO (paper Fig. 8): the host-visible registers, the register file, the trace RAM and the
host bus decode.

The register map (:mod:`ikcordic.coproc.regmap`) drives the decode: every register it lists
as readable is on the read multiplexer or, for the values the CM produces (VALUE_* and the
TERM_* and SOL_B* that name them), read from the trace RAM; every "rw" one is writable,
anything else sets BUS_ERR. Bus timing (``ikcordic.coproc.top`` has the full rules): the
first cycle of an access raises ``hold``; a read's data and a write's effect follow on the
next edge (a trace read is the block RAM's registered read, enabled only in that first cycle,
so its data holds for the rest of the access). Every register-file register and every trace
word carries a parity bit, written with it: the CM checks the file's where the computation
reads them; a trace word read by the host with a flipped bit sets STATUS.TRACE_PARITY (for a
STATUS read that follows at once; the check is of a copy registered with the read data,
not in the data's path). The CM reaches the register
file, the trace and the Start request over the local bus (:mod:`ikcordic.coproc.localbus`).
"""

from __future__ import annotations

from amaranth.hdl import Cat, Const, Module, Mux, Signal, signed, unsigned
from amaranth.lib import wiring
from amaranth.lib.memory import Memory
from amaranth.lib.wiring import In, Out

from ikcordic.coproc.floatwin import FloatBus, add_float_windows
from ikcordic.coproc.hostbus import HostBusSignature
from ikcordic.coproc.irq import IrqRegisters
from ikcordic.coproc.localbus import FLAGS, SOL, LocalBus
from ikcordic.coproc.muxes import mux_tree
from ikcordic.coproc.regmap import (
    ID_MAGIC,
    VALUE_BASE,
    FLOAT_INPUTS,
    ControlBit,
    Reg,
    RegisterMap,
    StatusBit,
    config_word,
    version_word,
)
from ikcordic.ik.equations import CURRENT_INPUTS, POSE_INPUTS
from ikcordic.ik.fkcheck import FK_INPUTS
from ikcordic.ik.schedule import INPUT_LATCH

__all__ = ["IO", "trace_reads"]

#: The host's inputs: the pose, then the current joints (as written, latched at Start).
INPUTS = POSE_INPUTS + CURRENT_INPUTS


class IO(wiring.Component):
    """The IO of a co-processor with the register map ``regmap``. Members: ``bus`` (the host
    bus, :class:`HostBusSignature`, with the adapter lines if ``adapter``), ``start`` (the
    Start line), ``local`` (the CM's local bus, flipped) and ``irq`` (IRQ_ENABLE and
    IRQ_PENDING, :class:`IrqRegisters`).

    ``graph``, ``cfg``, ``const_codes``, ``robot_crc``: what the read-only registers show;
    ``registers``: value -> register-file index (the inputs the Start latches into it);
    ``writers``: per register-file index, the unit outputs that write it."""

    def __init__(self, regmap: RegisterMap, local: LocalBus, *, graph, cfg, const_codes,
                 robot_crc: int, registers: dict[str, int], writers, adapter: bool = False,
                 check: bool = False):
        self.regmap, self.local_signature, self.graph, self.cfg = regmap, local, graph, cfg
        self.check = check
        #: the forward-kinematics check's joints as latched (VALUE_FK_Q*), with the check
        self.fk_inputs = {n: Signal(signed(cfg.width), name=f"v_{n}") for n in FK_INPUTS
                          if n in graph.inputs}
        self.const_codes, self.robot_crc = const_codes, robot_crc
        self.registers, self.writers = registers, writers
        self.adapter = adapter
        super().__init__({
            "bus": Out(HostBusSignature(regmap.addr_bits, regmap.bus_width, adapter)),
            "start": In(1), "local": In(local), "irq": Out(IrqRegisters()),
        })

    def elaborate(self, platform):
        m = Module()
        w, local = self.cfg.width, self.local
        host = {n: Signal(signed(w), name=f"h_{n}") for n in INPUTS}
        inputs = {n: Signal(signed(w), name=f"v_{n}") for n in INPUTS}
        # every register-file write also writes the register's parity bit (one XOR tree per
        # write port, shared by the registers it writes)
        parity = {port: getattr(local.results, port).data.xor()
                  for port in self.local_signature.write_ports}
        for r, writers in enumerate(self.writers):
            for port in writers:
                if port != INPUT_LATCH:
                    res = getattr(local.results, port)
                    with m.If(res.file_en & (res.file_addr == r)):
                        m.d.sync += [local.file[r].eq(res.data),
                                     local.file_parity[r].eq(parity[port])]
        # the trace banks: each word with its parity bit above it (a block RAM's 17th bit)
        trace = {}
        for port in self.local_signature.write_ports:
            res = getattr(local.results, port)
            trace[port] = mem = Memory(shape=unsigned(w + 1),
                                       depth=self.local_signature.trace_depth, init=[])
            m.submodules[f"trace_{port}"] = mem
            wp = mem.write_port()
            m.d.comb += [wp.addr.eq(res.trace_addr), wp.en.eq(res.trace_en),
                         wp.data.eq(Cat(res.data, parity[port]))]

        write_start = Signal(name="write_start")
        start_prev = Signal(name="start_prev")
        waiting = Signal(name="start_waiting")    # a Start that came during a conversion
        request = Signal(name="start_request")
        m.d.sync += start_prev.eq(self.start)
        m.d.comb += request.eq((self.start & ~start_prev) | write_start | waiting)
        fb = _add_host_bus(m, self, host, inputs, trace, write_start)
        m.d.comb += local.start.eq(request & ~fb.converting)
        m.d.sync += waiting.eq(request & fb.converting)
        m.d.comb += [local.refused.eq(fb.refused), local.refused_input.eq(fb.refused_input)]
        # Start: the inputs as the CM computes with them, into VALUE_* and the register file;
        # the check's second computation: those again, into the register file (one
        # multiplexer per input in front of its register and parity bit)
        filed = [n for n in INPUTS if n in self.registers]
        with m.If(local.latch):              # Start: the inputs as the CM computes with them
            m.d.sync += [inputs[n].eq(host[n]) for n in INPUTS]
            if not self.check:
                m.d.sync += [local.file[self.registers[n]].eq(host[n]) for n in filed]
                m.d.sync += [local.file_parity[self.registers[n]].eq(host[n].xor())
                             for n in filed]
        if self.check:
            for n in filed:
                src, r = Mux(local.relatch, inputs[n], host[n]), self.registers[n]
                with m.If(local.latch | local.relatch):
                    m.d.sync += [local.file[r].eq(src), local.file_parity[r].eq(src.xor())]
            # the forward-kinematics check's joints: at Start the JOINT_Q registers, for the
            # second computation the joints the first one wrote
            for i, n in enumerate(FK_INPUTS):
                if n not in self.graph.inputs:
                    continue
                src = Mux(local.relatch, local.check_joints[i], local.status.joints[i])
                with m.If(local.latch | local.relatch):
                    m.d.sync += self.fk_inputs[n].eq(src)
                    if n in self.registers:
                        r = self.registers[n]
                        m.d.sync += [local.file[r].eq(src), local.file_parity[r].eq(src.xor())]
        return m

    def sources(self, host, inputs) -> dict:
        """Register name (as in the register map) -> the signal or constant behind it (STATUS
        not included: the bus decode builds it)."""
        st, cfg, graph = self.local.status, self.cfg, self.graph
        src = {Reg.ID.name: Const(ID_MAGIC, 16), Reg.VERSION.name: Const(version_word(), 16),
               Reg.CONFIG.name: Const(config_word(cfg, self.check), 16),
               Reg.ROBOT_CRC.name: Const(self.robot_crc, 16),
               Reg.ERR_CODE.name: st.err_code, Reg.CYCLES.name: st.cycles,
               Reg.IRQ_ENABLE.name: self.irq.enable, Reg.IRQ_PENDING.name: self.irq.pending}
        src.update({f"POSE_{n.upper()}": host[n] for n in POSE_INPUTS})
        src.update({f"CURRENT_Q{i + 1}": host[n] for i, n in enumerate(CURRENT_INPUTS)})
        src.update({f"JOINT_Q{i + 1}": j for i, j in enumerate(st.joints)})
        src.update({k: getattr(st, k.lower()) for k in SOL})
        src.update({f"VALUE_{n.upper()}": r for n, r in inputs.items()})
        src.update({f"VALUE_{n.upper()}": r for n, r in self.fk_inputs.items()})
        src.update({f"VALUE_{c.upper()}": Const(self.const_codes[c], signed(cfg.width))
                    for c in graph.consts})
        src.update({f"TERM_{t.upper()}": src[f"VALUE_{v.upper()}"]
                    for t, v in graph.terms.items() if f"VALUE_{v.upper()}" in src})
        return src

    def status_word(self, bus_err, trace_parity):
        st = self.local.status
        bits = {StatusBit.BUSY: st.busy, StatusBit.DONE: st.done, StatusBit.ERR: st.err,
                StatusBit.BUS_ERR: bus_err, StatusBit.CHECKED: st.checked & ~st.busy,
                StatusBit.TRACE_PARITY: trace_parity,
                **{StatusBit[k]: getattr(st, k.lower()) for k in FLAGS}}
        return Cat(*(bits[b] if b in bits else Const(0) for b in range(max(bits) + 1)))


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


def _add_host_bus(m, io: IO, host, inputs, trace, write_start) -> FloatBus:
    """The host bus decoding the register map: reads from the register sources or the trace
    banks, writes of the "rw" registers, IRQ_PENDING's clear and CONTROL, and the float
    windows (``coproc.floatwin``). With the adapter lines, ``refuse`` (sampled with the
    access) refuses it as the map refuses misuse (no effect, a read returns 0, BUS_ERR), and
    ``fault`` tells, once ``hold`` is low, whether the access was refused."""
    bus, regmap, st = io.bus, io.regmap, io.local.status
    refuse = bus.refuse if io.adapter else Const(0)
    fault = bus.fault if io.adapter else Signal(name="bus_fault")
    bus_err = Signal(name="bus_err")
    strobe = bus.cs & (bus.rd | bus.wr)
    acked, first = Signal(name="bus_acked"), Signal(name="bus_first")
    m.d.sync += acked.eq(strobe)
    m.d.comb += first.eq(strobe & ~acked)
    with m.If(first):      # (before every statement that sets it: the later one wins)
        m.d.sync += fault.eq(0)

    trace_perr = Signal(name="trace_perr")        # sticky: a trace word read had a flipped bit
    trace_bad = Signal(name="trace_bad")          # the last trace word read has one, or had
    status = Signal(16, name="status")
    m.d.comb += status.eq(io.status_word(bus_err, trace_bad))
    src = {**io.sources(host, inputs), Reg.STATUS.name: status}
    registers = regmap.registers
    from_ram = trace_reads(regmap, io.graph)
    readable = {r.addr: src[r.name] for r in registers
                if r.readable and r.addr not in from_ram}
    writable = {r.addr: src[r.name] for r in registers if r.access == "rw"}
    clears = {r.addr: {Reg.IRQ_PENDING.name: io.irq.clear}[r.name]
              for r in registers if r.access == "rw1c"}

    # The trace banks, read at one row (the OR: a bank's rows of other banks stay 0).
    bw = regmap.bus_width
    gdb_reg = Signal(bw, name="gdb_reg")           # the read data of the other registers
    from_trace = Signal(name="gdb_from_trace")     # the access being answered reads the trace
    # (named to sort before the read ports' rp__addr: the VHDL and make equiv name the net by it)
    ram_addr = Signal(range(io.local_signature.trace_depth), name="read_row")
    ram_en = Signal(name="trace_ren")
    trace_word = Const(0, io.cfg.width + 1)
    for mem in trace.values():
        rp = mem.read_port(transparent_for=())
        m.d.comb += [rp.addr.eq(ram_addr), rp.en.eq(ram_en)]
        trace_word = trace_word | rp.data
    read = Mux(from_trace, trace_word[:io.cfg.width], gdb_reg)
    # its parity, checked beside the read on a copy of the word taken as the host takes the
    # data (a block RAM's clock-to-output is slow: an XOR tree right after it would be the
    # design's longest path); a STATUS read that follows at once already sees it
    # (once per read: the word the RAM put out in the cycle after its read edge, taken only
    # when the access reads the trace, so never a row outside the trace's)
    trace_seen = Signal(io.cfg.width + 1, name="trace_seen")
    trace_seen_valid = Signal(name="trace_seen_valid")
    ram_read = Signal(name="trace_read")
    m.d.sync += [ram_read.eq(ram_en), trace_seen_valid.eq(ram_read & from_trace)]
    with m.If(ram_read & from_trace):
        m.d.sync += trace_seen.eq(trace_word)
    m.d.comb += trace_bad.eq(trace_perr | (trace_seen_valid & trace_seen.xor()))
    m.d.sync += trace_perr.eq(trace_bad)

    # The float windows: an access there is one of the register it shows, issued again to
    # the decode below (its address and data then come from the windows).
    fb = add_float_windows(m, regmap=regmap, width=io.cfg.width, frac=io.cfg.frac,
                           trace_rows=from_ram, bus=bus, first=first, refuse=refuse,
                           value=read, bus_err=bus_err, fault=fault)
    from_float = Signal(name="gdb_from_float")   # the access being answered reads a window
    with m.If(first & bus.rd):
        m.d.sync += from_float.eq(fb.hit & ~refuse)
    m.d.comb += [bus.hold.eq(first | fb.hold), bus.gdb_r.eq(Mux(from_float, fb.data, read))]
    # (a read's and a write's address apart: the conversion's pipeline stays off the trace
    # RAM's read address)
    raddr = Signal.like(bus.gab, name="decode_raddr")
    waddr = Signal.like(bus.gab, name="decode_waddr")
    m.d.comb += [raddr.eq(Mux(fb.reissue_read, fb.read_addr, bus.gab)),
                 waddr.eq(Mux(fb.reissue_write, fb.write_addr, bus.gab))]
    wdata = Mux(fb.reissue_write, fb.code.as_unsigned(), bus.gdb_w[:io.cfg.width])
    reading = (first & bus.rd & ~refuse & ~fb.hit) | fb.reissue_read
    writing = (first & bus.wr & ~bus.rd & ~refuse & ~fb.hit) | fb.reissue_write
    # The trace RAM is read on every read (the decode's from_trace picks its data or
    # gdb_reg's) at the row the host's address names: VALUE_* at VALUE_BASE + row (the row is
    # the address's low bits), TERM_* and SOL_B* below VALUE_BASE (a table of the address's
    # low bits); a window's re-issued read at the row the window gives. Neither the decode
    # nor the window's stage is on the way to the RAM's address.
    rb, vb = len(ram_addr), VALUE_BASE.bit_length() - 1
    indirect = {a: row for a, row in from_ram.items() if a - VALUE_BASE != row}
    assert VALUE_BASE == 1 << vb and rb <= vb and max(indirect) < VALUE_BASE
    table = [Const(indirect.get(a, 0), rb) for a in range(max(indirect) + 1)]
    host_row = Mux(bus.gab[vb], bus.gab[:rb], mux_tree(table, bus.gab[:vb], rb))
    m.d.comb += [ram_en.eq(reading), ram_addr.eq(Mux(fb.reissue_read, fb.read_row, host_row))]

    with m.If(first & refuse):
        m.d.sync += [gdb_reg.eq(0), from_trace.eq(0), bus_err.eq(1), fault.eq(1)]
    with m.If(reading):
        m.d.sync += from_trace.eq(0)
        with m.Switch(raddr):
            for a, v in readable.items():
                with m.Case(a):
                    m.d.sync += gdb_reg.eq(v.as_unsigned() if v.shape().signed else v)
            with m.Case(*from_ram):                 # VALUE_*, TERM_*, SOL_B*
                m.d.sync += from_trace.eq(1)
            with m.Default():
                m.d.sync += [gdb_reg.eq(0), bus_err.eq(1), fault.eq(1)]
    input_regs = {regmap[n].addr: n for n in FLOAT_INPUTS}
    with m.If(writing):
        with m.Switch(waddr):
            for a, reg in writable.items():
                with m.Case(a):
                    m.d.sync += reg.eq(wdata)
                    if a in input_regs:
                        m.d.comb += fb.clear_refusal[input_regs[a]].eq(1)
            for a, clear in clears.items():
                with m.Case(a):
                    m.d.comb += clear.eq(bus.gdb_w[:len(clear)])
            with m.Case(Reg.CONTROL):
                pass                                  # below: the host's write only
            with m.Default():
                m.d.sync += [bus_err.eq(1), fault.eq(1)]
    # CONTROL decoded from the host's access alone, so that no re-issued write (and none of
    # the float conversion behind it) is on the path from the bus to the Start
    with m.If(first & bus.wr & ~bus.rd & ~refuse & (bus.gab == Reg.CONTROL)):
        m.d.comb += write_start.eq(bus.gdb_w[ControlBit.START])
        with m.If(bus.gdb_w[ControlBit.CLEAR]):
            m.d.sync += [bus_err.eq(0), trace_perr.eq(0)]
    # Start while busy is ignored and flagged (after the bus writes, so it wins).
    with m.If(io.local.start & st.busy):
        m.d.sync += bus_err.eq(1)
    with m.If(write_start & st.busy):
        m.d.sync += fault.eq(1)
    return fb
