"""CM (paper Fig. 8): the control module that runs the scheduled IK on the execution units.

An FSM, IDLE -> RUN -> CHOOSE (``chooser.CHOOSE_CYCLES``) -> FINISH -> IDLE. Start latches
the host's inputs into the register file (and into the input registers the host reads back
as VALUE_*); RUN steps the microcode ROM (``coproc.microcode``) one word per cycle: it loads
the operand registers for the next issue (a multiplexer per operand port over the registers,
forwarded core outputs and constants that port reads), issues to the cores, checks the
results due in that cycle and writes them into the register file where the allocation keeps
them and into the trace RAM (one bank per core output; a value's row is its VALUE_* index,
and rows a bank never writes stay 0, so the host reads the OR of the banks) and feeds the
joint distances to the chooser (``coproc.chooser``); CHOOSE runs the chooser's tournament;
FINISH decides the pose check and the joint limits and writes the chosen branch's joints and
the per-branch registers. The first core ``err`` that a node's policy does not cover ends
the computation with Err in that cycle and flushes the cores (``sclr``): ``coproc.outcome``
states the same rules for the testbenches.
"""

from __future__ import annotations

import operator
from functools import reduce

from amaranth.hdl import Cat, Const, Mux, Signal, signed

from ikcordic.coproc.chooser import CHOOSE_CYCLES, add_chooser
from ikcordic.coproc.microcode import POLICY
from ikcordic.coproc.regfile import mux_tree
from ikcordic.coproc.regmap import NODE_ERR_BASE, ErrCode
from ikcordic.ik.equations import CURRENT_INPUTS, POSE_INPUTS
from ikcordic.ik.schedule import INPUT_LATCH

__all__ = ["add_cm"]


