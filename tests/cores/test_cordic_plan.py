"""The CORDIC's plan (ikcordic.cores.cordic_plan): the latency and register layout it gives."""

from __future__ import annotations

from ikcordic.contract import default_config
from ikcordic.cores.cordic import Cordic
from ikcordic.cores.fixed import CoreConfig, Fixed

DEFAULT = CoreConfig()
WIDE = default_config(18)                                           # the 18-bit build
# Outside the accepted space (the tools refuse it): only for a fast RTL simulation of the
# pipeline's mechanics (stalls, bubbles, sclr), which do not depend on the size.
SMALL = CoreConfig(fmt=Fixed(8, 4), iterations=6, guard_bits=2)


def test_latency_formula():
    for cfg in (DEFAULT, WIDE, SMALL):
        c = Cordic(cfg)
        n_hyp = (cfg.iterations - 1) + sum(1 for k in (4, 13, 40) if k <= cfg.iterations - 1)
        assert c.latency == 7 + n_hyp   # in, pre, msr, scl, op, mul, out
        assert len(c.stage_registers()) == c.latency
        assert c.stage_registers()[-1] == ["x_out", "y_out", "z_out", "rdy", "err"]
