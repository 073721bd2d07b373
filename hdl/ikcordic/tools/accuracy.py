"""Accuracy of the cores and of the IK, measured against float references, in output LSB.

``python -m ikcordic.tools.accuracy`` measures the accuracy contract (``ikcordic.contract``) on
every row of :func:`contract_rows` (each width's documented configuration and the edges of
the accepted space: CORDIC error per mode, bit-exact IK against the float golden model) and
the guard-bit table, prints them, and exits 1 if a row breaks the contract. ``--write``
rewrites their sections in docs/cordic.md and README.md: the committed tables are the
regression reference of tests/test_contract.py. ``--json FILE`` writes everything as JSON.

Error of one sample = |output code * LSB - reference(input codes)| / LSB, over the outputs
that carry a result (x, y for rotation; x, z for vectoring). The reference is evaluated on
the exact input codes, so input quantisation is not counted. The domain of each mode is the
documented one (docs/cordic.md) restricted to inputs whose exact result is representable
(otherwise the output saturates and ``err`` says so).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

from ikcordic.contract import (
    CORDIC_BOUND,
    IK_BOUND,
    REGULAR,
    SPACE,
    accepted,
    default_config,
    max_iterations,
)
from ikcordic.cores.cordic import Cordic, Function, cordic_reference
from ikcordic.cores.fixed import CoreConfig, Fixed
from ikcordic.emit.docsections import write_sections
from ikcordic.model.fk import fk
from ikcordic.model.float_ik import ik as float_ik
from ikcordic.model.float_ik import branch_distances, ik_branches, wrap_angle
from ikcordic.robot import N_JOINTS, Robot

__all__ = ["MODES", "domain_samples", "measure", "measure_ik", "regular_joints", "near_one",
           "table", "contract_rows", "contract_table", "violations", "main"]

MODES = {f.label: (int(f.mode), int(f.ori)) for f in Function}


def domain_samples(cfg: CoreConfig, mode: str, n: int, rng: np.random.Generator):
    """``n`` input codes ``(x, y, z)`` spread over ``mode``'s documented domain, starting
    with its corners (full-scale codes, tiny vectors, |y| = x - 1)."""
    c, f = Cordic(cfg), cfg.fmt
    FS, lsb, p = f.max_value, f.lsb, c.plan
    ang = rng.uniform(-math.pi, math.pi, n)
    if mode == "circ-rot":
        r = FS * np.sqrt(rng.uniform(0, 1, n))
        x, y = f.to_code(r * np.cos(ang)), f.to_code(r * np.sin(ang))
        z = rng.integers(-p.pi_code, p.pi_code + 1, n)
        corners = [(f.max_code, 0, p.pi_code), (0, f.min_code + 1, -p.pi_code), (1, 1, 5)]
    elif mode == "circ-vec":
        r = 2.0 ** rng.uniform(math.log2(lsb), math.log2(FS), n)
        x, y = f.to_code(r * np.cos(ang)), f.to_code(r * np.sin(ang))
        z = f.to_code(rng.uniform(-FS / 2, FS / 2, n))     # z + atan2 must fit: see fits
        corners = [(1, 0, 0), (0, 1, 0), (-1, 0, 0), (-1, -1, 0), (f.min_code + 1, 0, 0),
                   (f.max_code, 1, 0), (-3, 1, 0)]
    elif mode == "hyp-vec":
        xv = f.to_code(2.0 ** rng.uniform(math.log2(2 * lsb), math.log2(FS), n))
        xv = np.maximum(xv, 2)
        y = np.clip(f.to_code(f.to_float(xv) * np.tanh(rng.uniform(-6, 6, n))), -xv + 1, xv - 1)
        x = xv
        z = f.to_code(rng.uniform(-1, 1, n))
        corners = [(f.max_code, f.max_code - 1, 0), (f.max_code, 1 - f.max_code, 0),
                   (2, 1, 0), (1, 0, 0), (f.max_code, 0, 0)]
    elif mode == "hyp-rot":
        x, y = rng.integers(f.min_code, f.max_code + 1, (2, n))
        scale = rng.uniform(0, 1, n) ** 2       # more small vectors: most of them fit
        x, y = (x * scale).astype(np.int64), (y * scale).astype(np.int64)
        z = rng.integers(-p.hyp_rot_zmax, p.hyp_rot_zmax + 1, n)
        corners = [(1 << f.frac, 0, p.hyp_rot_zmax), (1 << f.frac, 0, -p.hyp_rot_zmax),
                   (f.max_code // 4, f.min_code // 4, 0)]
    else:
        raise ValueError(f"unknown mode {mode!r}; one of {', '.join(MODES)}")
    cx, cy, cz = (np.array(v, dtype=np.int64) for v in zip(*corners))
    return (np.concatenate([cx, x])[:n], np.concatenate([cy, y])[:n],
            np.concatenate([cz, z])[:n])


def errors_lsb(cfg: CoreConfig, x, y, z, mode: int, ori: int):
    """Per-sample error (LSB) of the result-carrying outputs, the model result, and the mask
    of samples whose exact result is representable."""
    f = cfg.fmt
    res = Cordic(cfg).model(x, y, z, mode, ori)
    rx, ry, rz = cordic_reference(f.to_float(x), f.to_float(y), f.to_float(z), mode, ori)
    fits = np.ones(len(rx), dtype=bool)
    inner = np.ones(len(rx), dtype=bool)     # 2 LSB away from full scale: must not saturate
    for v in (rx, ry, rz):
        fits &= np.isfinite(v) & (v <= f.max_value) & (v >= f.min_value)
        inner &= np.isfinite(v) & (np.abs(v) <= f.max_value - 2 * f.lsb)
    outs = [(res.x, rx), (res.z, rz)] if ori else [(res.x, rx), (res.y, ry)]
    err = np.max([np.abs(f.to_float(o) - np.nan_to_num(r)) / f.lsb for o, r in outs], axis=0)
    return err, res, fits, inner


def measure(cfg: CoreConfig, n: int = 20000, seed: int = 1) -> dict[str, dict]:
    """Max/mean error (LSB) per mode over its domain, plus sanity counts."""
    rng = np.random.default_rng(seed)
    rows = {}
    for name, (mode, ori) in MODES.items():
        x, y, z = domain_samples(cfg, name, n, rng)
        err, res, fits, inner = errors_lsb(cfg, x, y, z, mode, ori)
        e = err[fits]
        rows[name] = {"max": float(e.max()), "mean": float(e.mean()), "samples": int(fits.sum()),
                      "err_in_domain": int(res.err[inner].sum()),
                      "overflow": int(res.overflow[fits].sum())}
    return rows


def near_one(cfg: CoreConfig, n: int = 4000, seed: int = 2) -> list[dict]:
    """Hyperbolic vectoring error of x = sqrt(x^2 - y^2) and z = atanh(y/x) in bands of |y/x|,
    at x = 1.8 +- 10 % (the paper arm's 2 l2 l3) and over all x."""
    rng = np.random.default_rng(seed)
    f = cfg.fmt
    rows = []
    for lo, hi in ((0.0, 0.9), (0.9, 0.99), (0.99, 0.998), (0.998, 0.9999), (0.9999, 1.0)):
        for label, xr in (("x~1.8", (1.62, 1.98)), ("any x", (0.25, f.max_value))):
            xv = f.to_code(rng.uniform(*xr, n))
            r = rng.uniform(lo, hi, n) * rng.choice([-1, 1], n)
            y = np.clip(f.to_code(f.to_float(xv) * r), -xv + 1, xv - 1)
            res = Cordic(cfg).model(xv, y, 0, 1, 1)
            rx, _, rz = cordic_reference(f.to_float(xv), f.to_float(y), 0.0, 1, 1)
            ex = np.abs(f.to_float(res.x) - rx) / f.lsb
            ez = np.abs(f.to_float(res.z) - rz) / f.lsb
            rows.append({"band": f"{lo}..{hi}", "x": label, "x_max": float(ex.max()),
                         "x_mean": float(ex.mean()), "z_max": float(ez.max()),
                         "z_mean": float(ez.mean()), "err": int(res.err.sum())})
    return rows


def regular_joints(robot: Robot, fmt: Fixed, rng: np.random.Generator, n: int) -> np.ndarray:
    """``n`` uniform joint vectors away from the singular bands of :data:`contract.REGULAR`."""
    reg, out = REGULAR, []
    min_c3 = reg.min_abs_c3_for(robot, fmt)
    while sum(len(o) for o in out) < n:
        q = rng.uniform(-np.pi, np.pi, (2 * n, N_JOINTS))
        br = ik_branches(robot, *fk(robot, q), q)
        radius = np.hypot(br.terms["pwx"][:, 0], br.terms["pwy"][:, 0])
        keep = ((np.abs(np.sin(q[:, 4])) >= reg.min_abs_s5)
                & (np.abs(np.cos(q[:, 2])) >= min_c3)
                & (radius >= reg.min_wrist_radius))
        out.append(q[keep])
    return np.concatenate(out)[:n]


def measure_ik(robot: Robot, cfg: CoreConfig, n: int = 2000, seed: int = 1) -> dict:
    """Bit-exact IK vs the float golden model on ``n`` regular poses, in LSB of the format:
    the forward kinematics of the fixed-point joints against the pose (tool point, each
    rotation entry) and each joint against the golden model's (which, with the true joints
    as current joints, picks the same branch)."""
    from ikcordic.ik.solvers import FixedSolver
    rng = np.random.default_rng(seed)
    q = regular_joints(robot, cfg.fmt, rng, n)
    p, R = fk(robot, q)
    res = FixedSolver(robot, cfg).solve(p, R, q)
    gold = float_ik(robot, p, R, q)
    ok = res.status == 0
    lsb = cfg.fmt.lsb
    p2, R2 = fk(robot, res.q[ok])
    e_pos = np.abs(p2 - p[ok]).max(1) / lsb
    e_rot = np.abs(R2 - R[ok]).max((1, 2)) / lsb
    e_q = np.abs(wrap_angle(res.q[ok] - gold.q[ok])) / lsb
    stat = lambda e: (float(e.max()), float(e.mean())) if e.size else (math.inf, math.inf)  # noqa: E731
    return {"poses": int(n), "solved": int(ok.sum()),
            "position": stat(e_pos), "rotation": stat(e_rot),
            "joints": [stat(e_q[:, i]) for i in range(N_JOINTS)]}


def scaled_robot(robot: Robot, s: float) -> Robot:
    return Robot(robot.l1 * s, robot.l2 * s, robot.l3 * s, robot.l4 * s,
                 name=f"{robot.name} x{s:g}")


def contract_rows() -> list[tuple[str, CoreConfig, Robot]]:
    """The configurations of the contract table: every width's documented configuration and
    the edges of the accepted space. Two integer bits need a smaller arm (links x 0.5)."""
    paper = Robot.load("paper")
    half = scaled_robot(paper, 0.5)
    rows = [(f"{w}-bit documented", default_config(w), paper) for w in (12, 14, 16, 18, 20, 24,
                                                                       28)]
    s = SPACE
    rows += [
        ("narrowest: 11 bits, Q2.8", accepted(11, 8), half),
        ("fewest iterations and guard bits", accepted(16, 12, 16 + s.extra_iterations,
                                                      s.min_guard_bits), paper),
        ("most iterations and guard bits", accepted(16, 12, max_iterations(16, 12, 8), 8), paper),
        ("Q2.13 (smaller arm)", accepted(16, 13), half),
        ("wide integer part: Q9.12", accepted(22, 12), paper),
        ("widest, fewest iterations", accepted(28, 24, 28 + s.extra_iterations,
                                              s.min_guard_bits), paper),
        ("widest integer part: Q19.8", accepted(28, 8), paper),
    ]
    return rows


def contract_table(n_cordic: int = 20000, n_ik: int = 2000) -> list[dict]:
    out = []
    for label, cfg, robot in contract_rows():
        out.append({"label": label, "robot": robot.name, "width": cfg.width, "frac": cfg.frac,
                    "iterations": cfg.iterations, "guard_bits": cfg.guard_bits,
                    "latency": Cordic(cfg).latency, "ik_scale": IK_BOUND.scale(robot),
                    "cordic": measure(cfg, n=n_cordic),
                    "ik": measure_ik(robot, cfg, n=n_ik)})
    return out


def violations(row: dict) -> list[str]:
    """Where a measured row breaks the contract (empty: it keeps it)."""
    bad, cb, ib = [], CORDIC_BOUND, IK_BOUND
    for mode, r in row["cordic"].items():
        if r["max"] > cb.max_lsb or r["mean"] > cb.mean_lsb:
            bad.append(f"CORDIC {mode} {r['max']:.2f} / {r['mean']:.2f} LSB")
    ik = row["ik"]
    k = row["ik_scale"]
    if ik["solved"] != ik["poses"]:
        bad.append(f"IK solved {ik['solved']} of {ik['poses']} regular poses")
    for key, mx, mn in (("position", ib.position_max, ib.position_mean),
                        ("rotation", ib.rotation_max, ib.rotation_mean)):
        if ik[key][0] > k * mx or ik[key][1] > k * mn:
            bad.append(f"IK {key} {ik[key][0]:.2f} / {ik[key][1]:.2f} LSB")
    for i, ((m, a), bound) in enumerate(zip(ik["joints"], ib.joint_max)):
        if m > k * bound or a > k * ib.joint_mean:
            bad.append(f"IK theta{i + 1} {m:.1f} / {a:.2f} LSB")
    return bad


def contract_markdown(rows: list[dict]) -> str:
    cb, ib = CORDIC_BOUND, IK_BOUND
    jb = ", ".join(f"{b:g}" for b in ib.joint_max)
    lines = [
        f"Promised for every accepted configuration (max / mean, LSB of the configuration's "
        f"format): **CORDIC** every mode ≤ {cb.max_lsb:g} / {cb.mean_lsb:g}; **IK** on "
        f"reachable poses away from the singular bands (|sin θ5| ≥ {REGULAR.min_abs_s5:g}, "
        f"|cos θ3| ≥ {REGULAR.min_abs_c3:g}, wrist centre ≥ {REGULAR.min_wrist_radius:g} m "
        f"from the base axis): every pose solved, tool point ≤ {ib.position_max:g} / "
        f"{ib.position_mean:g}, rotation entries ≤ {ib.rotation_max:g} / {ib.rotation_mean:g}, "
        f"joints θ1..θ6 ≤ {jb} / {ib.joint_mean:g} (θ4, θ6 carry 1/|sin θ5|); for an arm "
        f"shorter than l2 + l3 = {ib.reach:g} m the IK bounds grow by {ib.reach:g} / (l2 + l3) "
        f"(column k). The elbow band also keeps H1 {REGULAR.boundary_lsb:g} LSB from the "
        f"workspace boundary ±2 l2 l3 (it matters below 12 fraction bits).",
        "",
        f"Accepted: width {SPACE.min_width}..{SPACE.max_width}, frac {SPACE.min_frac}..width − "
        f"{1 + SPACE.min_int_bits}, iterations width + {SPACE.extra_iterations} .. angle "
        f"fraction bits + 2, guard bits {SPACE.min_guard_bits}..{SPACE.max_guard_bits}; and the "
        f"robot's values must fit (`ikcordic.ik.fit`, `ikcordic.ik.ranges`). Anything else is "
        f"refused with exit status 2 and a message naming the limit.",
        "",
        "| configuration | robot | k | W | F | iter | guard | latency | circ-rot | circ-vec "
        "| hyp-vec | hyp-rot | IK position | IK rotation | IK θ1..θ6 max | IK θ mean (worst) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        c, ik = r["cordic"], r["ik"]
        cells = [f"{c[m]['max']:.2f} / {c[m]['mean']:.2f}" for m in MODES]
        jmax = " ".join(f"{m:.1f}" for m, _ in ik["joints"])
        jmean = max(a for _, a in ik["joints"])
        lines.append(
            f"| {r['label']} | {r['robot']} | {r['ik_scale']:g} | {r['width']} | {r['frac']} | {r['iterations']} | "
            f"{r['guard_bits']} | {r['latency']} | " + " | ".join(cells) + " | "
            f"{ik['position'][0]:.2f} / {ik['position'][1]:.2f} | "
            f"{ik['rotation'][0]:.2f} / {ik['rotation'][1]:.2f} | {jmax} | {jmean:.2f} |")
    return "\n".join(lines) + "\n"


def draw_configs(rng: np.random.Generator, per_width: int = 1) -> list[tuple[CoreConfig, Robot]]:
    """Configurations drawn across the accepted space: ``per_width`` for every accepted
    width (frac, iterations, guard bits uniform over what that width accepts), each with the
    paper arm or the half-size one at random (the half-size one where the paper arm does not
    fit the format)."""
    from ikcordic.ik.fit import FitError, check_fits
    paper = Robot.load("paper")
    half = scaled_robot(paper, 0.5)
    out = []
    for w in range(SPACE.min_width, SPACE.max_width + 1):
        for _ in range(per_width):
            f = int(rng.integers(SPACE.min_frac, w - SPACE.min_int_bits))      # .. w - 3
            g = int(rng.integers(SPACE.min_guard_bits, SPACE.max_guard_bits + 1))
            n = int(rng.integers(w + SPACE.extra_iterations, max_iterations(w, f, g) + 1))
            cfg = accepted(w, f, n, g)
            robot = half if rng.random() < 0.5 else paper
            try:
                check_fits(robot, cfg.fmt)
            except FitError:
                robot = half
            out.append((cfg, robot))
    return out


def sweep(per_width: int = 1, seed: int = 1, n_cordic: int = 3000, n_ik: int = 300) -> list[dict]:
    """Measure drawn configurations (:func:`draw_configs`) against the contract."""
    rng = np.random.default_rng(seed)
    rows = []
    for i, (cfg, robot) in enumerate(draw_configs(rng, per_width)):
        row = {"label": f"W{cfg.width} F{cfg.frac} N{cfg.iterations} G{cfg.guard_bits}",
               "robot": robot.name, "width": cfg.width, "frac": cfg.frac,
               "iterations": cfg.iterations, "guard_bits": cfg.guard_bits,
               "ik_scale": IK_BOUND.scale(robot),
               "cordic": measure(cfg, n=n_cordic, seed=seed + i),
               "ik": measure_ik(robot, cfg, n=n_ik, seed=seed + i)}
        row["violations"] = violations(row)
        rows.append(row)
    return rows


def sweep_summary(rows: list[dict]) -> str:
    """Worst case per class (width band x integer bits), as a markdown table; the IK columns
    divided by each row's bound scale k (the contract's bounds are for k = 1)."""
    def cls(r):
        w, ib = r["width"], r["width"] - 1 - r["frac"]
        band = next(f"{lo}..{hi}" for lo, hi in ((11, 14), (15, 19), (20, 24), (25, 28))
                    if lo <= w <= hi)
        return band, "2" if ib == 2 else "3" if ib == 3 else ">3"
    groups: dict = {}
    for r in rows:
        groups.setdefault(cls(r), []).append(r)
    lines = ["| width | integer bits | configs | worst CORDIC max / mean | worst IK position "
             "max / k | worst IK rotation max / k | worst IK joint max / k (θ1..θ6) | broken |",
             "|---|---|---|---|---|---|---|---|"]
    for (band, ib), rs in sorted(groups.items()):
        cmax = max(m["max"] for r in rs for m in r["cordic"].values())
        cmean = max(m["mean"] for r in rs for m in r["cordic"].values())
        pos = max(r["ik"]["position"][0] / r["ik_scale"] for r in rs)
        rot = max(r["ik"]["rotation"][0] / r["ik_scale"] for r in rs)
        jm = " ".join(f"{max(r['ik']['joints'][i][0] / r['ik_scale'] for r in rs):.1f}"
                      for i in range(N_JOINTS))
        broken = sum(bool(r["violations"]) for r in rs)
        lines.append(f"| {band} | {ib} | {len(rs)} | {cmax:.2f} / {cmean:.2f} | {pos:.2f} | "
                     f"{rot:.2f} | {jm} | {broken} |")
    return "\n".join(lines) + "\n"


def table(n: int = 20000, guard_bits=range(9), widths=(16, 18)) -> list[dict]:
    """The guard-bit table: each width's documented configuration with 0..8 guard bits
    (those below the contract's minimum are marked refused)."""
    out = []
    for w in widths:
        for g in guard_bits:
            cfg = replace(default_config(w), guard_bits=g)
            out.append({"width": w, "format": cfg.fmt.name, "iterations": cfg.iterations,
                        "guard_bits": g, "latency": Cordic(cfg).latency,
                        "accepted": SPACE.min_guard_bits <= g <= SPACE.max_guard_bits,
                        "modes": measure(cfg, n=n)})
    return out


def to_markdown(rows: list[dict], near: list[dict] | None = None) -> str:
    default = CoreConfig()
    head = "| width | format | iter | guard | latency | " + " | ".join(
        f"{m} max / mean" for m in MODES) + " |"
    lines = [head, "|" + "---|" * (5 + len(MODES))]
    for r in rows:
        mark = " **(default)**" if (r["format"] == default.fmt.name and r["guard_bits"]
                                    == default.guard_bits and r["iterations"]
                                    == default.iterations) else ""
        mark += "" if r["accepted"] else " (refused)"
        cells = [f"{r['modes'][m]['max']:.2f} / {r['modes'][m]['mean']:.2f}" for m in MODES]
        lines.append(f"| {r['width']} | {r['format']} | {r['iterations']} | "
                     f"{r['guard_bits']}{mark} | {r['latency']} | " + " | ".join(cells) + " |")
    if near:
        lines += ["", "Hyperbolic vectoring as |y/x| -> 1 (default configuration):", "",
                  "| abs(y/x) | x range | x max / mean | z max / mean | err |",
                  "|---|---|---|---|---|"]
        for r in near:
            lines.append(f"| {r['band']} | {r['x']} | {r['x_max']:.2f} / {r['x_mean']:.2f} | "
                         f"{r['z_max']:.2f} / {r['z_mean']:.2f} | {r['err']} |")
    return "\n".join(lines) + "\n"


def parse_contract_markdown(section: str) -> list[dict]:
    """The measured rows of a contract section (the regression reference of the tests)."""
    rows = []
    for line in section.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 16 or not cells[3].isdigit():
            continue
        pair = lambda c: tuple(float(v) for v in c.split(" / "))  # noqa: E731
        rows.append({"label": cells[0], "width": int(cells[3]), "frac": int(cells[4]),
                     "iterations": int(cells[5]), "guard_bits": int(cells[6]),
                     "latency": int(cells[7]),
                     "cordic": {m: pair(cells[8 + i]) for i, m in enumerate(MODES)},
                     "position": pair(cells[12]), "rotation": pair(cells[13]),
                     "joints_max": [float(v) for v in cells[14].split()],
                     "joint_mean": float(cells[15])})
    return rows


def branch_ties(br, res) -> np.ndarray:
    """Per pose: the golden model's two nearest branches (``br``: ``ik_branches``) are closer
    together than twice the fixed-point error of that pose's joints over all eight branches
    (``res``: the bit-exact result), so a fixed-point model may order them either way."""
    err = np.nan_to_num(np.abs(wrap_angle(res.solutions - br.q)), nan=0.0).max((1, 2))
    dist = np.sort(branch_distances(br), axis=0)
    return dist[1] - dist[0] <= 2 * err


def branch_agreement(robot: Robot, cfg: CoreConfig, n: int = 20_000, seed: int = 1) -> dict:
    """The branch the bit-exact model (and so the RTL) chooses against the golden model's, on
    ``n`` regular poses (:data:`contract.REGULAR`) with the current joints drawn uniformly
    over the whole joint range: how many differ, and how many of those are ties."""
    from ikcordic.ik.solvers import FixedSolver
    rng = np.random.default_rng(seed)
    q = regular_joints(robot, cfg.fmt, rng, n)
    p, R = fk(robot, q)
    current = rng.uniform(-np.pi, np.pi, q.shape)
    gold = float_ik(robot, p, R, current)
    res = FixedSolver(robot, cfg).solve(p, R, current)
    differ = res.branch != gold.branch
    ties = branch_ties(ik_branches(robot, p, R, current), res)
    return {"poses": n, "seed": seed, "same": int((~differ).sum()), "differ": int(differ.sum()),
            "differ_ties": int((differ & ties).sum()), "agreement": float(1 - differ.mean()),
            "branches_chosen": len(set(res.branch.tolist())), "res": res, "gold": gold}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m ikcordic.tools.accuracy", description=__doc__.split(
        "\n\n")[0])
    ap.add_argument("--write", action="store_true",
                    help="rewrite the generated sections of README.md and docs/cordic.md")
    ap.add_argument("--json", metavar="FILE", help="also write the tables as JSON")
    ap.add_argument("--sweep", type=int, metavar="K",
                    help="instead: K configurations per accepted width, drawn at random "
                         "(--seed), checked against the contract; worst case per class")
    ap.add_argument("--seed", type=int, default=1, help="seed of --sweep / --branches (default 1)")
    ap.add_argument("--branches", type=int, metavar="N",
                    help="instead: the bit-exact model's branch choice against the golden "
                         "model's on N regular poses, current joints anywhere")
    a = ap.parse_args(argv)
    if a.branches is not None:
        if a.branches < 1:
            ap.error("--branches takes 1 or more")
        r = branch_agreement(Robot.load("paper"), CoreConfig(), a.branches, a.seed)
        print(f"branch choice, bit-exact = golden: {r['same']} of {r['poses']} "
              f"({100 * r['agreement']:.3f} %); {r['differ']} differ, {r['differ_ties']} of "
              f"them ties; {r['branches_chosen']} distinct branches chosen (seed {r['seed']})")
        return 0 if r["differ"] == r["differ_ties"] else 1
    if a.sweep is not None:
        if a.sweep < 1:
            ap.error("--sweep takes 1 or more")
        rows = sweep(a.sweep, a.seed, n_cordic=10000, n_ik=1000)
        sys.stdout.write(f"{len(rows)} configurations (seed {a.seed}), 10000 CORDIC samples "
                         f"per mode and 1000 regular poses each:\n\n" + sweep_summary(rows))
        bad = [f"{r['label']} ({r['robot']}): {v}" for r in rows for v in r["violations"]]
        if bad:
            print("contract broken:\n  " + "\n  ".join(bad), file=sys.stderr)
        return 1 if bad else 0
    contract = contract_table()
    guard = table()
    near = near_one(CoreConfig())
    sections = {"contract": contract_markdown(contract), "guard-bits": to_markdown(guard, near)}
    for body in sections.values():
        sys.stdout.write(body + "\n")
    bad = [f"{r['label']}: {v}" for r in contract for v in violations(r)]
    if a.json:
        with open(a.json, "w") as fh:
            json.dump({"contract": contract, "guard_bits": guard, "near_one": near}, fh, indent=1)
    if a.write:
        write_sections(Path.cwd(), sections)
    if bad:
        print("contract broken:\n  " + "\n  ".join(bad), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
