"""CM (paper Fig. 8): the control module that runs the scheduled IK on the execution units.

An FSM, IDLE -> RUN -> CHOOSE (``chooser.CHOOSE_CYCLES``) -> FINISH -> IDLE (or IDLE ->
REFUSE -> IDLE when an input holds a value a float window refused), with the IO on
the local bus (``coproc.localbus``) and a port per unit. A Start has the IO latch the host's
inputs into the register file (and into the VALUE_* registers); RUN steps the microcode ROM
(``coproc.microcode``) one word per cycle: it loads the operand registers for the next issue
(a multiplexer per operand port over the registers, forwarded core outputs and constants
that port reads), issues to the cores, checks the results due in that cycle, writes them
into the register file where the allocation keeps them and into the trace RAM (one bank per
core output; a value's row is its VALUE_* index, and rows a bank never writes stay 0, so the
host reads the OR of the banks) and feeds the joint distances to the chooser
(``coproc.chooser``); CHOOSE runs the chooser's tournament; FINISH decides the pose check and
the joint limits and writes the chosen branch's joints and the per-branch registers. The first
core ``err`` that a node's policy does not cover ends the computation with Err in that cycle
and flushes the cores (``sclr``): ``coproc.outcome`` states the same rules for the
testbenches. Every microcode word carries a parity bit: a word read with a flipped bit ends
the computation with Err (ERR_CODE UCODE_PARITY) in the cycle after it (in RUN, or in CHOOSE0
for the last word), before FINISH writes any joint. So does every register of the register
file (``localbus``): an operand loaded from a register whose bit does not match ends the
computation with Err (FILE_PARITY) two cycles after the load (in RUN, CHOOSE or FINISH), and
FINISH checks the flag registers as it reads them and the chosen branch's joints as they were
a cycle before (the last CHOOSE cycle).

With ``check`` (the self-check, ``coproc.top.describe``): the graph also holds the forward
kinematics check of the joints in its inputs ``ik.fkcheck.FK_INPUTS`` (background nodes,
scheduled after the IK's, which they never delay). The first computation runs the microcode
up to the IK's last word (``ik_length``: End at the same cycle as without the check; the
cores are flushed in CHOOSE1, dropping the check's nodes it issued), FINISH writes the joints
and raises End with BUSY held, and the IO copies the latched inputs and those joints into the
register file again (``relatch``); the second computation runs the whole microcode, and its
FINISH compares everything the first wrote and the check's flag: STATUS.CHECKED, or Err with
CHECK_MISMATCH (other bits, or an error in the second computation) or FK_RESIDUAL (the
joints' forward kinematics is off the pose by more than its bound), DONE cleared.
"""

from __future__ import annotations

import operator
from functools import reduce

from amaranth.hdl import Cat, Const, Module, Mux, Signal, signed
from amaranth.lib import wiring
from amaranth.lib.wiring import In, Out

from ikcordic.coproc.chooser import CHOOSE_CYCLES, Chooser
from ikcordic.coproc.localbus import FLAGS, LocalBus
from ikcordic.coproc.microcode import POLICY, Microcode
from ikcordic.coproc.muxes import mux_tree
from ikcordic.coproc.regmap import INPUT_ERR_BASE, NODE_ERR_BASE, ErrCode

__all__ = ["CM"]


