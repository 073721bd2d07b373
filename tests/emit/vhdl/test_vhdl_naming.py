"""The VHDL keeps the Verilog's entity and port names (ikcordic.emit.vhdl.naming), and refuses
ports it cannot keep."""

import pytest
from amaranth import Module
from amaranth.back import verilog
from amaranth.lib import wiring
from amaranth.lib.wiring import In, Out

from ikcordic.emit import EmitError, verilog_to_vhdl

from standin import TOP

pytestmark = pytest.mark.usefixtures("simulators")   # Debian's iverilog and ghdl


def test_vhdl_entity_keeps_verilog_ports(design):
    vhdl = design["vhdl"]
    assert f"entity {TOP} is" in vhdl
    for p in design["ports"]:
        mode = "in" if p.direction == "input" else "out"
        kind = "std_logic" if p.width == 1 else \
            f"{'signed' if p.signed else 'unsigned'}({p.width - 1} downto 0)"
        assert f"    {p.name} : {mode} {kind}" in vhdl


def test_illegal_port_name_is_refused():
    class Bad(wiring.Component):
        x__payload: In(4)
        out: Out(4)

        def elaborate(self, platform):
            m = Module()
            m.d.comb += self.out.eq(self.x__payload)
            return m

    with pytest.raises(EmitError, match=r"out, x__payload are not legal VHDL") as exc:
        verilog_to_vhdl(verilog.convert(Bad(), name="bad", emit_src=False), "bad")
    assert exc.value.tool == "vhdl"
