"""The CORDIC's angle tables (ikcordic.cores.cordic_tables) come from the parameters."""

from __future__ import annotations

import math

from ikcordic.cores.cordic import arctan_table, arctanh_table
from ikcordic.cores.fixed import CoreConfig

DEFAULT = CoreConfig()


def test_tables_come_from_the_parameters():
    t = arctan_table(DEFAULT)
    assert len(t) == DEFAULT.iterations
    assert t[0] == round(math.pi / 4 * 2 ** (DEFAULT.frac + DEFAULT.guard_bits))
    h = arctanh_table(CoreConfig(iterations=15))
    assert len(h) == 14 + 2          # 1..14 with 4 and 13 repeated
