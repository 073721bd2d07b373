"""The cell templates (ikcordic.emit.vhdl.cells, .cases, .registers): Icarus on the Verilog and
GHDL on the VHDL give the same output bits on every cycle of a random stimulus, with no X/U
after reset, on the stand-in and on the rarer cells; and the comparison catches a changed
operator."""

import re

import pytest
from amaranth import Cat, ClockDomain, Module, Signal, unsigned
from amaranth.back import verilog
from amaranth.lib import wiring
from amaranth.lib.wiring import In, Out

from ikcordic.emit import parse_ports, verilog_to_vhdl

from standin import CYCLES, simulate_verilog, simulate_vhdl, stimulus, verilog_tb, vhdl_tb

pytestmark = pytest.mark.usefixtures("simulators")   # Debian's iverilog and ghdl


def test_ghdl_on_vhdl_matches_icarus_on_verilog(sims):
    ref, got = sims["verilog"], sims["vhdl"]
    assert len(ref) == len(got) == CYCLES
    for cycle, (r, g) in enumerate(zip(ref, got)):
        assert r == g, f"cycle {cycle}: Icarus {r} != GHDL {g}"
    # no X/U after reset (the first edge sees rst = 1)
    for cycle, line in enumerate(ref[1:] + got[1:]):
        assert set(line) <= {"0", "1", " "}, f"undefined bit in {line}"
    # the stimulus really exercises the design
    assert len(set(ref)) > CYCLES // 2


class Extras(wiring.Component):
    """The rarer cells: async reset, reductions, variable bit-select and left shift, unsigned
    product, logical and/or, >=, a falling-edge-free second register bank; and registers the
    writer's clean-up splits (``split``: two halves loaded on different conditions) or merges
    (``same``: eight bits of one value), which keep their names."""

    a: In(unsigned(12))
    b: In(unsigned(12))
    k: In(unsigned(4))
    red: Out(4)
    sel: Out(3)
    shl: Out(20)
    uprod: Out(24)
    cmp: Out(2)
    mix: Out(8)

    def elaborate(self, platform):
        m = Module()
        m.d.sync += [
            self.red.eq(Cat(self.a.xor(), self.a.any(), self.a.all(), self.b.any() & self.a.all())),
            self.sel.eq(self.a.bit_select(self.k, 3)),
            self.shl.eq(self.b << self.k),
            self.uprod.eq(self.a * self.b),
            self.cmp.eq(Cat(self.a >= self.b, (self.a != 0) & (self.b == 0) | (self.k > 9))),
        ]
        split = Signal(6)
        same = Signal(8)
        with m.If(self.k[0]):
            m.d.sync += split[0:4].eq(self.a[0:4])
        with m.If(self.k[1]):
            m.d.sync += split[4:6].eq(self.b[4:6])
        with m.If(self.k[2] & self.k[3]):
            m.d.sync += same.eq(0xFF)
        m.d.sync += self.mix.eq((split + self.a[6:12]) ^ same)
        return m


def test_rarer_cells_match_too(tmp_path):
    # async reset, reductions, bit_select, variable <<, unsigned product: same bits in both
    m = Module()
    m.domains.sync = cd = ClockDomain("sync", async_reset=True)
    m.submodules.extras = extras = Extras()
    ports = [cd.clk, cd.rst, *(getattr(extras, n) for n in extras.signature.members)]
    v = verilog.convert(m, name="extras", ports=ports, emit_src=False)
    vhdl = verilog_to_vhdl(v, "extras")
    assert "process (clk, rst) is" in vhdl and "ikc_reduce_xor" in vhdl
    # a split and a merged register: one signal of the Verilog's name each, written by slices
    assert "signal extras_split : unsigned(5 downto 0)" in vhdl
    assert all(t in vhdl for t in ("extras_split(3 downto 0) <= a(3 downto 0);",
                                   "extras_split(5 downto 4) <= b(5 downto 4);",
                                   "extras_same <= unsigned'(\"11111111\");"))
    assert not re.search(r"signal r\d+ ", vhdl)          # no anonymous registers
    ports = parse_ports(v, "extras")
    vectors = stimulus(ports, seed=9, cycles=300)
    ref = simulate_verilog(v, verilog_tb(ports, vectors, "extras"), tmp_path / "iv")
    got = simulate_vhdl(vhdl, vhdl_tb(ports, vectors, "extras"), tmp_path / "ghdl")
    assert len(ref) == 300 and ref == got
    assert all(set(line) <= {"0", "1", " "} for line in ref + got)


def test_comparison_catches_a_changed_operator(design, sims):
    # Honesty check of the harness: one '+' turned into '-' in the VHDL must show.
    vhdl = design["vhdl"]
    assert " + " in vhdl
    broken = vhdl.replace(" + ", " - ", 1)
    got = simulate_vhdl(broken, vhdl_tb(design["ports"], sims["vectors"]), sims["tmp"] / "mut")
    assert got != sims["verilog"]
