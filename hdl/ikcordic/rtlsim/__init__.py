"""Running the generated RTL under cocotb (Icarus, Verilator, GHDL) from Python."""
