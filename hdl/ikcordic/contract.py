"""The accuracy contract: which core configurations the tools accept, and what each promises.

A configuration is (width, frac, iterations, guard bits). The tools (``ikcordic generate``,
``ik --model fixed|rtl``) accept exactly the configurations inside :data:`SPACE` (and, for
a robot, those whose IK values fit: ``ikcordic.ik.fit`` and ``ikcordic.ik.ranges``). Every
accepted configuration promises :data:`CORDIC_BOUND` and :data:`IK_BOUND`, in LSB of its own format,
so more fraction bits always mean a smaller absolute error.

Why each limit (measured with ``ikcordic.tools.accuracy``: ``make accuracy`` writes the table
in docs/cordic.md, ``make sweep`` checks configurations drawn across the space):

- ``width`` 11..28: the bit-exact models compute in int64 and the CORDIC's post-normalising
  product has 2 * (width + 2) bits; 11 bits is the narrowest word with a sign, 2 integer
  bits and 8 fraction bits (below).
- ``frac`` <= width - 3: two integer bits, for angles up to +-pi (the CORDIC's z).
- ``frac`` >= 8: the fixed-point singular bands are 4 LSB wide (``ik.solvers.FIXED_TOL_LSB``)
  and the workspace boundary is blurred by a few LSB of H1, i.e. by ~sqrt(LSB) in cos
  theta3: at frac 4, 13 % of regular poses came back singular, at frac 6 0.25 % (1.5 % for
  a half-size arm) unreachable.
- ``iterations`` >= width + 1: after n micro-rotations the residual angle is ~2^-(n-1) rad,
  i.e. 2^(width-n) LSB on a full-scale vector; at width + 0 the rotation modes exceed 2 LSB.
  At most the angle format's fraction bits + 2: later ArcTan entries round to zero, so
  further iterations add latency and nothing else.
- ``guard_bits`` 5..8: with 4 the micro-rotations' rounding takes the rotation modes to
  2.08 LSB at width 28 (3.1 with 3 guard bits); beyond 8 nothing improves measurably.
"""

from __future__ import annotations

from dataclasses import dataclass

from ikcordic.cores.fixed import CoreConfig, Fixed

__all__ = ["Space", "SPACE", "ConfigError", "CordicBound", "CORDIC_BOUND", "IKBound",
           "IK_BOUND", "Regular", "REGULAR", "accepted", "DEFAULT_WIDTH", "default_config", "default_frac",
           "max_iterations", "add_config_arguments", "config_from_args"]


class ConfigError(ValueError):
    """A configuration outside the accepted space; the message names the limit and what
    to use instead."""


@dataclass(frozen=True)
class Space:
    max_width: int = 28
    min_frac: int = 8
    min_int_bits: int = 2           # angles up to +-pi
    extra_iterations: int = 1       # iterations >= width + this
    min_guard_bits: int = 5
    max_guard_bits: int = 8

    @property
    def min_width(self) -> int:
        return 1 + self.min_int_bits + self.min_frac


SPACE = Space()


def max_iterations(width: int, frac: int, guard_bits: int) -> int:
    """The last useful iteration count (see the module doc)."""
    from ikcordic.cores.cordic import z_frac
    return z_frac(CoreConfig(Fixed(width, frac), 1, guard_bits)) + 2


#: The paper's word width: the default of every command and of :func:`default_config`.
DEFAULT_WIDTH = 16


def default_frac(width: int) -> int:
    """--frac when not given: three integer bits (Q3.(width-4)), but never below the minimum."""
    return max(SPACE.min_frac, width - 4)


def default_config(width: int = DEFAULT_WIDTH, frac: int | None = None) -> CoreConfig:
    """The documented configuration of a width, the one rule for every default: Q3.(width-4)
    (the paper's three integer bits; :func:`default_frac`), width + 2 iterations, 5 guard bits.
    Width 16 is the paper's Q3.12 with 18 (``CoreConfig()``'s defaults, checked by
    tests/test_contract.py)."""
    frac = default_frac(width) if frac is None else frac
    return CoreConfig(Fixed(width, frac), width + 2, 5)


def _int(name: str, v) -> int:
    if isinstance(v, bool) or not isinstance(v, int):
        raise ConfigError(f"--{name} takes a whole number, got {v!r}: use an integer")
    return v


