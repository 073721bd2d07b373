"""Kept submodules (ikcordic.emit.vhdl.instances): an entity of their own, instantiated by the
top, the same bits as Icarus."""

import pytest

from ikcordic.emit import verilog_to_vhdl

from standin import TOP, simulate_vhdl, vhdl_tb

pytestmark = pytest.mark.usefixtures("simulators")   # Debian's iverilog and ghdl


def test_a_kept_submodule_is_an_entity_of_its_own(design, sims, tmp_path):
    # how the top keeps its cores: the stand-in's stage written as its own entity before the
    # stand-in, instantiated by it (the clock mapped straight through), the same bits as Icarus
    vhdl = verilog_to_vhdl(design["verilog"], TOP, keep=("stage",))
    assert vhdl.index("entity standin_stage is") < vhdl.index(f"entity {TOP} is")
    assert "  stage : entity work.standin_stage\n" in vhdl and "      clk => clk" in vhdl
    got = simulate_vhdl(vhdl, vhdl_tb(design["ports"], sims["vectors"]), tmp_path / "ghdl")
    assert got == sims["verilog"]
