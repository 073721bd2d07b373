"""pytest entry point: the arithmetic core's cocotb tests on every simulator and configuration."""

from . import harness

# Verilator runs the full 10 000 vectors per op; Icarus is slower, a smaller set suffices.
test_arith = harness.make_pytest("arith", "cocotb_arith",
                                 {"icarus": 1000, "verilator": 10000, "ghdl": 1000})

# The accepted extremes (harness.EXTREMES: the narrowest accepted configuration and 28-bit
# Q3.24) on one fast simulator (Verilator), 300 vectors per op.
test_arith_extremes = harness.make_extremes_pytest("arith", "cocotb_arith", 300)