def accepted(width: int = DEFAULT_WIDTH, frac: int | None = None, iterations: int | None = None,
             guard_bits: int | None = None) -> CoreConfig:
    """The :class:`CoreConfig` of these numbers, or :class:`ConfigError` naming the limit.

    ``frac``, ``iterations`` and ``guard_bits`` default to the width's documented values
    (:func:`default_config`)."""
    s = SPACE
    width = _int("width", width)
    frac = default_frac(width) if frac is None else frac
    if not s.min_width <= width <= s.max_width:
        raise ConfigError(f"--width {width} is outside {s.min_width}..{s.max_width}: use a "
                          f"width in that range (16 is the paper's)")
    frac = _int("frac", frac)
    if frac < s.min_frac:
        raise ConfigError(
            f"--frac {frac} is below {s.min_frac}: the singular bands (a few LSB) would cover "
            f"part of the regular workspace; use --frac {s.min_frac} or more")
    if frac > width - 1 - s.min_int_bits:
        raise ConfigError(
            f"--frac {frac} leaves fewer than {s.min_int_bits} integer bits in a {width}-bit word "
            f"(angles reach +-pi): use --frac {width - 1 - s.min_int_bits} or less"
            + (f", or --width {frac + 1 + s.min_int_bits} or more"
               if frac + 1 + s.min_int_bits <= s.max_width else ""))
    d = default_config(width, frac)
    guard_bits = d.guard_bits if guard_bits is None else _int("guard-bits", guard_bits)
    if not s.min_guard_bits <= guard_bits <= s.max_guard_bits:
        raise ConfigError(
            f"--guard-bits {guard_bits} is outside {s.min_guard_bits}..{s.max_guard_bits}: fewer "
            f"let the rounding exceed the {CORDIC_BOUND.max_lsb:g} LSB contract, more gain "
            f"nothing; use --guard-bits {d.guard_bits}")
    iterations = d.iterations if iterations is None else _int("iterations", iterations)
    lo, hi = width + s.extra_iterations, max_iterations(width, frac, guard_bits)
    if not lo <= iterations <= hi:
        why = (f"fewer leave a residual angle above the {CORDIC_BOUND.max_lsb:g} LSB contract "
               f"on full-scale vectors" if iterations < lo else
               "more only add latency (the ArcTan table's entries are zero from there)")
        raise ConfigError(f"--iterations {iterations} is outside {lo}..{hi} for a {width}-bit "
                          f"word with {guard_bits} guard bits: {why}; use --iterations "
                          f"{min(max(d.iterations, lo), hi)}")
    return CoreConfig(fmt=Fixed(width, frac), iterations=iterations, guard_bits=guard_bits)


@dataclass(frozen=True)
class CordicBound:
    """Every mode, every accepted configuration, over the mode's documented domain."""
    max_lsb: float = 2.0
    mean_lsb: float = 0.5


CORDIC_BOUND = CordicBound()


@dataclass(frozen=True)
class IKBound:
    """Bit-exact IK against the float golden model, on reachable poses away from the
    singular bands (:data:`REGULAR`): FK of the fixed-point joints vs the pose, and the
    joints themselves, in LSB of the format. Every such pose is solved (status ok).

    For an arm shorter than the paper's (l2 + l3 < :attr:`reach`) the bounds grow with
    ``reach / (l2 + l3)``: the joint angles come from positions, and an LSB of position is
    more angle on a shorter arm (measured: the paper arm at half size doubles them)."""
    position_max: float = 8.0          # max |p - p_fk| component
    position_mean: float = 1.25
    rotation_max: float = 16.0         # max |R - R_fk| entry
    rotation_mean: float = 1.25
    #: per joint theta1..theta6; theta4 and theta6 carry the 1/|sin theta5| of the wrist
    joint_max: tuple = (16.0, 48.0, 32.0, 160.0, 48.0, 160.0)
    joint_mean: float = 2.5
    reach: float = 1.9                 # the paper arm's l2 + l3, m

    def scale(self, robot) -> float:
        return max(1.0, self.reach / (robot.l2 + robot.l3))


IK_BOUND = IKBound()


@dataclass(frozen=True)
class Regular:
    """"Away from the singular bands": the joint vectors the IK contract is stated on."""
    min_abs_s5: float = 0.2            # wrist: |sin theta5|
    min_abs_c3: float = 0.2            # elbow: |cos theta3| (arm not stretched or folded) ...
    boundary_lsb: float = 32.0         # ... and H1 at least this many LSB from +-2 l2 l3
    min_wrist_radius: float = 0.1      # shoulder: wrist centre's distance from the base axis, m

    def min_abs_c3_for(self, robot, fmt: Fixed) -> float:
        """The elbow band of a format: 2 l2 l3 (1 - |s3|) >= boundary_lsb LSB, i.e.
        |c3| >= ~sqrt(boundary_lsb * LSB / (l2 l3)) (0.2 for Q3.12 and wider)."""
        k = 2 * robot.l2 * robot.l3
        s3 = max(0.0, 1 - self.boundary_lsb * fmt.lsb / k)
        return max(self.min_abs_c3, (1 - s3 * s3) ** 0.5)


REGULAR = Regular()


def add_config_arguments(parser, what: str = "") -> None:
    """The four configuration options, declared once for every command that takes them.
    Unset, frac, iterations and guard bits follow the width (:func:`default_config`)."""
    d = default_config()
    note = f" {what}" if what else ""
    parser.add_argument("--width", type=int, default=d.width, metavar="W",
                        help=f"word width in bits, {SPACE.min_width}..{SPACE.max_width}"
                             f"{note} (default: {d.width})")
    parser.add_argument("--frac", type=int, default=None, metavar="F",
                        help=f"fraction bits, >= {SPACE.min_frac} (default: width - 4, i.e. "
                             f"Q3.{d.frac} at {d.width} bits, and at least {SPACE.min_frac})")
    parser.add_argument("--iterations", type=int, default=None, metavar="N",
                        help=f"CORDIC iterations, width + {SPACE.extra_iterations} or more "
                             f"(default: width + 2 = {d.iterations})")
    parser.add_argument("--guard-bits", type=int, default=None, metavar="G",
                        help=f"CORDIC guard bits, {SPACE.min_guard_bits}..{SPACE.max_guard_bits}"
                             f" (default: {d.guard_bits})")


def config_from_args(args) -> CoreConfig:
    """The accepted configuration of parsed :func:`add_config_arguments` options."""
    return accepted(args.width, args.frac, args.iterations, args.guard_bits)
