"""pytest entry point: the CORDIC core's cocotb tests on every simulator and configuration."""

from . import harness

# Verilator runs the full 10 000 vectors per function; Icarus (~4x slower) a smaller set.
test_cordic = harness.make_pytest("cordic", "cocotb_cordic",
                                  {"icarus": 600, "verilator": 10000, "ghdl": 300})

# The accepted extremes (harness.EXTREMES: the narrowest accepted configuration and 28-bit
# Q3.24) on one fast simulator (Verilator), 300 vectors per function.
test_cordic_extremes = harness.make_extremes_pytest("cordic", "cocotb_cordic", 300)
