"""Memories (ikcordic.emit.vhdl.memories): the block-RAM template against Icarus, and a memory
outside it refused."""

import pytest
from amaranth import Module, unsigned
from amaranth.back import verilog
from amaranth.lib import wiring
from amaranth.lib.memory import Memory
from amaranth.lib.wiring import In, Out

from ikcordic.emit import EmitError, parse_ports, verilog_to_vhdl

from standin import simulate_verilog, simulate_vhdl, stimulus, verilog_tb, vhdl_tb

pytestmark = pytest.mark.usefixtures("simulators")   # Debian's iverilog and ghdl


class Ram(wiring.Component):
    """A block RAM as the top's trace uses it: one write port, one registered read port with
    an enable, an initial content (non-zero rows too), the read data used by logic after it."""

    waddr: In(4)
    wdata: In(10)
    we: In(1)
    raddr: In(4)
    re: In(1)
    rdata: Out(10)

    def __init__(self, read_domain="sync"):
        self.read_domain = read_domain
        super().__init__()

    def elaborate(self, platform):
        m = Module()
        m.submodules.mem = mem = Memory(shape=unsigned(10), depth=16,
                                        init=[(37 * i) % 1024 for i in range(11)])
        wp = mem.write_port()
        rp = mem.read_port(domain=self.read_domain)
        m.d.comb += [wp.addr.eq(self.waddr), wp.data.eq(self.wdata), wp.en.eq(self.we),
                     rp.addr.eq(self.raddr), self.rdata.eq(rp.data ^ 0x155)]
        if self.read_domain != "comb":
            m.d.comb += rp.en.eq(self.re)
        return m


def test_block_ram_matches_too(tmp_path):
    """The memory support (the co-processor's trace RAM): the XST inferred-RAM template, its
    initial content, read enable and read-before-write, the same bits as Icarus."""
    v = verilog.convert(Ram(), name="ram", emit_src=False)
    vhdl = verilog_to_vhdl(v, "ram")
    assert "type mem_t is array (0 to 15) of unsigned(9 downto 0);" in vhdl
    assert 'signal mem : mem_t := (1 => "0000100101", ' in vhdl
    ports = parse_ports(v, "ram")
    vectors = stimulus(ports, seed=11, cycles=400)
    for i, row in enumerate(vectors):        # collisions: read the row being written, often
        if i % 5 == 0:
            row["raddr"] = row["waddr"]
    vectors[0]["re"] = 1                     # the read register has no initial value
    ref = simulate_verilog(v, verilog_tb(ports, vectors, "ram"), tmp_path / "iv")
    got = simulate_vhdl(vhdl, vhdl_tb(ports, vectors, "ram"), tmp_path / "ghdl")
    assert len(ref) == 400 and ref == got
    assert all(set(line) <= {"0", "1", " "} for line in ref + got)
    assert len(set(ref)) > 50


def test_unsupported_memory_is_refused():
    # an asynchronous read (distributed RAM) is not in the template: refused, not mistranslated
    v = verilog.convert(Ram(read_domain="comb"), name="ram", emit_src=False)
    with pytest.raises(EmitError, match="memory .*must be synchronous"):
        verilog_to_vhdl(v, "ram")
