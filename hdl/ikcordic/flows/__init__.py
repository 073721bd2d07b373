"""Tool flows run on the generated designs: ECP5 place and route (``make fpga``) and the
VHDL = Verilog equivalence proof (``make equiv``)."""
