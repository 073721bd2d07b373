"""Interval (range) analysis of the IK data-flow graph: for every value, the range it can take
over the robot's whole reachable workspace and every valid input pose, and the integer bits
it needs.

Inputs: the tool point of a reachable pose (|px|, |py| <= R + l4, pz within l1 +- (R + l4),
R = l2 + l3), rotation entries in [-1, 1], current joints in [-pi, pi]; constants exactly.
Propagation is plain interval arithmetic per node (a*a is a square, never negative), with
each core's own output bounds (a rotation keeps the length of (x, y), a vectoring returns a
magnitude and an angle in (-pi, pi] plus z). Nodes whose error policy is "unreachable" are
where the data flow detects poses out of reach: a saturation there *means* out of reach.
Where geometry gives a tighter bound than interval arithmetic can see (correlated operands),
the value's range is intersected with it (:func:`_reachable_bounds`: the wrist centre within
R of the shoulder, H1 within +-2 l2 l3, H4 within +-R, H5 and H6 within +-R^2). Every node
with the error policy "fail" must fit the format, or the generator refuses the configuration
and names the node.

Interval arithmetic ignores correlations between operands, so the ranges are safe upper
bounds, sometimes loose (e.g. |rho| <= sqrt(2) R instead of R).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass

from ikcordic.cores.fixed import Fixed
from ikcordic.ik.dataflow import Graph, Op
from ikcordic.robot import Robot

__all__ = ["Range", "analyse", "check_ranges", "ranges_json", "RangeError"]


class RangeError(ValueError):
    """A node of the data flow can overflow the format; the message names it."""


@dataclass(frozen=True)
class Range:
    lo: float
    hi: float

    def __add__(self, o):
        return Range(self.lo + o.lo, self.hi + o.hi)

    def __neg__(self):
        return Range(-self.hi, -self.lo)

    def __sub__(self, o):
        return self + (-o)

    def __mul__(self, o):
        p = (self.lo * o.lo, self.lo * o.hi, self.hi * o.lo, self.hi * o.hi)
        return Range(min(p), max(p))

    def square(self):
        m = max(abs(self.lo), abs(self.hi))
        low = 0.0 if self.lo <= 0 <= self.hi else min(self.lo ** 2, self.hi ** 2)
        return Range(low, m * m)

    def union(self, o):
        return Range(min(self.lo, o.lo), max(self.hi, o.hi))

    def intersect(self, o):
        return Range(max(self.lo, o.lo), min(self.hi, o.hi))

    @property
    def mag(self) -> float:
        return max(abs(self.lo), abs(self.hi))

    def sym(self):
        return Range(-self.mag, self.mag)


def _input_ranges(graph: Graph, robot: Robot) -> dict[str, Range]:
    R = robot.l2 + robot.l3
    reach = R + robot.l4
    r = {"px": Range(-reach, reach), "py": Range(-reach, reach),
         "pz": Range(robot.l1 - reach, robot.l1 + reach)}
    for k in graph.inputs:
        if k not in r:
            r[k] = Range(-math.pi, math.pi) if k.startswith("cur") else Range(-1.0, 1.0)
    return r


def _reachable_bounds(robot: Robot) -> dict[str, Range]:
    """Geometric ranges of values of a reachable pose (derivations in ikcordic.ik.fit): the wrist
    centre within R of the shoulder, H1 = 2 l2 l3 s3, |rho| = |H4| <= R, and |H5|, |H6| <= R^2
    by Cauchy-Schwarz ((H2, H3) and (l1 - pwz, H4) both have the shoulder-wrist length)."""
    l1, l2, l3 = robot.l1, robot.l2, robot.l3
    R, K, k = l2 + l3, l2 * l2 + l3 * l3, 2 * l2 * l3
    return {"pwx": Range(-R, R), "pwy": Range(-R, R), "pwz": Range(l1 - R, l1 + R),
            "l1_minus_pwz": Range(-R, R), "H1_y": Range(-K, R * R - K),
            "H1_xy": Range(-K, R * R - K), "H1": Range(-k, k),
            "rho": Range(0.0, R), "H4": Range(-R, R),
            "H5": Range(-R * R, R * R), "H6": Range(-R * R, R * R)}


def analyse(graph: Graph, robot: Robot) -> dict[str, dict]:
    """value name -> {"lo", "hi", "node", "op", "on_err", "raw_lo", "raw_hi"}."""
    rng = _input_ranges(graph, robot)
    for k, v in graph.consts.items():
        rng[k] = Range(v, v)
    reach = _reachable_bounds(robot)
    out = {}
    for n in graph.nodes:
        a = [rng[x] for x in n.args]
        op = n.op
        if op is Op.CROT:
            m = math.hypot(a[0].mag, a[1].mag)
            res = (Range(-m, m), Range(-m, m), None)
        elif op is Op.CVEC:
            res = (Range(0.0, math.hypot(a[0].mag, a[1].mag)), None,
                   a[2] + Range(-math.pi, math.pi))
        elif op is Op.HVEC:
            res = (Range(0.0, max(a[0].hi, 0.0)), None, None)   # its angle is never used
        else:
            same = len(n.args) >= 2 and n.args[0] == n.args[1]
            prod = (a[0].square() if same else a[0] * a[1]) if op in (Op.MUL, Op.MAC) else None
            res = ({Op.ADD: lambda: a[0] + a[1], Op.SUB: lambda: a[0] - a[1],
                    Op.NEG: lambda: -a[0], Op.MUL: lambda: prod,
                    Op.MAC: lambda: prod + a[2], Op.CNEG: lambda: a[0].sym(),
                    Op.SEL: lambda: a[0].union(a[1]),
                    Op.ASUB: lambda: Range(-math.pi, math.pi)}[op](),)
        for name, r in zip(n.outs, res):
            if name is None or r is None:
                continue
            used = r.intersect(reach[name]) if name in reach else r
            rng[name] = used
            out[name] = {"node": n.name, "op": op.name, "on_err": n.on_err,
                         "lo": used.lo, "hi": used.hi, "raw_lo": r.lo, "raw_hi": r.hi}
    return out


def _int_bits(mag: float, frac: int) -> int:
    bits = 1
    while Fixed(bits + 1 + frac, frac).overflows(mag) or Fixed(bits + 1 + frac, frac).overflows(-mag):
        bits += 1
    return bits


def check_ranges(graph: Graph, robot: Robot, fmt: Fixed, margin_lsb: int = 16) -> dict:
    """Analyse and refuse (RangeError) if a node that must not saturate can; returns the
    analysis with the integer bits each value needs."""
    res = analyse(graph, robot)
    bad = []
    for name, r in res.items():
        mag = max(abs(r["lo"]), abs(r["hi"])) + margin_lsb * fmt.lsb
        r["int_bits"] = _int_bits(mag, fmt.frac)
        r["fits"] = r["int_bits"] <= fmt.int_bits
        if not r["fits"] and r["on_err"] == "fail":
            bad.append(f"{name} (node {r['node']}) reaches +-{mag:.4g}, needs {r['int_bits']} "
                       f"integer bits")
    if bad:
        raise RangeError(f"{fmt.name} is too narrow for robot {robot.name!r}: "
                         + "; ".join(bad) + "; use fewer fraction bits (--frac) or a wider "
                         "--width")
    return res


def ranges_json(res: dict, fmt: Fixed) -> str:
    return json.dumps({"format": fmt.name, "values": res}, indent=1, sort_keys=True) + "\n"
