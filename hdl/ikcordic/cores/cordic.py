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

from amaranth.hdl import C, Cat, Module, Mux, Signal, signed, unsigned
from amaranth.lib import wiring
from amaranth.lib.wiring import In, Out

from ikcordic.cores.cordic_blocks import add_sub, hw_round_shift, hw_saturate, is_neg, msb, table
from ikcordic.cores.cordic_functions import (
    Function,
    Mode,
    Ori,
    by_post_class,
    cordic_reference,
    post_class,
)
from ikcordic.cores.cordic_model import CordicResult, run_model
from ikcordic.cores.cordic_plan import MULT_WIDTH, ROT_Z_SLACK, CordicPlan, Stage
from ikcordic.cores.cordic_tables import (
    arctan_table,
    arctanh_table,
    hyperbolic_indices,
    ln2_table,
    z_frac,
)
from ikcordic.cores.fixed import CoreConfig

__all__ = ["Mode", "Ori", "Function", "Cordic", "CordicPlan", "CordicResult", "cordic_reference",
           "hyperbolic_indices", "arctan_table", "arctanh_table", "ln2_table", "z_frac",
           "post_class", "MULT_WIDTH", "ROT_Z_SLACK", "Stage"]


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
        return dict(self.plan.register_shapes)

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
        dom_err = self._domain_error(m, x, y, z, hyp, vec)
        # Circular modes: the quadrant turn by -+pi/2 and circular iteration 0 (a turn by
        # -+pi/4 with gain sqrt 2) in one: the result is one of four sign patterns of x +- y
        # (see the model's rank_pre), chosen by (qa, qb): the sign of x and y in vectoring,
        # the region of z in rotation. Hyperbolic vectoring: u = x + y, v = x - y;
        # hyperbolic rotation: x, y. One adder per output, each operand +-x / +-y / 0.
        zi = z << p.z_shift
        hp = p.half_pi
        circ = ~hyp
        qa, qb = Signal(name="pre_qa"), Signal(name="pre_qb")
        m.d.comb += [qa.eq(Mux(vec, is_neg(x), (zi > hp) | (zi < -hp))),
                     qb.eq(Mux(vec, is_neg(y), ~is_neg(z)))]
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
                xk.eq(add_sub(Mux(circ & qa_k, nx, x), Mux(hyp & ~vec, 0, y), circ & qb)),
                yk.eq(add_sub(Mux(hyp & ~vec, 0, Mux(circ & ~qb, nx, x)), y,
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

    def _domain_error(self, m, x, y, z, hyp, vec):
        """The "pre" rank's domain check of the sample's function."""
        p, W = self.plan, self.cfg.width
        ay = Signal(unsigned(W), name="pre_abs_y")
        m.d.comb += ay.eq(Mux(is_neg(y), -y, y))
        dom_err = Signal(name="pre_dom_err")
        with m.Switch(post_class(hyp, vec)):
            with m.Case(Function.CIRC_ROT.post_class):     # |z| <= pi (+ 2 LSB)
                m.d.comb += dom_err.eq((z > p.rot_zmax) | (z < -p.rot_zmax))
            with m.Case(Function.CIRC_VEC.post_class):     # not (0, 0)
                m.d.comb += dom_err.eq((x == 0) & (y == 0))
            with m.Case(Function.HYP_ROT.post_class):      # |z| <= theta_hyp
                m.d.comb += dom_err.eq((z > p.hyp_rot_zmax) | (z < -p.hyp_rot_zmax))
            with m.Case(Function.HYP_VEC.post_class):      # |y| < x
                m.d.comb += dom_err.eq((x <= 0) | (ay >= x))
        return dom_err

    def _ranks_scaling(self, m, r):
        """Pipe-Control, ranks "msr" and "scl": argument scaling of the vectoring modes.

        Circular vectoring: shift (x, y) up by k so max(|x|, |y|) reaches FS/2..FS; atan2 is
        unchanged and the magnitude is shifted back by k in Post-Normalize, so tiny vectors
        get full angle precision. Hyperbolic vectoring: with a = min(u, v), b = max(u, v),
        atanh(y/x) = 1/2 ln(u/v) and sqrt(x^2 - y^2) = sqrt(ab), so scaling a by 4^j
        (a' in (b/8, b]) adds j ln2 to z and 2^j to the root; the CORDIC then sees
        |y'/x'| = (b - a')/(b + a') < 7/9, inside its 0.807 range, for any |y| < x. A further
        common shift by k brings b near 2 FS.

        "msr" measures bit lengths (priority encoders, no comparator per count) and turns them
        into shift counts, "scl" shifts b by k and a by m = 2j + k at once and adds: two ranks,
        so that the measuring and the shifting are not one path of logic."""
        self._rank_msr(m, r)
        self._rank_scl(m, r)

    def _rank_msr(self, m, r):
        W = self.cfg.width
        x, y, z = r["pre_x"], r["pre_y"], r["pre_z"]
        hyp, vec, err = r["pre_mode"], r["pre_ori"], r["pre_err"]
        mask = lambda v: v[:W + 1]                          # noqa: E731  unsigned(W + 1)
        # the measure of circular vectoring: |x| | |y| in ones' complement (~v for v < 0)
        mag = Signal(unsigned(W + 1), name="msr_mag")
        m.d.comb += mag.eq(mask(Mux(is_neg(x), ~x, x) | Mux(is_neg(y), ~y, y)))
        (ax, px), (ay, py), (am, pm) = (msb(m, mask(v), f"msr_msb_{n}") for v, n in
                                        ((x, "x"), (y, "y"), (mag, "mag")))
        neg = Signal(name="msr_u_smaller")   # u < v: a = u, b = v
        m.d.comb += neg.eq(y > x)
        cv, hv = Signal(name="msr_cv"), Signal(name="msr_hv")
        m.d.comb += [cv.eq(vec & ~hyp & ~err), hv.eq(vec & hyp & ~err)]
        # j, k and m for both orders of (a, b) at once: the compare that picks one is the
        # longest carry chain here and selects only the last mux.
        j_xy, kh_xy, m_xy = self._shift_counts(m, px, ax, py, ay, "xy")       # a = x, b = y
        j_yx, kh_yx, m_yx = self._shift_counts(m, py, ay, px, ax, "yx")
        kc = table(m, Cat(am, pm), lambda v: min(max(W - 1 - _blen(v), 0), W - 2), range(W),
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

    def _shift_counts(self, m, pa, aa, pb, ab, tag):
        """(j, k_h, m) of hyperbolic vectoring for the order (a, b), from the msb positions
        ``pa``, ``pb`` and any-bit flags ``aa``, ``ab``. Counts of a bit length
        len = msb + 1 (0 for 0) are tables of (any, msb), not arithmetic. a, b > 0 (hyperbolic
        vectoring is the only user of j and m), so d = len b - len a - 1 = msb b + ~msb a, one
        adder; m = 2j + k_h without j: 2j = d - (d & 1), so m = width - 1 - len a - (d & 1),
        and m = k_h if d < 0 (j = 0). j needs no upper clamp: d <= width, so
        j <= width / 2 < j_max."""
        p, W = self.plan, self.cfg.width
        d = Signal(signed(len(pa) + 2), name=f"msr_d_{tag}")
        j = Signal(range(p.j_max + 1), name=f"msr_j_{tag}")
        kh = table(m, Cat(ab, pb), lambda v: min(max(W - _blen(v), 0), W - 1), range(W),
                   f"msr_kh_{tag}")
        m1 = table(m, Cat(~(pa[0] ^ pb[0]), pa),
                   lambda v: max(W - 2 - (v >> 1) - (v & 1), 0),
                   range(2 * p.j_max + W), f"msr_m1_{tag}")
        mh = Signal(range(2 * p.j_max + W), name=f"msr_m_{tag}")
        m.d.comb += [d.eq(pb + Cat(~pa, C(1, 1)).as_signed()),
                     j.eq(Mux(is_neg(d), 0, d >> 1)), mh.eq(Mux(is_neg(d), kh, m1))]
        return j, kh, mh

    def _rank_scl(self, m, r):
        p, G = self.plan, self.cfg.guard_bits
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
        with m.Switch(post_class(hyp, vec)):
            for cls, sh in enumerate(p.op_shift):
                with m.Case(cls):
                    m.d.comb += opsh.eq(sh)
        # b << k and a << (2j + k) in parallel, then one adder per axis: x = b' + a',
        # y = +-(b' - a') (hyperbolic vectoring); x << k, y << k otherwise
        sw = p.xy_width - G + 1
        p1, p2 = Signal(signed(sw), name="scl_p1"), Signal(signed(sw), name="scl_p2")
        m.d.comb += [p1.eq(x << r["msr_k"]), p2.eq(y << r["msr_m"])]
        sx = add_sub(p1, Mux(hv, p2, 0), 0)
        sy = add_sub(Mux(hv, Mux(neg, p2, p1), 0), Mux(hv & neg, p1, p2), hv)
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
            m.d.comb += pos.eq(Mux(vec, is_neg(y), ~is_neg(z)))
            sh = st.shift
            # round_shift(v, sh) = (v >> sh) + (the bit below): that bit is the carry in
            rx, ry = (y[sh - 1] & act, x[sh - 1] & act) if sh > 0 else (0, 0)
            theta = Mux(hyp, st.atanh, st.atan)
            with m.If(self.ce):
                m.d.sync += [
                    r[f"{cur}_x"].eq(add_sub(x, Mux(act, y >> sh, 0), (pos ^ hyp) & act, rx)),
                    r[f"{cur}_y"].eq(add_sub(y, Mux(act, x >> sh, 0), ~pos & act, ry)),
                    r[f"{cur}_z"].eq(add_sub(z, Mux(act, theta, 0), pos & act))]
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
        with m.Switch(post_class(r[f"{prev}_mode"], vec)):
            for fn in by_post_class():
                sh = p.op_shift[fn.post_class]
                with m.Case(fn.post_class):
                    m.d.comb += ovx.eq(hw_saturate(hw_round_shift(x, sh), MW)[1])
                    if fn.ori == Ori.ROTATION:       # vectoring's y is 0
                        v, f = hw_saturate(hw_round_shift(y, sh), MW)
                        m.d.comb += [vy.eq(v), ovy.eq(f)]
        # round_shift(x, e) = ((2x >> e) + 1) >> 1, for e = 0 too
        vx = Signal(signed(p.xy_width + 1), name="op_vx")
        m.d.comb += vx.eq((((x << 1) >> r[f"{prev}_e"]) + 1) >> 1)
        with m.If(self.ce):
            m.d.sync += [r["op_x"].eq(Mux(ovx, Mux(is_neg(x), lo, hi), vx)), r["op_y"].eq(vy),
                         r["op_z"].eq(z), r["op_err"].eq(r[f"{prev}_err"] | ovx | ovy)]
            self._advance(m, r, prev, "op")

    def _rank_mul(self, m, r):
        """Post-Normalize, rank "mul": multiply by 1/gain (the class's M-bit constant)."""
        p = self.plan
        coef = Signal(signed(p.mult_width), name="mul_coef")
        with m.Switch(post_class(r["op_mode"], r["op_ori"])):
            for cls, const in enumerate(p.const):
                with m.Case(cls):
                    m.d.comb += coef.eq(const)
        with m.If(self.ce):
            m.d.sync += [r["mul_x"].eq(r["op_x"] * coef), r["mul_y"].eq(r["op_y"] * coef),
                         r["mul_z"].eq(r["op_z"]), r["mul_err"].eq(r["op_err"])]
            self._advance(m, r, "op", "mul")

    def _rank_out(self, m, r):
        """Post-Normalize, output rank: round by the class's fixed shift, saturate, err."""
        p, W = self.plan, self.cfg.width
        vec = r["mul_ori"]
        cls = post_class(r["mul_mode"], vec)
        # round_shift(v, t) = ((v >> (t - 1)) + 1) >> 1: the class's shift selected first,
        # so there is one rounding adder per output
        t_min = min(p.out_shift)
        wx = Signal(signed(2 * p.mult_width - t_min + 2), name="out_wx")
        wy = Signal(signed(2 * p.mult_width - t_min + 2), name="out_wy")
        with m.Switch(cls):
            for k, t in enumerate(p.out_shift):
                with m.Case(k):
                    m.d.comb += wx.eq(r["mul_x"] >> (t - 1))
        # y is 0 in vectoring: only the rotation classes' shifts
        t_hyp, t_circ = (p.out_shift[f.post_class] for f in (Function.HYP_ROT, Function.CIRC_ROT))
        m.d.comb += wy.eq(Mux(r["mul_mode"], r["mul_y"] >> (t_hyp - 1), r["mul_y"] >> (t_circ - 1)))
        xv, fx = hw_saturate((wx + 1) >> 1, W)
        yv, fy = hw_saturate((wy + 1) >> 1, W)
        zv, fz = hw_saturate(hw_round_shift(r["mul_z"], p.z_shift), W)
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
        The ranks are the methods of :class:`ikcordic.cores.cordic_model.ModelRun`, one per
        rank of :meth:`elaborate`.
        """
        return run_model(self.plan, x, y, z, mode, ori)


def _blen(v: int) -> int:
    """The bit length a table index ``Cat(any, msb)`` stands for (0 if no bit is set)."""
    return (v >> 1) + 1 if v & 1 else 0
