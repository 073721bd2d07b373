"""Fast tests of the arithmetic core: model vs real arithmetic, saturation, and amaranth.sim."""

from types import SimpleNamespace

import numpy as np
import pytest
from amaranth.hdl import Fragment
from amaranth.sim import Simulator

from ikcordic.cores.arith import Arith, Op, arith_reference
from ikcordic.cores.fixed import CoreConfig, Fixed

from pipecheck import advance, as_signed, compare_depths

CONFIGS = [CoreConfig(), CoreConfig(fmt=Fixed(18, 14)), CoreConfig(fmt=Fixed(8, 4))]


def _vectors(fmt: Fixed, n: int, seed: int):
    """Random codes plus every pairing of the edge codes, for every op."""
    rng = np.random.default_rng(seed)
    edges = np.array([fmt.min_code, fmt.min_code + 1, -1, 0, 1, fmt.max_code - 1, fmt.max_code,
                      1 << fmt.frac, -(1 << fmt.frac)], dtype=np.int64)
    ea, eb, ec = (g.ravel() for g in np.meshgrid(edges, edges, edges))
    ra, rb, rc = (rng.integers(fmt.min_code, fmt.max_code + 1, n) for _ in range(3))
    a, b, c = np.concatenate([ea, ra]), np.concatenate([eb, rb]), np.concatenate([ec, rc])
    ops = np.array([o.value for o in Op])
    op = np.repeat(ops, len(a))
    return op, np.tile(a, len(ops)), np.tile(b, len(ops)), np.tile(c, len(ops))


@pytest.mark.parametrize("cfg", CONFIGS, ids=lambda c: c.fmt.name)
def test_model_is_the_rounded_real_result(cfg):
    """Stated tolerance: every result is within 1/2 LSB of the real one, or saturated with err.

    Put differently, the model is the real result rounded once (half up) and saturated, which
    ``Fixed.to_code`` computes independently from the float reference.
    """
    fmt = cfg.fmt
    op, a, b, c = _vectors(fmt, 20000, seed=1)
    # ASUB and ADIST wrap by twice the code of pi, not by 2 pi (which no format holds
    # exactly): they have their own test in codes.
    keep = ~np.isin(op, [Op.ASUB.value, Op.ADIST.value])
    op, a, b, c = op[keep], a[keep], b[keep], c[keep]
    res = Arith(cfg).model(op, a, b, c)
    ref = arith_reference(op, fmt.to_float(a), fmt.to_float(b), fmt.to_float(c))
    over = fmt.overflows(ref)
    np.testing.assert_array_equal(res.err.astype(bool), over)
    np.testing.assert_array_equal(res.r, fmt.to_code(ref))
    in_range = ~over
    assert np.max(np.abs(fmt.to_float(res.r[in_range]) - ref[in_range])) <= fmt.lsb / 2
    # Add, sub and negate are exact when they do not saturate.
    exact = in_range & np.isin(op, [Op.ADD.value, Op.SUB.value, Op.NEG.value])
    np.testing.assert_array_equal(fmt.to_float(res.r[exact]), ref[exact])


