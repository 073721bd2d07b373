"""ikcordic.tools.blockarea: one module of a design synthesised alone, on both targets."""

from ikcordic.tools import blockarea

# A 6-bit register behind an adder, in a submodule named as Amaranth names them.
VERILOG = r"""
module top(input clk, input [5:0] a, input [5:0] b, output [5:0] q);
  \top.acc acc (.clk(clk), .a(a), .b(b), .q(q));
endmodule
module \top.acc (input clk, input [5:0] a, input [5:0] b, output reg [5:0] q);
  always @(posedge clk) q <= a + b;
endmodule
"""


def test_a_submodule_alone_on_both_targets():
    r = blockarea.block_area(VERILOG, "top.acc")
    assert r["spartan3"]["ff"] == 6 and r["ecp5"]["TRELLIS_FF"] == 6
    assert r["spartan3"]["lut4"] >= 6                  # a sum bit needs a LUT at least
    assert r["ecp5"]["LUT4"] + r["ecp5"]["CCU2C"] > 0
    assert "top.acc" in blockarea.format_rows([r])


def test_an_unknown_module_or_design_is_an_error(tmp_path, capsys):
    (tmp_path / "top.v").write_text(VERILOG)
    assert blockarea.main(["top", "top.nothing", "--verilog-dir", str(tmp_path)]) == 2
    assert "no module top.nothing" in capsys.readouterr().err
    assert blockarea.main(["nodesign", "--verilog-dir", str(tmp_path)]) == 2
    assert "no such design" in capsys.readouterr().err
