"""`make report`: the figures of docs/benchmarks.md, reproducibly, into docs/figures/.

``python -m ikcordic.tools.report [-o docs/figures] [--quick] [--rtl SIM]``

Every figure is computed in the run from the models (fixed seeds; PNGs carry no software
version or timestamp, so the same tools give the same bytes):

- ``fig10_joints.png``: the paper's Fig. 10, the six joints along the 400-point circle,
  float golden model and bit-exact fixed model (``--rtl SIM`` overlays the simulated RTL too;
  `make bench` checks RTL = fixed on the whole circle);
- ``fig11_path.png``: the paper's Fig. 11, the tool path, commanded against achieved
  (FK of the fixed-model joints), in 3-D, seen from above and from the side;
- ``ee_error.png``: tool-point error along the path and its histogram, with the paper's 3 mm;
- ``cordic_error.png``: CORDIC error in LSB per mode against the argument;
- ``guard_bits.png``: CORDIC accuracy against guard bits (Q3.12 and Q3.14);
- ``schedule_gantt.png``: the CM microcode over the two cores, cycle by cycle, with the
  critical path marked;
- ``system.png``: the paper's experiment on the simulated host (``make system``): time per IK
  in software and through the co-processor incl. its driver, PicoRV32 at 48 MHz beside the
  paper's AT91M40800, where the co-processor's period goes, and the cycles along the circle.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

from ikcordic.cores.fixed import CoreConfig
from ikcordic.robot import Robot
from ikcordic.rtlsim.run import SIMULATORS
from ikcordic.model.circle import circle_errors_mm
from ikcordic.paper import PAPER
from ikcordic.tools.bench import say

__all__ = ["FIGURES", "make_figures", "main"]

FIGURES = ("fig10_joints.png", "fig11_path.png", "ee_error.png", "cordic_error.png",
           "guard_bits.png", "schedule_gantt.png", "system.png")

FULL = dict(circle_points=400, cordic_n=4000, guard_n=20000, system_points=400)
QUICK = dict(circle_points=16, cordic_n=300, guard_n=300, system_points=2)

KIND_COLOUR = {"cordic": "tab:blue", "arith": "tab:orange"}     # by cores.units kind name


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams.update({"figure.dpi": 100, "savefig.dpi": 100, "font.size": 9,
                         "axes.grid": True, "grid.alpha": 0.3, "svg.hashsalt": "ikcordic"})
    return plt


def _save(plt, fig, path: Path) -> None:
    # No "Software" (matplotlib version) entry, no creation time: same tools, same bytes.
    fig.savefig(path, format="png", metadata={"Software": None})
    plt.close(fig)
    say(f"wrote {path}")


# -- the circle (Figs. 10, 11 and the error) --------------------------------------------------

def _unwrapped_deg(q: np.ndarray) -> np.ndarray:
    # Joints come out in (-pi, pi]; a joint passing +-180 deg (theta4 at the start, theta6
    # half way) would draw a 360 deg jump. Unwrapped along the path it is one smooth curve.
    ok = np.all(np.isfinite(q), axis=1)
    out = np.full_like(q, np.nan)
    out[ok] = np.degrees(np.unwrap(q[ok], axis=0))
    return out


def fig10(plt, d: dict, path: Path) -> None:
    qf, qx = _unwrapped_deg(d["float"][0]), _unwrapped_deg(d["fixed"][0])
    k = np.arange(len(qf))
    fig, axs = plt.subplots(3, 2, figsize=(10, 8), sharex=True)
    for j, ax in enumerate(axs.T.flat):
        ax.plot(k, qf[:, j], "-", color="tab:blue", lw=1.6, label="float golden model")
        ax.plot(k, qx[:, j], "--", color="tab:red", lw=1.0, label="fixed (bit-exact) model")
        if "rtl" in d:
            qr = _unwrapped_deg(d["rtl"][0])
            ax.plot(k[::8], qr[::8, j], "k.", ms=3, label=f"RTL ({d['rtl'][2]})")
        ax.set_ylabel(f"θ{j + 1} (deg)")
    for ax in axs[-1]:
        ax.set_xlabel("planning point")
    axs[0, 0].legend(loc="best", fontsize=8)
    fig.suptitle(f"Fig. 10 reproduced: six joint angles along the {len(k)}-point circle "
                 "(radius 0.4 m; angles unwrapped along the path)")
    fig.tight_layout()
    _save(plt, fig, path)


def fig11(plt, d: dict, robot: Robot, path: Path) -> None:
    from ikcordic.model.fk import fk
    p = d["p"]
    qx = d["fixed"][0]
    ok = np.all(np.isfinite(qx), axis=1)
    pa = np.full_like(p, np.nan)
    pa[ok] = fk(robot, qx[ok])[0]
    fig = plt.figure(figsize=(12, 4.2))
    ax = fig.add_subplot(1, 3, 1, projection="3d")
    ax.plot(*p.T, "-", color="tab:blue", lw=1.5, label="commanded")
    ax.plot(*pa[::4].T, ".", color="tab:red", ms=3, label="achieved (fixed model)")
    ax.plot([0, 0], [0, 0], [0, robot.l1], "k-", lw=3, label="base axis (z = 0 .. l1)")
    ax.set_xlabel("x (m)"), ax.set_ylabel("y (m)"), ax.set_zlabel("z (m)")
    ax.view_init(elev=25, azim=-60)
    ax.legend(loc="upper left", fontsize=7)
    for i, (a, b, name) in enumerate(((0, 1, "top view (x-y)"), (0, 2, "side view (x-z)"))):
        ax2 = fig.add_subplot(1, 3, 2 + i)
        ax2.plot(p[:, a], p[:, b], "-", color="tab:blue", lw=1.5, label="commanded")
        ax2.plot(pa[::4, a], pa[::4, b], ".", color="tab:red", ms=3, label="achieved")
        ax2.plot(p[0, a], p[0, b], "ko", ms=5, label="start")
        ax2.set_xlabel("xyz"[a] + " (m)"), ax2.set_ylabel("xyz"[b] + " (m)")
        ax2.set_title(name)
        # Same scale on both axes: the path as a robot would trace it (the sub-mm
        # deviations are in ee_error.png).
        ax2.set_aspect("equal", adjustable="datalim")
        ax2.legend(loc="best", fontsize=7)
    fig.suptitle("Fig. 11 reproduced: tool path, commanded vs achieved")
    fig.tight_layout()
    _save(plt, fig, path)


def ee_error(plt, d: dict, robot: Robot, path: Path) -> None:
    p = d["p"]
    ef = circle_errors_mm(robot, p, d["float"][0])
    ex = circle_errors_mm(robot, p, d["fixed"][0])
    k = np.arange(len(p))
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4), gridspec_kw={"width_ratios": [2, 1]})
    a1.semilogy(k, ex, "-", color="tab:red", lw=1, label="fixed (bit-exact) model")
    a1.semilogy(k, np.maximum(ef, 1e-15), "-", color="tab:blue", lw=1, label="float golden model")
    if "rtl" in d:
        er = circle_errors_mm(robot, p[:len(d["rtl"][0])], d["rtl"][0])
        a1.semilogy(k[:len(er)][::8], er[::8], "k.", ms=3, label=f"RTL ({d['rtl'][2]})")
    a1.axhline(PAPER["accuracy_mm"], color="k", ls="--", lw=1,
               label=f"paper: < {PAPER['accuracy_mm']:g} mm")
    a1.set_xlabel("planning point"), a1.set_ylabel("|FK(q) − p| (mm)")
    a1.set_title("tool-point error along the circle")
    a1.legend(loc="center right", fontsize=8)
    a2.hist(ex[np.isfinite(ex)], bins=30, color="tab:red", alpha=0.8, label="fixed model")
    a2.axvline(PAPER["accuracy_mm"], color="k", ls="--", lw=1, label="paper: 3 mm")
    a2.set_xlim(0, PAPER["accuracy_mm"] * 1.1)
    a2.set_xlabel("error (mm)"), a2.set_ylabel("points")
    a2.set_title(f"histogram (max {np.nanmax(ex):.3f} mm, mean {np.nanmean(ex):.3f} mm)")
    a2.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    _save(plt, fig, path)


# -- the CORDIC -------------------------------------------------------------------------------

def cordic_error(plt, cfg: CoreConfig, n: int, path: Path) -> None:
    from ikcordic.tools.accuracy import MODES, domain_samples, errors_lsb
    rng = np.random.default_rng(1)
    f = cfg.fmt
    fig, axs = plt.subplots(2, 2, figsize=(10, 7))
    labels = {"circ-rot": "z (rad)", "circ-vec": "atan2(y, x) (rad)",
              "hyp-vec": "atanh(y / x)", "hyp-rot": "z (rad)"}
    for ax, (name, (mode, ori)) in zip(axs.flat, MODES.items()):
        x, y, z = domain_samples(cfg, name, n, rng)
        err, _, fits, _ = errors_lsb(cfg, x, y, z, mode, ori)
        xf, yf, zf = f.to_float(x), f.to_float(y), f.to_float(z)
        arg = {"circ-rot": zf, "circ-vec": np.arctan2(yf, xf),
               "hyp-vec": np.arctanh(np.clip(yf / np.where(xf > 0, xf, 1.0), -1 + 1e-12, 1 - 1e-12)),
               "hyp-rot": zf}[name]
        ax.plot(arg[fits], err[fits], ".", ms=2, alpha=0.4, color="tab:blue")
        ax.set_title(f"{name}: max {err[fits].max():.2f}, mean {err[fits].mean():.2f} LSB "
                     f"({fits.sum()} samples)")
        ax.set_xlabel(labels[name]), ax.set_ylabel("error (LSB)")
    fig.suptitle(f"CORDIC error against the argument ({f.name}, {cfg.iterations} iterations, "
                 f"{cfg.guard_bits} guard bits; bit-exact model vs float reference)")
    fig.tight_layout()
    _save(plt, fig, path)


def guard_bits(plt, n: int, path: Path) -> None:
    from ikcordic.tools.accuracy import MODES, table
    say(f"accuracy vs guard bits, {n} samples per mode and row")
    from ikcordic.contract import CORDIC_BOUND, SPACE
    rows = table(n=n, guard_bits=range(7), widths=(16, 18))
    fig, axs = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    for ax, w in zip(axs, (16, 18)):
        rs = [r for r in rows if r["width"] == w]
        g = [r["guard_bits"] for r in rs]
        for i, m in enumerate(MODES):
            c = f"C{i}"
            ax.plot(g, [r["modes"][m]["max"] for r in rs], "o-", color=c, label=f"{m} max")
            ax.plot(g, [r["modes"][m]["mean"] for r in rs], "s--", color=c, ms=3,
                    label=f"{m} mean")
        cb = CORDIC_BOUND
        ax.axhline(cb.max_lsb, color="k", lw=0.8, ls=":",
                   label=f"contract: max {cb.max_lsb:g}, mean {cb.mean_lsb:g}")
        ax.axhline(cb.mean_lsb, color="k", lw=0.8, ls=":")
        ax.axvspan(-0.5, SPACE.min_guard_bits - 0.5, color="0.9", zorder=0)   # refused
        ax.axvline(CoreConfig().guard_bits, color="grey", lw=0.8)
        ax.set_yscale("log")
        ax.set_xlabel("guard bits"), ax.set_title(f"{rs[0]['format']}, {rs[0]['iterations']} "
                                                  f"iterations")
    axs[0].set_ylabel("error (LSB)")
    axs[1].legend(fontsize=7, ncol=2, loc="upper right")
    fig.suptitle("CORDIC accuracy against guard bits (grey line: the default; shaded: refused)")
    fig.tight_layout()
    _save(plt, fig, path)


# -- the schedule -----------------------------------------------------------------------------

def schedule_gantt(plt, robot: Robot, cfg: CoreConfig, path: Path) -> None:
    from ikcordic.coproc.top import IKCoprocessor
    top = IKCoprocessor(robot, cfg)
    s = top.schedule
    crit = set(s.critical_path)
    row = {u.name: k for k, u in enumerate(s.units)}
    nodes = sorted(s.graph.nodes, key=lambda n: (s.issue[n.name], row[s.unit[n.name]]))
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(13, 12), sharex=True,
                                 gridspec_kw={"height_ratios": [9, 1]})
    for i, n in enumerate(nodes):
        t0, t1 = s.issue[n.name], s.ready(n)
        on = n.name in crit
        a1.barh(i, t1 - t0 + 1, left=t0, height=0.7, color=KIND_COLOUR[n.op.core],
                alpha=0.9 if on else 0.45, edgecolor="red" if on else "none",
                linewidth=1.5 if on else 0)
        a1.plot([t0], [i], "k|", ms=6)
    a1.set_yticks(range(len(nodes)))
    a1.set_yticklabels([n.name for n in nodes], fontsize=6)
    for lab in a1.get_yticklabels():
        if lab.get_text() in crit:
            lab.set_color("red")
    a1.invert_yaxis()
    a1.set_ylabel("operation (issue | ... result written)")
    kinds = list(dict.fromkeys(u.kind for u in s.units))
    handles = [plt.Rectangle((0, 0), 1, 1, color=KIND_COLOUR[k.name], alpha=0.7) for k in kinds]
    handles.append(plt.Rectangle((0, 0), 1, 1, fc="white", ec="red", lw=1.5))
    lat = {u.kind: s.latency[u.name] for u in reversed(s.units)}
    a1.legend(handles, [f"{k.title} (latency {lat[k]})" for k in kinds] +
              [f"critical path ({len(s.critical_path)} ops, bound {s.bound} cycles)"],
              loc="upper right", fontsize=8)
    a1.set_title(f"CM microcode: {len(nodes)} operations on {len(s.units)} pipelined cores, "
                 f"schedule {s.length} cycles (lower bound {s.bound}); Start→End {top.cycles} "
                 "cycles incl. latch and finish")
    for n in s.graph.nodes:
        a2.barh(row[s.unit[n.name]], 1, left=s.issue[n.name], height=0.8,
                color=KIND_COLOUR[n.op.core],
                edgecolor="red" if n.name in crit else "none", linewidth=1.2)
    a2.set_yticks(range(len(s.units)))
    a2.set_yticklabels([f"{u.name} issue" for u in s.units])
    a2.invert_yaxis()
    a2.set_xlabel("cycle after the Start latch")
    a2.set_xlim(-1, s.length + 1)
    fig.tight_layout()
    _save(plt, fig, path)


# -- the system (make system) ----------------------------------------------------------------

PART_COLOUR = {"writes": "tab:blue", "computing": "tab:green", "reads": "tab:cyan",
               "driver": "tab:gray"}
PART_LABEL = {"writes": "pose, current joint and Start writes", "reads": "joint reads",
              "computing": "computing (Start -> DONE seen)",
              "driver": "driver (C)"}


def system_figure(plt, sy: dict, path: Path) -> None:
    """(1) ms per IK, ours and the paper's, software and co-processor; (2) the co-processor's
    period split; (3) cycles per IK along the circle."""
    mhz, pap = sy["clock_mhz"], sy["paper"]
    a, b = sy["software"], sy["coproc"]
    fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(15, 4.2),
                                     gridspec_kw={"width_ratios": [1.2, 1.1, 1.3]})
    labels = ["software IK", "co-processor\n(period incl. driver)"]
    y = np.arange(2)
    ours = [a["ms"]["mean"], b["us"]["mean"] / 1e3]
    paper = [pap["software_ms"], pap["period_ms"]]
    a1.barh(y + 0.2, paper, 0.38, color="tab:orange", label=f"paper: AT91M40800, {pap['clock_mhz']:g} MHz")
    a1.barh(y - 0.2, ours, 0.38, color="tab:purple", label=f"here: PicoRV32, {mhz:g} MHz "
            f"(simulated)")
    for yy, v in zip(y, paper):
        a1.text(v * 1.1, yy + 0.2, f"{v:g} ms", va="center", fontsize=8)
    for yy, v in zip(y, ours):
        a1.text(v * 1.1, yy - 0.2, f"{v:.3g} ms", va="center", fontsize=8)
    a1.set_xscale("log"), a1.set_xlim(min(ours + paper) / 4, 1000)
    a1.set_yticks(y, labels), a1.invert_yaxis()
    a1.set_xlabel("time per IK (ms, log)")
    a1.set_title(f"speed-up: here {sy['speedup']['mean']:.1f}x, paper {pap['speedup']:.1f}x")
    a1.legend(loc="center right", fontsize=7)
    bd = b["breakdown_cycles_mean"]
    parts = list(PART_COLOUR)
    us = [bd[k] / mhz for k in parts]
    a2.barh(np.arange(len(parts)), us, color=[PART_COLOUR[k] for k in parts])
    for i, (k, v) in enumerate(zip(parts, us)):
        a2.text(v * 1.15, i, f"{bd[k]:,.0f} cycles", va="center", fontsize=8)
    a2.set_xscale("log"), a2.set_xlim(0.3, 1e4)
    a2.set_yticks(np.arange(len(parts)), [PART_LABEL[k].replace(" (", "\n(") for k in parts],
                  fontsize=8)
    a2.invert_yaxis()
    a2.set_xlabel("µs per IK (log)")
    a2.set_title(f"co-processor period {b['us']['mean']:.0f} µs: "
                 f"{100 * bd['driver'] / b['cycles']['mean']:.0f} % driver")
    k = np.arange(sy["points"])
    a3.semilogy(k, a["per_pose_cycles"], "-", color="tab:purple", lw=1, label="(a) software")
    a3.semilogy(k, b["per_pose_cycles"], "-", color="tab:green", lw=1,
                label="(b) co-processor incl. driver")
    a3.axhline(pap["software_ms"] * mhz * 1e3, color="tab:orange", ls="--", lw=1,
               label=f"paper software (cycles at {pap['clock_mhz']:g} MHz)")
    a3.axhline(pap["period_ms"] * mhz * 1e3, color="tab:orange", ls=":", lw=1,
               label="paper period")
    a3.set_xlabel("planning point"), a3.set_ylabel("CPU cycles per IK")
    a3.set_title(f"along the circle ({sy['points']} points, followed)")
    a3.legend(loc="center right", fontsize=7)
    fig.tight_layout()
    _save(plt, fig, path)


# -- the run ----------------------------------------------------------------------------------

def make_figures(out: Path, quick: bool = False, rtl: str | None = None) -> list[Path]:
    from ikcordic.tools.bench import circle_runs
    sz = QUICK if quick else FULL
    plt = _pyplot()
    robot, cfg = Robot.load("paper"), CoreConfig()
    out.mkdir(parents=True, exist_ok=True)
    say(f"the circle: {sz['circle_points']} points, float and fixed, point to point")
    d = circle_runs(robot, cfg, sz["circle_points"])
    if rtl:
        from ikcordic.rtlsim.solver import RtlSolver
        say(f"the circle on the RTL ({rtl})")
        q, st = RtlSolver(robot, cfg, sim=rtl).solve(d["p"], d["R"], d["q0"], follow=True)
        d["rtl"] = (q, st, rtl)
    paths = [out / f for f in FIGURES]
    fig10(plt, d, paths[0])
    fig11(plt, d, robot, paths[1])
    ee_error(plt, d, robot, paths[2])
    cordic_error(plt, cfg, sz["cordic_n"], paths[3])
    guard_bits(plt, sz["guard_n"], paths[4])
    schedule_gantt(plt, robot, cfg, paths[5])
    import tempfile

    from ikcordic.tools.system import run_experiment
    say(f"the system (make system): {sz['system_points']} circle points")
    with tempfile.TemporaryDirectory(prefix="ikcordic-system-") as tmp:
        sy = run_experiment(Path(tmp), points=sz["system_points"])
    system_figure(plt, sy, paths[6])
    return paths


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m ikcordic.tools.report",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("-o", "--output", default="docs/figures", help="directory for the PNGs")
    ap.add_argument("--quick", action="store_true", help="tiny sizes (smoke test)")
    ap.add_argument("--rtl", metavar="SIM", choices=SIMULATORS,
                    help="also run the circle on the RTL in this simulator and overlay it")
    a = ap.parse_args(argv)
    t = time.perf_counter()
    from ikcordic.rtlsim.host_system import SystemSimError
    from ikcordic.tools.system import SystemCheckError
    try:
        paths = make_figures(Path(a.output), a.quick, a.rtl)
    except (SystemSimError, SystemCheckError) as e:
        print(f"ikcordic report: error: the system experiment failed: {e}", file=sys.stderr)
        return 1
    print("\n".join(str(p) for p in paths))
    print(f"{len(paths)} figures in {time.perf_counter() - t:.0f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
