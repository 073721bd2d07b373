"""cocotb tests of the CORDIC core (run through sim/test_cordic.py, not directly)."""

import math

import cocotb
import numpy as np

from ikcordic.cores.cordic import Cordic, Function, hyperbolic_indices

import harness
from tb_lib import CoreSpec, back_to_back, run_stream, scoreboard_catches_wrong_model

# (mode, ori) of the four functions, named as in docs/cordic.md.
FUNCTIONS = {f.title: (int(f.mode), int(f.ori)) for f in Function}


def _spec(cfg) -> CoreSpec:
    return CoreSpec(
        core=Cordic(cfg),
        inputs={"x_in": "x", "y_in": "y", "z_in": "z", "mode": "mode", "ori": "ori"},
        outputs={"x_out": "x", "y_out": "y", "z_out": "z", "err": "err"},
        model_args=["x", "y", "z", "mode", "ori"],
    )


def _domain_vectors(cfg, rng, mode, ori, n):
    """``n`` vectors of one function, mostly inside its documented domain (docs/cordic.md),
    some at and beyond its edges."""
    fmt = cfg.fmt
    # hyperbolic rotation: |z| <= sum of atanh(2^-i) over the iteration schedule
    hyp_theta_max = sum(math.atanh(2.0 ** -i) for i in hyperbolic_indices(cfg) if i > 0)
    lo, hi = fmt.min_code, fmt.max_code
    code = fmt.to_code

    def uni(a, b, size):
        return rng.uniform(a, b, size)

    k = rng.integers(4, size=n)  # families within a function (k == 0: the plain one)
    full = [rng.integers(lo, hi + 1, n) for _ in range(3)]
    if ori == 0:  # rotation: any (x, y); z in the documented range, and its edges
        zmax = math.pi if mode == 0 else hyp_theta_max
        r = np.where(k == 1, uni(0, 0.05, n), uni(0, fmt.max_value / 1.7, n))
        phi = uni(-math.pi, math.pi, n)
        x, y = code(r * np.cos(phi)), code(r * np.sin(phi))
        z = code(uni(-zmax, zmax, n))
        edge_z = code(np.where(rng.random(n) < 0.5, -zmax, zmax)) + rng.integers(-2, 3, n)
        z = np.where(k == 2, edge_z, z)
    elif mode == 0:  # circular vectoring: any (x, y) in every quadrant, z anywhere
        r = np.where(k == 1, uni(0, 0.01, n), uni(0, fmt.max_value / 1.5, n))
        phi = uni(-math.pi, math.pi, n)
        # atan2's branch cut: y = 0 with x < 0, and the axes
        phi = np.where(k == 2, rng.choice([-math.pi, -math.pi / 2, 0, math.pi / 2, math.pi], n),
                       phi)
        x, y = code(r * np.cos(phi)), code(r * np.sin(phi))
        z = code(uni(-1, 1, n))
    else:  # hyperbolic vectoring: x > 0, |y| < x, with |y/x| pushed towards 1 (the paper: 0.998)
        x = code(uni(0.01, fmt.max_value, n))
        t = np.where(k == 1, 1 - 10 ** uni(-4, -1, n), uni(0, 1, n))
        t = np.where(rng.random(n) < 0.5, -t, t)
        y = np.clip(np.round(x * t), -x + 1, x - 1).astype(np.int64)
        bad = rng.random(n) < 0.05  # |y| >= x or x <= 0: must give err
        y = np.where(bad & (k == 2), x, y)
        x = np.where(bad & (k == 3), -x, x)
        z = code(uni(-1, 1, n))
    # one in eight anywhere in the code space: out-of-domain err and saturation in every mode
    wild = rng.random(n) < 0.125
    x, y, z = (np.where(wild, f, v) for f, v in zip(full, (x, y, z)))
    return x, y, z


def stimulus(cfg, per_function: int, seed: int) -> dict[str, np.ndarray]:
    """``per_function`` vectors of each function plus the min/max/zero code pairings of all
    four, interleaved sample by sample."""
    fmt = cfg.fmt
    rng = np.random.default_rng(seed)
    edges = np.array([fmt.min_code, fmt.min_code + 1, -1, 0, 1, fmt.max_code - 1,
                      fmt.max_code], dtype=np.int64)
    ex, ey, ez = (g.ravel() for g in np.meshgrid(edges, edges, edges))
    cols = {k: [] for k in ("x", "y", "z", "mode", "ori")}
    for mode, ori in FUNCTIONS.values():
        for xs, ys, zs in ((ex, ey, ez), _domain_vectors(cfg, rng, mode, ori, per_function)):
            cols["x"].append(xs), cols["y"].append(ys), cols["z"].append(zs)
            cols["mode"].append(np.full(len(xs), mode))
            cols["ori"].append(np.full(len(xs), ori))
    order = rng.permutation(sum(len(v) for v in cols["x"]))
    return {k: np.clip(np.concatenate(v), fmt.min_code, fmt.max_code)[order]
            for k, v in cols.items()}


@cocotb.test()
async def cordic_stream(dut):
    """All four functions interleaved, random ce stalls, nd gaps, sclr mid-stream."""
    cfg = harness.config_from_env()
    per = harness.vectors_from_env(2000)
    seed = harness.seed_from_env()
    stim = stimulus(cfg, per, seed)
    spec = _spec(cfg)
    stats = await run_stream(dut, spec, stim, seed=seed)
    idx = np.asarray(stats.delivered_index)
    err = spec.run_model(stim).err.astype(bool)
    for name, (mode, ori) in FUNCTIONS.items():
        sel = (stim["mode"][idx] == mode) & (stim["ori"][idx] == ori)
        n, n_err = int(sel.sum()), int(err[idx][sel].sum())
        dut._log.info("%s: %d vectors checked (%d with err)", name, n, n_err)
        assert n >= per * 0.98, f"only {n} {name} vectors got through"


@cocotb.test()
async def cordic_back_to_back(dut):
    """No stalls and no gaps: a new sample on every clock, all functions interleaved."""
    cfg = harness.config_from_env()
    await back_to_back(dut, _spec(cfg), stimulus(cfg, 100, harness.seed_from_env() + 1))


@cocotb.test()
async def cordic_scoreboard_catches_wrong_model(dut):
    """A deliberately wrong model value (one output bit, one mid-pipe register bit) must fail."""
    cfg = harness.config_from_env()
    await scoreboard_catches_wrong_model(dut, _spec(cfg), stimulus(cfg, 10, 3), "y_out")
