"""The four functions of the CORDIC core: their port encoding (``mode``, ``ori``), their
post-normalisation class, and the float reference of the true functions they approximate."""

from __future__ import annotations

import enum

import numpy as np
from amaranth.hdl import Cat, Value

__all__ = ["Mode", "Ori", "Function", "post_class", "by_post_class", "cordic_reference"]


class Mode(enum.IntEnum):
    """``mode`` port: the coordinate system (the paper's m)."""
    CIRCULAR = 0      # m = +1
    HYPERBOLIC = 1    # m = -1


class Ori(enum.IntEnum):
    """``ori`` port: which coordinate the iterations drive to zero."""
    ROTATION = 0      # drive Z to 0, delta_i = sign(Z_i)
    VECTORING = 1     # drive Y to 0, delta_i = -sign(Y_i)


class Function(enum.Enum):
    """The four functions of the core: (mode, ori), named as in docs/cordic.md."""
    CIRC_ROT = (Mode.CIRCULAR, Ori.ROTATION)
    CIRC_VEC = (Mode.CIRCULAR, Ori.VECTORING)
    HYP_VEC = (Mode.HYPERBOLIC, Ori.VECTORING)
    HYP_ROT = (Mode.HYPERBOLIC, Ori.ROTATION)

    @property
    def mode(self) -> Mode:
        return self.value[0]

    @property
    def ori(self) -> Ori:
        return self.value[1]

    @property
    def label(self) -> str:
        """Short name: circ-rot, circ-vec, hyp-vec, hyp-rot."""
        return self.name.lower().replace("_", "-")

    @property
    def title(self) -> str:
        return {"circ": "circular", "hyp": "hyperbolic"}[self.label.split("-")[0]] + " " + \
            {"rot": "rotation", "vec": "vectoring"}[self.label.split("-")[1]]

    @property
    def post_class(self) -> int:
        """Post-normalisation class (:func:`post_class`): each has its own gain and constant."""
        return post_class(self.mode, self.ori)


def post_class(mode, ori):
    """The post-normalisation class of a sample, ori + 2 * mode (0 circular rotation, 1
    circular vectoring, 2 hyperbolic rotation, 3 hyperbolic vectoring): the index of the
    per-class constants of :class:`ikcordic.cores.cordic_plan.CordicPlan`. Of ints (or the
    enums), of NumPy arrays (int64, per sample), or of Amaranth values (their two bits)."""
    if isinstance(mode, Value) or isinstance(ori, Value):
        return Cat(ori, mode)
    if isinstance(mode, np.ndarray) or isinstance(ori, np.ndarray):
        return np.asarray(ori).astype(np.int64) + 2 * np.asarray(mode).astype(np.int64)
    return int(ori) + 2 * int(mode)


def by_post_class() -> list[Function]:
    """The functions in class order (0 .. 3)."""
    return sorted(Function, key=lambda f: f.post_class)


def cordic_reference(x, y, z, mode, ori):
    """The exact functions the core approximates, in real units (float64, vectorised).

    Returns ``(x, y, z)``. Outside a mode's domain the values are NaN.
    """
    x, y, z, mode, ori = np.broadcast_arrays(*(np.asarray(v, dtype=np.float64)
                                               for v in (x, y, z, mode, ori)))
    hyp, vec = mode.astype(bool), ori.astype(bool)
    with np.errstate(all="ignore"):
        c, s = np.cos(z), np.sin(z)
        ch, sh = np.cosh(z), np.sinh(z)
        ratio = np.where(x > 0, y / np.where(x == 0, 1, x), np.nan)
        hv_ok = (x > 0) & (np.abs(y) < x)
        xo = np.select([~hyp & ~vec, ~hyp & vec, hyp & vec, hyp & ~vec],
                       [x * c - y * s, np.hypot(x, y),
                        np.where(hv_ok, np.sqrt(np.abs(x * x - y * y)), np.nan),
                        x * ch + y * sh])
        yo = np.select([~hyp & ~vec, vec, hyp & ~vec],
                       [y * c + x * s, np.zeros_like(x), y * ch + x * sh])
        zo = np.select([~vec, ~hyp & vec, hyp & vec],
                       [np.zeros_like(x), z + np.arctan2(y, x),
                        np.where(hv_ok, z + np.arctanh(np.where(hv_ok, ratio, 0)), np.nan)])
    return xo, yo, zo
