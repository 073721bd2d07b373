"""The HDL back end (ikcordic.emit) on the stand-in pipeline of tests/standin.py, built from the
constructs the cores use: adds and subtracts, variable and constant arithmetic shifts, signed
compares, Mux, an Array ROM and a Switch/Case ROM, a signed multiplier, a submodule, and
registers with synchronous reset and a clock enable. Its VHDL (analysed by GHDL, the same bits
as the Verilog under Icarus) is tested in tests/emit/vhdl; here:

1. the VHDL, the report and the handoff files are the same bytes on a second run;
2. the Spartan-3 report maps the multiplier to a MULT18X18 and has sensible counts;
3. the UCF and the FuseSoC core name every port and file.
"""

import json

import pytest
from amaranth.back import verilog

from ikcordic.emit import (
    XC3S2000,
    format_report,
    fusesoc_core,
    parse_ports,
    spartan3_report,
    ucf_template,
    verilog_to_vhdl,
)

from standin import TOP, Standin

pytestmark = pytest.mark.usefixtures("simulators")   # Debian's iverilog and ghdl


# -- fixtures ------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def report(design):
    return spartan3_report(design["verilog"], TOP)


# -- 1. determinism ------------------------------------------------------------------------------

def test_outputs_are_reproducible(design, report):
    v = verilog.convert(Standin(), name=TOP, emit_src=False)
    assert v == design["verilog"]
    assert verilog_to_vhdl(v, TOP) == design["vhdl"]
    assert json.dumps(spartan3_report(v, TOP), sort_keys=True) == \
        json.dumps(report, sort_keys=True)
    assert "/tmp" not in design["vhdl"] and "Yosys" not in design["vhdl"]


# -- 2. Spartan-3 figures ------------------------------------------------------------------------

def test_synth_report_counts(report):
    json.dumps(report)                                # JSON-serialisable
    assert report["device"] == "xc3s2000" and report["top"] == TOP
    r = report["resources"]
    assert r["mult18x18"]["count"] == 1               # the 16x16 product, nothing else
    assert r["ramb16"]["count"] == 0
    # registers: s1 17 + d1 17 + sh 16 + v1 1 + p 32 + r 16 + out_sum 18 + rdy 1 + prod 32
    #            + rom 16 + flags 3 + stage.xo 18 = 187, less what Yosys proves constant
    assert 150 <= r["ff"]["count"] <= 187
    assert 30 <= r["lut4"]["count"] <= 1000
    for key, limit in (("lut4", 40960), ("ff", 40960), ("mult18x18", 40), ("ramb16", 40)):
        assert r[key]["available"] == limit == XC3S2000[key]
        assert r[key]["percent"] == pytest.approx(100 * r[key]["count"] / limit, abs=0.01)
    assert report["fits"] is True
    assert 2 <= report["logic_levels"] <= 60
    assert report["lut_levels"] + report["muxf_levels"] == report["logic_levels"]
    assert report["lut_levels"] >= 1


def test_format_report_table(report):
    text = format_report(report)
    assert TOP in text and "xc3s2000" in text.lower()
    for label in ("LUT4", "Flip-flops", "MULT18X18", "RAMB16", "LUT RAM / SRL16", "fits"):
        assert label in text
    assert f"{report['resources']['lut4']['count']}" in text


def test_report_flags_an_overfull_design(design, monkeypatch):
    # A real 41-multiplier design takes Yosys minutes to map; a device with room for no
    # multiplier at all makes the stand-in's single MULT18X18 overflow it just the same.
    import ikcordic.emit.synth as synth
    monkeypatch.setitem(synth.XC3S2000, "mult18x18", 0)
    rep = spartan3_report(design["verilog"], TOP)
    assert rep["fits"] is False and rep["over"] == ["mult18x18"]
    text = format_report(rep)
    assert "DOES NOT FIT" in text and "<-- OVER" in text


# -- 3. handoff ----------------------------------------------------------------------------------

def test_ucf_names_every_port_bit(design):
    ucf = ucf_template(TOP, design["ports"])
    for p in design["ports"]:
        if p.width == 1:
            assert f'# NET "{p.name}" LOC' in ucf
        else:
            for i in range(p.width):
                assert f'# NET "{p.name}<{i}>" LOC' in ucf
    assert 'TIMESPEC "TS_clk" = PERIOD "clk" 20 ns HIGH 50%;' in ucf
    assert ucf == ucf_template(TOP, design["ports"])


def test_core_lists_sources_and_ise_target():
    core = fusesoc_core(TOP, ["verilog/standin.v"], ["vhdl/standin.vhd"])
    assert core.startswith("CAPI=2:\n")
    for needle in ("verilog/standin.v", "vhdl/standin.vhd", "ikcordic.ucf",
                   "file_type: vhdlSource-93", "file_type: verilogSource", "file_type: UCF",
                   "default_tool: ise", "device: xc3s2000", "package: fg676", "speed: -4",
                   f"toplevel: {TOP}"):
        assert needle in core, needle


def test_parse_ports_reads_the_header(design):
    names = [p.name for p in design["ports"]]
    assert names[:3] == ["ce", "nd", "a"] or set(names) >= {"ce", "nd", "a", "clk", "rst"}
    by = {p.name: p for p in design["ports"]}
    assert by["a"].width == 16 and by["a"].signed and by["a"].direction == "input"
    assert by["prod"].width == 32 and by["prod"].direction == "output"
    assert by["clk"].width == 1 and not by["sel"].signed
    ansi = parse_ports("module m(input wire [3:0] a, b, output reg signed [7:0] y = 0);"
                       "endmodule", "m")
    assert [(p.name, p.direction, p.width, p.signed) for p in ansi] == \
        [("a", "input", 4, False), ("b", "input", 4, False), ("y", "output", 8, True)]
