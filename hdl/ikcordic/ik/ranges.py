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
R of the shoulder, H1 within +-2 l2 l3, |rho| = H4 within R, H5 and H6 of both elbows within +-R^2). Every node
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
from ikcordic.ik.fit import Workspace, int_bits_for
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
    w = Workspace.of(robot)
    r = {"px": Range(-w.reach, w.reach), "py": Range(-w.reach, w.reach),
         "pz": Range(w.l1 - w.reach, w.l1 + w.reach)}
    for k in graph.inputs:
        if k not in r:
            # angles: the current joints, the joints a check takes (ik.fkcheck.FK_INPUTS)
            angle = k.startswith(("cur", "fk_q"))
            r[k] = Range(-math.pi, math.pi) if angle else Range(-1.0, 1.0)
    return r


def _reachable_bounds(robot: Robot) -> dict[str, Range]:
    """Geometric ranges of values of a reachable pose (derivations in ikcordic.ik.fit): the wrist
    centre within R of the shoulder, H1 = 2 l2 l3 s3, |rho| = |H4| <= R, and |H5|, |H6| <= R^2
    by Cauchy-Schwarz ((H2, H3) and (l1 - pwz, H4) both have the shoulder-wrist length).
    Keyed by value name: :func:`analyse` refuses a name the graph does not have."""
    w = Workspace.of(robot)
    R, K, k, l1 = w.R, w.K, w.k, w.l1
    return {"pwx": Range(-R, R), "pwy": Range(-R, R), "pwz": Range(l1 - R, l1 + R),
            "l1_minus_pwz": Range(-R, R), "H1_y": Range(-K, R * R - K),
            "H1_xy": Range(-K, R * R - K), "H1": Range(-k, k),
            "rho": Range(0.0, R),       # = H4 of shoulder 0
            **{f"H{i}{x}": Range(-R * R, R * R) for i in (5, 6) for x in ("", "_e1")}}


def analyse(graph: Graph, robot: Robot, geometric: bool = True) -> dict[str, dict]:
    """value name -> {"lo", "hi", "node", "op", "on_err", "raw_lo", "raw_hi"}.
    ``geometric``: use the IK graph's geometric bounds (a graph without its values, such as
    the forward-kinematics check alone, is analysed with the intervals only)."""
    rng = _input_ranges(graph, robot)
    for k, v in graph.consts.items():
        rng[k] = Range(v, v)
    reach = _reachable_bounds(robot) if geometric else {}
    defined = {o for n in graph.nodes for o in n.outs if o is not None}
    if set(reach) - defined:   # a renamed value would silently lose its bound
        raise ValueError(f"geometric bounds for values the graph does not have: "
                         f"{sorted(set(reach) - defined)}")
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
                    Op.ASUB: lambda: Range(-math.pi, math.pi),
                    Op.ADIST: lambda: Range(0.0, math.pi)}[op](),)
        for name, r in zip(n.outs, res):
            if name is None or r is None:
                continue
            used = r.intersect(reach[name]) if name in reach else r
            rng[name] = used
            out[name] = {"node": n.name, "op": op.name, "on_err": n.on_err,
                         "lo": used.lo, "hi": used.hi, "raw_lo": r.lo, "raw_hi": r.hi}
    return out


def check_ranges(graph: Graph, robot: Robot, fmt: Fixed, margin_lsb: int = 16,
                 geometric: bool = True) -> dict:
    """Analyse and refuse (RangeError) if a node that must not saturate can; returns the
    analysis with the integer bits each value needs."""
    res = analyse(graph, robot, geometric)
    bad = []
    for name, r in res.items():
        mag = max(abs(r["lo"]), abs(r["hi"])) + margin_lsb * fmt.lsb
        r["int_bits"] = int_bits_for(mag, fmt.frac)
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