class CM(wiring.Component):
    """The CM of the microcode ``ucode`` (for ``graph``, whose values the schedule keeps in
    the registers ``registers``: value -> index). Members: ``local`` (:class:`LocalBus`) and,
    per unit, its core's signature flipped (``cordic``, ``arith``, ...: the CM drives the
    core's inputs). ``check``: after End, compute again and compare (the module's doc)."""

    def __init__(self, ucode: Microcode, graph, registers: dict[str, int],
                 const_codes: dict[str, int], local: LocalBus, cores: dict,
                 check: bool = False, ik_length: int | None = None):
        self.ucode, self.graph, self.registers = ucode, graph, registers
        self.check = check
        #: microcode words of the first computation (the check's nodes come after them)
        self.ik_length = len(ucode) if ik_length is None else ik_length
        self.const_codes, self.width = const_codes, local.width
        self.local_signature = local
        super().__init__({"local": Out(local),
                          **{name: In(core.signature) for name, core in cores.items()}})

    def elaborate(self, platform):
        m = Module()
        ucode, local = self.ucode, self.local
        T, ucode_ik = len(ucode), self.ik_length
        step = Signal(range(T + 1), name="step")        # microcode cycle
        run = Signal(name="run")
        word, rom_addr, parity_err = _rom(m, ucode, run)
        flush = Signal(name="flush")                # the cores' sclr: drop what is in flight
        outs = self._core_outputs()
        operand_perr = self._drive_cores(m, word, run, flush, outs)
        for port in ucode.write_ports:          # the allocation's register-file writes
            res = getattr(local.results, port)
            m.d.comb += [res.data.eq(outs[port]), res.file_en.eq(run & word[f"{port}_we"]),
                         res.file_addr.eq(word[f"{port}_dst"])]
        self._write_trace(m, word, run)
        starting = Signal(name="starting")              # the Start edge, in IDLE
        # the check's second computation (a constant 0 without the check)
        second = Signal(name="second_pass") if self.check else Const(0)
        restarting = Signal(name="restarting")          # FINISH begins it
        regs, graph, w, st = self.registers, self.graph, self.width, local.status
        sign = lambda value: local.file[regs[value]][w - 1]    # noqa: E731  a flag value < 0

        limits = graph.masks.get("out_of_limits")
        m.submodules.chooser = chooser = Chooser(w, len(ucode.dist_units), limits is not None)
        for k, u in enumerate(ucode.dist_units):
            m.d.comb += [chooser.dist[k].eq(outs[u.result_ports[0]]),
                         chooser.mask[k].eq(word[u.dist_field])]
        m.d.comb += [chooser.run.eq(run), chooser.clear.eq(starting | restarting)]
        if limits:
            m.d.comb += chooser.out_of_limits.eq(Cat(*(sign(v) for v in limits)))

        # Register-file parity: an operand register loaded from a register whose bit does not
        # match, flagged a cycle later (file_perr); at FINISH, every flag register it decides
        # with, checked as it is read, and the chosen branch's joints: each branch's joints
        # checked every cycle, registered (branch_perr), so that FINISH selects one bit by the
        # chooser's index instead of a parity over a multiplexed joint (its critical path).
        # Nothing writes the file after RUN: the bits FINISH reads were checked a cycle earlier.
        file_perr = Signal(name="file_perr")
        m.d.sync += file_perr.eq(operand_perr)
        par = local.file_parity
        chosen = [mux_tree([local.file[regs[q[i]]] for q in graph.solutions], chooser.index, w)
                  for i in range(len(st.joints))]      # the chosen branch's joints
        branch_perr = Signal(len(graph.solutions), name="branch_perr")
        m.d.sync += branch_perr.eq(Cat(*(
            reduce(operator.or_, [local.file[regs[v]].xor() ^ par[regs[v]] for v in q])
            for q in graph.solutions)))
        flag_regs = sorted({regs[v] for v in list(graph.flags.values())
                            + [v for ms in graph.masks.values() for v in ms]})
        flags_bad = [local.file[r].xor() ^ par[r] for r in flag_regs]
        finish_perr = reduce(operator.or_, [file_perr, branch_perr.bit_select(chooser.index, 1),
                                            *flags_bad])

        # Error checks on the results due in this cycle; the first unit in the table reports
        # first when several err in one cycle.
        covered = POLICY["covered"]
        units = ucode.units
        bad = [word[u.field("due")] & outs[f"{u.name}_err"] & (word[u.field("pol")] != covered)
               for u in units]
        out_of_step = reduce(operator.or_, [word[u.field("due")] != outs[f"{u.name}_rdy"]
                                            for u in units])

        m.d.sync += flush.eq(0)
        with m.FSM(name="fsm"):
            with m.State("IDLE"):
                with m.If(local.start):
                    m.d.sync += [st.busy.eq(1), st.done.eq(0), st.err.eq(0), st.err_code.eq(0),
                                 st.cycles.eq(1), step.eq(0), st.checked.eq(0)]
                    if self.check:
                        m.d.sync += second.eq(0)
                    m.d.sync += [getattr(st, k.lower()).eq(0) for k in FLAGS]
                    with m.If(local.refused):      # an input holds a refused float
                        m.next = "REFUSE"
                    with m.Else():
                        m.d.comb += [starting.eq(1), local.latch.eq(1)]
                        m.next = "RUN"
            with m.State("REFUSE"):   # Err a cycle after Start (so that Err rises again)
                m.d.sync += [st.busy.eq(0), st.err.eq(1), st.input_refused.eq(1),
                             st.cycles.eq(st.cycles + 1),
                             st.err_code.eq(INPUT_ERR_BASE + local.refused_input)]
                m.next = "IDLE"
            with m.State("RUN"):
                # the next word's address, one further ahead for the register after the ROM
                m.d.comb += [run.eq(1), rom_addr.eq(step + 1 + 1)]
                m.d.sync += step.eq(step + 1)
                with m.If(~second):             # CYCLES counts Start to End
                    m.d.sync += st.cycles.eq(st.cycles + 1)
                stop = [st.err.eq(1), st.busy.eq(0), st.done.eq(0), flush.eq(1)]
                with m.If(parity_err):          # the word before had a flipped bit
                    m.d.sync += [st.err_code.eq(ErrCode.UCODE_PARITY), *stop]
                    m.next = "IDLE"
                with m.Elif(file_perr):
                    m.d.sync += [st.err_code.eq(ErrCode.FILE_PARITY), *stop]
                    m.next = "IDLE"
                with m.Elif(out_of_step):
                    m.d.sync += [st.err_code.eq(Mux(second, ErrCode.CHECK_MISMATCH,
                                                    ErrCode.INTERNAL)), *stop]
                    m.next = "IDLE"
                with m.Elif(reduce(operator.or_, bad)):
                    unreachable = _first(bad, [word[u.field("pol")] for u in units]) \
                        == POLICY["unreachable"]
                    node = _first(bad, [word[u.field("node")] for u in units])
                    code = Mux(unreachable, ErrCode.UNREACHABLE, NODE_ERR_BASE + node)
                    m.d.sync += [*stop, st.unreachable.eq(unreachable & ~second),
                                 st.err_code.eq(Mux(second, ErrCode.CHECK_MISMATCH, code))]
                    m.next = "IDLE"
                # the first computation ends with the IK's last word (the check's nodes after
                # it are of the second's joints); the second runs the whole microcode
                last = Mux(second, T - 1, ucode_ik - 1) if self.check else T - 1
                with m.Elif(step == last):
                    m.next = "CHOOSE0"
            for k in range(CHOOSE_CYCLES):
                with m.State(f"CHOOSE{k}"):
                    m.d.comb += chooser.step.eq(1)
                    with m.If(~second):
                        m.d.sync += st.cycles.eq(st.cycles + 1)
                    m.next = f"CHOOSE{k + 1}" if k + 1 < CHOOSE_CYCLES else "FINISH"
                    if self.check and k == 0:
                        # drop the check's nodes the first computation issued (the cores'
                        # sclr in CHOOSE1: nothing of them is due in the second)
                        with m.If(~second):
                            m.d.sync += flush.eq(1)
                    stop = [st.err.eq(1), st.busy.eq(0), st.done.eq(0)]
                    with m.If(parity_err if k == 0 else Const(0)):   # the last word's check
                        m.d.sync += [st.err_code.eq(ErrCode.UCODE_PARITY), *stop]
                        m.next = "IDLE"
                    with m.Elif(file_perr):
                        m.d.sync += [st.err_code.eq(ErrCode.FILE_PARITY), *stop]
                        m.next = "IDLE"
            with m.State("FINISH"):
                m.next = "IDLE"
                wrist = Cat(*(sign(v) for v in graph.masks["wrist_singular"]))
                outcome = [(st.shoulder_singular, sign(graph.flags["shoulder_singular"])),
                           (st.wrist_singular, wrist.bit_select(chooser.index, 1)),
                           (st.sol_chosen, chooser.index), (st.sol_valid, chooser.feasible),
                           (st.sol_singular, wrist), (st.sol_limits, ~chooser.feasible),
                           *zip(st.joints, chosen)]
                with m.If(~second):
                    m.d.sync += [st.busy.eq(0), st.cycles.eq(st.cycles + 1)]
                    # The pose check (graph flag invalid_pose) and the joint limits are
                    # decided here, at the end: a non-rotation, or no branch inside the limits,
                    # ends with Err and writes no joints.
                    with m.If(finish_perr):
                        m.d.sync += [st.err.eq(1), st.err_code.eq(ErrCode.FILE_PARITY)]
                    with m.Elif(sign(graph.flags["invalid_pose"])):
                        m.d.sync += [st.err.eq(1), st.err_code.eq(ErrCode.INVALID),
                                     st.invalid.eq(1)]
                    with m.Elif(~chooser.any):
                        m.d.sync += [st.err.eq(1), st.err_code.eq(ErrCode.OUT_OF_LIMITS),
                                     st.out_of_limits.eq(1)]
                    with m.Else():
                        m.d.sync += st.done.eq(1)
                        m.d.sync += [reg.eq(v) for reg, v in outcome]
                        if self.check:          # End now; the check runs while busy
                            m.d.comb += [restarting.eq(1), local.relatch.eq(1),
                                         *(j.eq(v) for j, v in zip(local.check_joints, chosen))]
                            m.d.sync += [st.busy.eq(1), second.eq(1), step.eq(0)]
                            m.next = "RUN"
                if self.check:
                    self._check_end(m, st, outcome, finish_perr, sign, chooser)
        return m

    def _check_end(self, m, st, outcome, finish_perr, sign, chooser) -> None:
        """FINISH of the check's second computation (``with m.Else()`` of the first's): the
        same bits as the first wrote, and the forward kinematics of its joints within the
        bound, or Err."""
        graph = self.graph
        with m.Else():
            same = reduce(operator.and_, [reg == v for reg, v in outcome])
            fk = graph.flags.get("fk_residual")
            fk_over = sign(fk) if fk is not None else Const(0)
            m.d.sync += st.busy.eq(0)
            with m.If(finish_perr):
                m.d.sync += [st.err.eq(1), st.done.eq(0), st.err_code.eq(ErrCode.FILE_PARITY)]
            with m.Elif(~same | sign(graph.flags["invalid_pose"]) | ~chooser.any):
                m.d.sync += [st.err.eq(1), st.done.eq(0),
                             st.err_code.eq(ErrCode.CHECK_MISMATCH)]
            with m.Elif(fk_over):
                m.d.sync += [st.err.eq(1), st.done.eq(0), st.fk_residual.eq(1),
                             st.err_code.eq(ErrCode.FK_RESIDUAL)]
            with m.Else():
                m.d.sync += st.checked.eq(1)

    def _drive_cores(self, m, word, run, flush, outs):
        """Controls from the word; operands from each port's multiplexer into the core's input,
        a register loaded a cycle ahead of the issue. Beside each operand register, the parity
        bit of the register it was loaded from and whether it was one (a load in RUN from the
        register file); returns the check of those, high in the cycle after a load from a
        register whose bit does not match."""
        w, bad = self.width, []
        for key, sources in self.ucode.sources.items():
            inputs = [self.local.file[what] if kind == "reg" else outs[what]
                      if kind == "port" else Const(self.const_codes[what], signed(w))
                      for kind, what in sources]
            unit, port = self.ucode.operands[key]
            core_in = getattr(getattr(self, unit.name), f"{port}_in")
            m.d.sync += core_in.eq(mux_tree(inputs, word[key], w))
            if not any(kind == "reg" for kind, _ in sources):
                continue
            in_par = Signal(name=f"{key}_par")
            in_reg = Signal(name=f"{key}_from_file")
            m.d.sync += [
                in_par.eq(mux_tree([self.local.file_parity[what] if kind == "reg" else Const(0)
                                    for kind, what in sources], word[key], 1)),
                in_reg.eq(run & mux_tree([Const(int(kind == "reg")) for kind, _ in sources],
                                         word[key], 1))]
            bad.append(in_reg & (core_in.xor() ^ in_par))
        for u in self.ucode.units:
            core = getattr(self, u.name)
            m.d.comb += core.ce.eq(1)  # the CM issues every cycle; nothing stalls the cores
            m.d.comb += [core.sclr.eq(flush), core.nd.eq(run & word[u.field("nd")]),
                         *(getattr(core, c).eq(word[u.field(c)]) for c, _ in u.kind.controls)]
        return reduce(operator.or_, bad, Const(0))

    def _write_trace(self, m, word, run) -> None:
        """Every result into its bank of the trace at the next rows, in the microcode's port
        order (the rows the register map gives the VALUE_* registers). A port's row is the
        row plus the count of the ports before it that write in this cycle: a count of a few
        bits, added to the row once per port (side by side, not one adder after another)."""
        lb = self.local_signature
        row = Signal(range(lb.trace_depth + 1), name="trace_row")
        ports = self.ucode.write_ports
        with m.If(self.local.latch | self.local.relatch):
            m.d.sync += row.eq(lb.trace_base)
        for k, port in enumerate(ports + [None]):
            before = [word[f"{p}_tr"] for p in ports[:k]]
            offset = Signal(range(k + 1), name=f"trace_off_{port or 'next'}")
            m.d.comb += offset.eq(sum(before) if before else 0)
            if port is None:
                with m.If(run):
                    m.d.sync += row.eq(row + offset)
            else:
                res = getattr(self.local.results, port)
                m.d.comb += [res.trace_addr.eq(row + offset),
                             res.trace_en.eq(run & word[f"{port}_tr"])]

    def _core_outputs(self) -> dict:
        """The units' outputs by ``<unit>_<port>`` (``cordic_x_out``, ``arith_rdy``, ...) and
        the results also by their write-port names (``x_out``, ``r_out``)."""
        outs = {}
        for u in self.ucode.units:
            core = getattr(self, u.name)
            for port in u.kind.results + ("rdy", "err"):
                outs[f"{u.name}_{port}"] = getattr(core, port)
            for port, wp in zip(u.kind.results, u.result_ports):
                outs[wp] = getattr(core, port)
        return outs


