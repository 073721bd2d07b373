"""cocotb tests of the arithmetic core (run through sim/test_arith.py, not directly)."""

import cocotb
import numpy as np

from ikcordic.cores.arith import Arith, Op

import harness
from tb_lib import CoreSpec, back_to_back, run_stream, scoreboard_catches_wrong_model

UNDEFINED_OPS = (9, 12, 15)


def _spec(cfg) -> CoreSpec:
    return CoreSpec(
        core=Arith(cfg),
        inputs={"op": "op", "a_in": "a", "b_in": "b", "c_in": "c"},
        outputs={"r_out": "r", "err": "err"},
        model_args=["op", "a", "b", "c"],
    )


def stimulus(cfg, per_op: int, seed: int) -> dict[str, np.ndarray]:
    """``per_op`` random vectors of every op plus every pairing of the edge codes, interleaved.

    Random operands are drawn from three distributions: uniform codes (saturate often in
    MUL), small magnitudes (rounding of products) and near-limit values (add/sub overflow).
    """
    fmt = cfg.fmt
    rng = np.random.default_rng(seed)
    lo, hi, one = fmt.min_code, fmt.max_code, 1 << fmt.frac
    edges = np.array([lo, lo + 1, -one, -1, 0, 1, one, hi - 1, hi], dtype=np.int64)
    ea, eb, ec = (g.ravel() for g in np.meshgrid(edges, edges, edges))
    ops = [o.value for o in Op]
    cols = {k: [] for k in "opabc"}
    for code in ops:
        cols["o"].append(np.full(ea.size, code))
        cols["a"].append(ea), cols["b"].append(eb), cols["c"].append(ec)

    def operands(n):
        kind = rng.integers(3, size=n)
        uniform = rng.integers(lo, hi + 1, size=n)
        small = rng.integers(-2 * one, 2 * one + 1, size=n)
        near = np.where(rng.random(n) < 0.5, hi, lo) - np.sign(uniform) * rng.integers(0, 64, n)
        return np.clip(np.choose(kind, [uniform, small, near]), lo, hi)

    for code in ops:
        cols["o"].append(np.full(per_op, code))
        for k in "abc":
            cols[k].append(operands(per_op))
    cols["o"].append(np.repeat(UNDEFINED_OPS, 10))
    for k in "abc":
        cols[k].append(rng.integers(lo, hi + 1, size=10 * len(UNDEFINED_OPS)))
    order = rng.permutation(sum(len(x) for x in cols["o"]))
    op, a, b, c = (np.concatenate(cols[k])[order] for k in "oabc")
    return {"op": op, "a": a, "b": b, "c": c}


@cocotb.test()
async def arith_stream(dut):
    """Every op interleaved, random ce stalls, nd gaps, sclr mid-stream; all stages checked."""
    cfg = harness.config_from_env()
    per_op = harness.vectors_from_env(2000)
    stim = stimulus(cfg, per_op, harness.seed_from_env())
    stats = await run_stream(dut, _spec(cfg), stim, seed=harness.seed_from_env())
    delivered = stim["op"][stats.delivered_index]
    for o in Op:
        n = int(np.sum(delivered == o.value))
        dut._log.info("%s: %d vectors checked at the output", o.name, n)
        assert n >= per_op * 0.98, f"only {n} {o.name} vectors got through"


@cocotb.test()
async def arith_back_to_back(dut):
    """No stalls and no gaps: a new sample on every clock, all ops interleaved."""
    cfg = harness.config_from_env()
    await back_to_back(dut, _spec(cfg), stimulus(cfg, 200, harness.seed_from_env() + 1))


@cocotb.test()
async def arith_scoreboard_catches_wrong_model(dut):
    """A deliberately wrong model value (one output bit, one mid-pipe register bit) must fail."""
    cfg = harness.config_from_env()
    await scoreboard_catches_wrong_model(dut, _spec(cfg), stimulus(cfg, 50, 3), "r_out")
