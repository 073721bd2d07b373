"""pytest entry point: the arithmetic core's cocotb tests on every simulator and configuration."""

import pytest

from . import harness

# Verilator runs the full 10 000 vectors per op; Icarus is ~10x slower, a smaller set suffices.
VECTORS = {"icarus": 1500, "verilator": 10000}


@pytest.mark.parametrize("cfg_name", list(harness.CONFIGS))
@pytest.mark.parametrize("sim", harness.SIMULATORS)
def test_arith(sim, cfg_name):
    harness.run_cocotb("arith", sim, harness.CONFIGS[cfg_name], "cocotb_arith",
                       vectors=VECTORS[sim])
