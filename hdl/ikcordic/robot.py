"""The robot: the paper's D-H Table 1 with link lengths and optional joint limits.

A robot file is TOML::

    name = "myarm"            # optional
    [links]                   # metres
    l1 = 0.45                 # d1
    l2 = 1.00                 # a2 = -l2
    l3 = 0.90                 # d4
    l4 = 0.18                 # d6 (wrist centre to tool point, along a)
    [limits]                  # optional, radians, any subset of q1..q6
    q2 = [-3.0, 0.5]

``Robot.load("paper")`` picks a robot shipped with the package, anything else is a path.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path

import numpy as np

__all__ = ["Robot", "RobotError", "BUILTIN_ROBOTS", "N_JOINTS"]

#: The arm's joints (a six-joint arm with a spherical wrist): every joint vector, the joint
#: registers and the joint columns have this many.
N_JOINTS = 6
BUILTIN_ROBOTS = ("paper",)
_LINKS = ("l1", "l2", "l3", "l4")
_JOINTS = tuple(f"q{i}" for i in range(1, N_JOINTS + 1))


class RobotError(ValueError):
    """A robot file that cannot be used; the message names the file and the field."""


@dataclass(frozen=True)
class Robot:
    l1: float
    l2: float
    l3: float
    l4: float
    name: str = "custom"
    #: (6, 2) array of [lo, hi] in radians, or None for no limits at all.
    #: A joint without limits in the file gets [-inf, inf].
    limits: np.ndarray | None = field(default=None, compare=False)

    def __post_init__(self):
        for k in _LINKS:
            v = getattr(self, k)
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v):
                raise RobotError(f"link {k} must be a finite number of metres, got {v!r}")
        if self.l2 <= 0 or self.l3 <= 0:
            raise RobotError(f"links l2 and l3 must be positive, got l2={self.l2}, l3={self.l3}")
        if self.l4 < 0:
            raise RobotError(f"link l4 must be >= 0, got {self.l4}")

    # Modified (Craig) D-H parameters, rows (a_{i-1}, alpha_{i-1}, d_i) of Table 1.
    @property
    def dh(self) -> tuple[tuple[float, float, float], ...]:
        h = math.pi / 2
        return ((0.0, 0.0, self.l1),
                (0.0, -h, 0.0),
                (-self.l2, math.pi, 0.0),
                (0.0, -h, self.l3),
                (0.0, h, 0.0),
                (0.0, -h, self.l4))

    @property
    def reach(self) -> float:
        """Largest distance of the wrist centre from the shoulder (l2 + l3)."""
        return self.l2 + self.l3

    @classmethod
    def load(cls, spec: str | Path = "paper") -> "Robot":
        spec = str(spec)
        if spec in BUILTIN_ROBOTS:
            text = resources.files("ikcordic").joinpath(f"robots/{spec}.toml").read_text()
            return cls.from_toml(text, source=f"<builtin robot {spec}>")
        path = Path(spec)
        if not path.is_file():
            raise RobotError(
                f"robot {spec!r}: no such file (built-in robots: {', '.join(BUILTIN_ROBOTS)})")
        try:
            text = path.read_text()
        except (OSError, UnicodeDecodeError) as e:
            raise RobotError(f"{spec}: cannot read: {e}") from None
        return cls.from_toml(text, source=spec)

    @classmethod
    def from_toml(cls, text: str, source: str = "<robot>") -> "Robot":
        try:
            doc = tomllib.loads(text)
        except tomllib.TOMLDecodeError as e:
            raise RobotError(f"{source}: not valid TOML: {e}") from None
        unknown = set(doc) - {"name", "links", "limits"}
        if unknown:
            raise RobotError(f"{source}: unknown key(s) {sorted(unknown)}; "
                             "expected name, [links], [limits]")
        links = doc.get("links")
        if not isinstance(links, dict):
            raise RobotError(f"{source}: missing table [links] with l1, l2, l3, l4")
        missing = [k for k in _LINKS if k not in links]
        extra = sorted(set(links) - set(_LINKS))
        if missing or extra:
            raise RobotError(f"{source}: [links] needs exactly l1, l2, l3, l4"
                             + (f"; missing {missing}" if missing else "")
                             + (f"; unknown {extra}" if extra else ""))
        limits = None
        if "limits" in doc:
            limits = _parse_limits(doc["limits"], source)
        name = doc.get("name", Path(source).stem if not source.startswith("<") else "custom")
        if not isinstance(name, str):
            raise RobotError(f"{source}: name must be a string")
        try:
            return cls(**{k: links[k] for k in _LINKS}, name=name, limits=limits)
        except RobotError as e:
            raise RobotError(f"{source}: {e}") from None

    def constants_checksum(self) -> int:
        """16-bit checksum of the link lengths (for the co-processor's ID register)."""
        import zlib
        text = ",".join(f"{getattr(self, k):.9f}" for k in _LINKS)
        return zlib.crc32(text.encode()) & 0xFFFF


def _parse_limits(tab, source) -> np.ndarray:
    if not isinstance(tab, dict):
        raise RobotError(f"{source}: [limits] must be a table of q1..q6 = [lo, hi]")
    extra = sorted(set(tab) - set(_JOINTS))
    if extra:
        raise RobotError(f"{source}: [limits] has unknown joint(s) {extra}; use q1..q6")
    lim = np.tile([-np.inf, np.inf], (N_JOINTS, 1))
    for i, q in enumerate(_JOINTS):
        if q not in tab:
            continue
        v = tab[q]
        ok = (isinstance(v, list) and len(v) == 2
              and all(isinstance(e, (int, float)) and not isinstance(e, bool) for e in v))
        if not ok or not all(math.isfinite(e) for e in v):
            raise RobotError(f"{source}: limits.{q} must be [lo, hi] in radians, got {v!r}")
        lo, hi = float(v[0]), float(v[1])
        if not lo < hi:
            raise RobotError(f"{source}: limits.{q} needs lo < hi, got [{lo}, {hi}]")
        lim[i] = lo, hi
    return lim
