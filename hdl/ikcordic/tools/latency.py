"""Where one IK's cycles go: the chain of operations that ends the schedule, node by node,
with the cycles each takes and waits for its unit, beside the critical-path bound; the
cycles the CM adds around the microcode; and the latency in µs at a clock.

    python -m ikcordic.tools.latency                      # the default co-processor
    python -m ikcordic.tools.latency --arith 2            # a variant with two arithmetic units
    python -m ikcordic.tools.latency --mhz 100            # µs at another clock too

The chain is found backwards from the result written last: each node's operand written last
is its predecessor. A node's cycles are its unit's latency + 1 (issue to a dependent's
issue, forwarded); ``waited`` is the cycles from its operands being ready to its issue, spent
queueing for its unit (the bound counts none). So READ_AHEAD + the chain's cycles + its waits
is the schedule's length, and the bound is the same sum over the graph's longest path with no
wait. The µs are at 48 MHz (the paper's clock) and at the routed Fmax of ``make fpga`` if its
report (build/fpga/ikcordic_top/report.json) is of this design's cycle count.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass
from pathlib import Path

from ikcordic.contract import ConfigError, add_config_arguments, config_from_args
from ikcordic.coproc.chooser import CHOOSE_CYCLES
from ikcordic.coproc.top import describe
from ikcordic.cores.units import units as make_units
from ikcordic.ik.schedule import READ_AHEAD, Schedule
from ikcordic.paper import CLOCK_MHZ
from ikcordic.robot import Robot, RobotError

__all__ = ["Step", "ending_chain", "bound_path", "cm_cycles", "format_report", "main"]

FPGA_REPORT = Path("build/fpga/ikcordic_top/report.json")


@dataclass(frozen=True)
class Step:
    node: str
    op: str
    unit: str
    cycles: int        # latency + 1
    issued: int        # issue cycle in the schedule
    waited: int        # cycles from its operands' readiness to its issue


def _steps(s: Schedule, names: list[str]) -> list[Step]:
    by_name = {n.name: n for n in s.graph.nodes}
    prod = s.graph.producer()
    out = []
    for name in names:
        n = by_name[name]
        ready = max((s.ready(prod[a]) + 1 for a in n.args if a in prod), default=READ_AHEAD)
        out.append(Step(name, n.op.name, s.unit[name], s.latency[s.unit[name]] + 1,
                        s.issue[name], s.issue[name] - ready))
    return out


def ending_chain(s: Schedule) -> list[Step]:
    """The chain of nodes that ends the schedule, first to last."""
    prod = s.graph.producer()
    node = max(s.graph.nodes, key=lambda n: (s.ready(n), -s.graph.nodes.index(n)))
    names = []
    while node is not None:
        names.append(node.name)
        before = [prod[a] for a in node.args if a in prod]
        node = max(before, key=lambda p: s.ready(p)) if before else None
    return _steps(s, names[::-1])


def bound_path(s: Schedule) -> list[Step]:
    """The graph's longest path (the bound's), as the schedule issued it."""
    return _steps(s, s.critical_path)


def cm_cycles(ucode_len: int) -> dict[str, int]:
    """Start -> End: the CM's cycles around the microcode (coproc.top.IKCoprocessor.cycles)."""
    return {"latch": 1, "microcode": ucode_len, "choose": CHOOSE_CYCLES, "finish": 1}


def routed_fmax(cycles: int, report: Path = FPGA_REPORT) -> float | None:
    """``make fpga``'s Fmax if its report is of a design with ``cycles``."""
    try:
        r = json.loads(report.read_text())
    except (OSError, ValueError):
        return None
    return r.get("fmax_mhz") if r.get("ik", {}).get("cycles") == cycles else None


def _table(title: str, steps: list[Step]) -> list[str]:
    lines = [title, f"  {'#':>3}  {'node':<20}{'op':<7}{'unit':<9}{'cycles':>7}{'issued':>8}"
             f"{'waited':>8}"]
    for i, st in enumerate(steps, 1):
        lines.append(f"  {i:>3}  {st.node:<20}{st.op:<7}{st.unit:<9}{st.cycles:>7}{st.issued:>8}"
                     f"{st.waited:>8}")
    return lines


def format_report(desc, clocks: list[tuple[str, float]]) -> str:
    s = desc.schedule
    chain, path = ending_chain(s), bound_path(s)
    cm = cm_cycles(len(desc.ucode))
    total = sum(cm.values())
    kinds: dict[str, tuple[int, int]] = {}
    kind_of = {u.name: u.kind.name for u in desc.units}
    for st in path:
        n, c = kinds.get(kind_of[st.unit], (0, st.cycles))
        kinds[kind_of[st.unit]] = (n + 1, c)
    terms = " + ".join(f"{n} {k} x {c}" for k, (n, c) in kinds.items())
    waits = sum(st.waited for st in chain)
    lines = [f"{desc.robot.name}, {desc.cfg.width}-bit (frac {desc.cfg.frac}), units "
             f"{', '.join(u.name for u in desc.units)}",
             f"bound {s.bound} cycles = {READ_AHEAD} + {terms} (the graph's longest path, "
             "no queueing)",
             f"schedule {s.length} cycles = {READ_AHEAD} + {sum(st.cycles for st in chain)} "
             f"along the chain that ends it + {waits} waited for a unit",
             ""]
    lines += _table("the chain that ends the schedule:", chain) + [""]
    lines += _table("the bound's path, as scheduled:", path) + [""]
    lines.append("Start -> End " + f"{total} cycles = "
                 + " + ".join(f"{k} {v}" for k, v in cm.items()))
    for label, mhz in clocks:
        lines.append(f"  at {mhz:.2f} MHz ({label}): {total / mhz:.3f} us per IK")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m ikcordic.tools.latency",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("--robot", default="paper", help="robot name or YAML (default paper)")
    add_config_arguments(ap)
    ap.add_argument("--arith", type=int, default=1, help="arithmetic units (default 1)")
    ap.add_argument("--cordic", type=int, default=1, help="CORDIC units (default 1)")
    ap.add_argument("--mhz", type=float, action="append", default=[],
                    help="also the µs at this clock (repeatable)")
    a = ap.parse_args(argv)
    if any(m <= 0 for m in a.mhz):
        print("error: --mhz must be a clock above 0 MHz", file=sys.stderr)
        return 2
    try:
        desc = describe(Robot.load(a.robot), config_from_args(a),
                        make_units(cordic=a.cordic, arith=a.arith))
    except (ConfigError, RobotError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    total = sum(cm_cycles(len(desc.ucode)).values())
    clocks = [("the paper's clock", CLOCK_MHZ)]
    fmax = routed_fmax(total)
    if fmax:
        clocks.append((f"routed Fmax, {FPGA_REPORT}", fmax))
    clocks += [("given", m) for m in a.mhz]
    print(format_report(desc, clocks))
    return 0


if __name__ == "__main__":
    sys.exit(main())