def add_cm(m, top, io) -> Signal:
    """The CM of ``top`` (an ``IKCoprocessor``) on the IO state ``io``; returns the Start
    request (a pin edge or a CONTROL.START write)."""
    T = len(top.ucode)
    step = Signal(range(T + 1), name="cm_step")     # microcode cycle
    run = Signal(name="cm_run")
    word, rom_addr = _rom(m, top.ucode, run)
    flush = Signal(name="flush")                     # the cores' sclr: drop what is in flight
    outs = _core_outputs(m, top)
    _drive_cores(m, top, io, word, run, flush, outs)
    ucode = top.ucode
    for r, writers in enumerate(ucode.writers):     # the allocation's write ports
        for port in writers:
            if port != INPUT_LATCH:
                with m.If(run & word[f"{port}_we"] & (word[f"{port}_dst"] == r)):
                    m.d.sync += io.file[r].eq(outs[port])
    _write_trace(m, top, io, word, run, outs)
    starting = Signal(name="cm_starting")           # the Start edge, in IDLE
    regs, graph, w = top.schedule.registers, top.graph, top.cfg.width
    sign = lambda value: io.file[regs[value]][w - 1]       # noqa: E731  a flag value < 0
    distances = [(outs[u.result_ports[0]], word[u.dist_field]) for u in ucode.dist_units]
    limits = graph.masks.get("out_of_limits")
    chooser = add_chooser(m, w, run, distances, limits and [sign(v) for v in limits],
                          clear=starting)
    chosen, feasible_any = chooser.index, chooser.any

    # Error checks on the results due in this cycle; the first unit in the table reports
    # first when several err in one cycle.
    covered = POLICY["covered"]
    units = ucode.units
    bad = [word[u.field("due")] & outs[f"{u.name}_err"] & (word[u.field("pol")] != covered)
           for u in units]
    out_of_step = reduce(operator.or_, [word[u.field("due")] != outs[f"{u.name}_rdy"]
                                        for u in units])

    start_prev, start_req = Signal(name="start_prev"), Signal(name="start_req")
    m.d.sync += start_prev.eq(top.start)
    m.d.comb += start_req.eq((top.start & ~start_prev) | io.write_start)

    m.d.sync += flush.eq(0)
    with m.FSM(name="cm"):
        with m.State("IDLE"):
            with m.If(start_req):
                m.d.comb += starting.eq(1)
                m.d.sync += [io.busy.eq(1), io.done.eq(0), io.err.eq(0), io.err_code.eq(0),
                             io.cycles.eq(1), step.eq(0)]
                m.d.sync += [f.eq(0) for f in io.flags.values()]
                m.d.sync += io.trace_row.eq(io.trace_base)
                for name in POSE_INPUTS + CURRENT_INPUTS:   # latch the inputs
                    m.d.sync += io.inputs[name].eq(io.host[name])
                    if name in regs:
                        m.d.sync += io.file[regs[name]].eq(io.host[name])
                m.next = "RUN"
        with m.State("RUN"):
            # the next word's address, one further ahead for the register after the ROM
            m.d.comb += [run.eq(1), rom_addr.eq(step + 1 + 1)]
            m.d.sync += [step.eq(step + 1), io.cycles.eq(io.cycles + 1)]
            with m.If(out_of_step):
                m.d.sync += [io.err_code.eq(ErrCode.INTERNAL), io.err.eq(1), io.busy.eq(0),
                             flush.eq(1)]
                m.next = "IDLE"
            with m.Elif(reduce(operator.or_, bad)):
                unreachable = _first(bad, [word[u.field("pol")] for u in units]) \
                    == POLICY["unreachable"]
                node = _first(bad, [word[u.field("node")] for u in units])
                m.d.sync += [io.err.eq(1), io.busy.eq(0), flush.eq(1),
                             io.flags["UNREACHABLE"].eq(unreachable),
                             io.err_code.eq(Mux(unreachable, ErrCode.UNREACHABLE,
                                                NODE_ERR_BASE + node))]
                m.next = "IDLE"
            with m.Elif(step == T - 1):
                m.next = "CHOOSE0"
        for k in range(CHOOSE_CYCLES):
            with m.State(f"CHOOSE{k}"):
                m.d.comb += chooser.step.eq(1)
                m.d.sync += io.cycles.eq(io.cycles + 1)
                m.next = f"CHOOSE{k + 1}" if k + 1 < CHOOSE_CYCLES else "FINISH"
        with m.State("FINISH"):
            m.d.sync += [io.busy.eq(0), io.cycles.eq(io.cycles + 1)]
            # The pose check (graph flag invalid_pose) and the joint limits are decided here,
            # at the end: a non-rotation, or no branch inside the limits, ends with Err and
            # writes no joints.
            with m.If(sign(graph.flags["invalid_pose"])):
                m.d.sync += [io.err.eq(1), io.err_code.eq(ErrCode.INVALID),
                             io.flags["INVALID"].eq(1)]
            with m.Elif(~feasible_any):
                m.d.sync += [io.err.eq(1), io.err_code.eq(ErrCode.OUT_OF_LIMITS),
                             io.flags["OUT_OF_LIMITS"].eq(1)]
            with m.Else():
                m.d.sync += io.done.eq(1)
                for i, joint in enumerate(io.joints):
                    branch_values = [io.file[regs[q[i]]] for q in graph.solutions]
                    m.d.sync += joint.eq(mux_tree(branch_values, chosen, w))
                wrist = Cat(*(sign(v) for v in graph.masks["wrist_singular"]))
                shoulder = sign(graph.flags["shoulder_singular"])
                m.d.sync += [io.flags["SHOULDER_SINGULAR"].eq(shoulder),
                             io.flags["WRIST_SINGULAR"].eq(wrist.bit_select(chosen, 1)),
                             io.sol["SOL_CHOSEN"].eq(chosen),
                             io.sol["SOL_VALID"].eq(chooser.feasible),
                             io.sol["SOL_SINGULAR"].eq(wrist),
                             io.sol["SOL_LIMITS"].eq(~chooser.feasible)]
            m.next = "IDLE"
    return start_req


