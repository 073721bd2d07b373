"""Tool flows run on the generated designs: ECP5 place and route (``make fpga``), the
VHDL = Verilog equivalence proof (``make equiv``) and the LiteX SoC (``make litex``)."""
