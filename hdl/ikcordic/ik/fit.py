"""Does a robot fit a fixed-point format? Geometric bounds of the IK's values.

For every reachable pose (wrist centre within R = l2 + l3 of the shoulder) the values of the
IK data flow obey bounds that follow from the geometry, not from sampling:

- pose inputs:  |px|, |py| <= R + l4,  |pz| <= |l1| + R + l4 (the host must be able to write
  every reachable pose); pw:  |pwx|, |pwy|, |l1 - pwz| <= R, |pwz| <= |l1| + R;
- H1 and its partial sums: -(l2^2 + l3^2) <= ... <= R^2 - (l2^2 + l3^2) = 2 l2 l3;
- H5, H6 (and the products inside them): Cauchy-Schwarz on (H2, H3), whose length is the
  shoulder-wrist distance <= R, and (l1 - pwz, H4), of length <= R: |H5|, |H6| <= R^2;
- the constants l1, -l4, -(l2^2 + l3^2), 2 l2 l3, l2, 1 / (2 l2);
- angles and current joints: |.| <= pi.

Each bound is checked with a margin (MARGIN_REL, MARGIN_LSB) for the rounding of the
fixed-point chain (measured: H1 exceeds its exact bound by up to ~4 LSB). Values beyond these
only occur for unreachable poses, which the data flow reports as such
(its position nodes treat saturation as "out of reach"). A robot is accepted when every bound
fits the format; otherwise the message names the value and the integer bits it needs.
The exhaustive interval analysis over every node is ``ikcordic.ik.ranges``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from ikcordic.cores.fixed import Fixed
from ikcordic.robot import Robot

__all__ = ["Workspace", "bounds", "int_bits_for", "check_fits", "FitError", "MARGIN_REL", "MARGIN_LSB"]

MARGIN_REL = 0.01
MARGIN_LSB = 16


class FitError(ValueError):
    """The robot's IK values do not fit the format; the message says what to change."""


@dataclass(frozen=True)
class Workspace:
    """The geometry every bound of a reachable pose comes from (here and in ik.ranges)."""
    l1: float
    R: float        # l2 + l3: the wrist centre is at most this far from the shoulder
    K: float        # l2^2 + l3^2
    k: float        # 2 l2 l3: |H1| <= k
    reach: float    # R + l4: the tool point's distance from the shoulder

    @classmethod
    def of(cls, robot: Robot) -> "Workspace":
        l2, l3 = robot.l2, robot.l3
        return cls(robot.l1, l2 + l3, l2 * l2 + l3 * l3, 2 * l2 * l3, l2 + l3 + robot.l4)


def bounds(robot: Robot) -> dict[str, float]:
    """Largest magnitude of each group of values, for reachable poses."""
    w = Workspace.of(robot)
    return {
        "pose position (px, py, pz)": abs(w.l1) + w.reach,
        "wrist centre (pwx, pwy, pwz)": abs(w.l1) + w.R,
        "H1 partial sums (l2^2 + l3^2)": w.K,
        "H1 = 2 l2 l3 s3": w.k,
        "H5, H6 (<= (l2 + l3)^2)": w.R * w.R,
        "constant 1 / (2 l2)": 1 / (2 * robot.l2),
        "angles (pi)": math.pi,
    }


def int_bits_for(v: float, frac: int) -> int:
    """Integer bits (without sign) so that code(v) does not saturate."""
    bits = 1
    while Fixed(bits + 1 + frac, frac).overflows(v) or Fixed(bits + 1 + frac, frac).overflows(-v):
        bits += 1
    return bits


def check_fits(robot: Robot, fmt: Fixed) -> None:
    """Raise FitError unless every bound fits ``fmt``."""
    problems = []
    need = fmt.int_bits
    for name, exact in bounds(robot).items():
        b = exact * (1 + MARGIN_REL) + MARGIN_LSB * fmt.lsb
        if fmt.overflows(b) or fmt.overflows(-b):
            bits = int_bits_for(b, fmt.frac)
            need = max(need, bits)
            problems.append(f"{name} reaches {exact:.4g} (+ rounding margin), beyond "
                            f"{fmt.name}'s range "
                            f"+-{fmt.max_value:.4g} (needs {bits} integer bits)")
    if problems:
        from ikcordic.contract import SPACE
        frac = fmt.width - 1 - need
        width = need + 1 + max(fmt.frac, SPACE.min_frac)
        if frac >= SPACE.min_frac:
            hint = f"use --frac {frac} (Q{need}.{frac}) or a wider --width, or shorter links"
        elif width <= SPACE.max_width:
            hint = f"use --width {width} (Q{need}.{width - 1 - need}), or shorter links"
        else:
            hint = (f"no accepted format holds it ({need} integer bits and {SPACE.min_frac} "
                    f"fraction bits exceed {SPACE.max_width} bits): use shorter links")
        raise FitError(f"robot {robot.name!r} does not fit {fmt.name}: " + "; ".join(problems)
                       + f"; {hint}")