def test_saturation_cases():
    cfg = CoreConfig()
    fmt = cfg.fmt
    arith = Arith(cfg)
    lo, hi = fmt.min_code, fmt.max_code
    one = 1 << fmt.frac
    cases = [  # (op, a, b, c, expected code, expected err)
        (Op.NEG, lo, 0, 0, hi, 1),          # -(-8) does not exist in Q3.12
        (Op.NEG, hi, 0, 0, -hi, 0),
        (Op.ADD, hi, 1, 0, hi, 1),
        (Op.SUB, lo, 1, 0, lo, 1),
        (Op.ADD, hi, lo, 0, -1, 0),
        (Op.MUL, lo, lo, 0, hi, 1),         # (-8)^2 = 64
        (Op.MUL, lo, one, 0, lo, 0),        # -8 * 1 is exact
        (Op.MUL, 1, 1, 0, 0, 0),            # 2^-24 rounds to 0
        (Op.MUL, 1 << 6, 1 << 5, 0, 1, 0),  # exactly half an LSB rounds up
        (Op.MUL, -(1 << 6), 1 << 5, 0, 0, 0),  # -1/2 LSB rounds up to 0
        (Op.MAC, 2 * one, 2 * one, hi, hi, 1),
        (Op.MAC, 2 * one, 2 * one, -4 * one, 0, 0),  # 4 - 4: no intermediate overflow
        (Op.MAC, 1 << 6, 1 << 5, 0, 1, 0),
        (Op.CNEG, 5, 0, 0, 5, 0),           # c = 0 counts as non-negative
        (Op.CNEG, 5, 0, -1, -5, 0),
        (Op.CNEG, lo, 0, -1, hi, 1),        # -(-8) saturates
        (Op.SEL, 5, 7, 0, 5, 0),
        (Op.SEL, 5, 7, -1, 7, 0),
        (Op.ASUB, 0, 0, 0, 0, 0),
    ]
    op, a, b, c, want, werr = (np.array([int(getattr(x, "value", x)) for x in col])
                               for col in zip(*cases))
    res = arith.model(op, a, b, c)
    np.testing.assert_array_equal(res.r, want)
    np.testing.assert_array_equal(res.err, werr)
    # Codes outside Op: result 0 with err, never a silent value.
    bad = arith.model(np.array([9, 12, 15]), np.array([1, 2, 3]), 1, 1)
    np.testing.assert_array_equal(bad.r, 0)
    np.testing.assert_array_equal(bad.err, 1)


def test_latency_and_stage_registers_agree_with_model():
    arith = Arith(CoreConfig())
    regs = arith.stage_registers()
    assert len(regs) == arith.latency == 4
    assert regs[-1] == ["r_out", "rdy", "err"]  # the last rank is the output ports
    names = [n for depth in regs for n in depth]
    assert len(names) == len(set(names))
    res = arith.model(np.array([0]), np.array([1]), np.array([2]), np.array([3]))
    assert set(res.stages) == set(names)


def test_wide_formats_are_refused():
    with pytest.raises(ValueError, match="width"):
        Arith(CoreConfig(fmt=Fixed(31, 12)))


