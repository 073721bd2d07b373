"""The one fixed-point definition of the project.

Every model, every core, the docs and the C header take their number format from here.

Format: two's complement, ``width`` bits of which ``frac`` are fraction bits. The paper's
default is 16-bit Q3.12 (1 sign, 3 integer, 12 fraction bits): range [-8, 8 - 2^-12].

Rounding rule (the only one in the project): *round half up*, i.e. ``floor(v + 1/2)`` in
units of the destination LSB. In hardware this is "add half an LSB, then arithmetic shift
right", one adder and no sign logic; in NumPy it is :func:`round_shift`.

Saturation rule (the only one): a value outside the representable range is clamped to the
nearest end (``min_code`` or ``max_code``) and the operation reports an overflow flag, which
the cores raise as ``err``. Nothing wraps silently.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Fixed", "Q3_12", "CoreConfig", "round_shift", "saturate"]


@dataclass(frozen=True)
class Fixed:
    """A signed fixed-point format: ``width`` bits in all, ``frac`` of them after the point."""

    width: int = 16
    frac: int = 12

    def __post_init__(self):
        if not isinstance(self.width, int) or not isinstance(self.frac, int):
            raise TypeError("Fixed(width, frac) takes integers")
        if self.width < 2:
            raise ValueError(f"width must be at least 2 bits, got {self.width}")
        if not 0 <= self.frac <= self.width - 2:
            raise ValueError(
                f"frac must be in 0..width-2 (one sign bit and at least one integer bit), "
                f"got width={self.width}, frac={self.frac}")

    @property
    def int_bits(self) -> int:
        """Integer bits, not counting the sign bit (3 for Q3.12)."""
        return self.width - 1 - self.frac

    @property
    def name(self) -> str:
        return f"Q{self.int_bits}.{self.frac}"

    @property
    def lsb(self) -> float:
        return 2.0 ** -self.frac

    @property
    def min_code(self) -> int:
        return -(1 << (self.width - 1))

    @property
    def max_code(self) -> int:
        return (1 << (self.width - 1)) - 1

    @property
    def min_value(self) -> float:
        return self.min_code * self.lsb

    @property
    def max_value(self) -> float:
        return self.max_code * self.lsb

    def to_code(self, x, *, check: bool = True) -> np.ndarray:
        """Float -> code with the project's rounding and saturation rules.

        Non-finite input raises ``ValueError`` (there is no code for it). Out-of-range input
        saturates; use :meth:`overflows` to find out which elements did.
        """
        x = np.asarray(x, dtype=np.float64)
        if check and not np.all(np.isfinite(x)):
            raise ValueError("cannot convert NaN or inf to a fixed-point code")
        v = np.floor(x * (1 << self.frac) + 0.5)
        return np.clip(v, self.min_code, self.max_code).astype(np.int64)

    def overflows(self, x) -> np.ndarray:
        """True where :meth:`to_code` would saturate."""
        v = np.floor(np.asarray(x, dtype=np.float64) * (1 << self.frac) + 0.5)
        return (v < self.min_code) | (v > self.max_code)

    def to_float(self, code) -> np.ndarray:
        return np.asarray(code, dtype=np.int64).astype(np.float64) * self.lsb

    def wrap(self, code) -> np.ndarray:
        """Reinterpret integers as ``width``-bit two's complement (what a bus readback gives)."""
        c = np.asarray(code, dtype=np.int64)
        m = 1 << self.width
        return ((c + (m >> 1)) % m) - (m >> 1)

    def to_unsigned(self, code) -> np.ndarray:
        """Code -> the raw ``width``-bit pattern (for buses and simulators)."""
        return np.asarray(code, dtype=np.int64) & ((1 << self.width) - 1)


Q3_12 = Fixed(16, 12)


def round_shift(v, n: int) -> np.ndarray:
    """Arithmetic shift right by ``n`` with the project's rounding rule (round half up).

    Bit-exact with the hardware's ``(v + (1 << (n - 1))) >> n``. ``n <= 0`` shifts left.
    """
    v = np.asarray(v, dtype=np.int64)
    if n <= 0:
        return v << (-n)
    return (v + (1 << (n - 1))) >> n


def saturate(v, fmt: Fixed) -> tuple[np.ndarray, np.ndarray]:
    """Clamp integer codes to ``fmt``; returns ``(codes, overflow_mask)``."""
    v = np.asarray(v, dtype=np.int64)
    over = (v < fmt.min_code) | (v > fmt.max_code)
    return np.clip(v, fmt.min_code, fmt.max_code), over


@dataclass(frozen=True)
class CoreConfig:
    """Parameters shared by every core: the number format, CORDIC iterations, guard bits.

    The defaults are chosen from the measured accuracy table (``python -m ikcordic.tools.accuracy``,
    reproduced in ``docs/cordic.md``): with Q3.12, 18 iterations and 5 guard bits every CORDIC
    mode stays within 2 LSB max and 1 LSB mean over its documented domain. 16 iterations
    leave the residual rotation angle (up to 2^-15 rad, i.e. 1 LSB at full scale) as the
    largest error in the rotation modes; fewer than 5 guard bits let the rounding of the
    micro-rotations and the angle tables add more than 1 LSB.
    """

    fmt: Fixed = Q3_12
    iterations: int = 18
    guard_bits: int = 5

    def __post_init__(self):
        if self.iterations < 1:
            raise ValueError(f"iterations must be >= 1, got {self.iterations}")
        if self.guard_bits < 0:
            raise ValueError(f"guard_bits must be >= 0, got {self.guard_bits}")

    @property
    def width(self) -> int:
        return self.fmt.width

    @property
    def frac(self) -> int:
        return self.fmt.frac
