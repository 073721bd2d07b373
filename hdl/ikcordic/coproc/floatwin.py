"""The float windows of the IO's host bus (:class:`ikcordic.coproc.regmap.FloatRegister`):
IEEE-754 binary32 and binary64 views of the inputs and results, converted by
:mod:`ikcordic.coproc.floatio`'s blocks.

A window's access becomes an access of the fixed-point register it shows, issued again to
the same register decode a cycle later (``reissue``: the decode's address and write data
come from here then), so the windows add the conversions and no multiplexer of their own
over the registers or the trace.

- Write: a part goes into a 64-bit holding register; the write of the value's last part
  (each part after the one before it: anything else is refused as misuse) converts the
  pattern (``ToFixed``'s pipeline, ``WRITE_WAIT`` cycles, ``hold`` high) and then, if the
  format holds the value, writes the code to the input register, in the cycle ``hold`` is
  low; if not, the input is marked refused (the register keeps its value) until it is
  written again. A Start while a conversion is under way (the start pin can rise then) is
  taken after it (``converting``).
- Read: the register is read in the cycle after the access's first (the decode loads its
  value, or the trace RAM reads the row the window gives it for SOL_B*), registered in the
  next, converted
  (``FromFixed``'s rank) and the part registered after that: ``READ_WAIT`` cycles more than
  a register's read, with ``hold`` high.

The windows' addresses are decoded as logic, not compared with carry chains (``below``),
and a part's offset in its window is the address's low bits with the high bits less the
base's (the bits where the base has its trailing zeros need no subtraction).
"""

from __future__ import annotations

from dataclasses import dataclass

from amaranth.hdl import Cat, Const, Mux, Signal, signed

from ikcordic.coproc.floatio import FromFixed, ToFixed
from ikcordic.coproc.muxes import below, mux_tree
from ikcordic.coproc.regmap import FLOAT_INPUTS, FLOAT_RESULTS, RegisterMap

__all__ = ["PART", "READ_WAIT", "WRITE_WAIT", "Window", "windows", "slow_accesses", "FloatBus",
           "add_float_windows"]

PART = 16       # bits of a pattern per native address
#: The cycles a read of a float window's part holds the host beyond a register's read:
#: re-issue, register, FromFixed's ranks, the part.
READ_WAIT = 3 + FromFixed.LATENCY
#: ... and a write of an input's last part (accepted or not) beyond a register's write.
WRITE_WAIT = ToFixed.LATENCY


@dataclass(frozen=True)
class Window:
    """One format's window: value i (FLOAT_INPUTS, then FLOAT_RESULTS) at base + parts * i."""
    format: str
    base: int
    parts: int
    count: int

    @property
    def end(self) -> int:
        return self.base + self.parts * self.count

    @property
    def offset_bits(self) -> int:
        """The bits of a part's offset in the window."""
        return (self.parts * self.count - 1).bit_length()

    def offset(self, addr):
        """``addr - base`` (for an address in the window), subtracting only above the base's
        trailing zeros."""
        k = min((self.base & -self.base).bit_length() - 1, self.offset_bits)
        high = (addr[k:] - (self.base >> k))[:self.offset_bits - k]
        return Cat(addr[:k], high) if k < self.offset_bits else addr[:k]


def slow_accesses(regmap: RegisterMap) -> dict[int, tuple[int, int]]:
    """Native address -> (extra hold cycles of a read, of a write) for the windows' parts:
    READ_WAIT for every part's read, WRITE_WAIT for the write of an input's last part."""
    return {a: (READ_WAIT, WRITE_WAIT if f.access == "rw" and k == f.parts - 1 else 0)
            for a, (f, k) in regmap.float_parts().items()}


def windows(regmap: RegisterMap) -> list[Window]:
    """The windows of ``regmap``'s float registers (checked to be laid out as stated)."""
    out = []
    for fmt in dict.fromkeys(f.format for f in regmap.floats):
        regs = [f for f in regmap.floats if f.format == fmt]
        win = Window(fmt, regs[0].addr, regs[0].parts, len(regs))
        names = FLOAT_INPUTS + FLOAT_RESULTS
        assert [(f.addr, f.of) for f in regs] == \
            [(win.base + win.parts * i, n) for i, n in enumerate(names)], fmt
        out.append(win)
    return out


