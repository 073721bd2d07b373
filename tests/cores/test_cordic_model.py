"""The CORDIC's bit-exact model (ikcordic.cores.cordic_model) against the float reference (accuracy,
with the tolerances stated here), and its domain, err and saturation rules."""

from __future__ import annotations

import math

import numpy as np
import pytest

from ikcordic.contract import CORDIC_BOUND, default_config
from ikcordic.cores.cordic import ROT_Z_SLACK, Cordic
from ikcordic.cores.fixed import CoreConfig
from ikcordic.tools.accuracy import MODES, measure

DEFAULT = CoreConfig()
WIDE = default_config(18)                                           # the 18-bit build

# The accuracy contract's bounds, in output LSB (max, mean), over each mode's domain (the
# committed per-configuration figures are checked much tighter by tests/test_contract.py).
TOL_DEFAULT = TOL_WIDE = {m: (CORDIC_BOUND.max_lsb, CORDIC_BOUND.mean_lsb) for m in MODES}


@pytest.mark.parametrize("cfg,tol", [(DEFAULT, TOL_DEFAULT), (WIDE, TOL_WIDE)],
                         ids=["16bit", "18bit"])
def test_model_accuracy_over_domain(cfg, tol):
    rows = measure(cfg, n=6000, seed=11)
    for mode, row in rows.items():
        mx, mean = tol[mode]
        assert row["max"] <= mx and row["mean"] <= mean, (mode, row)
        assert row["err_in_domain"] == 0, (mode, row)
        assert row["overflow"] == 0, (mode, row)


def _run(cfg, x, y, z, mode, ori):
    f = cfg.fmt
    return Cordic(cfg).model(f.to_code(x), f.to_code(y), f.to_code(z), mode, ori)


def test_known_values_default():
    f = DEFAULT.fmt
    # circular rotation of (1, 0) by 3 rad: needs the quadrant pre-rotation
    r = _run(DEFAULT, 1.0, 0.0, 3.0, 0, 0)
    assert abs(f.to_float(r.x[0]) - math.cos(3.0)) < 2 * f.lsb
    assert abs(f.to_float(r.y[0]) - math.sin(3.0)) < 2 * f.lsb
    assert r.z[0] == 0 and not r.err[0]
    # atan2 in the left half-plane, including y = 0, x < 0 -> +pi
    r = _run(DEFAULT, [-3.0, -2.0, 0.0], [0.0, -2.0, -1.5], 0.0, 0, 1)
    assert np.allclose(f.to_float(r.z), [math.pi, -0.75 * math.pi, -math.pi / 2], atol=2 * f.lsb)
    assert np.allclose(f.to_float(r.x), [3.0, math.sqrt(8), 1.5], atol=2 * f.lsb)
    assert not r.err.any()


def test_hyperbolic_vectoring_near_one():
    # the paper's theta3 case: sqrt((2 l2 l3)^2 - H1^2) with 2 l2 l3 = 1.8, |H1/1.8| ~ 0.998
    f = DEFAULT.fmt
    for ratio in (0.9, 0.99, 0.998, 0.9999):
        x, y = 1.8, 1.8 * ratio
        r = _run(DEFAULT, x, y, 0.0, 1, 1)
        xc, yc = f.to_float(f.to_code(x)), f.to_float(f.to_code(y))
        assert not r.err[0]
        assert abs(f.to_float(r.x[0]) - math.sqrt(xc * xc - yc * yc)) <= 1.0 * f.lsb, ratio
        assert abs(f.to_float(r.z[0]) - math.atanh(yc / xc)) <= 1.0 * f.lsb, ratio
    # the largest ratio a code pair can have
    r = Cordic(DEFAULT).model(f.max_code, f.max_code - 1, 0, 1, 1)
    assert not r.err[0]
    want = math.atanh((f.max_code - 1) / f.max_code)
    assert abs(f.to_float(r.z[0]) - want) <= 1.0 * f.lsb


def test_domain_errors():
    c, f = Cordic(DEFAULT), DEFAULT.fmt
    pi = f.to_code(math.pi)
    cases = [  # (x, y, z, mode, ori, err)
        (100, 50, pi, 0, 0, False), (100, 50, pi + ROT_Z_SLACK, 0, 0, False),
        (100, 50, -pi - ROT_Z_SLACK, 0, 0, False),
        (100, 50, pi + ROT_Z_SLACK + 1, 0, 0, True), (100, 50, -pi - ROT_Z_SLACK - 1, 0, 0, True),
        (0, 0, 0, 0, 1, True), (0, 1, 0, 0, 1, False), (-1, 0, 0, 0, 1, False),
        (100, 99, 0, 1, 1, False), (100, 100, 0, 1, 1, True), (100, -100, 0, 1, 1, True),
        (0, 0, 0, 1, 1, True), (-100, 10, 0, 1, 1, True),
        (100, 0, f.to_code(1.1), 1, 0, False), (100, 0, f.to_code(1.2), 1, 0, True),
    ]
    x, y, z, mode, ori, want = (np.array(v) for v in zip(*cases))
    r = c.model(x, y, z, mode, ori)
    assert r.err.tolist() == want.tolist()
    # a domain error gives all-zero outputs, never a half-computed value
    assert not r.x[want].any() and not r.y[want].any() and not r.z[want].any()


def test_saturation_sets_err_and_clamps():
    f = DEFAULT.fmt
    # |(7, 7)| = 9.9 > 8: the magnitude saturates
    r = _run(DEFAULT, 7.0, 7.0, 0.0, 0, 1)
    assert r.err[0] and r.x[0] == f.max_code
    # z + atan2 beyond +8
    r = _run(DEFAULT, -1.0, 0.1, 7.0, 0, 1)
    assert r.err[0] and r.z[0] == f.max_code
    # cosh(1.1) * 7 > 8
    r = _run(DEFAULT, 7.0, 0.0, 1.1, 1, 0)
    assert r.err[0] and r.x[0] == f.max_code
    # a rotation that stays in range has no err
    r = _run(DEFAULT, 5.0, 5.0, 0.78, 0, 0)
    assert not r.err[0] and abs(f.to_float(r.x[0])) < 0.1


def test_no_internal_wraparound_at_the_corners():
    c, f = Cordic(DEFAULT), DEFAULT.fmt
    e = [f.min_code, f.min_code + 1, -1, 0, 1, f.max_code]
    xs, ys, zs = np.meshgrid(e, e, e + [f.to_code(math.pi), -f.to_code(math.pi)])
    x, y, z = xs.ravel(), ys.ravel(), zs.ravel()
    for mode in (0, 1):
        for ori in (0, 1):
            r = c.model(x, y, z, mode, ori)
            assert not r.overflow[~r.err].any(), (mode, ori)