def test_amaranth_sim_bit_exact_small_config():
    """8-bit core in amaranth.sim against model(): random ops, ce stalls, gaps, one sclr."""
    cfg = CoreConfig(fmt=Fixed(8, 4))
    fmt = cfg.fmt
    dut = Arith(cfg)
    rng = np.random.default_rng(7)
    n = 600
    op = rng.integers(0, 11, n)  # includes the undefined codes 9, 10
    a, b, c = (rng.integers(fmt.min_code, fmt.max_code + 1, n) for _ in range(3))
    want = dut.model(op, a, b, c)
    cycles = 4 * n
    ce = rng.random(cycles) < 0.8
    nd = rng.random(cycles) < 0.7
    sclr_at = {cycles // 3, 2 * cycles // 3}  # one with ce high, one with ce low
    ce[cycles // 3], ce[2 * cycles // 3] = True, False
    got, expected = [], []

    async def tb(ctx):
        i = 0
        shadow = [None] * dut.latency  # sample index per depth; the last depth is the output
        for t in range(cycles):
            offer = bool(nd[t]) and i < n
            sclr = t in sclr_at
            ctx.set(dut.ce, int(ce[t]))
            ctx.set(dut.sclr, int(sclr))
            ctx.set(dut.nd, int(offer))
            if offer:
                ctx.set(dut.op.as_value(), int(op[i]))
                ctx.set(dut.a_in, int(a[i]))
                ctx.set(dut.b_in, int(b[i]))
                ctx.set(dut.c_in, int(c[i]))
            await ctx.tick()
            shadow = advance(shadow, ce=ce[t], sample=i if offer else None, sclr=sclr)
            if offer and ce[t]:
                i += 1
            out = shadow[-1]
            assert ctx.get(dut.rdy) == (out is not None), t
            if out is None:
                assert ctx.get(dut.err) == 0, t
            elif ce[t] and not sclr:  # the sample has just reached the output
                got.append((ctx.get(dut.r_out), ctx.get(dut.err)))
                expected.append((int(want.r[out]), int(want.err[out])))

    sim = Simulator(dut)
    sim.add_clock(1e-6)
    sim.add_testbench(tb)
    sim.run()
    assert len(got) > n // 3
    assert got == expected


def test_asub_wraps_angle_differences_into_the_half_open_interval():
    cfg = CoreConfig()
    fmt, arith = cfg.fmt, Arith(cfg)
    P = int(fmt.to_code(np.pi))
    rng = np.random.default_rng(3)
    a = rng.integers(-P + 1, P + 1, 5000)
    b = rng.integers(-P + 1, P + 1, 5000)
    a[:4], b[:4] = [P, -P + 1, P, 0], [-P + 1, P, P, P]
    res = arith.model(np.full(a.size, Op.ASUB.value), a, b, 0)
    assert not res.err.any()
    assert ((res.r > -P) & (res.r <= P)).all()
    assert (((res.r - (a - b)) % (2 * P)) == 0).all()     # a - b modulo the 2 pi code
    # Inputs outside (-pi, pi] that one wrap cannot fix are an error, not a silent value.
    res = arith.model(np.array([Op.ASUB.value] * 2), np.array([fmt.max_code, 0]),
                      np.array([fmt.min_code, 0]), 0)
    assert res.err.tolist() == [1, 0] and res.r[0] == 0


def test_adist_is_the_magnitude_of_asub():
    cfg = CoreConfig()
    fmt, arith = cfg.fmt, Arith(cfg)
    P = int(fmt.to_code(np.pi))
    rng = np.random.default_rng(4)
    a = rng.integers(-P + 1, P + 1, 5000)
    b = rng.integers(-P + 1, P + 1, 5000)
    a[:5], b[:5] = [P, -P + 1, P, 0, 0], [-P + 1, P, P, P, -P + 1]
    asub = arith.model(np.full(a.size, Op.ASUB.value), a, b, 0)
    adist = arith.model(np.full(a.size, Op.ADIST.value), a, b, 0)
    assert not adist.err.any()
    np.testing.assert_array_equal(adist.r, np.abs(asub.r))
    # the distance in radians, computed here without the core's wrap
    d = np.abs(fmt.to_float(a) - fmt.to_float(b))
    want = np.minimum(d, 2 * P * fmt.lsb - d)
    assert np.max(np.abs(fmt.to_float(adist.r) - want)) < 1e-12
    res = arith.model(np.array([Op.ADIST.value]), np.array([fmt.max_code]),
                      np.array([fmt.min_code]), 0)
    assert res.err.tolist() == [1] and res.r[0] == 0


# ------------------------------------------------------------------ RTL vs model, cycle by cycle
#
# The shadow-pipeline check of tests/cores/test_cordic.py, for the arithmetic core: the testbench
# keeps, per pipeline depth, the index of the sample that depth holds (or None), shifting it
# on every enabled edge and emptying it on sclr, and after every edge compares EVERY register
# of every occupied depth with ``model().stages``. An empty depth must have its valid bit low
# (an empty output rank: rdy and err low).

DEFAULT = CoreConfig()                                               # 16-bit Q3.12
WIDE = CoreConfig(fmt=Fixed(18, 14), iterations=20, guard_bits=5)    # the 18-bit build
SMALL = CoreConfig(fmt=Fixed(8, 4))


def _elaborated_registers(dut: Arith):
    """Elaborate ``dut`` once; return the fragment (to simulate) and its registers by name.

    Arith keeps its stage registers local to ``elaborate``, so this test-only accessor finds
    them as the signals the fragment assigns in the sync domain (``_lhs_signals`` is
    Amaranth-internal). Simulating this same fragment makes them the Signals the simulator runs.
    """
    frag = Fragment.get(dut, None)
    regs = {}
    for stmt in frag.statements["sync"]:
        for sig in stmt._lhs_signals():
            assert regs.setdefault(sig.name, sig) is sig, f"two registers named {sig.name}"
    return frag, regs


def _sim_stimulus(fmt: Fixed, n: int, rng):
    """``n`` samples: every op with random full-range codes, plus the corner codes.

    8 * 7 * 7 of them pair every corner code (min, max, 0, +-1, +-pi) as a with every one as
    b, for every op (c: a random corner). The rest are random over the full range, with corner
    codes sprinkled in, some operands shrunk (so MUL/MAC also give unsaturated, rounded
    results), ASUB operands mostly in (-pi, pi], and a few undefined op codes (9..15). The
    order is shuffled, so corners meet stalls and gaps too.
    """
    P = int(fmt.to_code(np.pi))
    corners = np.array([fmt.min_code, fmt.max_code, 0, 1, -1, P, -P], dtype=np.int64)
    ops = np.array([o.value for o in Op], dtype=np.int64)
    go, ga, gb = (g.ravel() for g in np.meshgrid(ops, corners, corners, indexing="ij"))
    gc = rng.choice(corners, go.size)
    m = n - go.size
    assert m > 0, n
    op = rng.choice(ops, m)
    op = np.where(rng.random(m) < 0.03, rng.integers(9, 16, m), op)
    a, b, c = (rng.integers(fmt.min_code, fmt.max_code + 1, m) for _ in range(3))
    small = rng.random(m) < 0.3
    a = np.where(small, a >> rng.integers(1, fmt.int_bits + 2, m), a)
    b = np.where(small, b >> rng.integers(1, fmt.int_bits + 2, m), b)
    asub = np.isin(op, [Op.ASUB.value, Op.ADIST.value]) & (rng.random(m) < 0.6)
    a = np.where(asub, rng.integers(-P + 1, P + 1, m), a)
    b = np.where(asub, rng.integers(-P + 1, P + 1, m), b)
    for v in (a, b, c):
        hit = rng.random(m) < 0.1
        v[hit] = rng.choice(corners, hit.sum())
    op, a, b, c = (np.concatenate(p) for p in ((go, op), (ga, a), (gb, b), (gc, c)))
    order = rng.permutation(n)
    return op[order], a[order], b[order], c[order]


def _simulate(cfg, *, n, seed, ce_prob=1.0, nd_prob=1.0, sclr_at=None, check_all_zero=(),
              tamper=None, inject=None):
    """Drive ``n`` samples through Arith(cfg) in amaranth.sim; after every edge compare every
    register of every occupied depth with model(). Returns a namespace: ``delivered`` (sample
    indices, in the order they reached the output), ``dropped`` (by sclr), ``op`` (the op
    codes driven), ``want`` (model result), ``outputs`` ((r_out, err) per delivered sample),
    ``problems`` (the checker's findings; empty means bit-exact), ``compared`` ((sample,
    register) pairs compared) and ``registers`` (every stage register name).

    ``sclr_at``: {cycle: sclr there, with ce forced to this value (None: random)}. ``tamper(want)`` may edit
    the expected values; ``inject = (name, bit, ops)`` flips ``bit`` of register ``name`` in
    the simulated hardware (after an edge, before the check), the first time the depth of
    ``name`` holds a sample whose op is in ``ops``; both exist to prove the checker fails.
    """
    sclr_at = sclr_at or {}
    rng = np.random.default_rng(seed)
    dut = Arith(cfg)
    op, a, b, c = _sim_stimulus(cfg.fmt, n, rng)
    want = dut.model(op, a, b, c)
    if tamper is not None:
        tamper(want)
    L = dut.latency
    names = dut.stage_registers()
    shapes = dut.stage_register_shapes()
    frag, regs = _elaborated_registers(dut)
    valid = [f"s{d}_valid" for d in range(L - 1)]
    # Every register of the design is a stage register or a valid bit: nothing unchecked.
    assert set(regs) == {nm for depth in names for nm in depth} | set(valid)
    depth_of = {nm: d for d, depth in enumerate(names) for nm in depth}
    delivered, dropped, outputs, problems = [], [], [], []
    compared = set()   # (sample, register name) pairs compared at least once

    def raw(v, name):
        return as_signed(v, *shapes[name])

    async def tb(ctx):
        slots = [None] * L
        i = cycle = 0
        injected = inject is None
        while i < n or any(s is not None for s in slots):
            ce = int(rng.random() < ce_prob)
            nd = int(i < n and rng.random() < nd_prob)
            sclr = int(cycle in sclr_at)
            if sclr and sclr_at[cycle] is not None:
                ce = int(sclr_at[cycle])
            ctx.set(dut.ce, ce)
            ctx.set(dut.nd, nd)
            ctx.set(dut.sclr, sclr)
            if nd:
                ctx.set(dut.op.as_value(), int(op[i]))
                ctx.set(dut.a_in, int(a[i]))
                ctx.set(dut.b_in, int(b[i]))
                ctx.set(dut.c_in, int(c[i]))
            else:  # garbage on the data pins while nd is low must not matter
                ctx.set(dut.op.as_value(), int(rng.integers(0, 16)))
                ctx.set(dut.a_in, int(rng.integers(cfg.fmt.min_code, cfg.fmt.max_code + 1)))
                ctx.set(dut.c_in, int(rng.integers(cfg.fmt.min_code, cfg.fmt.max_code + 1)))
            await ctx.tick()
            if sclr:  # clears whether or not ce is high; a sample offered now is dropped too
                # (the output rank's sample was delivered when it got there)
                dropped.extend(s for s in slots[:-1] if s is not None)
                if ce and nd:
                    dropped.append(i)
            slots = advance(slots, ce=ce, sample=i if nd else None, sclr=sclr)
            if ce and nd:
                i += 1
            cycle += 1
            if not injected:
                nm, bit, on_ops = inject
                s = slots[depth_of[nm]]
                if s is not None and int(op[s]) in on_ops:
                    ctx.set(regs[nm], ctx.get(regs[nm]) ^ (1 << bit))
                    injected = True
            if cycle in check_all_zero:
                nonzero = [nm for nm, sig in regs.items() if ctx.get(sig) != 0]
                if nonzero:
                    problems.append(f"cycle {cycle}: not cleared: {nonzero}")
            rdy, err = ctx.get(dut.rdy), ctx.get(dut.err)
            if rdy != (slots[-1] is not None):
                problems.append(f"cycle {cycle}: rdy={rdy}, want sample {slots[-1]}")
            if err and not rdy:
                problems.append(f"cycle {cycle}: err without rdy")
            if ce and not sclr and slots[-1] is not None:  # just reached the output
                delivered.append(slots[-1])
                outputs.append((raw(ctx.get(dut.r_out), "r_out"), err))
            problems.extend(compare_depths(
                ctx, regs, names, shapes, want.stages, slots, cycle, compared=compared,
                valid_of=lambda d: regs[valid[d]] if d < L - 1 else None,
                describe=lambda s: f"sample {s} (op {op[s]})"))
            if len(problems) > 10 or cycle > 20 * (n + L):
                break
        if not injected:
            problems.append("injection never happened")

    sim = Simulator(frag)
    sim.add_clock(1e-6)
    sim.add_testbench(tb)
    sim.run()
    return SimpleNamespace(delivered=delivered, dropped=dropped, op=op, want=want,
                           outputs=outputs, problems=problems, compared=compared,
                           registers=[nm for depth in names for nm in depth])


@pytest.mark.parametrize("cfg,n", [(DEFAULT, 2000), (WIDE, 2000), (SMALL, 800)],
                         ids=["16bit", "18bit", "8bit"])
def test_rtl_every_stage_register_matches_model(cfg, n):
    """Every stage register, every cycle, with random nd gaps and ce stalls, and two sclr
    (one with ce high, one with ce low), each followed by an all-zero check of every register."""
    s1, s2 = n // 3, 2 * n // 3
    run = _simulate(cfg, n=n, seed=11, ce_prob=0.8, nd_prob=0.7,
                    sclr_at={s1: True, s2: False}, check_all_zero=(s1 + 1, s2 + 1))
    assert not run.problems, "\n".join(run.problems[:10])
    # Every sample came out exactly once, in order, except the ones the two clears dropped.
    assert run.delivered == sorted(run.delivered)
    assert sorted(run.delivered + run.dropped) == list(range(n))
    assert 0 < len(run.dropped) <= 2 * (Arith(cfg).latency + 1)
    # Each delivered sample had every one of its stage registers compared.
    assert {(s, nm) for s in run.delivered for nm in run.registers} <= run.compared
    # The outputs are the model's (already part of the r_out/err stage check above).
    want = run.want
    assert run.outputs == [(int(want.r[s]), int(want.err[s])) for s in run.delivered]
    # The stimulus really reached every op, an undefined op, and both err outcomes.
    seen = run.op[run.delivered]
    assert set(seen.tolist()) >= {o.value for o in Op} and (seen >= 8).any()
    err = want.err[run.delivered]
    assert err.any() and not err.all()


def test_rtl_back_to_back_delivers_one_per_clock():
    run = _simulate(DEFAULT, n=700, seed=12)
    assert not run.problems, "\n".join(run.problems[:10])
    assert run.delivered == list(range(700)) and not run.dropped


# ------------------------------------------------------------------ the checker can fail

def test_checker_catches_a_flipped_bit_in_the_expected_stage_values():
    """One bit of one mid-pipeline register of one sample flipped in model()'s stages: the
    check reports that register, sample and depth, and nothing else."""
    def tamper(want):
        want.stages["s1_q"][123] ^= 1 << 2

    run = _simulate(DEFAULT, n=700, seed=13, ce_prob=0.8, nd_prob=0.7, tamper=tamper)
    # (reported once per cycle the sample sits at depth 1: more than once across a ce stall)
    assert run.problems and all("sample 123 " in p and "depth 1 s1_q=" in p
                                for p in run.problems), run.problems


# Registers a flip in which cannot reach the outputs of an ADD (s0_c and s1_p are not used
# by it), and ones it can.
@pytest.mark.parametrize("reg,bit,silent", [("s0_c", 0, True), ("s1_p", 3, True),
                                            ("s1_q", 1, False), ("s2_sum", 13, False),
                                            ("r_out", 0, False)])
def test_checker_catches_a_bit_flipped_in_a_hardware_stage_register(reg, bit, silent):
    """Fault injection: one bit of one register flipped in the running simulation, while it
    holds an ADD sample. The cycle-by-cycle check names that register; for s0_c and s1_p the
    outputs stay right, so an output-only check would have missed it."""
    run = _simulate(DEFAULT, n=700, seed=14, ce_prob=0.8, nd_prob=0.7,
                    inject=(reg, bit, {Op.ADD.value}))
    assert run.problems, "the flipped bit went unnoticed"
    assert f" {reg}=" in run.problems[0], run.problems
    if silent:  # nothing downstream noticed: only the flipped register, of one sample
        first = run.problems[0].split(" depth")[0].split(": ", 1)[1]   # "sample S (op 0)"
        assert all(f"{first} depth" in p and f" {reg}=" in p for p in run.problems), run.problems
        want = run.want
        assert run.outputs == [(int(want.r[s]), int(want.err[s])) for s in run.delivered]
