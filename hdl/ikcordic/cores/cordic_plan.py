"""The plan of one CORDIC configuration: every derived number (widths, schedule, tables,
post-normalise constants, register layout), shared by the RTL and the bit-exact model so the
two cannot drift apart."""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

from ikcordic.cores.cordic_functions import Function, by_post_class
from ikcordic.cores.cordic_tables import (
    angle_code,
    arctan_table,
    arctanh_table,
    hyperbolic_indices,
    ln2_table,
    z_frac,
)
from ikcordic.cores.fixed import CoreConfig, Fixed

__all__ = ["MULT_WIDTH", "ROT_Z_SLACK", "Stage", "CordicPlan"]

MULT_WIDTH = 18       # Spartan-3 MULT18X18: both multiplier operands are 18-bit signed
ROT_Z_SLACK = 2       # LSB beyond pi that circular rotation accepts (see CordicPlan.rot_zmax)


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
        self.fmt: Fixed = cfg.fmt
        hyp = hyperbolic_indices(cfg)
        self._schedule(hyp)
        k_circ = math.prod(math.sqrt(1 + 4.0 ** -i) for i in range(cfg.iterations))
        k_hyp = math.prod(math.sqrt(1 - 4.0 ** -i) for i in hyp)
        self.theta_circ = sum(math.atan(2.0 ** -i) for i in range(cfg.iterations))
        self.theta_hyp = sum(math.atanh(2.0 ** -i) for i in hyp)
        FS = self.fmt.max_code + 1                      # full scale, in codes
        # Post-normalisation classes (index: Function.post_class): the gain between x_n and the
        # result, and the largest result (in codes) x_n can represent without saturating.
        # Hyperbolic vectoring works on (x+y, x-y)-derived operands of twice the size, hence
        # the factor 2 (see the "scl" rank).
        gain = {Function.CIRC_ROT: k_circ, Function.CIRC_VEC: k_circ,
                Function.HYP_ROT: k_hyp, Function.HYP_VEC: 2 * k_hyp}
        bound = {Function.CIRC_ROT: FS, Function.CIRC_VEC: math.sqrt(2) * FS,
                 Function.HYP_ROT: FS, Function.HYP_VEC: 2 * FS}
        self.gain = tuple(gain[f] for f in by_post_class())
        self._widths(k_circ, k_hyp, FS)
        self._domain()
        self._post_normalise([bound[f] for f in by_post_class()])

    def _schedule(self, hyp: list[int]):
        """The CORDIC-Pipe ranks and the hyperbolic-vectoring scaling table."""
        cfg = self.cfg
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

    def _widths(self, k_circ: float, k_hyp: float, FS: int):
        """The x, y and z paths' widths and fractions, and the normalisation exponent's range."""
        W, F, G = self.cfg.width, self.cfg.frac, self.cfg.guard_bits
        # Integer growth inside the pipe, in bits above the input format: circular values
        # reach K1 * sqrt(2) * FS; hyperbolic rotation (|z| <= theta_hyp) reaches at most
        # K-1 * exp(theta_hyp) * FS; hyperbolic vectoring starts below 4 FS and only shrinks.
        self.grow = max(math.ceil(math.log2(k_circ * math.sqrt(2))),
                        math.ceil(math.log2(k_hyp * math.exp(self.theta_hyp))), 2)
        self.xy_width = W + self.grow + G
        self.xy_frac = F + G
        self.z_frac = z_frac(self.cfg)
        self.z_shift = self.z_frac - F        # input/output z code <-> internal z
        # z: |z0| < FS plus the accumulated angle (pi/2 + theta_circ, or j*ln2 + theta_hyp).
        zmax = FS / (1 << F) + max(math.pi / 2 + self.theta_circ,
                                   self.j_max * math.log(2) + self.theta_hyp)
        self.z_width = 2 + math.ceil(math.log2(zmax)) + self.z_frac
        # Normalisation exponent: circular vectoring shifts by up to W-2, hyperbolic
        # vectoring by j (<= j_max) for the ratio plus up to W-1 for the size.
        self.e_max = self.j_max + W - 1

    def _domain(self):
        """Domain limits (input codes) and the "pre" rank's constants."""
        self.pi_code = int(self.fmt.to_code(math.pi))
        # Circular rotation accepts |z| up to pi plus ROT_Z_SLACK LSB: a vectoring result
        # (atan2, within 1 LSB) is then always a valid rotation angle, e.g. theta1 = pi + 1 LSB
        # fed back as the current joint. The quadrant pre-rotation covers far more.
        self.rot_zmax = self.pi_code + ROT_Z_SLACK
        self.hyp_rot_zmax = int(math.floor(self.theta_hyp * (1 << self.cfg.frac)))
        self.half_pi = angle_code(math.pi / 2, self.z_frac)
        # The "pre" rank's z offset by (hyp, qa, qb): circular iteration 0 (-+atan 1) and the
        # quadrant turn (-+pi/2) of the sign patterns A (qa, qb) .. D (qa, ~qb); 0 hyperbolic.
        a0, hp = self.atan0, self.half_pi
        self.pre_z_const = [a0, -a0, hp + a0, -hp - a0, 0, 0, 0, 0]

    def _post_normalise(self, bound: list[float]):
        """Post-Normalize: op = sat18(round_shift(x_n, op_shift)), then
        out = round_shift(op * const, out_shift + e), per class. op_shift is the smallest
        shift whose 18-bit window covers the class's bound, so a saturated operand always
        means a saturated output (reported as err)."""
        W, G = self.cfg.width, self.cfg.guard_bits
        self.op_shift, self.const, self.out_shift = [], [], []
        # The multiplier operands carry two bits more than the output word (never fewer than
        # one MULT18X18 takes): the operand's rounding and the constant's then stay a fixed
        # fraction of an output LSB at every width (an 18-bit window at width 24 would leave
        # the result ~100 LSB off).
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

    @cached_property
    def register_shapes(self) -> dict[str, tuple[int, bool]]:
        """``name -> (width, signed)`` of every register of :attr:`layout`."""
        return {name: (w, s) for depth in self.layout for name, w, s in depth}

    @staticmethod
    def stage_prefix(k: int) -> str:
        return f"s{k:02d}"

    @property
    def latency(self) -> int:
        return len(self.layout)
