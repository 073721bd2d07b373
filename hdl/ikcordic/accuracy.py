"""Accuracy of the CORDIC core: bit-exact model vs the float reference, in output LSB.

``python -m ikcordic.accuracy`` prints the table of docs/cordic.md: max and mean error per
mode (circ-rot, circ-vec, hyp-vec, hyp-rot) for width 16 (Q3.12) and 18 (Q3.14) with 0..6
guard bits, and the latency. ``--json FILE`` / ``--markdown FILE`` also write it;
``--near-one`` adds the hyperbolic-vectoring error as |y/x| -> 1.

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

import numpy as np

from .cordic import Cordic, cordic_reference
from .fixed import CoreConfig, Fixed

__all__ = ["MODES", "domain_samples", "measure", "near_one", "table", "main"]

MODES = {"circ-rot": (0, 0), "circ-vec": (0, 1), "hyp-vec": (1, 1), "hyp-rot": (1, 0)}

WIDTHS = {16: Fixed(16, 12), 18: Fixed(18, 14)}


def iterations_for(fmt: Fixed) -> int:
    """The iteration count the table uses for a format (the default's rule: frac + 6)."""
    return fmt.frac + CoreConfig().iterations - CoreConfig().fmt.frac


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
        z = f.to_code(rng.uniform(-(FS - 4), FS - 4, n))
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


def table(n: int = 20000, guard_bits=range(7), widths=(16, 18)) -> list[dict]:
    out = []
    for w in widths:
        fmt = WIDTHS[w]
        for g in guard_bits:
            cfg = CoreConfig(fmt=fmt, iterations=iterations_for(fmt), guard_bits=g)
            out.append({"width": w, "format": fmt.name, "iterations": cfg.iterations,
                        "guard_bits": g, "latency": Cordic(cfg).latency,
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


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m ikcordic.accuracy", description=__doc__.split(
        "\n\n")[0])
    ap.add_argument("-n", type=int, default=20000, help="samples per mode (default 20000)")
    ap.add_argument("--json", metavar="FILE", help="also write the table as JSON")
    ap.add_argument("--markdown", metavar="FILE", help="also write the table as markdown")
    ap.add_argument("--near-one", action="store_true",
                    help="add the hyperbolic-vectoring table for |y/x| -> 1")
    ap.add_argument("--width", type=int, choices=sorted(WIDTHS), action="append",
                    help="only this width (repeatable)")
    a = ap.parse_args(argv)
    rows = table(n=a.n, widths=tuple(a.width or WIDTHS))
    near = near_one(CoreConfig()) if a.near_one else None
    md = to_markdown(rows, near)
    sys.stdout.write(md)
    if a.markdown:
        with open(a.markdown, "w") as fh:
            fh.write(md)
    if a.json:
        with open(a.json, "w") as fh:
            json.dump({"table": rows, "near_one": near}, fh, indent=1)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
