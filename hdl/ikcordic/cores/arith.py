"""The arithmetic core: the paper's "inversion, addition and multiplication" unit.

One pipelined datapath executes every operation the IK data flow needs, selected per sample
by ``op`` (so one core can interleave operations sample by sample, like the CORDIC core):

=======  ==========================  ==============================================
``op``   result                      note
=======  ==========================  ==============================================
ADD      ``a + b``                   exact, then saturated
SUB      ``a - b``                   exact, then saturated
NEG      ``-a``                      the paper's "inversion"; ``-min_code`` saturates
MUL      ``a * b``                   Q x Q -> Q, rounded once, then saturated
MAC      ``a * b + c``               rounded once (not twice), then saturated
CNEG     ``a if c >= 0 else -a``     conditional negate: the IK's branch-sign rules
SEL      ``a if c >= 0 else b``      select: singular-case results, branch choices
ASUB     ``a - b`` wrapped           angle difference into (-pi, pi] (one wrap by
                                     2 pi; ``err`` if the result is still outside)
ADIST    ``|a - b|`` wrapped         angle distance in [0, pi]: the magnitude of ASUB
                                     (a joint's distance from the current joint)
=======  ==========================  ==============================================

The condition of CNEG and SEL is always the sign of port ``c``. The angle ``pi`` of ASUB
is ``fmt.to_code(pi)``, the same code the CORDIC's range checks use.

Why a multiply-add: the IK terms H4..H8 of the paper are all sums of two products
(``c1*nx + s1*ny``); with MAC they take two passes instead of three (MUL, MUL, ADD), and the
sum is rounded once instead of three times.

Pipeline (depth d is the register loaded d enabled edges after the accepting edge)::

    d=0  s0_op s0_a s0_b s0_c      input register (the paper: "sampled on the same edge")
    d=1  s1_p s1_q s1_use_p s1_neg  s1_p = a*b, a registered multiplier (one MULT18X18S at
                                    <= 18 bits); s1_q is the addend already aligned to the
                                    operation (c, a+b, a-b, -a, +-a, a or b, or the wrapped
                                    a-b, in output LSBs)
    d=2  s2_sum s2_bad              s2_sum = p + (q << frac) + half-LSB: the one rounding
                                    adder, in units of 2^-2frac
    d=3  r_out rdy err              the output ports: r_out = saturate(s2_sum >> frac),
                                    err = overflow (low whenever rdy is low)

so the latency is 4 register ranks (``Arith(cfg).latency``, the CORDIC core's convention): a
sample presented with ``nd`` in enabled cycle n is on ``r_out`` with ``rdy`` in enabled cycle
n + 4, i.e. three enabled edges after the edge that sampled it. Splitting the multiplier, the
adder and the saturating compare into their own ranks keeps each path to one of them.

Handshake, the same as the CORDIC core: ``ce`` low freezes every register (including
``rdy``); ``nd`` qualifies the inputs on an enabled edge; ``rdy`` is high for exactly one
enabled clock per accepted sample; ``sclr`` is a synchronous clear that acts whether or not
``ce`` is high (as in the CORDIC core, and as Xilinx's SCLR overrides CE): every register
returns to 0, samples in flight are dropped (no ``rdy`` for them), including one offered
with ``nd`` on the clearing edge.
An op code outside :class:`Op` gives ``r_out = 0`` with ``err`` set, never a silent value.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from amaranth import Const, Module, Mux, Shape, Signal, signed
from amaranth.lib import enum, wiring
from amaranth.lib.wiring import In, Out

from ikcordic.angles import wrap_angle
from ikcordic.cores.fixed import CoreConfig, Fixed, round_shift, saturate

__all__ = ["Op", "Arith", "ArithResult", "arith_reference"]

# The products and the rounding sum are carried in int64 by the model; 2*width + 2 bits must fit.
MAX_WIDTH = 30


class Op(enum.Enum, shape=4):
    """Operation codes of the arithmetic core (the ``op`` port, 4 bits; 9..15 undefined)."""

    ADD = 0
    SUB = 1
    NEG = 2
    MUL = 3
    MAC = 4
    CNEG = 5
    SEL = 6
    ASUB = 7
    ADIST = 8


@dataclass
class ArithResult:
    """What :meth:`Arith.model` returns: outputs, ``err`` and every stage register."""

    r: np.ndarray
    err: np.ndarray
    stages: dict[str, np.ndarray]


class Arith(wiring.Component):
    """Pipelined add / sub / negate / multiply / multiply-add on ``cfg.fmt`` codes."""

    def __init__(self, cfg: CoreConfig = CoreConfig()):
        # Also the core's descriptor (latency, register names, model), legitimately used
        # without being elaborated: no "created but never used" warning (as Cordic does;
        # first, so a refused configuration does not warn either).
        self._MustUse__silence = True
        if cfg.width > MAX_WIDTH:
            raise ValueError(f"Arith supports width <= {MAX_WIDTH}, got {cfg.width}")
        self.cfg = cfg
        w = cfg.width
        super().__init__({
            "ce": In(1),
            "nd": In(1),
            "sclr": In(1),
            "op": In(Op),
            "a_in": In(signed(w)),
            "b_in": In(signed(w)),
            "c_in": In(signed(w)),
            "r_out": Out(signed(w)),
            "rdy": Out(1),
            "err": Out(1),
        })

    @property
    def fmt(self) -> Fixed:
        return self.cfg.fmt

    @property
    def pi_code(self) -> int:
        """The code of pi for ASUB (the same rounding as every other constant)."""
        return int(self.fmt.to_code(np.pi))

    @property
    def latency(self) -> int:
        """Register ranks from input to output: a sample presented with ``nd`` in enabled
        cycle n is on the outputs, with ``rdy``, in enabled cycle n + latency."""
        return len(self._stage_shapes())

    def _stage_shapes(self) -> list[dict[str, object]]:
        """Register name -> shape, per depth. The single source of the pipeline layout."""
        w = self.cfg.width
        return [
            {"s0_op": Shape.cast(Op).width, "s0_a": signed(w), "s0_b": signed(w), "s0_c": signed(w)},
            # q holds a+b / a-b / -a / c: one bit more than the operands.
            # s1_neg: ADIST's sign of the wrapped difference, negated in the rounding adder.
            {"s1_p": signed(2 * w), "s1_q": signed(w + 1), "s1_use_p": 1, "s1_neg": 1,
             "s1_bad": 1},
            # |p| <= 2^(2w-2) and |q << f| <= 2^(w+f) <= 2^(2w-2): 2w+1 bits hold the sum.
            {"s2_sum": signed(2 * w + 1), "s2_bad": 1},
            {"r_out": signed(w), "rdy": 1, "err": 1},  # the output ports are the last rank
        ]

    def stage_registers(self) -> list[list[str]]:
        """Per depth d = 0 .. latency-1, the Verilog names of the registers holding the sample
        (d = 0: loaded on the accepting edge; d = latency-1: the output ports)."""
        return [list(stage) for stage in self._stage_shapes()]

    def stage_register_shapes(self) -> dict[str, tuple[int, bool]]:
        """``name -> (width, signed)`` for every register of :meth:`stage_registers`."""
        out = {}
        for stage in self._stage_shapes():
            for name, shape in stage.items():
                shape = Shape.cast(shape)
                out[name] = (shape.width, shape.signed)
        return out

    # ------------------------------------------------------------------ bit-exact model
    def model(self, op, a, b, c) -> ArithResult:
        """Bit-exact NumPy model, vectorised over samples (int64 codes in, int64 codes out).

        Returns the outputs, ``err`` and, for every name in :meth:`stage_registers`, the value
        that register holds (as a signed integer) while the sample sits at that depth.
        """
        f, fmt = self.cfg.frac, self.fmt
        op, a, b, c = (np.asarray(v, dtype=np.int64) for v in (op, a, b, c))
        op, a, b, c = np.broadcast_arrays(op, a, b, c)
        known = np.isin(op, [o.value for o in Op])

        p = a * b
        pi = self.pi_code
        d = a - b
        wrapped = np.where(d > pi, d - 2 * pi, np.where(d <= -pi, d + 2 * pi, d))
        is_asub = op == Op.ASUB.value
        is_adist = op == Op.ADIST.value
        q = np.select(
            [op == Op.ADD.value, op == Op.SUB.value, op == Op.NEG.value, op == Op.MAC.value,
             op == Op.CNEG.value, op == Op.SEL.value, is_asub | is_adist],
            [a + b, d, -a, c, np.where(c >= 0, a, -a), np.where(c >= 0, a, b), wrapped],
            default=0)
        q = np.where(known, q, 0)
        use_p = ((op == Op.MUL.value) | (op == Op.MAC.value)).astype(np.int64)
        neg = (is_adist & (q < 0)).astype(np.int64)
        bad = (~known | ((is_asub | is_adist) & ((wrapped > pi) | (wrapped <= -pi)))
               ).astype(np.int64)

        # The one rounding: round_shift(total, f) is (total + half) >> f. The hardware adds the
        # half in the d=2 adder (so s2_sum holds total + half) and the shift is wiring.
        total = use_p * p + (np.where(neg.astype(bool), -q, q) << f)
        s2_sum = total + ((1 << f) >> 1)
        r, over = saturate(round_shift(total, f), fmt)
        r = np.where(bad.astype(bool), 0, r)
        err = (over & known) | bad.astype(bool)

        stages = {
            "s0_op": op, "s0_a": a, "s0_b": b, "s0_c": c,
            "s1_p": p, "s1_q": q, "s1_use_p": use_p, "s1_neg": neg, "s1_bad": bad,
            "s2_sum": s2_sum, "s2_bad": bad,
            "r_out": r, "rdy": np.ones_like(r), "err": err,
        }
        return ArithResult(r=r.astype(np.int64), err=err.astype(np.int64), stages=stages)

    # ------------------------------------------------------------------ hardware
    def elaborate(self, platform):
        m = Module()
        f = self.cfg.frac
        shapes = self._stage_shapes()
        regs = [{name: Signal(shape, name=name) for name, shape in stage.items()}
                for stage in shapes[:-1]]  # the last rank is the output ports
        s0, s1, s2 = regs
        valid = [Signal(name=f"s{d}_valid") for d in range(len(regs))]

        # Combinational next-state of each depth, from the depth before it.
        op = s0["s0_op"]
        a, b, c = s0["s0_a"], s0["s0_b"], s0["s0_c"]
        known = Signal()
        q_next = Signal(signed(self.cfg.width + 1))
        # ASUB: a - b wrapped once by 2 pi into (-pi, pi]. Every comparison of d = a - b with
        # a constant, and d -/+ 2 pi, is a + ~b + k (~b = -b - 1) taken in one carry chain
        # after a carry-save level (_sum3), side by side with d, so the rank's path is one
        # chain and the multiplexers. The wrapped value is outside (-pi, pi] exactly when
        # |d| is beyond 3 pi (d > pi gives d - 2 pi, outside iff d > 3 pi; d <= -pi gives
        # d + 2 pi, outside iff d <= -3 pi).
        pi, wide = self.pi_code, self.cfg.width + 3      # |a + ~b + k| < 2^(width + 2)
        nb = ~b
        diff = Signal(signed(self.cfg.width + 1))
        wrapped = Signal(signed(self.cfg.width + 2))
        wrap_bad = Signal()
        above = lambda k: ~_sum3(m, a, nb, -k, wide)[-1]        # noqa: E731  d > k
        at_or_below = lambda k: _sum3(m, a, nb, k, wide)[-1]    # noqa: E731  d <= -k
        m.d.comb += [
            diff.eq(a - b),
            wrapped.eq(Mux(above(pi), _sum3(m, a, nb, 1 - 2 * pi, wide),
                           Mux(at_or_below(pi), _sum3(m, a, nb, 1 + 2 * pi, wide), diff))),
            wrap_bad.eq(above(3 * pi) | at_or_below(3 * pi)),
        ]
        q_other = Signal(signed(self.cfg.width + 1))
        with m.Switch(op):
            with m.Case(Op.ADD):
                m.d.comb += [q_other.eq(a + b), known.eq(1)]
            with m.Case(Op.SUB):
                m.d.comb += [q_other.eq(a - b), known.eq(1)]
            with m.Case(Op.NEG):
                m.d.comb += [q_other.eq(-a), known.eq(1)]
            with m.Case(Op.MUL):
                m.d.comb += [q_other.eq(0), known.eq(1)]
            with m.Case(Op.MAC):
                m.d.comb += [q_other.eq(c), known.eq(1)]
            with m.Case(Op.CNEG):
                m.d.comb += [q_other.eq(Mux(c[-1], -a, a)), known.eq(1)]
            with m.Case(Op.SEL):
                m.d.comb += [q_other.eq(Mux(c[-1], b, a)), known.eq(1)]
            with m.Case(Op.ASUB, Op.ADIST):
                m.d.comb += known.eq(~wrap_bad)
        # the wrapped difference, the latest of the candidates, is selected last
        is_wrap = (op == Op.ASUB.value) | (op == Op.ADIST.value)
        m.d.comb += q_next.eq(Mux(is_wrap, wrapped, q_other))
        use_p_next = (op == Op.MUL.value) | (op == Op.MAC.value)
        neg_next = (op == Op.ADIST.value) & wrapped[-1]

        half = (1 << f) >> 1
        # ADIST's |q|: -q = ~q + 1, the +1 as this adder's carry (no adder of its own)
        q_ones = Mux(s1["s1_neg"], ~s1["s1_q"], s1["s1_q"])
        sum_next = (Mux(s1["s1_use_p"], s1["s1_p"], 0) + (q_ones << f)
                    + half + (s1["s1_neg"] << f))

        r_next = Signal(signed(self.cfg.width))
        over = Signal()
        shifted = s2["s2_sum"] >> f
        fmt = self.fmt
        with m.If(shifted > fmt.max_code):
            m.d.comb += [r_next.eq(fmt.max_code), over.eq(1)]
        with m.Elif(shifted < fmt.min_code):
            m.d.comb += [r_next.eq(fmt.min_code), over.eq(1)]
        with m.Else():
            m.d.comb += r_next.eq(shifted)

        with m.If(self.sclr):
            # Every flip-flop back to its initial value (the paper's SCLR), ce or not.
            for stage in regs:
                m.d.sync += [reg.eq(0) for reg in stage.values()]
            m.d.sync += [v.eq(0) for v in valid]
            m.d.sync += [self.r_out.eq(0), self.err.eq(0), self.rdy.eq(0)]
        with m.Elif(self.ce):
            m.d.sync += [
                valid[0].eq(self.nd),
                *[valid[d].eq(valid[d - 1]) for d in range(1, len(valid))],
                self.rdy.eq(valid[-1]),
                self.err.eq(valid[-1] & (s2["s2_bad"] | over)),
            ]
            # Data registers load only with a sample (fewer toggles, and the stage contents
            # of a bubble are simply the previous sample's).
            with m.If(self.nd):
                m.d.sync += [
                    op.eq(self.op), a.eq(self.a_in), b.eq(self.b_in), c.eq(self.c_in),
                ]
            with m.If(valid[0]):
                m.d.sync += [
                    s1["s1_p"].eq(a * b),
                    s1["s1_q"].eq(q_next),
                    s1["s1_use_p"].eq(use_p_next),
                    s1["s1_neg"].eq(neg_next),
                    s1["s1_bad"].eq(~known),
                ]
            with m.If(valid[1]):
                m.d.sync += [
                    s2["s2_sum"].eq(sum_next),
                    s2["s2_bad"].eq(s1["s1_bad"]),
                ]
            with m.If(valid[2]):
                m.d.sync += [
                    self.r_out.eq(Mux(s2["s2_bad"], 0, r_next)),
                ]
        return m


def _sum3(m, x, y, k: int, width: int) -> Signal:
    """x + y + k (signals x, y; a constant k) as a ``width``-bit signed signal, in one carry
    chain: a carry-save level (sum and carry bits of x, y and k, which Yosys keeps as LUTs)
    and one adder, where ``(x + y) + k`` would be two chains, one after the other."""
    xs, ys = Signal(signed(width)), Signal(signed(width))
    kc = Const(k, signed(width))
    total = Signal(signed(width))
    m.d.comb += [xs.eq(x), ys.eq(y),
                 total.eq((xs ^ ys ^ kc) + (((xs & ys) | (xs & kc) | (ys & kc)) << 1))]
    return total


def arith_reference(op, a, b, c):
    """Float reference of the operations (real numbers in, real numbers out, no rounding)."""
    op = np.asarray(op)
    a, b, c = (np.asarray(v, dtype=np.float64) for v in (a, b, c))
    return np.select(
        [op == Op.ADD.value, op == Op.SUB.value, op == Op.NEG.value,
         op == Op.MUL.value, op == Op.MAC.value, op == Op.CNEG.value, op == Op.SEL.value,
         op == Op.ASUB.value, op == Op.ADIST.value],
        [a + b, a - b, -a, a * b, a * b + c, np.where(c >= 0, a, -a), np.where(c >= 0, a, b),
         wrap_angle(a - b), np.abs(wrap_angle(a - b))],
        default=np.nan)
