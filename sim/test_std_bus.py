"""pytest entry point: the AXI4-Lite and Wishbone wrappers' cocotb tests (sim/cocotb_std_bus.py)
on every simulator, driven by third-party bus models."""

import pytest

from . import harness

WRAPPERS = {"axil": "ikcordic_axil", "wb": "ikcordic_wb"}
# Poses of std_random_poses per run (each a full sequence of bus transactions).
VECTORS = {"icarus": 16, "verilator": 40, "ghdl": 16}  # >= 16: every kind of pose


@pytest.mark.parametrize("sim", harness.SIMULATORS)
@pytest.mark.parametrize("bus", list(WRAPPERS))
def test_std_bus(bus, sim):
    harness.run_cocotb(WRAPPERS[bus], sim, harness.CONFIGS["default"], "cocotb_std_bus",
                       vectors=VECTORS.get(sim, 16))
