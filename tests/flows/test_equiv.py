"""The VHDL through an independent synthesis front end (GHDL) and proven equal to the Verilog.

- every generated VHDL file synthesises with ``ghdl --synth`` (synthesizable, not only
  simulatable);
- the arithmetic core's VHDL is proven equivalent to its Verilog by Yosys (``make equiv`` does
  all three designs; the CORDIC and the top take minutes);
- the proof can fail: one changed constant in the VHDL leaves obligations unproven, and a
  multiplier without a partner is refused.
"""

import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from amaranth import Module, Mux, Signal, signed, unsigned
from amaranth.back import verilog
from amaranth.lib import wiring
from amaranth.lib.memory import Memory
from amaranth.lib.wiring import In, Out

from ikcordic.emit import EmitError, run_tool, verilog_to_vhdl
from ikcordic.flows.equiv import (
    DESIGNS,
    _Mul,
    _netlist,
    ghdl_synth,
    main,
    narrowed,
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


def test_the_clean_up_keeps_named_wires_whole(tmp_path):
    # wreduce would drop the constant top bits of `w`: on one side only where only one side
    # knows them constant (the top's err_code), and the other side's top bits would be unpaired
    (tmp_path / "w.v").write_text(
        "module w(input clk, input [2:0] a, output [7:0] y);\n"
        "  reg [2:0] r = 3'h0;\n  wire [7:0] w = {5'h00, r} + 8'h01;\n"
        "  always @(posedge clk) r <= {2'h0, a[0]};\n  assign y = w;\nendmodule\n")
    net = _netlist("w.v", "w", tmp_path)
    assert len(net["netnames"]["w"]["bits"]) == 8 and len(net["netnames"]["r"]["bits"]) == 3


def test_a_name_of_two_widths_is_paired_on_its_common_bits():
    # the writer declares a signal at the width its own clean-up left (here 2 bits of `w`'s 8,
    # whose top bits are constant): equiv_make pairs names of one width only, so the prepared
    # sides get `w`'s low bits under a shared name
    gold = {"netnames": {"w": {"bits": list(range(8))}, "r": {"bits": [1, 2]},
                         "arith.s0": {"bits": [3, 4, 5]}}}
    gate = {"netnames": {"w": {"bits": [7, 8]}, "r": {"bits": [1, 2]},
                         "arith_s0": {"bits": [3, 4]}, "$x": {"bits": [1]}}}
    assert narrowed(gold, gate, [("arith.s0", "arith_s0")]) == [("arith_s0", 2), ("w", 2)]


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


class _Core(wiring.Component):
    """A small pipelined core: (a + b) registered, then xor'ed with a registered constant."""
    a: In(signed(8))
    b: In(signed(8))
    y: Out(signed(9))

    def elaborate(self, platform):
        m = Module()
        s = Signal(signed(9))
        m.d.sync += [s.eq(self.a + self.b), self.y.eq(s ^ 0x55)]
        return m


class _Hier(wiring.Component):
    """A top around the core: a counter feeds it, its result selects what comes out, and a
    RAM of 12 rows (the VHDL declares 16) keeps its results, read back at ``x``."""
    x: In(signed(8))
    q: Out(signed(9))
    r: Out(9)

    def elaborate(self, platform):
        m = Module()
        m.submodules.core = core = _Core()
        m.submodules.ram = ram = Memory(shape=unsigned(9), depth=137, init=[])
        count = Signal(signed(8))
        m.d.sync += count.eq(count + 3)
        m.d.comb += [core.a.eq(self.x), core.b.eq(count)]
        m.d.sync += self.q.eq(Mux(core.y[0], core.y, -core.y))
        wp, rp = ram.write_port(), ram.read_port()
        row, at = Signal(8), Signal(8)                # addresses, as the trace's: registers
        m.d.sync += [row.eq(Mux(row == 136, 0, row + 1)), at.eq(self.x)]
        m.d.comb += [wp.addr.eq(row), wp.data.eq(core.y), wp.en.eq(count[0]),
                     rp.addr.eq(at), self.r.eq(rp.data)]
        return m


@pytest.fixture(scope="module")
def hier(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("hier")
    v = verilog.convert(_Hier(), name="hier", emit_src=False)
    (tmp / "hier.v").write_text(v)
    vhdl = verilog_to_vhdl(v, "hier", keep=("core",))
    assert "  core : entity work.hier_core\n" in vhdl
    return tmp, vhdl


def test_a_kept_core_is_proven_on_its_own_and_a_black_box_around_it(hier, tmp_path):
    tmp, vhdl = hier
    (tmp_path / "hier.vhd").write_text(vhdl)
    r = prove("hier", tmp / "hier.v", tmp_path / "hier.vhd", tmp_path / "w", jobs=2,
              keep=("core",))
    assert r.ok, r
    assert [(p["design"], p["cut"]) for p in r.parts] == [("hier", ["hier.core"]),
                                                          ("hier.core", [])]
    assert all(p["proven"] > 0 and p["unproven"] == 0 for p in r.parts)
    assert r.proven == sum(p["proven"] for p in r.parts)
    assert r.parts[0]["memories"] == 1


@pytest.mark.parametrize("where, old, new", [
    ("hier.core", "y_not <= not unsigned'", "y_not <= unsigned'"),      # the core's xor
    ("hier", "b + unsigned'(\"00000011\")", "b + unsigned'(\"00000001\")"),  # the counter
])
def test_a_change_shows_in_its_own_part_only(hier, tmp_path, where, old, new):
    # (a false pairing cannot prove this: the changed parts' obligations stay unproven)
    tmp, vhdl = hier
    assert vhdl.count(old) == 1, old
    (tmp_path / "hier.vhd").write_text(vhdl.replace(old, new))
    r = prove("hier", tmp / "hier.v", tmp_path / "hier.vhd", tmp_path / "w", keep=("core",))
    bad = {p["design"] for p in r.parts if p["unproven"]}
    assert not r.ok and bad == {where}, r


class _RamIO(wiring.Component):
    """As the top's IO: a RAM of 137 rows inside a submodule, written at a counter's row and
    read synchronously (an enable, not transparent) at a registered address."""
    d: In(9)
    we: In(1)
    at: In(8)
    re: In(1)
    q: Out(9)

    def elaborate(self, platform):
        m = Module()
        m.submodules.ram = ram = Memory(shape=unsigned(9), depth=137, init=[])
        wp, rp = ram.write_port(), ram.read_port(transparent_for=())
        row, read_row = Signal(8, name="write_row"), Signal(8, name="read_row")
        m.d.sync += [row.eq(Mux(row == 136, 0, row + 1)), read_row.eq(self.at)]
        m.d.comb += [wp.addr.eq(row), wp.data.eq(self.d), wp.en.eq(self.we),
                     rp.addr.eq(read_row), rp.en.eq(self.re), self.q.eq(rp.data)]
        return m


class _SubRam(wiring.Component):
    d: In(9)
    we: In(1)
    at: In(8)
    re: In(1)
    q: Out(9)

    def elaborate(self, platform):
        m = Module()
        m.submodules.io = io = _RamIO()
        m.d.comb += [io.d.eq(self.d ^ 0x0F), io.we.eq(self.we), io.at.eq(self.at),
                     io.re.eq(self.re)]
        m.d.sync += self.q.eq(io.q + 1)
        return m


@pytest.mark.parametrize("old, new", [
    (None, None),
    ("= unsigned'(\"10001000\")", "= unsigned'(\"10000111\")"),    # the write row wraps early
])
def test_a_memory_inside_a_submodule_is_merged_and_its_inputs_proven(tmp_path, old, new):
    # flattened, the Verilog's memory is `io.ram`, the VHDL's `io_ram`: each pair gets one
    # name and MEMID, else equiv_make keeps two cells and their read data are unprovable
    v = verilog.convert(_SubRam(), name="subram", emit_src=False)
    vhdl = verilog_to_vhdl(v, "subram")
    if old is not None:
        assert vhdl.count(old) == 1, old
        vhdl = vhdl.replace(old, new)
    (tmp_path / "subram.v").write_text(v)
    (tmp_path / "subram.vhd").write_text(vhdl)
    r = prove("subram", tmp_path / "subram.v", tmp_path / "subram.vhd", tmp_path / "w")
    assert r.memories == 1, r
    if old is None:
        assert r.ok, r
    else:
        assert not r.ok and any("write_row" in n for n in r.unproven_signals), r


class _Split(wiring.Component):
    """Registers the VHDL writer's clean-up splits and merges, as in the top: ``r``'s halves
    load on different conditions (two registers, as the top's CORDIC's ``msr_m``), ``flags``'
    eight bits have one value (one register, as ``sol_valid``); ``y`` reads both."""
    a: In(6)
    c: In(1)
    d: In(1)
    s: In(2)
    y: Out(8)

    def elaborate(self, platform):
        m = Module()
        r = Signal(6)
        flags = Signal(8)
        with m.If(self.c):
            m.d.sync += r[0:4].eq(self.a[0:4])
        with m.If(self.d):
            m.d.sync += r[4:6].eq(self.a[4:6])
        with m.If(self.c & self.d):
            m.d.sync += flags.eq(0xFF)
        with m.Switch(self.s):
            with m.Case(0):
                m.d.sync += self.y.eq(r + 1)
            with m.Case(1):
                m.d.sync += self.y.eq(flags)
            with m.Default():
                m.d.sync += self.y.eq(r[2:6] ^ flags)
        return m


@pytest.fixture(scope="module")
def split(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("split")
    v = verilog.convert(_Split(), name="split", emit_src=False)
    (tmp / "split.v").write_text(v)
    vhdl = verilog_to_vhdl(v, "split")
    # one signal each, of the Verilog's name (its state is what the induction pairs)
    assert "r(3 downto 0) <= a(3 downto 0);" in vhdl and "r(5 downto 4) <= a(5 downto 4);" in vhdl
    assert "flags <= unsigned'(\"11111111\");" in vhdl
    return tmp, vhdl


@pytest.mark.parametrize("old, new, where", [
    (None, None, None),
    ("r(5 downto 4) <= a(5 downto 4);", "r(5 downto 4) <= a(4) & a(5);", "r"),    # one half
    ("flags <= unsigned'(\"11111111\");", "flags <= unsigned'(\"11110111\");", "flags"),
])
def test_split_and_merged_registers_are_paired_by_name(split, tmp_path, old, new, where):
    tmp, vhdl = split
    if old is not None:
        assert vhdl.count(old) == 1, old
        vhdl = vhdl.replace(old, new)
    (tmp_path / "split.vhd").write_text(vhdl)
    r = prove("split", tmp / "split.v", tmp_path / "split.vhd", tmp_path / "w")
    if where is None:
        assert r.ok, r
    else:
        assert not r.ok and any(n.startswith(f"\\{where}_gold ") for n in r.unproven_signals), r


class _Unreachable(wiring.Component):
    """As the top's chooser and ``sol_limits`` (without joint limits): in an if/elif/else in a
    case, a 3-bit register loaded with a 1-bit value (``idx``, as ``choose0_i0``) and a register
    only ever loaded with its reset value (``lim``). Amaranth marks the chain ``full_case``, so
    the Verilog's next value is undefined where no branch is taken (no such case exists); the
    VHDL has no register for ``lim`` and one bit for ``idx``. Left undefined, ``lim`` would be
    state only the Verilog has, which the induction cannot pair."""
    st: In(3)
    x: In(2)
    a: In(8)
    y: Out(8)

    def elaborate(self, platform):
        m = Module()
        lim = Signal(8)
        idx = Signal(3)
        with m.Switch(self.st):
            with m.Case(4):
                with m.If(self.x[0]):
                    pass
                with m.Elif(self.x[1]):
                    m.d.sync += idx.eq(self.a[0])
                with m.Else():
                    m.d.sync += lim.eq(0)
        m.d.sync += self.y.eq(lim + self.a + idx)
        return m


def test_a_register_of_constant_value_is_proven(tmp_path):
    v = verilog.convert(_Unreachable(), name="unreach", emit_src=False)
    assert "full_case" in v and "reg [7:0] lim" in v
    vhdl = verilog_to_vhdl(v, "unreach")
    assert "lim" not in vhdl.split("architecture", 1)[1]
    (tmp_path / "unreach.v").write_text(v)
    (tmp_path / "unreach.vhd").write_text(vhdl)
    r = prove("unreach", tmp_path / "unreach.v", tmp_path / "unreach.vhd", tmp_path / "w")
    assert r.ok and r.proven == 8, r


def _gone(pid: int, seconds: float = 10) -> bool:
    """The process has ended (or is a zombie waiting for its parent), within ``seconds``."""
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        try:
            state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
        except FileNotFoundError:
            return True
        if state == "Z":
            return True
        time.sleep(0.05)
    return False


def test_a_tool_that_times_out_is_killed_with_its_children(tmp_path):
    script = "sleep 60 & echo $! > child; wait"
    with pytest.raises(EmitError, match="timed out"):
        run_tool("sh", ["-c", script], tmp_path, "a slow tool", timeout=1)
    assert _gone(int((tmp_path / "child").read_text()))


def _yosys_children(pid: int) -> list[int]:
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
            cmd = (stat.parent / "cmdline").read_bytes()
        except OSError:
            continue
        if int(fields[1]) == pid and b"yosys" in cmd:
            out.append(int(stat.parent.name))
    return out


def test_sigterm_to_make_equiv_ends_its_yosys(tmp_path):
    proc = subprocess.Popen([sys.executable, "-m", "ikcordic.flows.equiv", "--design", "cordic",
                             "--gen", str(GEN), "-o", str(tmp_path / "o")],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        end, kids = time.monotonic() + 60, []
        while not kids and time.monotonic() < end:     # until a Yosys run has started
            kids = _yosys_children(proc.pid)
            time.sleep(0.1)
        assert kids, "no Yosys started"
        proc.send_signal(signal.SIGTERM)
        assert proc.wait(timeout=90) == 128 + signal.SIGTERM
        assert all(_gone(k) for k in kids), kids
    finally:
        proc.kill()
        proc.wait()
