"""The CORDIC core of the co-processor (paper Fig. 9), its bit-exact model and a float reference.

One pipeline computes all four functions, chosen per sample by ``mode`` (0 circular, 1
hyperbolic) and ``ori`` (0 rotation: drive Z to 0, 1 vectoring: drive Y to 0)::

    circ rot  (x cos z - y sin z,  y cos z + x sin z,  0)        |z| <= pi + 2 LSB
    circ vec  (sqrt(x^2 + y^2),    0,                  z + atan2(y, x))
    hyp  vec  (sqrt(x^2 - y^2),    0,                  z + atanh(y / x))   |y| < x
    hyp  rot  (x cosh z + y sinh z, y cosh z + x sinh z, 0)      |z| <= theta_hyp (1.118)

Results are post-normalised (the CORDIC gain is removed). ``docs/cordic.md`` is the data
sheet; this module is the single source of every number in it (widths, tables, gains,
latency), and :class:`Cordic` derives both the RTL and :meth:`Cordic.model` from one
:class:`CordicPlan`, so the two cannot drift apart.

Pipeline (one depth = one register rank, all ranks advance together while ``ce`` is high)::

    in     Pipe-Control: sample x_in/y_in/z_in/mode/ori on nd & ce
    pre    Pipe-Control: domain check; quadrant turn and circular iteration 0 in one adder
           per output (hyperbolic vectoring: u = x + y, v = x - y)
    msr    Pipe-Control: shift counts of the argument scaling from bit lengths
    scl    Pipe-Control: argument scaling (vectoring modes), guard bits for all
    sNN    CORDIC-Pipe: one micro-rotation per rank, the same shift for both modes (circular
           and hyperbolic iteration i share a rank), one adder each for x, y, z
    op     Post-Normalize: multiplier operands, x_n rounded by its whole shift e
    mul    Post-Normalize: multiply by 1/gain, width + 2 bits (one MULT18X18 per output up
           to 16 bits)
    out    Post-Normalize: rounding by the class's fixed shift, saturation, err; the output
           ports are this rank
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from amaranth.hdl import C, Cat, Module, Mux, Signal, Value, signed, unsigned
from amaranth.lib import wiring
from amaranth.lib.wiring import In, Out

from ikcordic.cores.fixed import CoreConfig, Fixed, round_shift, saturate

__all__ = ["Mode", "Ori", "Function", "Cordic", "CordicPlan", "CordicResult", "cordic_reference",
           "hyperbolic_indices", "arctan_table", "arctanh_table", "ln2_table"]


class Mode(enum.IntEnum):
    """``mode`` port: the coordinate system (the paper's m)."""
    CIRCULAR = 0      # m = +1
    HYPERBOLIC = 1    # m = -1


class Ori(enum.IntEnum):
    """``ori`` port: which coordinate the iterations drive to zero."""
    ROTATION = 0      # drive Z to 0, delta_i = sign(Z_i)
    VECTORING = 1     # drive Y to 0, delta_i = -sign(Y_i)


class Function(enum.Enum):
    """The four functions of the core: (mode, ori), named as in docs/cordic.md."""
    CIRC_ROT = (Mode.CIRCULAR, Ori.ROTATION)
    CIRC_VEC = (Mode.CIRCULAR, Ori.VECTORING)
    HYP_VEC = (Mode.HYPERBOLIC, Ori.VECTORING)
    HYP_ROT = (Mode.HYPERBOLIC, Ori.ROTATION)

    @property
    def mode(self) -> Mode:
        return self.value[0]

    @property
    def ori(self) -> Ori:
        return self.value[1]

    @property
    def label(self) -> str:
        """Short name: circ-rot, circ-vec, hyp-vec, hyp-rot."""
        return self.name.lower().replace("_", "-")

    @property
    def title(self) -> str:
        return {"circ": "circular", "hyp": "hyperbolic"}[self.label.split("-")[0]] + " " + \
            {"rot": "rotation", "vec": "vectoring"}[self.label.split("-")[1]]

    @property
    def post_class(self) -> int:
        """Post-normalisation class, ori + 2 * mode: each has its own gain and constant."""
        return int(self.ori) + 2 * int(self.mode)


MULT_WIDTH = 18       # Spartan-3 MULT18X18: both multiplier operands are 18-bit signed
ROT_Z_SLACK = 2       # LSB beyond pi that circular rotation accepts (see CordicPlan.rot_zmax)


# --------------------------------------------------------------------------------------
# Iteration schedule and tables (computed from the parameters; nothing is typed in)
# --------------------------------------------------------------------------------------

def _repeats(last: int) -> list[int]:
    """Hyperbolic indices that must be done twice for convergence: 4, 13, 40, ... (3k + 1)."""
    out, k = [], 4
    while k <= last:
        out.append(k)
        k = 3 * k + 1
    return out


def hyperbolic_indices(cfg: CoreConfig) -> list[int]:
    """Hyperbolic iteration indices in pipeline order: 1 .. iterations-1, 4, 13, 40 twice."""
    last = cfg.iterations - 1
    return sorted(list(range(1, last + 1)) + _repeats(last))


# The z path's fraction bits. A rotation by a z that is off by dz moves a vector of length r
# by r * dz, so the angle must be finer than the output LSB by the largest r the format
# holds (2^int_bits): with Q3.12's 3 integer bits, frac + guard bits do that; every further
# integer bit needs one more angle bit. (Without it, Q17.12 rotations were ~1000 LSB off.)
_ANGLE_INT_BITS = 3


def z_frac(cfg: CoreConfig) -> int:
    """Fraction bits of the internal angle (z) format."""
    return cfg.frac + cfg.guard_bits + max(0, cfg.fmt.int_bits - _ANGLE_INT_BITS)


def _angle_code(theta: float, frac: int) -> int:
    """Angle -> code in the internal z format, with the project's rounding (half up)."""
    return int(math.floor(theta * (1 << frac) + 0.5))


def arctan_table(cfg: CoreConfig) -> list[int]:
    """ArcTan-Table: atan(2^-i) for i = 0 .. iterations-1, in internal z LSBs."""
    fz = z_frac(cfg)
    return [_angle_code(math.atan(2.0 ** -i), fz) for i in range(cfg.iterations)]


def arctanh_table(cfg: CoreConfig) -> list[int]:
    """ArcTanh-Table: atanh(2^-i) for every hyperbolic index, in internal z LSBs."""
    fz = z_frac(cfg)
    return [_angle_code(math.atanh(2.0 ** -i), fz) for i in hyperbolic_indices(cfg)]


def ln2_table(cfg: CoreConfig) -> list[int]:
    """j * ln 2 for the hyperbolic-vectoring argument scaling, j = 0 .. width/2 + 1."""
    fz = z_frac(cfg)
    return [_angle_code(j * math.log(2), fz) for j in range(cfg.width // 2 + 2)]


# --------------------------------------------------------------------------------------
# The plan: every derived number, shared by the RTL and the model
# --------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Stage:
    """One CORDIC-Pipe rank: its shift (the same for both modes, so no rank selects between
    two shifted operands), whether the circular and the hyperbolic iteration run there
    (otherwise that mode passes through), and its table angles."""
    shift: int
    circ: bool
    hyp: bool
    atan: int          # ArcTan-Table entry (0 if unused)
    atanh: int         # ArcTanh-Table entry (0 if unused)


class CordicPlan:
    """Widths, schedule, tables and post-normalise constants of one configuration."""

    def __init__(self, cfg: CoreConfig):
        self.cfg = cfg
        W, F, G = cfg.width, cfg.frac, cfg.guard_bits
        self.fmt: Fixed = cfg.fmt
        FS = self.fmt.max_code + 1                      # full scale, in codes
        hyp = hyperbolic_indices(cfg)
        atan, atanh = arctan_table(cfg), arctanh_table(cfg)
        # Circular iteration 0 (shift 0) is done in the "pre" rank together with the
        # quadrant turn; iterations 1 .. n-1 share a rank with the hyperbolic iteration of
        # the same index, and the hyperbolic repeats (4, 13, 40) have a rank of their own.
        self.atan0 = atan[0]
        self.stages = [
            Stage(shift=i, circ=i < cfg.iterations and i not in hyp[:k], hyp=True,
                  atan=atan[i] if i < cfg.iterations and i not in hyp[:k] else 0,
                  atanh=atanh[k])
            for k, i in enumerate(hyp)]
        self.ln2 = ln2_table(cfg)
        self.j_max = len(self.ln2) - 1

        k_circ = math.prod(math.sqrt(1 + 4.0 ** -i) for i in range(cfg.iterations))
        k_hyp = math.prod(math.sqrt(1 - 4.0 ** -i) for i in hyp)
        self.theta_circ = sum(math.atan(2.0 ** -i) for i in range(cfg.iterations))
        self.theta_hyp = sum(math.atanh(2.0 ** -i) for i in hyp)

        # Post-normalisation classes (index = ori + 2*mode): the gain between x_n and the
        # result, and the largest result (in codes) x_n can represent without saturating.
        # Hyperbolic vectoring works on (x+y, x-y)-derived operands of twice the size, hence
        # the factor 2 (see the "scl" rank).
        self.gain = (k_circ, k_circ, k_hyp, 2 * k_hyp)
        bound = (FS, math.sqrt(2) * FS, FS, 2 * FS)
        # Integer growth inside the pipe, in bits above the input format: circular values
        # reach K1 * sqrt(2) * FS; hyperbolic rotation (|z| <= theta_hyp) reaches at most
        # K-1 * exp(theta_hyp) * FS; hyperbolic vectoring starts below 4 FS and only shrinks.
        self.grow = max(math.ceil(math.log2(k_circ * math.sqrt(2))),
                        math.ceil(math.log2(k_hyp * math.exp(self.theta_hyp))), 2)
        self.xy_width = W + self.grow + G
        self.xy_frac = F + G
        self.z_frac = z_frac(cfg)
        self.z_shift = self.z_frac - F        # input/output z code <-> internal z
        # z: |z0| < FS plus the accumulated angle (pi/2 + theta_circ, or j*ln2 + theta_hyp).
        zmax = FS / (1 << F) + max(math.pi / 2 + self.theta_circ,
                                   self.j_max * math.log(2) + self.theta_hyp)
        self.z_width = 2 + math.ceil(math.log2(zmax)) + self.z_frac
        # Normalisation exponent: circular vectoring shifts by up to W-2, hyperbolic
        # vectoring by j (<= j_max) for the ratio plus up to W-1 for the size.
        self.e_max = self.j_max + W - 1

        # Domain limits (input codes).
        self.pi_code = int(self.fmt.to_code(math.pi))
        # Circular rotation accepts |z| up to pi plus ROT_Z_SLACK LSB: a vectoring result
        # (atan2, within 1 LSB) is then always a valid rotation angle, e.g. theta1 = pi + 1 LSB
        # fed back as the current joint. The quadrant pre-rotation covers far more.
        self.rot_zmax = self.pi_code + ROT_Z_SLACK
        self.hyp_rot_zmax = int(math.floor(self.theta_hyp * (1 << F)))
        self.half_pi = _angle_code(math.pi / 2, self.z_frac)
        # The "pre" rank's z offset by (hyp, qa, qb): circular iteration 0 (-+atan 1) and the
        # quadrant turn (-+pi/2) of the sign patterns A (qa, qb) .. D (qa, ~qb); 0 hyperbolic.
        a0, hp = self.atan0, self.half_pi
        self.pre_z_const = [a0, -a0, hp + a0, -hp - a0, 0, 0, 0, 0]

        # Post-Normalize: op = sat18(round_shift(x_n, op_shift)), then
        # out = round_shift(op * const, out_shift + e). op_shift is the smallest shift whose
        # 18-bit window covers the class's bound, so a saturated operand always means a
        # saturated output (reported as err).
        self.op_shift, self.const, self.out_shift = [], [], []
        # The multiplier operands carry two bits more than the output word (never fewer than
        # one MULT18X18 takes): the operand's rounding and the constant's then stay a fixed
        # fraction of an output LSB at every width. An 18-bit window at any width was the
        # wide-word bug: at width 24 it left the result ~100 LSB off.
        self.mult_width = max(MULT_WIDTH, W + 2)
        MW = self.mult_width
        op_max = (1 << (MW - 1)) - 1
        for g, b in zip(self.gain, bound):
            need = g * (b + 2) * 2.0 ** G                       # internal LSBs
            s = 0
            while need / 2.0 ** s > op_max:
                s += 1
            c = 1.0 / g
            q = MW - 2 - math.floor(math.log2(c))        # c * 2^q in [2^(MW-2), 2^(MW-1))
            code = int(math.floor(c * 2.0 ** q + 0.5))
            if code > op_max:
                q -= 1
                code = int(math.floor(c * 2.0 ** q + 0.5))
            self.op_shift.append(s)
            self.const.append(code)
            self.out_shift.append(q + G - s)
            assert self.out_shift[-1] > 0
        # The "e" registers carry the operand's whole shift: op_shift_c + the exponent.
        self.e_width = (self.e_max + max(self.op_shift)).bit_length()

    # Register layout: [(name, width, signed)] per depth. The RTL creates exactly these
    # registers and the model fills exactly these names.
    @cached_property
    def layout(self) -> list[list[tuple[str, int, bool]]]:
        W = self.cfg.width

        def ctl(p, err=True, mode=True):
            bits = [(f"{p}_vld", 1, False)] + ([(f"{p}_mode", 1, False)] if mode else [])
            return bits + [(f"{p}_ori", 1, False)] + ([(f"{p}_err", 1, False)] if err else [])

        def data(p, e=True, xy=self.xy_width):
            regs = [(f"{p}_x", xy, True), (f"{p}_y", xy, True), (f"{p}_z", self.z_width, True)]
            return regs + ([(f"{p}_e", self.e_width, False)] if e else [])

        depths = [[("in_x", W, True), ("in_y", W, True), ("in_z", W, True)] + ctl("in", False)]
        # before the scaling x, y are codes of x +- y (|.| <= 2 FS): width + 2 bits
        depths.append(data("pre", e=False, xy=W + 2) + ctl("pre"))
        depths.append(data("msr", e=False, xy=W + 2) + self._shifts + ctl("msr"))
        # scl_x, scl_y without the guard bits' zeros (a register of constant bits is left
        # out of the synthesised netlist, and so of the VHDL): the first rotation adds them
        depths.append(data("scl", xy=self.xy_width - self.cfg.guard_bits) + ctl("scl"))
        for k in range(len(self.stages)):
            depths.append(data(self.stage_prefix(k)) + ctl(self.stage_prefix(k)))
        MW = self.mult_width
        depths.append([("op_x", MW, True), ("op_y", MW, True), ("op_z", self.z_width, True)]
                      + ctl("op"))
        depths.append([("mul_x", 2 * MW, True), ("mul_y", 2 * MW, True),
                       ("mul_z", self.z_width, True)] + ctl("mul"))
        depths.append([("x_out", W, True), ("y_out", W, True), ("z_out", W, True),
                       ("rdy", 1, False), ("err", 1, False)])
        return depths

    @property
    def _shifts(self) -> list[tuple[str, int, bool]]:
        """The "msr" rank's shift counts for the "scl" rank: k for x (and the other modes'
        y), m for y (2j + k in hyperbolic vectoring), j, and which of u, v is smaller."""
        W = self.cfg.width
        bits = lambda n: max(1, (n - 1).bit_length())      # as Signal(range(n))
        return [("msr_k", bits(W), False), ("msr_m", bits(2 * self.j_max + W), False),
                ("msr_j", bits(self.j_max + 1), False), ("msr_neg", 1, False)]

    @staticmethod
    def stage_prefix(k: int) -> str:
        return f"s{k:02d}"

    @property
    def latency(self) -> int:
        return len(self.layout)


# --------------------------------------------------------------------------------------
# Float reference of the true functions (real units)
# --------------------------------------------------------------------------------------

def cordic_reference(x, y, z, mode, ori):
    """The exact functions the core approximates, in real units (float64, vectorised).

    Returns ``(x, y, z)``. Outside a mode's domain the values are NaN.
    """
    x, y, z, mode, ori = np.broadcast_arrays(*(np.asarray(v, dtype=np.float64)
                                               for v in (x, y, z, mode, ori)))
    hyp, vec = mode.astype(bool), ori.astype(bool)
    with np.errstate(all="ignore"):
        c, s = np.cos(z), np.sin(z)
        ch, sh = np.cosh(z), np.sinh(z)
        ratio = np.where(x > 0, y / np.where(x == 0, 1, x), np.nan)
        hv_ok = (x > 0) & (np.abs(y) < x)
        xo = np.select([~hyp & ~vec, ~hyp & vec, hyp & vec, hyp & ~vec],
                       [x * c - y * s, np.hypot(x, y),
                        np.where(hv_ok, np.sqrt(np.abs(x * x - y * y)), np.nan),
                        x * ch + y * sh])
        yo = np.select([~hyp & ~vec, vec, hyp & ~vec],
                       [y * c + x * s, np.zeros_like(x), y * ch + x * sh])
        zo = np.select([~vec, ~hyp & vec, hyp & vec],
                       [np.zeros_like(x), z + np.arctan2(y, x),
                        np.where(hv_ok, z + np.arctanh(np.where(hv_ok, ratio, 0)), np.nan)])
    return xo, yo, zo


# --------------------------------------------------------------------------------------
# The component
# --------------------------------------------------------------------------------------

@dataclass
class CordicResult:
    """What :meth:`Cordic.model` returns; also indexable like a dict (``r["x"]``)."""
    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    err: np.ndarray
    stages: dict[str, np.ndarray]
    overflow: np.ndarray   # internal wrap-around happened (a design bug for in-domain input)

    def __getitem__(self, key):
        return getattr(self, key)


def _hw_round_shift(v, n: int):
    """Hardware form of :func:`ikcordic.cores.fixed.round_shift`: add half an LSB, shift right."""
    return v if n <= 0 else (v + (1 << (n - 1))) >> n


def _neg(v):
    """``v < 0`` as the sign bit (Yosys maps a compare with 0 to a carry chain)."""
    return v[-1]


def _signed(v):
    """``v`` as a signed value of the same numeric value (one more bit if it was unsigned)."""
    v = Value.cast(v)
    return v if v.shape().signed else Cat(v, C(0, 1)).as_signed()


def _add_sub(a, b, sub, rnd=0):
    """a + (b + rnd), or a - (b + rnd) if ``sub``, as one adder: b inverted by ``sub`` and
    ``rnd ^ sub`` as the carry in (the extra low bit 1 + cin carries it). ``rnd`` is the
    rounding bit of a shifted b, so x +- round_shift(y, s) costs one carry chain, not three."""
    a, b = _signed(a), _signed(b)
    ext_a = Cat(C(1, 1), a).as_signed()
    ext_b = Cat(Value.cast(rnd) ^ sub, b ^ Mux(sub, -1, 0)).as_signed()
    return (ext_a + ext_b) >> 1


def _hw_saturate(v, width: int):
    """Hardware form of :func:`ikcordic.cores.fixed.saturate`: (clamped value, overflow bit)."""
    lo, hi = -(1 << (width - 1)), (1 << (width - 1)) - 1
    over = (v > hi) | (v < lo)
    return Mux(v > hi, hi, Mux(v < lo, lo, v)), over


def _as_width(v, width: int) -> np.ndarray:
    """Integers reinterpreted as ``width``-bit two's complement (what a register holds)."""
    return Fixed(width, 0).wrap(v)


class Cordic(wiring.Component):
    """Pipelined CORDIC core, all four functions selectable per sample.

    Ports (names as in the generated Verilog; ``clk``/``rst`` come from the ``sync`` domain):

    ``ce``  clock enable: low freezes every register.
    ``nd``  new data: ``x_in``/``y_in``/``z_in``/``mode``/``ori`` are sampled on a clock edge
            with ``nd & ce``; one sample per enabled clock.
    ``sclr`` synchronous clear, independent of ``ce``: every register returns to 0, samples in
            flight are dropped (no ``rdy`` for them).
    ``x_out``/``y_out``/``z_out``, ``err`` valid while ``rdy`` is high; ``rdy`` is high for one
            enabled clock per sample, :attr:`latency` enabled clocks after the sample was
            presented. ``x/y/z_out`` hold their last value while ``rdy`` is low; ``err`` is
            low whenever ``rdy`` is low.
    """

    def __init__(self, cfg: CoreConfig = CoreConfig()):
        self.cfg = cfg
        self.plan = CordicPlan(cfg)
        # The object is also the core's descriptor (latency, register names, model) and is
        # legitimately used without being elaborated: no "created but never used" warning.
        self._MustUse__silence = True
        W = cfg.width
        super().__init__({
            "ce": In(1), "nd": In(1), "mode": In(1), "ori": In(1), "sclr": In(1),
            "x_in": In(signed(W)), "y_in": In(signed(W)), "z_in": In(signed(W)),
            "x_out": Out(signed(W)), "y_out": Out(signed(W)), "z_out": Out(signed(W)),
            "rdy": Out(1), "err": Out(1),
        })

    # ---- the contract with the testbenches -------------------------------------------

    @property
    def latency(self) -> int:
        """Register ranks from input to output: a sample presented with ``nd`` in enabled
        cycle n is on the outputs, with ``rdy``, in enabled cycle n + latency."""
        return self.plan.latency

    def stage_registers(self) -> list[list[str]]:
        """Names of the registers at each depth 0 .. latency-1, as in the generated Verilog."""
        return [[name for name, _, _ in depth] for depth in self.plan.layout]

    def stage_register_shapes(self) -> dict[str, tuple[int, bool]]:
        """``name -> (width, signed)`` for every register of :meth:`stage_registers`."""
        return {name: (w, s) for depth in self.plan.layout for name, w, s in depth}

    def rank_blocks(self) -> dict[str, str]:
        """The block (docs/cordic.md) of each rank, by the rank's register prefix (for the
        LUT breakdown in gen/synth/cordic_breakdown.txt)."""
        pipe = "CORDIC-Pipe: micro-rotations (x, y, z add/sub, ArcTan/ArcTanh)"
        return {"in": "Pipe-Control: input register",
                "pre": "Pipe-Control: domain check, quadrant turn + iteration 0",
                "msr": "range extension: measures (bit lengths)",
                "scl": "range extension: argument-scaling shifters",
                **{self.plan.stage_prefix(k): pipe for k in range(len(self.plan.stages))},
                "op": "Post-Normalize: operand shift, round, saturate",
                "mul": "Post-Normalize: multiply by 1/gain (MULT18X18)",
                "out": "Post-Normalize: round, saturate, err"}

    # ---- RTL ------------------------------------------------------------------------

    def elaborate(self, platform):
        m = Module()
        r = {}
        for depth in self.plan.layout[:-1]:
            for name, w, s in depth:
                r[name] = Signal(signed(w) if s else unsigned(w), name=name)
        r.update(x_out=self.x_out, y_out=self.y_out, z_out=self.z_out,
                 rdy=self.rdy, err=self.err)
        self.stage_signals = r       # for amaranth.sim testbenches: name -> Signal
        self._rank_in(m, r)
        self._rank_pre(m, r)
        self._ranks_scaling(m, r)
        last = self._cordic_pipe(m, r)
        self._rank_op(m, r, last)
        self._rank_mul(m, r)
        self._rank_out(m, r)
        # sclr: synchronous clear of every register, regardless of ce
        with m.If(self.sclr):
            m.d.sync += [sig.eq(0) for sig in r.values()]
        return m

    @staticmethod
    def _advance(m, r, prev, cur):
        """Control bits travel with the sample."""
        m.d.sync += [r[f"{cur}_{b}"].eq(r[f"{prev}_{b}"]) for b in ("vld", "mode", "ori")
                     if f"{cur}_{b}" in r]

    def _rank_in(self, m, r):
        """Pipe-Control, rank "in": sample on nd (data held otherwise: no X gets in)."""
        with m.If(self.ce):
            m.d.sync += r["in_vld"].eq(self.nd)
            with m.If(self.nd):
                m.d.sync += [r["in_x"].eq(self.x_in), r["in_y"].eq(self.y_in),
                             r["in_z"].eq(self.z_in), r["in_mode"].eq(self.mode),
                             r["in_ori"].eq(self.ori)]

    def _rank_pre(self, m, r):
        """Pipe-Control, rank "pre": domain check, quadrant turn and circular iteration 0."""
        p, W = self.plan, self.cfg.width
        x, y, z = r["in_x"], r["in_y"], r["in_z"]
        hyp, vec = r["in_mode"], r["in_ori"]
        ay = Signal(unsigned(W), name="pre_abs_y")
        m.d.comb += ay.eq(Mux(_neg(y), -y, y))
        dom_err = Signal(name="pre_dom_err")
        with m.Switch(Cat(vec, hyp)):
            with m.Case(0b00):   # circular rotation: |z| <= pi (+ 2 LSB)
                m.d.comb += dom_err.eq((z > p.rot_zmax) | (z < -p.rot_zmax))
            with m.Case(0b01):   # circular vectoring: not (0, 0)
                m.d.comb += dom_err.eq((x == 0) & (y == 0))
            with m.Case(0b10):   # hyperbolic rotation: |z| <= theta_hyp
                m.d.comb += dom_err.eq((z > p.hyp_rot_zmax) | (z < -p.hyp_rot_zmax))
            with m.Case(0b11):   # hyperbolic vectoring: |y| < x
                m.d.comb += dom_err.eq((x <= 0) | (ay >= x))
        # Circular modes: the quadrant turn by -+pi/2 and circular iteration 0 (a turn by
        # -+pi/4 with gain sqrt 2) in one: the result is one of four sign patterns of x +- y
        # (see the model's rank_pre), chosen by (qa, qb): the sign of x and y in vectoring,
        # the region of z in rotation. Hyperbolic vectoring: u = x + y, v = x - y;
        # hyperbolic rotation: x, y. One adder per output, each operand +-x / +-y / 0.
        zi = z << p.z_shift
        hp = p.half_pi
        circ = ~hyp
        qa, qb = Signal(name="pre_qa"), Signal(name="pre_qb")
        m.d.comb += [qa.eq(Mux(vec, _neg(x), (zi > hp) | (zi < -hp))),
                     qb.eq(Mux(vec, _neg(y), ~_neg(z)))]
        nx = Signal(signed(W + 1), name="pre_nx")
        m.d.comb += nx.eq(-x)
        px, py, pz = (Signal(signed(W + 2), name="pre_xr"), Signal(signed(W + 2), name="pre_yr"),
                      Signal(signed(p.z_width + 1), name="pre_zr"))
        # qa of rotation is z against +-pi/2, a compare chain: each output is computed for
        # both values of qa, side by side, and qa selects last (no chain after the compare).
        both = []
        for qa_k in (C(0, 1), C(1, 1)):
            xk, yk = Signal(signed(W + 2)), Signal(signed(W + 2))
            zk, zck = Signal(signed(p.z_width + 1)), Signal(signed(p.z_width))
            m.d.comb += [
                xk.eq(_add_sub(Mux(circ & qa_k, nx, x), Mux(hyp & ~vec, 0, y), circ & qb)),
                yk.eq(_add_sub(Mux(hyp & ~vec, 0, Mux(circ & ~qb, nx, x)), y,
                               Mux(circ, qa_k, vec))),
            ]
            with m.Switch(Cat(qb, qa_k, hyp)):
                for code, const in enumerate(p.pre_z_const):
                    with m.Case(code):
                        m.d.comb += zck.eq(const)
            m.d.comb += zk.eq(zi + zck)
            both.append((xk, yk, zk))
        (x0, y0, z0), (x1, y1, z1) = both
        m.d.comb += [px.eq(Mux(qa, x1, x0)), py.eq(Mux(qa, y1, y0)), pz.eq(Mux(qa, z1, z0))]
        with m.If(self.ce):
            # (a sample with a domain error is zeroed in "msr": the check is not on this
            # rank's data path)
            m.d.sync += [r["pre_x"].eq(px), r["pre_y"].eq(py), r["pre_z"].eq(pz),
                         r["pre_err"].eq(dom_err)]
            self._advance(m, r, "in", "pre")

    def _ranks_scaling(self, m, r):
        """Pipe-Control, ranks "msr" and "scl": argument scaling of the vectoring modes."""
        p, cfg = self.plan, self.cfg
        W, G = cfg.width, cfg.guard_bits
        # Circular vectoring: shift (x, y) up by k so max(|x|, |y|) reaches FS/2..FS; atan2
        # is unchanged and the magnitude is shifted back by k in Post-Normalize, so tiny
        # vectors get full angle precision. Hyperbolic vectoring: with a = min(u, v),
        # b = max(u, v), atanh(y/x) = 1/2 ln(u/v) and sqrt(x^2 - y^2) = sqrt(ab), so
        # scaling a by 4^j (a' in (b/8, b]) adds j ln2 to z and 2^j to the root; the CORDIC
        # then sees |y'/x'| = (b - a')/(b + a') < 7/9, inside its 0.807 range, for any
        # |y| < x. A further common shift by k brings b near 2 FS.
        # "msr" measures bit lengths (priority encoders, no comparator per count) and turns
        # them into shift counts, "scl" shifts b by k and a by m = 2j + k at once and adds
        # (one rank for all of it was 27 LUT/MUXF levels).
        x, y, z = r["pre_x"], r["pre_y"], r["pre_z"]
        hyp, vec, err = r["pre_mode"], r["pre_ori"], r["pre_err"]
        mask = lambda v: v[:W + 1]                          # noqa: E731  unsigned(W + 1)
        # the measure of circular vectoring: |x| | |y| in ones' complement (~v for v < 0)
        mag = Signal(unsigned(W + 1), name="msr_mag")
        m.d.comb += mag.eq(mask(Mux(_neg(x), ~x, x) | Mux(_neg(y), ~y, y)))
        (ax, px), (ay, py), (am, pm) = (_msb(m, mask(v), f"msr_msb_{n}") for v, n in
                                        ((x, "x"), (y, "y"), (mag, "mag")))
        neg = Signal(name="msr_u_smaller")   # u < v: a = u, b = v
        m.d.comb += neg.eq(y > x)
        cv, hv = Signal(name="msr_cv"), Signal(name="msr_hv")
        m.d.comb += [cv.eq(vec & ~hyp & ~err), hv.eq(vec & hyp & ~err)]
        # Counts of a bit length len = msb + 1 (0 for 0) are tables of (any, msb), not
        # arithmetic. j, k and m for both orders of (a, b) at once: the compare that picks one
        # is the longest carry chain here and selects only the last mux. In hyperbolic
        # vectoring (the only user of j and m) a, b > 0, so d = len b - len a - 1 =
        # msb b + ~msb a, one adder; m = 2j + k_h without j: 2j = d - (d & 1), so
        # m = width - 1 - len a - (d & 1), and m = k_h if d < 0 (j = 0). j needs no upper
        # clamp: d <= width, so j <= width / 2 < j_max.
        blen = lambda v: (v >> 1) + 1 if v & 1 else 0     # noqa: E731  Cat(any, msb) -> len
        def counts(pa, aa, pb, ab, tag):
            d = Signal(signed(len(pa) + 2), name=f"msr_d_{tag}")
            j = Signal(range(p.j_max + 1), name=f"msr_j_{tag}")
            kh = _table(m, Cat(ab, pb), lambda v: min(max(W - blen(v), 0), W - 1), range(W),
                        f"msr_kh_{tag}")
            m1 = _table(m, Cat(~(pa[0] ^ pb[0]), pa),
                        lambda v: max(W - 2 - (v >> 1) - (v & 1), 0),
                        range(2 * p.j_max + W), f"msr_m1_{tag}")
            mh = Signal(range(2 * p.j_max + W), name=f"msr_m_{tag}")
            m.d.comb += [d.eq(pb + Cat(~pa, C(1, 1)).as_signed()),
                         j.eq(Mux(_neg(d), 0, d >> 1)), mh.eq(Mux(_neg(d), kh, m1))]
            return j, kh, mh
        j_xy, kh_xy, m_xy = counts(px, ax, py, ay, "xy")       # a = x, b = y
        j_yx, kh_yx, m_yx = counts(py, ay, px, ax, "yx")
        kc = _table(m, Cat(am, pm), lambda v: min(max(W - 1 - blen(v), 0), W - 2), range(W),
                    "msr_kc")
        k = Mux(hv, Mux(neg, kh_xy, kh_yx), Mux(cv, kc, 0))     # 0 in rotation and on err
        with m.If(self.ce):
            m.d.sync += [
                # a sample with a domain error is zeroed here; hyperbolic vectoring goes on
                # with (b, a), the others with (x, y)
                r["msr_x"].eq(Mux(err, 0, Mux(hv & neg, y, x))),
                r["msr_y"].eq(Mux(err, 0, Mux(hv & neg, x, y))),
                r["msr_z"].eq(Mux(err, 0, z)), r["msr_err"].eq(err),
                r["msr_k"].eq(k), r["msr_m"].eq(Mux(hv, Mux(neg, m_xy, m_yx), k)),
                r["msr_j"].eq(Mux(hv, Mux(neg, j_xy, j_yx), 0)), r["msr_neg"].eq(neg)]
            self._advance(m, r, "pre", "msr")

        x, y, z = r["msr_x"], r["msr_y"], r["msr_z"]
        hyp, vec, neg = r["msr_mode"], r["msr_ori"], r["msr_neg"]
        hv = Signal(name="scl_hv")
        m.d.comb += hv.eq(vec & hyp & ~r["msr_err"])
        j = r["msr_j"]
        lnj = Signal(signed(p.z_width), name="scl_lnj")
        with m.Switch(j):
            for jj, code in enumerate(p.ln2):
                with m.Case(jj):
                    m.d.comb += lnj.eq(code)
        opsh = Signal(range(max(p.op_shift) + 1), name="scl_opsh")   # Post-Normalize's shift
        with m.Switch(Cat(vec, hyp)):
            for cls, sh in enumerate(p.op_shift):
                with m.Case(cls):
                    m.d.comb += opsh.eq(sh)
        # b << k and a << (2j + k) in parallel, then one adder per axis: x = b' + a',
        # y = +-(b' - a') (hyperbolic vectoring); x << k, y << k otherwise
        sw = p.xy_width - G + 1
        p1, p2 = Signal(signed(sw), name="scl_p1"), Signal(signed(sw), name="scl_p2")
        m.d.comb += [p1.eq(x << r["msr_k"]), p2.eq(y << r["msr_m"])]
        sx = _add_sub(p1, Mux(hv, p2, 0), 0)
        sy = _add_sub(Mux(hv, Mux(neg, p2, p1), 0), Mux(hv & neg, p1, p2), hv)
        with m.If(self.ce):
            m.d.sync += [r["scl_x"].eq(sx), r["scl_y"].eq(sy),
                         r["scl_z"].eq(Mux(hv, Mux(neg, z - lnj, z + lnj), z)),
                         # the operand shift of Post-Normalize: op_shift_c + the exponent
                         r["scl_e"].eq(opsh + r["msr_k"] + Mux(hv, j, 0)),
                         r["scl_err"].eq(r["msr_err"])]
            self._advance(m, r, "msr", "scl")

    def _cordic_pipe(self, m, r):
        """CORDIC-Pipe, one micro-rotation per rank; the ArcTan/ArcTanh tables are per-rank
        constants. Returns the last rank's prefix."""
        p = self.plan
        prev = "scl"
        for k, st in enumerate(p.stages):
            cur = p.stage_prefix(k)
            x, y, z = r[f"{prev}_x"], r[f"{prev}_y"], r[f"{prev}_z"]
            if prev == "scl":       # the guard bits
                x, y = x << self.cfg.guard_bits, y << self.cfg.guard_bits
            hyp, vec = r[f"{prev}_mode"], r[f"{prev}_ori"]
            # A rank without an iteration for the sample's mode passes it through, and a
            # sample with a domain error is frozen at 0 (its outputs are all 0): both as an
            # operand of 0, so the pass-through is inside the adder's LUTs, not a mux after it.
            act = Signal(name=f"{cur}_act")
            m.d.comb += act.eq(Mux(hyp, st.hyp, st.circ) & ~r[f"{prev}_err"])
            # delta = +1 (pos) or -1: rotation follows sign(z), vectoring -sign(y);
            # x' = x - m * delta * 2^-i y: subtract for circular, add for hyperbolic
            pos = Signal(name=f"{cur}_pos")
            m.d.comb += pos.eq(Mux(vec, _neg(y), ~_neg(z)))
            sh = st.shift
            # round_shift(v, sh) = (v >> sh) + (the bit below): that bit is the carry in
            rx, ry = (y[sh - 1] & act, x[sh - 1] & act) if sh > 0 else (0, 0)
            theta = Mux(hyp, st.atanh, st.atan)
            with m.If(self.ce):
                m.d.sync += [
                    r[f"{cur}_x"].eq(_add_sub(x, Mux(act, y >> sh, 0), (pos ^ hyp) & act, rx)),
                    r[f"{cur}_y"].eq(_add_sub(y, Mux(act, x >> sh, 0), ~pos & act, ry)),
                    r[f"{cur}_z"].eq(_add_sub(z, Mux(act, theta, 0), pos & act))]
                m.d.sync += [r[f"{cur}_e"].eq(r[f"{prev}_e"]),
                             r[f"{cur}_err"].eq(r[f"{prev}_err"])]
                self._advance(m, r, prev, cur)
            prev = cur
        return prev

    def _rank_op(self, m, r, prev):
        """Post-Normalize, rank "op": the multiplier operands, x_n rounded by its whole shift
        e (op_shift_c plus the scaling exponent, so the product needs only the class's
        fixed shift), y_n by op_shift_c; saturated if x_n exceeds the class's window at
        op_shift_c (then the result is out of range: err)."""
        p = self.plan
        x, y, z = r[f"{prev}_x"], r[f"{prev}_y"], r[f"{prev}_z"]
        vec = r[f"{prev}_ori"]
        MW = p.mult_width
        lo, hi = -(1 << (MW - 1)), (1 << (MW - 1)) - 1
        ovx, ovy = Signal(name="op_ovx"), Signal(name="op_ovy")
        vy = Signal(signed(MW), name="op_vy")
        with m.Switch(Cat(vec, r[f"{prev}_mode"])):
            for k in range(4):
                with m.Case(k):
                    m.d.comb += ovx.eq(_hw_saturate(_hw_round_shift(x, p.op_shift[k]), MW)[1])
                    if k & 1 == 0:       # rotation; vectoring's y is 0
                        v, f = _hw_saturate(_hw_round_shift(y, p.op_shift[k]), MW)
                        m.d.comb += [vy.eq(v), ovy.eq(f)]
        # round_shift(x, e) = ((2x >> e) + 1) >> 1, for e = 0 too
        vx = Signal(signed(p.xy_width + 1), name="op_vx")
        m.d.comb += vx.eq((((x << 1) >> r[f"{prev}_e"]) + 1) >> 1)
        with m.If(self.ce):
            m.d.sync += [r["op_x"].eq(Mux(ovx, Mux(_neg(x), lo, hi), vx)), r["op_y"].eq(vy),
                         r["op_z"].eq(z), r["op_err"].eq(r[f"{prev}_err"] | ovx | ovy)]
            self._advance(m, r, prev, "op")

    def _rank_mul(self, m, r):
        """Post-Normalize, rank "mul": multiply by 1/gain (the class's M-bit constant)."""
        p = self.plan
        coef = Signal(signed(p.mult_width), name="mul_coef")
        with m.Switch(Cat(r["op_ori"], r["op_mode"])):
            for k in range(4):
                with m.Case(k):
                    m.d.comb += coef.eq(p.const[k])
        with m.If(self.ce):
            m.d.sync += [r["mul_x"].eq(r["op_x"] * coef), r["mul_y"].eq(r["op_y"] * coef),
                         r["mul_z"].eq(r["op_z"]), r["mul_err"].eq(r["op_err"])]
            self._advance(m, r, "op", "mul")

    def _rank_out(self, m, r):
        """Post-Normalize, output rank: round by the class's fixed shift, saturate, err."""
        p, W = self.plan, self.cfg.width
        vec = r["mul_ori"]
        cls = Cat(vec, r["mul_mode"])
        # round_shift(v, t) = ((v >> (t - 1)) + 1) >> 1: the class's shift selected first,
        # so there is one rounding adder per output
        t_min = min(p.out_shift)
        wx = Signal(signed(2 * p.mult_width - t_min + 2), name="out_wx")
        wy = Signal(signed(2 * p.mult_width - t_min + 2), name="out_wy")
        with m.Switch(cls):
            for k in range(4):
                with m.Case(k):
                    m.d.comb += wx.eq(r["mul_x"] >> (p.out_shift[k] - 1))
        # y is 0 in vectoring: only the rotation classes' shifts
        m.d.comb += wy.eq(Mux(r["mul_mode"], r["mul_y"] >> (p.out_shift[2] - 1),
                              r["mul_y"] >> (p.out_shift[0] - 1)))
        xv, fx = _hw_saturate((wx + 1) >> 1, W)
        yv, fy = _hw_saturate((wy + 1) >> 1, W)
        zv, fz = _hw_saturate(_hw_round_shift(r["mul_z"], p.z_shift), W)
        xo, yo, zo = (Signal(signed(W), name=f"norm_{c}o") for c in "xyz")
        sat = Signal(name="norm_sat")
        m.d.comb += [xo.eq(xv), yo.eq(Mux(vec, 0, yv)), zo.eq(Mux(vec, zv, 0)),
                     sat.eq(fx | (fy & ~vec) | (fz & vec))]
        with m.If(self.ce):
            m.d.sync += [self.rdy.eq(r["mul_vld"]),
                         self.err.eq(r["mul_vld"] & (r["mul_err"] | sat))]
            with m.If(r["mul_vld"]):
                m.d.sync += [self.x_out.eq(xo), self.y_out.eq(yo), self.z_out.eq(zo)]

    # ---- bit-exact model --------------------------------------------------------------

    def model(self, x, y, z, mode, ori) -> CordicResult:
        """Bit-exact NumPy model (integer arithmetic, vectorised over samples).

        Arguments are input codes (signed ints) and 0/1 mode/ori. Returns the output codes,
        ``err``, and ``stages``: the value of every register of :meth:`stage_registers` while
        the sample sits at that depth (signed as the register holds it). ``overflow`` marks
        samples for which some register wrapped around (never for in-domain input).
        The ranks are the methods of :class:`_ModelRun`, one per rank of :meth:`elaborate`.
        """
        run = _ModelRun(self, x, y, z, mode, ori)
        err, X, Y, Z = run.rank_pre()
        X, Y, Z, E = run.ranks_scaling(err, X, Y, Z)
        X, Y, Z, E = run.cordic_pipe(err, X, Y, Z, E)
        return run.post_normalize(err, X, Y, Z, E)


class _ModelRun:
    """One vectorised pass of :meth:`Cordic.model`: the samples' mode and ori, and every
    stage register as it is filled (:meth:`put`)."""

    def __init__(self, core: Cordic, x, y, z, mode, ori):
        self.p, self.cfg = core.plan, core.cfg
        W = self.cfg.width
        x, y, z, hyp, vec = (np.atleast_1d(np.asarray(v, dtype=np.int64))
                             for v in np.broadcast_arrays(x, y, z, mode, ori))
        self.hyp, self.vec = hyp.astype(bool), vec.astype(bool)
        self.x, self.y, self.z = (_as_width(v, W) for v in (x, y, z))
        n = self.x.shape[0]
        self.ones = np.ones(n, dtype=np.int64)
        self.st: dict[str, np.ndarray] = {}
        self.shapes = core.stage_register_shapes()
        self.ovf = np.zeros(n, dtype=bool)
        self.put("in", x=self.x, y=self.y, z=self.z)

    def put(self, prefix, err=None, **vals):
        """Store one rank's registers, wrapped to their widths as the hardware does."""
        st, shapes = self.st, self.shapes
        for key, v in vals.items():
            name = f"{prefix}_{key}"
            w, signed_ = shapes[name]
            wv = _as_width(v, w) if signed_ else np.asarray(v, np.int64) & ((1 << w) - 1)
            self.ovf |= wv != v
            st[name] = wv
        st[f"{prefix}_vld"] = self.ones
        if f"{prefix}_mode" in shapes:
            st[f"{prefix}_mode"] = self.hyp.astype(np.int64)
        st[f"{prefix}_ori"] = self.vec.astype(np.int64)
        if err is not None:
            st[f"{prefix}_err"] = err.astype(np.int64)
        return [st[f"{prefix}_{key}"] for key in vals]

    def rank_pre(self):
        """Pipe-Control "pre": domain check, quadrant turn and circular iteration 0."""
        p = self.p
        x, y, z, hyp, vec = self.x, self.y, self.z, self.hyp, self.vec
        cr, cv, hr, hv = ~hyp & ~vec, ~hyp & vec, hyp & ~vec, hyp & vec
        err = np.select([cr, cv, hr, hv],
                        [np.abs(z) > p.rot_zmax, (x == 0) & (y == 0),
                         np.abs(z) > p.hyp_rot_zmax, (x <= 0) | (np.abs(y) >= x)],
                        False).astype(bool)
        zi = z << p.z_shift
        circ = ~hyp
        # the four sign patterns A (qa, qb), B (~qa, qb), C (~qa, ~qb), D (qa, ~qb) of
        # (quadrant turn, iteration 0): vectoring by the signs of x and y, rotation by z
        qa = np.where(vec, x < 0, (zi > p.half_pi) | (zi < -p.half_pi))
        qb = np.where(vec, y < 0, zi >= 0)
        px = np.where(circ & qa, -x, x) + np.where(hr, 0, np.where(circ & qb, -y, y))
        py = np.where(hr, 0, np.where(circ & ~qb, -x, x)) + \
            np.where(np.where(circ, qa, vec), -y, y)
        code = qb.astype(np.int64) + 2 * qa.astype(np.int64) + 4 * hyp.astype(np.int64)
        pz = zi + np.asarray(p.pre_z_const, dtype=np.int64)[code]
        X, Y, Z = self.put("pre", err, x=px, y=py, z=pz)
        return err, X, Y, Z

    def ranks_scaling(self, err, X, Y, Z):
        """Pipe-Control "msr" (shift counts from bit lengths) and "scl" (shift): argument
        scaling of the vectoring modes."""
        p, W, G = self.p, self.cfg.width, self.cfg.guard_bits
        cv, hv = ~self.hyp & self.vec, self.hyp & self.vec
        mask = (1 << (W + 1)) - 1                                   # unsigned(W+1) as in RTL
        mag = (np.where(X < 0, ~X, X) | np.where(Y < 0, ~Y, Y)) & mask
        lx, ly, lm = (_np_bit_length(v & mask) for v in (X, Y, mag))
        neg = Y > X
        la, lb = np.where(neg, lx, ly), np.where(neg, ly, lx)
        j = np.clip((lb - la - 1) >> 1, 0, p.j_max)
        kh = np.clip(W - lb, 0, W - 1)
        kc = np.clip(W - 1 - lm, 0, W - 2)
        cvs, hvs = cv & ~err, hv & ~err
        k = np.select([hvs, cvs], [kh, kc], 0)
        a, b = np.where(neg, X, Y), np.where(neg, Y, X)            # (b, a) in hyp. vectoring
        X, Y, Z, k, m_, j, neg = self.put(
            "msr", err, x=np.where(err, 0, np.where(hvs, b, X)),
            y=np.where(err, 0, np.where(hvs, a, Y)), z=np.where(err, 0, Z), k=k,
            m=np.where(hvs, 2 * j + kh, k), j=np.where(hvs, j, 0), neg=neg.astype(np.int64))
        neg = neg.astype(bool)
        lnj = np.asarray(p.ln2, dtype=np.int64)[j]
        cls = self.vec.astype(np.int64) + 2 * self.hyp.astype(np.int64)
        se = np.asarray(p.op_shift)[cls] + k + np.where(hvs, j, 0)
        p1, p2 = X << k, Y << m_
        sx = np.where(hvs, p1 + p2, p1)
        sy = np.where(hvs, np.where(neg, p2 - p1, p1 - p2), p2)
        sz = np.where(hvs, np.where(neg, Z - lnj, Z + lnj), Z)
        X, Y, Z, E = self.put("scl", err, x=sx, y=sy, z=sz, e=se)
        return X << G, Y << G, Z, E                     # the guard bits

    def cordic_pipe(self, err, X, Y, Z, E):
        """CORDIC-Pipe: one micro-rotation per rank."""
        hyp, vec = self.hyp, self.vec
        for k, s in enumerate(self.p.stages):
            active = np.where(hyp, s.hyp, s.circ) & ~err
            xs, ys = round_shift(Y, s.shift), round_shift(X, s.shift)
            pos = np.where(vec, Y < 0, Z >= 0)
            theta = np.where(hyp, s.atanh, s.atan)
            x_add = pos ^ ~hyp
            nx = np.where(x_add, X + xs, X - xs)
            ny = np.where(pos, Y + ys, Y - ys)
            nz = np.where(pos, Z - theta, Z + theta)
            X, Y, Z, E = self.put(self.p.stage_prefix(k), err, x=np.where(active, nx, X),
                                  y=np.where(active, ny, Y), z=np.where(active, nz, Z), e=E)
        return X, Y, Z, E

    def post_normalize(self, err, X, Y, Z, E) -> CordicResult:
        """Post-Normalize: ranks "op" (operands), "mul" (multiply by 1/gain) and the output
        rank."""
        p, fmt, hyp, vec = self.p, self.cfg.fmt, self.hyp, self.vec
        cls = vec.astype(np.int64) + 2 * hyp.astype(np.int64)
        op_fmt = Fixed(p.mult_width, 0)
        sh = np.asarray(p.op_shift)[cls]
        satx, ovx = saturate(_shift_by(X, sh), op_fmt)
        opx = np.where(ovx, satx, _shift_by(X, E))
        opy, ovy = saturate(_shift_by(Y, sh), op_fmt)
        opy, ovy = np.where(vec, 0, opy), ovy & ~vec
        err = err | ovx | ovy
        OX, OY, OZ = self.put("op", err, x=opx, y=opy, z=Z)
        coef = np.asarray(p.const, dtype=np.int64)[cls]
        MX, MY, MZ = self.put("mul", err, x=OX * coef, y=OY * coef, z=OZ)
        t = np.asarray(p.out_shift)[cls]
        xo, fx = saturate(_shift_by(MX, t), fmt)
        yo, fy = saturate(_shift_by(MY, t), fmt)
        zo, fz = saturate(round_shift(MZ, p.z_shift), fmt)
        yo, zo = np.where(vec, 0, yo), np.where(vec, zo, 0)
        err = err | fx | (fy & ~vec) | (fz & vec)
        self.st.update(x_out=xo, y_out=yo, z_out=zo, rdy=self.ones, err=err.astype(np.int64))
        return CordicResult(x=xo, y=yo, z=zo, err=err, stages=self.st, overflow=self.ovf)


def _msb(m, v, name: str):
    """(any bit set, msb position) of the unsigned ``v``: a priority encoder as a balanced
    tree (log2 levels of 2:1 muxes, no adder): the msb position of the upper half if it has a
    one (with that half's weight as one more bit), else of the lower half. The bit length is
    position + 1 if any bit is set, else 0."""
    def tree(bits):                 # -> (any bit set, msb position) of bits[0 .. n-1]
        if len(bits) == 1:
            return bits[0], C(0, 1)
        half = 1 << ((len(bits) - 1).bit_length() - 1)
        lo_any, lo_pos = tree(bits[:half])
        hi_any, hi_pos = tree(bits[half:])
        width = half.bit_length()
        return lo_any | hi_any, Mux(hi_any, hi_pos | half, lo_pos)[:width]
    v = Value.cast(v)
    any_, pos = tree([v[i] for i in range(len(v))])
    a, p = Signal(name=f"{name}_any"), Signal(range(len(v)), name=f"{name}_pos")
    m.d.comb += [a.eq(any_), p.eq(pos)]
    return a, p


def _table(m, index, f, shape, name: str):
    """A Signal of ``shape`` that is ``f(index)`` for every value of the unsigned ``index``
    (a LUT function of its bits, not arithmetic on them)."""
    out = Signal(shape, name=name)
    with m.Switch(index):
        for v in range(1 << len(index)):
            with m.Case(v):
                m.d.comb += out.eq(f(v))
    return out


def _np_bit_length(v: np.ndarray) -> np.ndarray:
    """``int.bit_length`` of non-negative int64s, vectorised (the RTL: :func:`_msb`)."""
    out = np.zeros(v.shape, dtype=np.int64)
    v = v.copy()
    while np.any(v > 0):
        out += v > 0
        v >>= 1
    return out


def _shift_by(v: np.ndarray, shifts: np.ndarray) -> np.ndarray:
    """:func:`round_shift` with a per-sample shift amount (a mux of fixed shifts in RTL)."""
    out = np.empty_like(v)
    for s in np.unique(shifts):
        sel = shifts == s
        out[sel] = round_shift(v[sel], int(s))
    return out