@dataclass
class FloatBus:
    """What the windows give the IO's decode and the rest of the IO."""
    hit: Signal           # the access's address is in a window (the decode leaves it alone)
    reissue_read: Signal  # the decode reads ``addr`` this cycle
    reissue_write: Signal  # the decode writes ``code`` to ``addr`` this cycle
    read_addr: Signal     # the register a re-issued read reads ...
    read_row: Signal      # ... and the trace RAM's row of it (if it is read from there)
    write_addr: Signal    # ... and a re-issued write writes
    code: Signal          # the converted input
    data: Signal          # a read's part, valid once ``hold`` is low
    hold: Signal          # keep the host waiting
    refused: Signal       # some input holds a refused value ...
    refused_input: Signal  # ... the first such input's index (FLOAT_INPUTS)
    clear_refusal: dict   # input name -> drive 1 when its register is written
    converting: Signal    # an input is being converted: a Start waits a cycle


def add_float_windows(m, *, regmap: RegisterMap, width: int, frac: int, trace_rows, bus,
                      first, refuse, value, bus_err, fault) -> FloatBus:
    """The windows beside the register decode of ``bus`` (the IO's host bus): ``trace_rows``
    (address -> trace row, of the registers read from the trace RAM), ``first`` (an access's
    first cycle), ``refuse`` (the adapter refuses it), ``value`` (what the decode read, in
    the cycle after the re-issued read), and the IO's ``bus_err`` and ``fault``."""
    wins = windows(regmap)
    n_in, names = len(FLOAT_INPUTS), FLOAT_INPUTS + FLOAT_RESULTS
    gab = bus.gab
    ab = len(gab)
    offs = [w.offset(gab) for w in wins]
    hits = [~below(gab, w.base) & below(gab, w.end) for w in wins]
    hit = Signal(name="fw_hit")
    m.d.comb += hit.eq(Cat(*hits).any())
    index = Signal(range(len(names)), name="fw_index")
    part = Signal(2, name="fw_part")
    last = Signal(name="fw_last")                     # the value's last part
    single = Signal(name="fw_single")                 # a binary32 window
    is_input = Signal(name="fw_is_input")             # an input's part, not a result's
    for w, h, off in zip(wins, hits, offs):
        p = w.parts.bit_length() - 1
        with m.If(h):
            m.d.comb += [index.eq(off[p:]), part.eq(off[:p]),
                         last.eq(off[:p] == w.parts - 1),
                         single.eq(w.format == "binary32"),
                         is_input.eq(below(off, w.parts * n_in))]
    shows = [Const(regmap[n].addr, ab) for n in names]    # index -> the register it shows

    # --- writes: parts into the holding register, the last one converts -----------------
    held = Signal(64, name="fw_held")
    expect = Signal(ab, name="fw_expect")                # the next part's address
    expecting = Signal(name="fw_expecting")
    conv = Signal(name="fw_convert")                     # converting this cycle
    conv_single = Signal(name="fw_convert_single")
    target = Signal(range(n_in), name="fw_target")
    bad = Signal(n_in, name="fw_refused")                # per input, until rewritten
    m.submodules.to_fixed = to_fixed = ToFixed(width, frac)
    m.d.comb += [to_fixed.raw.eq(held), to_fixed.single.eq(conv_single)]
    m.d.sync += conv.eq(0)
    with m.If(first & bus.wr & ~bus.rd & ~refuse & hit):
        # (the part is held even if the write is refused below: a refusal ends the sequence,
        # and the next one rewrites every part before its last converts)
        with m.Switch(part):
            for k in range(4):
                with m.Case(k):
                    m.d.sync += held[PART * k:PART * (k + 1)].eq(bus.gdb_w[:PART])
        in_order = (part == 0) | (expecting & (expect == gab))
        with m.If(~is_input | ~in_order):                  # a result, or a part out of order
            m.d.sync += [bus_err.eq(1), fault.eq(1), expecting.eq(0)]
        with m.Else():
            m.d.sync += [expect.eq(gab + 1), expecting.eq(~last)]
            with m.If(last):
                m.d.sync += [conv.eq(1), conv_single.eq(single), target.eq(index)]
    # a write of an input's last part holds the host while a conversion would run (accepted
    # or not: the wait depends on the address alone)
    wwait = Signal(WRITE_WAIT, name="fw_write_wait")
    m.d.sync += wwait.eq(Cat(first & bus.wr & ~bus.rd & ~refuse & hit & last & is_input,
                             wwait[:-1]))
    # the conversion's pipeline: which input each rank holds, and whether it is one
    valid = [conv] + [Signal(name=f"fw_convert{k}") for k in range(1, ToFixed.LATENCY + 1)]
    which = [target] + [Signal(range(n_in), name=f"fw_target{k}")
                        for k in range(1, ToFixed.LATENCY + 1)]
    for k in range(1, ToFixed.LATENCY + 1):
        m.d.sync += [valid[k].eq(valid[k - 1]), which[k].eq(which[k - 1])]
    conv_done, done_input = valid[-1], which[-1]        # the code: write it now
    code, ok = to_fixed.code, to_fixed.ok
    clear = {n: Signal(name=f"fw_clear_{k}") for k, n in enumerate(FLOAT_INPUTS)}
    with m.If(conv_done & ~ok):
        m.d.sync += bad.bit_select(done_input, 1).eq(1)
    for k, n in enumerate(FLOAT_INPUTS):    # a write of the register (also the converted one)
        with m.If(clear[n]):
            m.d.sync += bad[k].eq(0)
    refused, refused_input = Signal(name="fw_refused_any"), Signal(range(n_in), name="fw_first")
    m.d.comb += refused.eq(bad.any())
    for k in reversed(range(n_in)):                     # the lowest refused input
        with m.If(bad[k]):
            m.d.comb += refused_input.eq(k)

    # --- reads: re-issue, register, convert -----------------------------------------------
    # one bit per cycle of the read (one-hot: the re-issue is a flip-flop, not a compare)
    stage = Signal(READ_WAIT, name="fw_read_stage")
    r_part, r_single = Signal(2, name="fw_read_part"), Signal(name="fw_read_single")
    r_addr = Signal(ab, name="fw_read_addr")
    rb = max(trace_rows.values()).bit_length()
    r_row = Signal(rb, name="fw_read_row")
    rows = [Const(trace_rows.get(regmap[n].addr, 0), rb) for n in names]
    fixed = Signal(signed(width), name="fw_read_value")       # the register's value
    data = Signal(PART, name="fw_read_data")                  # the part, for gdb_r
    m.submodules.from_fixed = from_fixed = FromFixed(
        width, frac, single=any(w.format == "binary32" for w in wins))
    m.d.comb += from_fixed.code.eq(fixed)
    with m.If(first & bus.rd & ~refuse & hit):
        m.d.sync += [r_part.eq(part), r_single.eq(single),
                     r_addr.eq(mux_tree(shows, index, ab)), r_row.eq(mux_tree(rows, index, rb))]
    m.d.sync += stage.eq(Cat(first & bus.rd & ~refuse & hit, stage[:-1]))
    with m.If(stage[1]):                                # the cycle after the re-issue
        m.d.sync += fixed.eq(value[:width])
    with m.If(stage[-1]):                               # after FromFixed's ranks
        pattern = Mux(r_single, from_fixed.raw32, from_fixed.raw64)
        parts = [pattern[PART * k:PART * (k + 1)] for k in range(4)]
        m.d.sync += [data.eq(Mux(r_part[1], Mux(r_part[0], parts[3], parts[2]),
                                 Mux(r_part[0], parts[1], parts[0])))]

    reissue_read, reissue_write = Signal(name="fw_reissue_read"), Signal(name="fw_reissue_write")
    write_addr = Signal(ab, name="fw_write_addr")
    hold = Signal(name="fw_hold")
    converting = Signal(name="fw_converting")
    m.d.comb += [reissue_read.eq(stage[0]), reissue_write.eq(conv_done & ok),
                 write_addr.eq(mux_tree(shows[:n_in], done_input, ab)),
                 # a read converts; a write of the last part waits for its conversion
                 hold.eq(stage.any() | wwait.any()),
                 converting.eq(Cat(*valid).any())]
    return FloatBus(hit, reissue_read, reissue_write, r_addr, r_row, write_addr, code, data,
                    hold, refused, refused_input, clear, converting)
