"""pytest entry point: the co-processor's end-to-end cocotb tests on every simulator."""

import pytest

from . import harness

# Poses per run (each is a full bus transaction sequence plus ~190 compute cycles).
VECTORS = {"icarus": 40, "verilator": 200, "ghdl": 16}


@pytest.mark.parametrize("sim", harness.SIMULATORS)
def test_top(sim):
    harness.run_cocotb("ikcordic_top", sim, harness.CONFIGS["default"], "cocotb_top",
                       vectors=VECTORS.get(sim, 40))


def test_top_18_bit_on_icarus():
    """The 18-bit configuration (one MULT18X18 operand width) builds and is bit-exact too."""
    harness.run_cocotb("ikcordic_top", "icarus", harness.CONFIGS["w18"], "cocotb_top",
                       vectors=24)
