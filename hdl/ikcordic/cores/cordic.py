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
    pre    Pipe-Control: domain check, quadrant pre-rotation, scaling to the internal format
    msr    Pipe-Control: measures for the argument scaling (shift counts, smaller of u, v)
    scl    Pipe-Control: argument scaling of the vectoring modes (hyperbolic range extension)
    sNN    CORDIC-Pipe: one micro-rotation per rank, angles from the ArcTan/ArcTanh tables
    mul    Post-Normalize: multiply by 1/gain, width + 2 bits (one MULT18X18 per output up
           to 16 bits)
    out    Post-Normalize: rounding, saturation, err; the output ports are this rank
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from amaranth.hdl import Cat, Module, Mux, Signal, signed, unsigned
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
    """One CORDIC-Pipe rank: its circular and hyperbolic index (None: pass-through)."""
    circ: int | None
    hyp: int | None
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
        n = max(cfg.iterations, len(hyp))
        self.stages = [
            Stage(circ=k if k < cfg.iterations else None,
                  hyp=hyp[k] if k < len(hyp) else None,
                  atan=atan[k] if k < cfg.iterations else 0,
                  atanh=atanh[k] if k < len(hyp) else 0)
            for k in range(n)]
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
        self.e_width = self.e_max.bit_length()

        # Domain limits (input codes).
        self.pi_code = int(self.fmt.to_code(math.pi))
        # Circular rotation accepts |z| up to pi plus ROT_Z_SLACK LSB: a vectoring result
        # (atan2, within 1 LSB) is then always a valid rotation angle, e.g. theta1 = pi + 1 LSB
        # fed back as the current joint. The quadrant pre-rotation covers far more.
        self.rot_zmax = self.pi_code + ROT_Z_SLACK
        self.hyp_rot_zmax = int(math.floor(self.theta_hyp * (1 << F)))
        self.half_pi = _angle_code(math.pi / 2, self.z_frac)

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

    # Register layout: [(name, width, signed)] per depth. The RTL creates exactly these
    # registers and the model fills exactly these names.
    @cached_property
    def layout(self) -> list[list[tuple[str, int, bool]]]:
        W = self.cfg.width

        def ctl(p, err=True, mode=True):
            bits = [(f"{p}_vld", 1, False)] + ([(f"{p}_mode", 1, False)] if mode else [])
            return bits + [(f"{p}_ori", 1, False)] + ([(f"{p}_err", 1, False)] if err else [])

        def data(p, e=True):
            regs = [(f"{p}_x", self.xy_width, True), (f"{p}_y", self.xy_width, True),
                    (f"{p}_z", self.z_width, True)]
            return regs + ([(f"{p}_e", self.e_width, False)] if e else [])

        depths = [[("in_x", W, True), ("in_y", W, True), ("in_z", W, True)] + ctl("in", False)]
        depths.append(data("pre", e=False) + ctl("pre"))
        depths.append(data("msr", e=False) + self._measures + ctl("msr"))
        depths.append(data("scl") + ctl("scl"))
        for k in range(len(self.stages)):
            depths.append(data(self.stage_prefix(k)) + ctl(self.stage_prefix(k)))
        depths.append([("mul_x", 2 * self.mult_width, True), ("mul_y", 2 * self.mult_width, True),
                       ("mul_z", self.z_width, True),
                       ("mul_t", (max(self.out_shift) + self.e_max).bit_length(), False)]
                      + ctl("mul", mode=False))    # the output rank needs no mode
        depths.append([("x_out", W, True), ("y_out", W, True), ("z_out", W, True),
                       ("rdy", 1, False), ("err", 1, False)])
        return depths

    @property
    def _measures(self) -> list[tuple[str, int, bool]]:
        """The "msr" rank's measurements for the "scl" rank (see Cordic.elaborate)."""
        W = self.cfg.width
        bits = lambda n: max(1, (n - 1).bit_length())      # as Signal(range(n))
        return [("msr_kc", bits(W), False), ("msr_neg", 1, False),
                ("msr_j", bits(self.j_max + 1), False), ("msr_kh", bits(W), False)]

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
        self._rank_mul(m, r, last)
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
        """Pipe-Control, rank "pre": domain check and quadrant pre-rotation."""
        p, cfg = self.plan, self.cfg
        W, G = cfg.width, cfg.guard_bits
        x, y, z = r["in_x"], r["in_y"], r["in_z"]
        hyp, vec = r["in_mode"], r["in_ori"]
        ay = Signal(unsigned(W), name="pre_abs_y")
        m.d.comb += ay.eq(Mux(y < 0, -y, y))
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
        px = Signal(signed(p.xy_width + 1), name="pre_xr")
        py = Signal(signed(p.xy_width + 1), name="pre_yr")
        pz = Signal(signed(p.z_width + 1), name="pre_zr")
        hp = p.half_pi
        zi = z << p.z_shift
        with m.Switch(Cat(vec, hyp)):
            with m.Case(0b00):
                # rotation: turn by -+pi/2 first so the CORDIC angle is within +-pi/2
                m.d.comb += [px.eq(x << G), py.eq(y << G), pz.eq(zi)]
                with m.If(zi > hp):
                    m.d.comb += [px.eq(-(y << G)), py.eq(x << G), pz.eq(zi - hp)]
                with m.Elif(zi < -hp):
                    m.d.comb += [px.eq(y << G), py.eq(-(x << G)), pz.eq(zi + hp)]
            with m.Case(0b01):
                # vectoring, left half-plane: turn by -+pi/2 into the right one (in codes;
                # the "scl" rank normalises)
                m.d.comb += [px.eq(x), py.eq(y), pz.eq(zi)]
                with m.If(x < 0):
                    with m.If(y >= 0):
                        m.d.comb += [px.eq(y), py.eq(-x), pz.eq(zi + hp)]
                    with m.Else():
                        m.d.comb += [px.eq(-y), py.eq(x), pz.eq(zi - hp)]
            with m.Case(0b10):
                m.d.comb += [px.eq(x << G), py.eq(y << G), pz.eq(zi)]
            with m.Case(0b11):
                # hyperbolic vectoring works on u = x + y, v = x - y (0 < u, v < 2 FS)
                m.d.comb += [px.eq(x + y), py.eq(x - y), pz.eq(zi)]
        with m.If(self.ce):
            m.d.sync += [r["pre_x"].eq(Mux(dom_err, 0, px)), r["pre_y"].eq(Mux(dom_err, 0, py)),
                         r["pre_z"].eq(Mux(dom_err, 0, pz)), r["pre_err"].eq(dom_err)]
            self._advance(m, r, "in", "pre")

    def _ranks_scaling(self, m, r):
        """Pipe-Control, ranks "msr" and "scl": argument scaling of the vectoring modes."""
        p, cfg = self.plan, self.cfg
        W, G = cfg.width, cfg.guard_bits
        # Circular vectoring: shift (x, y) up by e so max(|x|, |y|) reaches FS/2..FS; atan2
        # is unchanged and the magnitude is shifted back by e in Post-Normalize, so tiny
        # vectors get full angle precision. Hyperbolic vectoring: with a = min(u, v),
        # b = max(u, v), atanh(y/x) = 1/2 ln(u/v) and sqrt(x^2 - y^2) = sqrt(ab), so
        # scaling a by 4^j (a' in (b/4, b]) adds j ln2 to z and 2^j to the root; the CORDIC
        # then sees |y'/x'| = (b - a')/(b + a') < 0.6, well inside its 0.807 range, for any
        # |y| < x. A further common shift by k brings b near 2 FS.
        # "msr" measures (the shift counts, which of u, v is smaller), "scl" shifts: in one
        # rank the compares, counts, two variable shifts and an add were the core's deepest
        # logic (27 LUT/MUXF levels, now two ranks of about half that).
        x, y, z = r["pre_x"], r["pre_y"], r["pre_z"]
        mag = Signal(unsigned(W + 1), name="msr_mag")
        m.d.comb += mag.eq(Mux(x < 0, -x, x) | Mux(y < 0, -y, y))
        neg = Signal(name="msr_u_smaller")   # u < v: a = u, b = v
        a = Signal(unsigned(W + 1), name="msr_a")
        b = Signal(unsigned(W + 1), name="msr_b")
        m.d.comb += [neg.eq(y > x), a.eq(Mux(neg, x, y)), b.eq(Mux(neg, y, x))]
        with m.If(self.ce):
            m.d.sync += [
                r["msr_x"].eq(x), r["msr_y"].eq(y), r["msr_z"].eq(z), r["msr_err"].eq(r["pre_err"]),
                r["msr_kc"].eq(_tree_sum(mag < (1 << (W - 1 - kk)) for kk in range(1, W - 1))),
                r["msr_neg"].eq(neg),
                r["msr_j"].eq(_tree_sum((a << (2 * jj)) <= b for jj in range(1, p.j_max + 1))),
                r["msr_kh"].eq(_tree_sum(b < (1 << (W - kk)) for kk in range(1, W)))]
            self._advance(m, r, "pre", "msr")

        x, y, z = r["msr_x"], r["msr_y"], r["msr_z"]
        hyp, vec = r["msr_mode"], r["msr_ori"]
        kc, neg, j, kh = r["msr_kc"], r["msr_neg"], r["msr_j"], r["msr_kh"]
        sx = Signal(signed(p.xy_width + 1), name="scl_xr")
        sy = Signal(signed(p.xy_width + 1), name="scl_yr")
        sz = Signal(signed(p.z_width + 1), name="scl_zr")
        se = Signal(unsigned(p.e_width), name="scl_er")
        m.d.comb += [sx.eq(x), sy.eq(y), sz.eq(z), se.eq(0)]
        a = Signal(unsigned(W + 1), name="scl_a")
        b = Signal(unsigned(W + 1), name="scl_b")
        m.d.comb += [a.eq(Mux(neg, x, y)), b.eq(Mux(neg, y, x))]
        a2 = Signal(unsigned(W + 1), name="scl_a2")
        m.d.comb += a2.eq(a << (2 * j))
        lnj = Signal(signed(p.z_width), name="scl_lnj")
        with m.Switch(j):
            for jj, code in enumerate(p.ln2):
                with m.Case(jj):
                    m.d.comb += lnj.eq(code)
        ok = ~r["msr_err"]
        with m.If(vec & ~hyp & ok):
            m.d.comb += [sx.eq(x << (kc + G)), sy.eq(y << (kc + G)), se.eq(kc)]
        with m.If(vec & hyp & ok):
            m.d.comb += [sx.eq((b + a2) << (kh + G)),
                         sy.eq(Mux(neg, a2 - b, b - a2) << (kh + G)),
                         sz.eq(Mux(neg, z - lnj, z + lnj)), se.eq(j + kh)]
        with m.If(self.ce):
            m.d.sync += [r["scl_x"].eq(sx), r["scl_y"].eq(sy), r["scl_z"].eq(sz),
                         r["scl_e"].eq(se), r["scl_err"].eq(r["msr_err"])]
            self._advance(m, r, "msr", "scl")

    def _cordic_pipe(self, m, r):
        """CORDIC-Pipe, one micro-rotation per rank; the ArcTan/ArcTanh tables are per-rank
        constants. Returns the last rank's prefix."""
        p = self.plan
        prev = "scl"
        for k, st in enumerate(p.stages):
            cur = p.stage_prefix(k)
            x, y, z = r[f"{prev}_x"], r[f"{prev}_y"], r[f"{prev}_z"]
            hyp, vec = r[f"{prev}_mode"], r[f"{prev}_ori"]
            # a sample with a domain error is frozen at 0: its outputs are all 0
            active = Mux(hyp, st.hyp is not None, st.circ is not None) & ~r[f"{prev}_err"]

            def shifted(v, st=st):
                c = _hw_round_shift(v, st.circ) if st.circ is not None else 0
                h = _hw_round_shift(v, st.hyp) if st.hyp is not None else 0
                return Mux(hyp, h, c)
            xs = Signal(signed(p.xy_width + 1), name=f"{cur}_xs")
            ys = Signal(signed(p.xy_width + 1), name=f"{cur}_ys")
            m.d.comb += [xs.eq(shifted(y)), ys.eq(shifted(x))]
            # delta = +1 (pos) or -1: rotation follows sign(z), vectoring -sign(y)
            pos = Signal(name=f"{cur}_pos")
            m.d.comb += pos.eq(Mux(vec, y < 0, z >= 0))
            theta = Mux(hyp, st.atanh, st.atan)
            # x' = x - m * delta * 2^-i y: subtract for circular, add for hyperbolic
            x_add = pos ^ ~hyp
            with m.If(self.ce):
                with m.If(active):
                    m.d.sync += [
                        r[f"{cur}_x"].eq(Mux(x_add, x + xs, x - xs)),
                        r[f"{cur}_y"].eq(Mux(pos, y + ys, y - ys)),
                        r[f"{cur}_z"].eq(Mux(pos, z - theta, z + theta))]
                with m.Else():
                    m.d.sync += [r[f"{cur}_x"].eq(x), r[f"{cur}_y"].eq(y),
                                 r[f"{cur}_z"].eq(z)]
                m.d.sync += [r[f"{cur}_e"].eq(r[f"{prev}_e"]),
                             r[f"{cur}_err"].eq(r[f"{prev}_err"])]
                self._advance(m, r, prev, cur)
            prev = cur
        return prev

    def _rank_mul(self, m, r, prev):
        """Post-Normalize, rank "mul": multiply by 1/gain."""
        p = self.plan
        x, y, z = r[f"{prev}_x"], r[f"{prev}_y"], r[f"{prev}_z"]
        vec = r[f"{prev}_ori"]
        cls = Cat(vec, r[f"{prev}_mode"])
        MW = p.mult_width
        opx = Signal(signed(MW), name="norm_opx")
        opy = Signal(signed(MW), name="norm_opy")
        coef = Signal(signed(MW), name="norm_coef")
        ovx, ovy = Signal(name="norm_ovx"), Signal(name="norm_ovy")
        with m.Switch(cls):
            for k in range(4):
                with m.Case(k):
                    vx, fx = _hw_saturate(_hw_round_shift(x, p.op_shift[k]), MW)
                    vy, fy = _hw_saturate(_hw_round_shift(y, p.op_shift[k]), MW)
                    m.d.comb += [opx.eq(vx), ovx.eq(fx), opy.eq(Mux(vec, 0, vy)),
                                 ovy.eq(fy & ~vec), coef.eq(p.const[k])]
        # The output rank's shift, less one, computed here beside the multiplier (in the
        # output rank it lengthened the deepest path there).
        t1 = Signal(range(max(p.out_shift) + p.e_max + 1), name="norm_t1")
        with m.Switch(cls):
            for k in range(4):
                with m.Case(k):
                    m.d.comb += t1.eq(p.out_shift[k] - 1 + r[f"{prev}_e"])
        with m.If(self.ce):
            m.d.sync += [r["mul_x"].eq(opx * coef), r["mul_y"].eq(opy * coef),
                         r["mul_z"].eq(z), r["mul_t"].eq(t1),
                         r["mul_err"].eq(r[f"{prev}_err"] | ovx | ovy)]
            self._advance(m, r, prev, "mul")

    def _rank_out(self, m, r):
        """Post-Normalize, output rank: round, undo the scaling, saturate, err."""
        p, W = self.plan, self.cfg.width
        vec = r["mul_ori"]
        t1 = r["mul_t"]
        # round_shift(v, t) = ((v >> (t - 1)) + 1) >> 1 for t >= 1: one rounding only
        xv, fx = _hw_saturate(((r["mul_x"] >> t1) + 1) >> 1, W)
        yv, fy = _hw_saturate(((r["mul_y"] >> t1) + 1) >> 1, W)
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
        """Pipe-Control "pre": domain check and quadrant pre-rotation."""
        p, G = self.p, self.cfg.guard_bits
        x, y, z, hyp, vec = self.x, self.y, self.z, self.hyp, self.vec
        cr, cv, hr, hv = ~hyp & ~vec, ~hyp & vec, hyp & ~vec, hyp & vec
        err = np.select([cr, cv, hr, hv],
                        [np.abs(z) > p.rot_zmax, (x == 0) & (y == 0),
                         np.abs(z) > p.hyp_rot_zmax, (x <= 0) | (np.abs(y) >= x)],
                        False).astype(bool)
        hp, zi = p.half_pi, z << p.z_shift
        up, dn = cr & (zi > hp), cr & (zi < -hp)
        lu, ld = cv & (x < 0) & (y >= 0), cv & (x < 0) & (y < 0)
        px = np.select([up, dn, cr | hr, lu, ld, hv], [-(y << G), y << G, x << G, y, -y, x + y], x)
        py = np.select([up, dn, cr | hr, lu, ld, hv], [x << G, -(x << G), y << G, -x, x, x - y], y)
        pz = np.select([up, dn, lu, ld], [zi - hp, zi + hp, zi + hp, zi - hp], zi)
        X, Y, Z = self.put("pre", err, x=np.where(err, 0, px), y=np.where(err, 0, py),
                           z=np.where(err, 0, pz))
        return err, X, Y, Z

    def ranks_scaling(self, err, X, Y, Z):
        """Pipe-Control "msr" (measure) and "scl" (shift): argument scaling of the vectoring
        modes."""
        p, W, G = self.p, self.cfg.width, self.cfg.guard_bits
        cv, hv = ~self.hyp & self.vec, self.hyp & self.vec
        mask = (1 << (W + 1)) - 1                                   # unsigned(W+1) as in RTL
        mag = (np.abs(X) | np.abs(Y)) & mask
        kc = sum((mag < (1 << (W - 1 - kk))).astype(np.int64) for kk in range(1, W - 1))
        neg = Y > X
        a, b = np.where(neg, X, Y) & mask, np.where(neg, Y, X) & mask
        j = sum(((a << (2 * jj)) <= b).astype(np.int64) for jj in range(1, p.j_max + 1))
        kh = sum((b < (1 << (W - kk))).astype(np.int64) for kk in range(1, W))
        X, Y, Z, kc, neg, j, kh = self.put("msr", err, x=X, y=Y, z=Z, kc=kc,
                                           neg=neg.astype(np.int64), j=j, kh=kh)
        neg = neg.astype(bool)
        a, b = np.where(neg, X, Y) & mask, np.where(neg, Y, X) & mask
        a2 = (a << (2 * j)) & mask
        lnj = np.asarray(p.ln2, dtype=np.int64)[j]
        cvs, hvs = cv & ~err, hv & ~err
        sx = np.select([cvs, hvs], [X << (kc + G), (b + a2) << (kh + G)], X)
        sy = np.select([cvs, hvs], [Y << (kc + G), np.where(neg, a2 - b, b - a2) << (kh + G)], Y)
        sz = np.where(hvs, np.where(neg, Z - lnj, Z + lnj), Z)
        se = np.select([cvs, hvs], [kc, j + kh], 0)
        return self.put("scl", err, x=sx, y=sy, z=sz, e=se)

    def cordic_pipe(self, err, X, Y, Z, E):
        """CORDIC-Pipe: one micro-rotation per rank."""
        hyp, vec = self.hyp, self.vec
        for k, s in enumerate(self.p.stages):
            active = np.where(hyp, s.hyp is not None, s.circ is not None) & ~err

            def shifted(v, s=s):
                c = round_shift(v, s.circ) if s.circ is not None else np.zeros_like(v)
                h = round_shift(v, s.hyp) if s.hyp is not None else np.zeros_like(v)
                return np.where(hyp, h, c)
            xs, ys = shifted(Y), shifted(X)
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
        """Post-Normalize: rank "mul" (multiply by 1/gain) and the output rank."""
        p, fmt, hyp, vec = self.p, self.cfg.fmt, self.hyp, self.vec
        cls = vec.astype(np.int64) + 2 * hyp.astype(np.int64)
        op_fmt = Fixed(p.mult_width, 0)
        sh = np.asarray(p.op_shift)[cls]
        coef = np.asarray(p.const, dtype=np.int64)[cls]
        opx, ovx = saturate(_shift_by(X, sh), op_fmt)
        opy, ovy = saturate(_shift_by(Y, sh), op_fmt)
        opy = np.where(vec, 0, opy)
        err = err | ovx | (ovy & ~vec)
        MX, MY, MZ, MT = self.put("mul", err, x=opx * coef, y=opy * coef, z=Z,
                                  t=np.asarray(p.out_shift)[cls] - 1 + E)
        t = MT + 1
        xo, fx = saturate(_shift_by(MX, t), fmt)
        yo, fy = saturate(_shift_by(MY, t), fmt)
        zo, fz = saturate(round_shift(MZ, p.z_shift), fmt)
        yo, zo = np.where(vec, 0, yo), np.where(vec, zo, 0)
        err = err | fx | (fy & ~vec) | (fz & vec)
        self.st.update(x_out=xo, y_out=yo, z_out=zo, rdy=self.ones, err=err.astype(np.int64))
        return CordicResult(x=xo, y=yo, z=zo, err=err, stages=self.st, overflow=self.ovf)


def _tree_sum(terms):
    """Sum as a balanced tree of adders: log2(n) adder levels instead of a chain of n - 1
    (the thermometer counts of the "scl" rank were its deepest logic)."""
    terms = list(terms)
    while len(terms) > 1:
        terms = [terms[i] + terms[i + 1] if i + 1 < len(terms) else terms[i]
                 for i in range(0, len(terms), 2)]
    return terms[0]


def _shift_by(v: np.ndarray, shifts: np.ndarray) -> np.ndarray:
    """:func:`round_shift` with a per-sample shift amount (a mux of fixed shifts in RTL)."""
    out = np.empty_like(v)
    for s in np.unique(shifts):
        sel = shifts == s
        out[sel] = round_shift(v[sel], int(s))
    return out
