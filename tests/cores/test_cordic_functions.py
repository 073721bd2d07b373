"""The CORDIC's four functions (ikcordic.cores.cordic_functions): the float reference is the true
function, and the post-normalisation class is one encoding for ints, arrays and the RTL."""

from __future__ import annotations

import math

import numpy as np
import pytest
from amaranth.hdl import Const, Value

from ikcordic.cores.cordic import Function, Mode, Ori, cordic_reference, post_class
from ikcordic.cores.cordic_functions import by_post_class


def test_reference_is_the_true_function():
    # independent spot values, not derived from the model
    x, y, z = cordic_reference(1.0, 0.0, math.pi / 6, Mode.CIRCULAR, Ori.ROTATION)
    assert (x, y, z) == pytest.approx((math.sqrt(3) / 2, 0.5, 0.0))
    x, y, z = cordic_reference(-1.0, 0.0, 0.25, Mode.CIRCULAR, Ori.VECTORING)
    assert (x, y, z) == pytest.approx((1.0, 0.0, 0.25 + math.pi))
    x, y, z = cordic_reference(5.0, 4.0, 0.0, Mode.HYPERBOLIC, Ori.VECTORING)
    assert (x, y, z) == pytest.approx((3.0, 0.0, 0.5 * math.log(9.0)))
    x, y, z = cordic_reference(1.0, 0.0, 1.0, Mode.HYPERBOLIC, Ori.ROTATION)
    assert (x, y, z) == pytest.approx((math.cosh(1), math.sinh(1), 0.0))


def test_post_class_is_ori_plus_twice_mode_everywhere():
    # one definition for the enums, for per-sample arrays (the model) and for the RTL's bits
    assert [f.post_class for f in by_post_class()] == [0, 1, 2, 3]
    assert [(f.mode, f.ori) for f in by_post_class()] == [
        (Mode.CIRCULAR, Ori.ROTATION), (Mode.CIRCULAR, Ori.VECTORING),
        (Mode.HYPERBOLIC, Ori.ROTATION), (Mode.HYPERBOLIC, Ori.VECTORING)]
    mode, ori = np.array([0, 0, 1, 1]), np.array([0, 1, 0, 1], dtype=bool)
    cls = post_class(mode, ori)
    assert cls.dtype == np.int64 and cls.tolist() == [0, 1, 2, 3]
    for f in Function:
        bits = post_class(Const(int(f.mode), 1), Const(int(f.ori), 1))
        assert isinstance(bits, Value) and len(bits) == 2
        assert Const.cast(bits).value == f.post_class == post_class(f.mode, f.ori)