def _rom(m, ucode, run):
    """The microcode: a registered case ROM (Yosys maps it to block RAM) and a register after
    it, ``word`` (a DP16KD's clock-to-output is 5.8 ns on ECP5-6: the word's fan-out starts
    at a flip-flop instead), so the ROM is read two words ahead of the word's cycle. Returns
    (word, the ROM address, parity_err). Outside RUN the address is word 1's and
    ``word`` loads word 0 as a constant, so whatever state RUN was left in, the first RUN
    cycle sees word 0 and the ROM holds word 1.

    Each word is stored with its parity bit (:meth:`Microcode.parity`), through the ROM and
    the register; ``parity_err`` is the check of ``word`` and its bit, registered: high in the
    cycle after a word with a flipped bit was used (off the word's own path)."""
    T = len(ucode)
    rom_word = Signal(ucode.layout, name="rom_word")
    rom_parity = Signal(name="rom_parity")
    word = Signal(ucode.layout, name="word")
    parity = Signal(name="word_parity")
    parity_err = Signal(name="parity_err")
    addr = Signal(range(T + 2), name="rom_addr", init=1)
    with m.Switch(addr):
        for i in range(T):
            with m.Case(i):
                m.d.sync += [rom_word.eq(ucode.packed(i)), rom_parity.eq(ucode.parity(i))]
        with m.Default():
            m.d.sync += [rom_word.eq(0), rom_parity.eq(0)]
    with m.If(run):
        m.d.sync += [word.eq(rom_word), parity.eq(rom_parity)]
    with m.Else():
        m.d.sync += [word.eq(ucode.packed(0)), parity.eq(ucode.parity(0))]
    m.d.sync += parity_err.eq(Cat(word.as_value(), parity).xor())
    return word, addr, parity_err


def _first(bad, values):
    """The value of the first unit whose ``bad`` is high (the last unit's if none is)."""
    acc = values[-1]
    for b, v in reversed(list(zip(bad[:-1], values[:-1]))):
        acc = Mux(b, v, acc)
    return acc
