"""The VHDL through an independent synthesis front end (GHDL) and proven equal to the Verilog.

- every generated VHDL file synthesises with ``ghdl --synth`` (synthesizable, not only
  simulatable);
- the arithmetic core's VHDL is proven equivalent to its Verilog by Yosys (``make equiv`` does
  all three designs; the CORDIC and the top take minutes);
- the proof can fail: one changed constant in the VHDL leaves obligations unproven, and a
  multiplier without a partner is refused.
"""

import shutil
from pathlib import Path

import pytest

from ikcordic.emit import EmitError
from ikcordic.emit.equiv import (
    DESIGNS,
    _Mul,
    ghdl_synth,
    main,
    pair_multipliers,
    prove,
    repair_ghdl_verilog,
)

GEN = Path(__file__).resolve().parents[2] / "gen"


@pytest.fixture(autouse=True)
def _ghdl():
    if not shutil.which("ghdl"):
        pytest.fail("needs Debian's ghdl: run make simulators (make test installs it)")


@pytest.mark.parametrize("design", DESIGNS)
def test_every_generated_vhdl_synthesises_with_ghdl(design, tmp_path):
    netlist = ghdl_synth(GEN / "vhdl" / f"{design}.vhd", design, tmp_path, out_verilog=False)
    assert f"entity {design} is" in netlist
    verilog = ghdl_synth(GEN / "vhdl" / f"{design}.vhd", design, tmp_path / "v")
    assert f"module {design}" in verilog and '"0' not in verilog   # no quoted constants left


def test_arith_vhdl_is_proven_equal_to_its_verilog(tmp_path):
    r = prove("arith", GEN / "verilog" / "arith.v", GEN / "vhdl" / "arith.vhd", tmp_path)
    assert r.ok and r.unproven == 0 and r.proven > 200 and r.multipliers == 1, r


def test_a_changed_vhdl_is_not_proven(tmp_path):
    text = (GEN / "vhdl" / "arith.vhd").read_text()
    # the rounding constant of the product (half an LSB of Q3.12: bit 11)
    old = '"000000000000000000000100000000000"'
    assert text.count(old) == 1
    bad = tmp_path / "arith.vhd"
    bad.write_text(text.replace(old, '"000000000000000000000010000000000"'))
    r = prove("arith", GEN / "verilog" / "arith.v", bad, tmp_path / "w")
    assert not r.ok and r.unproven > 0
    assert any("s2_sum" in n for n in r.unproven_signals), r.unproven_signals


def _mul(cell, a, b, width=16):
    params = (("A_SIGNED", 1), ("A_WIDTH", width), ("B_SIGNED", 1), ("B_WIDTH", width),
              ("Y_WIDTH", 2 * width))
    return _Mul(cell, params, (frozenset(a), frozenset(b)), f"{cell}_y", 2 * width)


def test_multipliers_pair_by_operands_and_refuse_ambiguity():
    gold = [_mul("g0", {"x"}, {"k"}), _mul("g1", {"y"}, {"k"})]
    gate = [_mul("h1", {"n1", "y"}, {"n9"}), _mul("h0", {"x"}, {"n9"})]
    assert [(g.cell, h.cell) for g, h in pair_multipliers(gold, gate)] == [("g0", "h0"),
                                                                          ("g1", "h1")]
    with pytest.raises(EmitError, match="0 structural partners"):
        pair_multipliers([_mul("g0", {"x"}, {"k"})], [_mul("h0", {"p"}, {"q"})])
    with pytest.raises(EmitError, match="2 structural partners"):
        pair_multipliers([_mul("g0", {"x"}, {"k"})],
                         [_mul("h0", {"x"}, {"q"}), _mul("h1", {"x"}, {"r"})])
    with pytest.raises(EmitError, match="does not"):
        pair_multipliers([], [_mul("h0", {"x"}, {"q"})])
    # widths must agree: a 16x16 gold product has no 18x18 partner
    with pytest.raises(EmitError, match="0 structural partners"):
        pair_multipliers([_mul("g0", {"x"}, {"k"})], [_mul("h0", {"x"}, {"k"}, width=18)])


def test_cli_reports_missing_files_without_a_traceback(tmp_path, capsys):
    assert main(["--design", "arith", "--gen", str(tmp_path), "-o", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "error:" in err and "make generate" in err and "Traceback" not in err
    assert not (tmp_path / "o").exists()


def test_ghdl_verilog_writer_bugs_are_repaired():
    verilog = ("  assign n1_o = a + \"0101\";\n"
               "  assign n2_o = $signed(x) >> n3_o;\n"
               "  assign n4_o = y >> 2;\n"
               "  always @*\n"
               "    case (n5_o)\n"
               "      2'b10: n6_o <= k;\n"
               "      2'b01: n6_o <= 1'b1;\n"
               "    endcase\n")
    netlist = "  with n5_o select n6_o <=\n    k when \"10\",\n    '1' when \"01\",\n" \
              "    '0' when others;\n"
    fixed = repair_ghdl_verilog(verilog, netlist)
    assert "a + 4'b0101;" in fixed
    assert "$signed(x) >>> n3_o;" in fixed and "y >> 2;" in fixed      # only the signed one
    assert "      default: n6_o <= 1'b0;\n    endcase" in fixed
    with pytest.raises(EmitError, match="no 'when others' value for n6_o"):
        repair_ghdl_verilog(verilog, "")
