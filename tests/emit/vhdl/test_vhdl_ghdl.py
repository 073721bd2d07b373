"""The stand-in's VHDL analyses and elaborates under GHDL (ikcordic.emit.vhdl.ghdl does that
itself; repeated here without it) and has nothing XST rejects."""

import pytest

from standin import TOP, run_ok

pytestmark = pytest.mark.usefixtures("simulators")   # Debian's iverilog and ghdl


def test_vhdl_has_nothing_xst_rejects(design):
    body = design["vhdl"].lower()
    for word in ("wait", " after ", "report", "assert", "buffer", "inout", "textio",
                 "std_logic_arith", "'x'", "'u'"):
        assert word not in body, word
    # registers are reset by the reset branch of the clocked process, not by their initialiser
    assert "if rst = '1' then" in body and "elsif ce = '1' then" in body
    # submodule names come out legal (no dots, no doubled underscores)
    assert "stage_xo" in body and "." not in body.split("architecture", 1)[1].replace("..", "")


def test_vhdl_analyses_with_ghdl(design, tmp_path):
    # verilog_to_vhdl already did this; repeat it here so the proof does not rest on that code
    # (and under --std=08, which a cocotb GHDL run may use)
    # the Switch ROM comes out as a selected assignment, so the GHDL-vs-Icarus run covers it
    assert "with sel select r_next <=" in design["vhdl"]
    (tmp_path / "d.vhd").write_text(design["vhdl"])
    for std in ("--std=93c", "--std=08"):
        for f in tmp_path.glob("*.cf"):
            f.unlink()
        run_ok(["ghdl", "-a", std, "--workdir=.", "d.vhd"], tmp_path)
        run_ok(["ghdl", "-e", std, "--workdir=.", TOP], tmp_path)
