"""The CORDIC's iteration schedule and angle tables, computed from the configuration (nothing is
typed in)."""

from __future__ import annotations

import math

from ikcordic.cores.fixed import CoreConfig

__all__ = ["hyperbolic_indices", "z_frac", "angle_code", "arctan_table", "arctanh_table",
           "ln2_table"]


def _repeats(last: int) -> list[int]:
    """Hyperbolic indices that must be done twice for convergence: 4, 13, 40, ... (3k + 1)."""
    out, k = [], 4
    while k <= last:
        out.append(k)
        k = 3 * k + 1
    return out


def hyperbolic_indices(cfg: CoreConfig) -> list[int]:
    """Hyperbolic iteration indices in pipeline order: 1 .. iterations-1, 4, 13, 40 twice."""
    last = cfg.iterations - 1
    return sorted(list(range(1, last + 1)) + _repeats(last))


# The z path's fraction bits. A rotation by a z that is off by dz moves a vector of length r
# by r * dz, so the angle must be finer than the output LSB by the largest r the format
# holds (2^int_bits): with Q3.12's 3 integer bits, frac + guard bits do that; every further
# integer bit needs one more angle bit.
_ANGLE_INT_BITS = 3


def z_frac(cfg: CoreConfig) -> int:
    """Fraction bits of the internal angle (z) format."""
    return cfg.frac + cfg.guard_bits + max(0, cfg.fmt.int_bits - _ANGLE_INT_BITS)


def angle_code(theta: float, frac: int) -> int:
    """Angle -> code in the internal z format, with the project's rounding (half up)."""
    return int(math.floor(theta * (1 << frac) + 0.5))


def arctan_table(cfg: CoreConfig) -> list[int]:
    """ArcTan-Table: atan(2^-i) for i = 0 .. iterations-1, in internal z LSBs."""
    fz = z_frac(cfg)
    return [angle_code(math.atan(2.0 ** -i), fz) for i in range(cfg.iterations)]


def arctanh_table(cfg: CoreConfig) -> list[int]:
    """ArcTanh-Table: atanh(2^-i) for every hyperbolic index, in internal z LSBs."""
    fz = z_frac(cfg)
    return [angle_code(math.atanh(2.0 ** -i), fz) for i in hyperbolic_indices(cfg)]


def ln2_table(cfg: CoreConfig) -> list[int]:
    """j * ln 2 for the hyperbolic-vectoring argument scaling, j = 0 .. width/2 + 1."""
    fz = z_frac(cfg)
    return [angle_code(j * math.log(2), fz) for j in range(cfg.width // 2 + 2)]