def _rom(m, ucode, run):
    """The microcode: a registered case ROM (Yosys maps it to block RAM) and a register after
    it, ``word`` (a DP16KD's clock-to-output is 5.8 ns on ECP5-6: the word's fan-out starts
    at a flip-flop instead), so the ROM is read two words ahead of the word's cycle. Returns
    (word, the ROM address). Outside RUN the address is word 1's and
    ``word`` loads word 0 as a constant, so whatever state RUN was left in, the first RUN
    cycle sees word 0 and the ROM holds word 1."""
    T = len(ucode)
    rom_word = Signal(ucode.layout, name="rom_word")
    word = Signal(ucode.layout, name="word")
    addr = Signal(range(T + 2), name="rom_addr", init=1)
    with m.Switch(addr):
        for i, wd in enumerate(ucode.words):
            with m.Case(i):
                m.d.sync += rom_word.eq(ucode.layout.const(wd))
        with m.Default():
            m.d.sync += rom_word.eq(0)
    with m.If(run):
        m.d.sync += word.eq(rom_word)
    with m.Else():
        m.d.sync += word.eq(ucode.layout.const(ucode.words[0]))
    return word, addr


def _first(bad, values):
    """The value of the first unit whose ``bad`` is high (the last unit's if none is)."""
    acc = values[-1]
    for b, v in reversed(list(zip(bad[:-1], values[:-1]))):
        acc = Mux(b, v, acc)
    return acc


def _drive_cores(m, top, io, word, run, flush, outs) -> None:
    """Controls from the word; operands from the operand registers, loaded a cycle ahead from
    each port's multiplexer. Every port is driven from a signal named after it
    (cordic_x_in, arith_nd, ...), so the instances in the generated HDL read as the design."""
    w = top.cfg.width
    operand, fields = {}, top.ucode.operands
    for key, sources in top.ucode.sources.items():
        inputs = [io.file[what] if kind == "reg" else outs[what] if kind == "port"
                  else Const(top.const_codes[what], signed(w)) for kind, what in sources]
        unit, port = fields[key]
        operand[key] = Signal(signed(w), name=f"{unit.name}_{port}_in")
        m.d.sync += operand[key].eq(mux_tree(inputs, word[key], w))
    for u in top.ucode.units:
        core = top.cores[u.name]
        ports = {"sclr": flush, "nd": run & word[u.field("nd")],
                 **{c: word[u.field(c)] for c, _ in u.kind.controls},
                 **{f"{p}_in": operand[u.field(p)] for p in u.kind.operands}}
        m.d.comb += core.ce.eq(1)      # the CM issues every cycle; nothing stalls the cores
        for port, value in ports.items():
            sig = getattr(core, port)
            if not isinstance(value, Signal):
                named = Signal(sig.shape(), name=f"{u.name}_{port}")
                m.d.comb += named.eq(value)
                value = named
            m.d.comb += sig.eq(value)


def _write_trace(m, top, io, word, run, outs) -> None:
    """Every result into its bank of the trace at the next rows, in the microcode's port
    order (the rows the register map gives the VALUE_* registers). A port's row is the row
    plus the count of the ports before it that write in this cycle: a count of a few bits,
    added to the row once per port (side by side, not one adder after another)."""
    ports = top.ucode.write_ports
    for k, port in enumerate(ports + [None]):
        before = [word[f"{p}_tr"] for p in ports[:k]]
        offset = Signal(range(k + 1), name=f"trace_off_{port or 'next'}")
        m.d.comb += offset.eq(sum(before) if before else 0)
        if port is None:
            with m.If(run):
                m.d.sync += io.trace_row.eq(io.trace_row + offset)
        else:
            wp = io.trace[port].write_port()
            m.d.comb += [wp.addr.eq(io.trace_row + offset), wp.en.eq(run & word[f"{port}_tr"]),
                         wp.data.eq(outs[port])]


def _core_outputs(m, top) -> dict:
    """The units' outputs under names of their own (``cordic_x_out``, ``arith_rdy``, ...);
    the results also under their write-port names (``x_out``, ``r_out``)."""
    outs = {}
    for u in top.ucode.units:
        core = top.cores[u.name]
        for port in u.kind.results + ("rdy", "err"):
            sig = getattr(core, port)
            outs[f"{u.name}_{port}"] = Signal(sig.shape(), name=f"{u.name}_{port}")
            m.d.comb += outs[f"{u.name}_{port}"].eq(sig)
    for u in top.ucode.units:
        for port, wp in zip(u.kind.results, u.result_ports):
            outs[wp] = outs[f"{u.name}_{port}"]
    return outs
