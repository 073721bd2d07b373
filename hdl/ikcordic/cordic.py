"""The CORDIC core of the co-processor (paper Fig. 9), its bit-exact model and a float reference.

One pipeline computes all four functions, chosen per sample by ``mode`` (0 circular, 1
hyperbolic) and ``ori`` (0 rotation: drive Z to 0, 1 vectoring: drive Y to 0)::

    circ rot  (x cos z - y sin z,  y cos z + x sin z,  0)        |z| <= pi
    circ vec  (sqrt(x^2 + y^2),    0,                  z + atan2(y, x))
    hyp  vec  (sqrt(x^2 - y^2),    0,                  z + atanh(y / x))   0 <= |y| < x
    hyp  rot  (x cosh z + y sinh z, y cosh z + x sinh z, 0)      |z| <= theta_hyp_rot

Results are post-normalised (the CORDIC gain is removed). ``docs/cordic.md`` is the data
sheet; this module is the single source of every number in it (widths, tables, gains,
latency), and :class:`Cordic` derives both the RTL and :meth:`Cordic.model` from one
:class:`CordicPlan`, so the two cannot drift apart.

Pipeline (one depth = one register rank, all ranks advance together while ``ce`` is high)::

    in     Pipe-Control: sample x_in/y_in/z_in/mode/ori on nd & ce
    pre    Pipe-Control: domain check, quadrant pre-rotation, scaling to the internal format
    sNN    CORDIC-Pipe: one micro-rotation per rank, angles from the ArcTan/ArcTanh tables
    mul    Post-Normalize: 18 x 18 multiply by 1/gain (one MULT18X18 per output)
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

from .fixed import CoreConfig, Fixed, round_shift, saturate

__all__ = ["Mode", "Ori", "Cordic", "CordicPlan", "CordicResult", "cordic_reference",
           "hyperbolic_indices", "arctan_table", "arctanh_table"]


class Mode(enum.IntEnum):
    """``mode`` port: the coordinate system (the paper's m)."""
    CIRCULAR = 0      # m = +1
    HYPERBOLIC = 1    # m = -1


class Ori(enum.IntEnum):
    """``ori`` port: which coordinate the iterations drive to zero."""
    ROTATION = 0      # drive Z to 0, delta_i = sign(Z_i)
    VECTORING = 1     # drive Y to 0, delta_i = -sign(Y_i)


# Post-normalisation classes: each has its own gain, hence its own constant.
CLS_CIRC, CLS_HYP_ROT, CLS_HYP_VEC = 0, 1, 2
CLASS_NAMES = ("circular", "hyperbolic rotation", "hyperbolic vectoring")

MULT_WIDTH = 18       # Spartan-3 MULT18X18: both multiplier operands are 18-bit signed
_PROD_WIDTH = 2 * MULT_WIDTH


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


def _hyp_theta(i: int) -> float:
    """Micro-rotation angle of hyperbolic index ``i``; i <= 0 are the range-extension steps
    of Hu, Naganathan & Harber (1991): tanh(theta_i) = 1 - 2^(i-2)."""
    return math.atanh(1.0 - 2.0 ** (i - 2)) if i <= 0 else math.atanh(2.0 ** -i)


def _neg_stages_needed(width: int, last: int) -> int:
    """How many negative-index steps make the hyperbolic vectoring range cover every code pair
    with |y| < x, i.e. |y/x| up to 1 - 2^-(width-1), so the only domain rule is |y| < x."""
    base = sum(_hyp_theta(i) for i in list(range(1, last + 1)) + _repeats(last))
    worst = math.atanh(1.0 - 2.0 ** -(width - 1))
    m = 0
    while base + sum(_hyp_theta(-j) for j in range(m)) < worst:
        m += 1
    return m


def hyperbolic_indices(cfg: CoreConfig) -> list[int]:
    """Hyperbolic iteration indices in pipeline order: the negative-index range extension
    (vectoring only), then 1 .. iterations-1 with 4, 13, 40, ... repeated."""
    last = cfg.iterations - 1
    m = _neg_stages_needed(cfg.width, last)
    pos = sorted(list(range(1, last + 1)) + _repeats(last))
    return list(range(-m + 1, 1)) + pos


def _angle_code(theta: float, frac: int) -> int:
    """Angle -> code in the internal z format, with the project's rounding (half up)."""
    return int(math.floor(theta * (1 << frac) + 0.5))


def arctan_table(cfg: CoreConfig) -> list[int]:
    """ArcTan-Table: atan(2^-i) for i = 0 .. iterations-1, in internal z LSBs."""
    fz = cfg.frac + cfg.guard_bits
    return [_angle_code(math.atan(2.0 ** -i), fz) for i in range(cfg.iterations)]


def arctanh_table(cfg: CoreConfig) -> list[int]:
    """ArcTanh-Table: theta_i for every hyperbolic index (see :func:`hyperbolic_indices`)."""
    fz = cfg.frac + cfg.guard_bits
    return [_angle_code(_hyp_theta(i), fz) for i in hyperbolic_indices(cfg)]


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
        hyp = hyperbolic_indices(cfg)
        atan, atanh = arctan_table(cfg), arctanh_table(cfg)
        n = max(cfg.iterations, len(hyp))
        self.stages = [
            Stage(circ=k if k < cfg.iterations else None,
                  hyp=hyp[k] if k < len(hyp) else None,
                  atan=atan[k] if k < cfg.iterations else 0,
                  atanh=atanh[k] if k < len(hyp) else 0)
            for k in range(n)]
        self.neg_stages = sum(1 for i in hyp if i <= 0)

        # Gains of the three post-normalisation classes.
        k_circ = math.prod(math.sqrt(1 + 4.0 ** -i) for i in range(cfg.iterations))
        k_hrot = math.prod(math.sqrt(1 - 4.0 ** -i) for i in hyp if i > 0)
        k_hvec = k_hrot * math.prod(math.sqrt(1 - (1 - 2.0 ** (i - 2)) ** 2)
                                    for i in hyp if i <= 0)
        self.gain = (k_circ, k_hrot, k_hvec)

        # Integer growth inside the pipe: the circular result grows to K1 * sqrt(2) * FS,
        # hyperbolic rotation (|z| <= theta_hyp_rot) to K-1 * (cosh + sinh)(theta) * FS.
        self.theta_hyp_rot = sum(_hyp_theta(i) for i in hyp if i > 0)
        bound_hrot = k_hrot * math.exp(self.theta_hyp_rot)
        self.grow = max(math.ceil(math.log2(k_circ * math.sqrt(2))),
                        math.ceil(math.log2(bound_hrot)))
        # Hyperbolic vectoring never grows (x_i <= x_0, |y_i| <= x_0) but its gain is small:
        # shift its input up into the unused growth bits to keep the precision.
        self.prescale = (0, 0, self.grow)
        self.xy_width = W + self.grow + G
        self.xy_frac = F + G
        # z holds |z0| < 8 plus up to pi/2 + sum(theta) of accumulated angle: one extra bit.
        theta_hyp_all = sum(_hyp_theta(i) for i in hyp)
        zmax = 2.0 ** (W - 1 - F) + max(math.pi / 2 + 1.75, theta_hyp_all)
        self.z_width = 1 + max(W - 1 + G, math.ceil(math.log2(zmax)) + F + G)
        self.theta_hyp_vec = theta_hyp_all

        # Domain limits (input codes).
        self.pi_code = int(self.fmt.to_code(math.pi))
        self.hyp_rot_zmax = int(math.floor(self.theta_hyp_rot * (1 << F)))
        self.half_pi = _angle_code(math.pi / 2, F + G)

        # Post-Normalize: op = sat18(round_shift(x_n, op_shift)), out = round_shift(op * c, out_shift).
        # op_shift is the smallest shift whose 18-bit window still covers the full-scale
        # output, so that a saturated operand always means a saturated (err) output.
        self.op_shift, self.const, self.out_shift = [], [], []
        op_max = (1 << (MULT_WIDTH - 1)) - 1
        for k in range(3):
            g = self.gain[k] * 2.0 ** self.prescale[k]          # x_n = g * result
            need = g * (self.fmt.max_code + 2) * 2.0 ** G        # internal LSBs at full scale
            s = 0
            while need / 2.0 ** s > op_max:
                s += 1
            c = 1.0 / g
            q = MULT_WIDTH - 2 - math.floor(math.log2(c))        # c * 2^q in [2^16, 2^17)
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
        ctl = lambda p, err=True: ([(f"{p}_vld", 1, False), (f"{p}_mode", 1, False),
                                     (f"{p}_ori", 1, False)]
                                    + ([(f"{p}_err", 1, False)] if err else []))
        depths = [[("in_x", W, True), ("in_y", W, True), ("in_z", W, True)] + ctl("in", False)]
        data = lambda p: [(f"{p}_x", self.xy_width, True), (f"{p}_y", self.xy_width, True),
                          (f"{p}_z", self.z_width, True)]
        depths.append(data("pre") + ctl("pre"))
        for k in range(len(self.stages)):
            depths.append(data(self.stage_prefix(k)) + ctl(self.stage_prefix(k)))
        depths.append([("mul_x", _PROD_WIDTH, True), ("mul_y", _PROD_WIDTH, True),
                       ("mul_z", self.z_width, True)] + ctl("mul"))
        depths.append([("x_out", W, True), ("y_out", W, True), ("z_out", W, True),
                       ("rdy", 1, False), ("err", 1, False)])
        return depths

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
    """Hardware form of :func:`ikcordic.fixed.round_shift`: add half an LSB, shift right."""
    return v if n <= 0 else (v + (1 << (n - 1))) >> n


def _hw_saturate(v, width: int):
    """Hardware form of :func:`ikcordic.fixed.saturate`: (clamped value, overflow bit)."""
    lo, hi = -(1 << (width - 1)), (1 << (width - 1)) - 1
    over = (v > hi) | (v < lo)
    return Mux(v > hi, hi, Mux(v < lo, lo, v)), over


def _wrap(v, width: int) -> np.ndarray:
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
        p, cfg = self.plan, self.cfg
        G = cfg.guard_bits
        regs = {}
        for depth in p.layout[:-1]:
            for name, w, s in depth:
                regs[name] = Signal(signed(w) if s else unsigned(w), name=name)
        out_ports = {"x_out": self.x_out, "y_out": self.y_out, "z_out": self.z_out,
                     "rdy": self.rdy, "err": self.err}
        regs.update(out_ports)
        r = regs

        # ---- Pipe-Control: input rank (data held while nd is low: no X can get in) -----
        with m.If(self.ce):
            m.d.sync += r["in_vld"].eq(self.nd)
            with m.If(self.nd):
                m.d.sync += [r["in_x"].eq(self.x_in), r["in_y"].eq(self.y_in),
                             r["in_z"].eq(self.z_in), r["in_mode"].eq(self.mode),
                             r["in_ori"].eq(self.ori)]

        # ---- Pipe-Control: domain check, pre-rotation, scaling --------------------------
        x, y, z = r["in_x"], r["in_y"], r["in_z"]
        hyp, vec = r["in_mode"], r["in_ori"]
        xi = Signal(signed(p.xy_width + 1), name="pre_xs")
        yi = Signal(signed(p.xy_width + 1), name="pre_ys")
        zi = Signal(signed(p.z_width + 1), name="pre_zs")
        m.d.comb += [xi.eq(x << G), yi.eq(y << G), zi.eq(z << G)]
        ay = Signal(unsigned(cfg.width), name="pre_abs_y")
        m.d.comb += ay.eq(Mux(y < 0, -y, y))
        dom_err = Signal(name="pre_dom_err")
        with m.Switch(Cat(vec, hyp)):
            with m.Case(0b00):   # circular rotation: |z| <= pi
                m.d.comb += dom_err.eq((z > p.pi_code) | (z < -p.pi_code))
            with m.Case(0b01):   # circular vectoring: not (0, 0)
                m.d.comb += dom_err.eq((x == 0) & (y == 0))
            with m.Case(0b11):   # hyperbolic vectoring: 0 <= |y| < x
                m.d.comb += dom_err.eq((x <= 0) | (ay >= x))
            with m.Case(0b10):   # hyperbolic rotation: |z| <= theta_hyp_rot
                m.d.comb += dom_err.eq((z > p.hyp_rot_zmax) | (z < -p.hyp_rot_zmax))
        px = Signal(signed(p.xy_width + 2), name="pre_xr")
        py = Signal(signed(p.xy_width + 2), name="pre_yr")
        pz = Signal(signed(p.z_width + 1), name="pre_zr")
        hp = p.half_pi
        m.d.comb += [px.eq(xi), py.eq(yi), pz.eq(zi)]
        with m.If(~hyp & ~vec):
            # rotate by -+pi/2 so the residual angle is within +-pi/2
            with m.If(zi > hp):
                m.d.comb += [px.eq(-yi), py.eq(xi), pz.eq(zi - hp)]
            with m.Elif(zi < -hp):
                m.d.comb += [px.eq(yi), py.eq(-xi), pz.eq(zi + hp)]
        with m.If(~hyp & vec & (xi < 0)):
            # left half-plane: rotate by -+pi/2 into the right half-plane, z compensates
            with m.If(yi >= 0):
                m.d.comb += [px.eq(yi), py.eq(-xi), pz.eq(zi + hp)]
            with m.Else():
                m.d.comb += [px.eq(-yi), py.eq(xi), pz.eq(zi - hp)]
        with m.If(hyp & vec):
            m.d.comb += [px.eq(xi << p.prescale[CLS_HYP_VEC]),
                         py.eq(yi << p.prescale[CLS_HYP_VEC])]
        with m.If(self.ce):
            m.d.sync += [
                r["pre_x"].eq(Mux(dom_err, 0, px)), r["pre_y"].eq(Mux(dom_err, 0, py)),
                r["pre_z"].eq(Mux(dom_err, 0, pz)),
                r["pre_vld"].eq(r["in_vld"]), r["pre_mode"].eq(hyp), r["pre_ori"].eq(vec),
                r["pre_err"].eq(dom_err)]

        # ---- CORDIC-Pipe, with the ArcTan/ArcTanh tables as per-rank constants ----------
        prev = "pre"
        for k, st in enumerate(p.stages):
            cur = p.stage_prefix(k)
            x, y, z = r[f"{prev}_x"], r[f"{prev}_y"], r[f"{prev}_z"]
            hyp, vec = r[f"{prev}_mode"], r[f"{prev}_ori"]
            # which sample kinds this rank works on
            act_c = 1 if st.circ is not None else 0
            act_h = 0 if st.hyp is None else (1 if st.hyp > 0 else vec)
            active = Signal(name=f"{cur}_act")
            m.d.comb += active.eq(Mux(hyp, act_h, act_c))
            # shifted operands: 2^-i * v, or (1 - 2^(i-2)) * v for the negative indices
            def shifted(v, st=st):
                c = _hw_round_shift(v, st.circ) if st.circ is not None else 0
                if st.hyp is None:
                    h = 0
                elif st.hyp > 0:
                    h = _hw_round_shift(v, st.hyp)
                else:
                    h = v - _hw_round_shift(v, 2 - st.hyp)
                return Mux(hyp, h, c)
            xs = Signal(signed(p.xy_width + 1), name=f"{cur}_xs")
            ys = Signal(signed(p.xy_width + 1), name=f"{cur}_ys")
            m.d.comb += [xs.eq(shifted(y)), ys.eq(shifted(x))]
            # delta = +1 (pos) or -1: rotation follows sign(z), vectoring -sign(y)
            pos = Signal(name=f"{cur}_pos")
            m.d.comb += pos.eq(Mux(vec, y < 0, z >= 0))
            theta = Mux(hyp, st.atanh, st.atan)
            # x' = x - m*delta*ys_shift: subtract for circular, add for hyperbolic
            x_add = Signal(name=f"{cur}_xadd")
            m.d.comb += x_add.eq(pos ^ ~hyp)
            with m.If(self.ce):
                with m.If(active):
                    m.d.sync += [
                        r[f"{cur}_x"].eq(Mux(x_add, x + xs, x - xs)),
                        r[f"{cur}_y"].eq(Mux(pos, y + ys, y - ys)),
                        r[f"{cur}_z"].eq(Mux(pos, z - theta, z + theta))]
                with m.Else():
                    m.d.sync += [r[f"{cur}_x"].eq(x), r[f"{cur}_y"].eq(y),
                                 r[f"{cur}_z"].eq(z)]
                m.d.sync += [r[f"{cur}_{b}"].eq(r[f"{prev}_{b}"])
                             for b in ("vld", "mode", "ori", "err")]
            prev = cur

        # ---- Post-Normalize, rank 1: 18 x 18 multiply by 1/gain ------------------------
        x, y, z = r[f"{prev}_x"], r[f"{prev}_y"], r[f"{prev}_z"]
        hyp, vec = r[f"{prev}_mode"], r[f"{prev}_ori"]
        cls = Signal(range(3), name="norm_cls")
        m.d.comb += cls.eq(Mux(hyp, Mux(vec, CLS_HYP_VEC, CLS_HYP_ROT), CLS_CIRC))
        opx = Signal(signed(MULT_WIDTH), name="norm_opx")
        opy = Signal(signed(MULT_WIDTH), name="norm_opy")
        coef = Signal(signed(MULT_WIDTH), name="norm_coef")
        ovx, ovy = Signal(name="norm_ovx"), Signal(name="norm_ovy")
        with m.Switch(cls):
            for k in range(3):
                with m.Case(k):
                    vx, fx = _hw_saturate(_hw_round_shift(x, p.op_shift[k]), MULT_WIDTH)
                    vy, fy = _hw_saturate(_hw_round_shift(y, p.op_shift[k]), MULT_WIDTH)
                    m.d.comb += [opx.eq(vx), ovx.eq(fx), opy.eq(Mux(vec, 0, vy)),
                                 ovy.eq(fy & ~vec), coef.eq(p.const[k])]
        with m.If(self.ce):
            m.d.sync += [r["mul_x"].eq(opx * coef), r["mul_y"].eq(opy * coef),
                         r["mul_z"].eq(z),
                         r["mul_vld"].eq(r[f"{prev}_vld"]), r["mul_mode"].eq(hyp),
                         r["mul_ori"].eq(vec), r["mul_err"].eq(r[f"{prev}_err"] | ovx | ovy)]

        # ---- Post-Normalize, rank 2: round, saturate, err -> output ports ---------------
        hyp, vec = r["mul_mode"], r["mul_ori"]
        xo = Signal(signed(cfg.width), name="norm_xo")
        yo = Signal(signed(cfg.width), name="norm_yo")
        sx, sy = Signal(name="norm_satx"), Signal(name="norm_saty")
        with m.Switch(Mux(hyp, Mux(vec, CLS_HYP_VEC, CLS_HYP_ROT), CLS_CIRC)):
            for k in range(3):
                with m.Case(k):
                    vx, fx = _hw_saturate(_hw_round_shift(r["mul_x"], p.out_shift[k]),
                                          cfg.width)
                    vy, fy = _hw_saturate(_hw_round_shift(r["mul_y"], p.out_shift[k]),
                                          cfg.width)
                    m.d.comb += [xo.eq(vx), sx.eq(fx), yo.eq(vy), sy.eq(fy)]
        zv, sz = _hw_saturate(_hw_round_shift(r["mul_z"], G), cfg.width)
        zo = Signal(signed(cfg.width), name="norm_zo")
        szo = Signal(name="norm_satz")
        m.d.comb += [zo.eq(Mux(vec, zv, 0)), szo.eq(sz & vec)]
        with m.If(self.ce):
            m.d.sync += [self.rdy.eq(r["mul_vld"]),
                         self.err.eq(r["mul_vld"] & (r["mul_err"] | sx | sy | szo))]
            with m.If(r["mul_vld"]):
                m.d.sync += [self.x_out.eq(xo), self.y_out.eq(Mux(vec, 0, yo)),
                             self.z_out.eq(zo)]

        # ---- sclr: synchronous clear of every register, regardless of ce ---------------
        with m.If(self.sclr):
            m.d.sync += [s.eq(0) for s in regs.values()]
        return m

    # ---- bit-exact model --------------------------------------------------------------

    def model(self, x, y, z, mode, ori) -> CordicResult:
        """Bit-exact NumPy model (integer arithmetic, vectorised over samples).

        Arguments are input codes (signed ints) and 0/1 mode/ori. Returns the output codes,
        ``err``, and ``stages``: the value of every register of :meth:`stage_registers` while
        the sample sits at that depth (signed as the register holds it).
        """
        p, cfg = self.plan, self.cfg
        G = cfg.guard_bits
        x, y, z, hyp, vec = (np.atleast_1d(np.asarray(v, dtype=np.int64))
                             for v in np.broadcast_arrays(x, y, z, mode, ori))
        hyp, vec = hyp.astype(bool), vec.astype(bool)
        x, y, z = (_wrap(v, cfg.width) for v in (x, y, z))
        n = x.shape[0]
        ones = np.ones(n, dtype=np.int64)
        st: dict[str, np.ndarray] = {}
        ovf = np.zeros(n, dtype=bool)

        def put(prefix, xv, yv, zv, err=None, widths=None):
            nonlocal ovf
            wx, wz = widths or (p.xy_width, p.z_width)
            for nm, v, w in (("x", xv, wx), ("y", yv, wx), ("z", zv, wz)):
                wv = _wrap(v, w)
                ovf |= wv != v
                st[f"{prefix}_{nm}"] = wv
            st[f"{prefix}_vld"] = ones
            st[f"{prefix}_mode"] = hyp.astype(np.int64)
            st[f"{prefix}_ori"] = vec.astype(np.int64)
            if err is not None:
                st[f"{prefix}_err"] = err.astype(np.int64)
            return st[f"{prefix}_x"], st[f"{prefix}_y"], st[f"{prefix}_z"]

        put("in", x, y, z, widths=(cfg.width, cfg.width))

        # Pipe-Control: domain check, pre-rotation, scaling
        dom = np.select(
            [~hyp & ~vec, ~hyp & vec, hyp & vec, hyp & ~vec],
            [np.abs(z) > p.pi_code, (x == 0) & (y == 0), (x <= 0) | (np.abs(y) >= x),
             np.abs(z) > p.hyp_rot_zmax])
        xi, yi, zi = x << G, y << G, z << G
        hp = p.half_pi
        cr = ~hyp & ~vec
        up, dn = cr & (zi > hp), cr & (zi < -hp)
        lh = ~hyp & vec & (xi < 0)
        lu, ld = lh & (yi >= 0), lh & (yi < 0)
        px = np.select([up, dn, lu, ld], [-yi, yi, yi, -yi], xi)
        py = np.select([up, dn, lu, ld], [xi, -xi, -xi, xi], yi)
        pz = np.select([up, dn, lu, ld], [zi - hp, zi + hp, zi + hp, zi - hp], zi)
        hv = hyp & vec
        px = np.where(hv, px << p.prescale[CLS_HYP_VEC], px)
        py = np.where(hv, py << p.prescale[CLS_HYP_VEC], py)
        err = dom.copy()
        X, Y, Z = put("pre", np.where(dom, 0, px), np.where(dom, 0, py),
                      np.where(dom, 0, pz), err)

        # CORDIC-Pipe
        for k, s in enumerate(p.stages):
            act_c = s.circ is not None
            act_h = np.zeros(n, bool) if s.hyp is None else (
                np.ones(n, bool) if s.hyp > 0 else vec)
            active = np.where(hyp, act_h, act_c)

            def shifted(v, s=s):
                c = round_shift(v, s.circ) if s.circ is not None else np.zeros_like(v)
                if s.hyp is None:
                    h = np.zeros_like(v)
                elif s.hyp > 0:
                    h = round_shift(v, s.hyp)
                else:
                    h = v - round_shift(v, 2 - s.hyp)
                return np.where(hyp, h, c)
            xs, ys = shifted(Y), shifted(X)
            pos = np.where(vec, Y < 0, Z >= 0)
            theta = np.where(hyp, s.atanh, s.atan)
            x_add = pos ^ ~hyp
            nx = np.where(x_add, X + xs, X - xs)
            ny = np.where(pos, Y + ys, Y - ys)
            nz = np.where(pos, Z - theta, Z + theta)
            X, Y, Z = put(p.stage_prefix(k), np.where(active, nx, X),
                          np.where(active, ny, Y), np.where(active, nz, Z), err)

        # Post-Normalize
        cls = np.where(hyp, np.where(vec, CLS_HYP_VEC, CLS_HYP_ROT), CLS_CIRC)
        op_fmt = Fixed(MULT_WIDTH, 0)
        sh = np.asarray(p.op_shift)[cls]
        coef = np.asarray(p.const, dtype=np.int64)[cls]
        opx, ovx = saturate(_shift_by(X, sh), op_fmt)
        opy, ovy = saturate(_shift_by(Y, sh), op_fmt)
        opy = np.where(vec, 0, opy)
        ovy = ovy & ~vec
        err = err | ovx | ovy
        MX, MY, MZ = put("mul", opx * coef, opy * coef, Z, err,
                         widths=(_PROD_WIDTH, p.z_width))
        osh = np.asarray(p.out_shift)[cls]
        xo, sx = saturate(_shift_by(MX, osh), cfg.fmt)
        yo, sy = saturate(_shift_by(MY, osh), cfg.fmt)
        zo, sz = saturate(round_shift(MZ, G), cfg.fmt)
        zo = np.where(vec, zo, 0)
        yo = np.where(vec, 0, yo)
        err = err | sx | sy | (sz & vec)
        st.update(x_out=xo, y_out=yo, z_out=zo, rdy=ones, err=err.astype(np.int64))
        return CordicResult(x=xo, y=yo, z=zo, err=err, stages=st, overflow=ovf)


def _shift_by(v: np.ndarray, shifts: np.ndarray) -> np.ndarray:
    """:func:`round_shift` with a per-sample shift amount (a mux of fixed shifts in RTL)."""
    out = np.empty_like(v)
    for s in np.unique(shifts):
        sel = shifts == s
        out[sel] = round_shift(v[sel], int(s))
    return out
