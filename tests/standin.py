"""The stand-in design of the HDL back end's tests (tests/emit): a pipeline built from the
constructs the cores use, and the same random stimulus as a Verilog and a VHDL testbench, run
under Icarus and GHDL."""

import random
import subprocess

from amaranth import Array, Const, Module, Mux, Signal, signed, unsigned
from amaranth.lib import wiring
from amaranth.lib.wiring import In, Out

TOP = "standin"
CYCLES = 400


class Stage(wiring.Component):
    """One CORDIC-like micro-rotation: x -/+ (y >>> k) depending on the sign of z."""

    x: In(signed(18))
    y: In(signed(18))
    z: In(signed(18))
    k: In(unsigned(4))
    xo: Out(signed(18))

    def elaborate(self, platform):
        m = Module()
        step = Signal(signed(18))
        m.d.comb += step.eq(self.y >> self.k)
        m.d.sync += self.xo.eq(Mux(self.z < 0, self.x + step, self.x - step))
        return m


class Standin(wiring.Component):
    ce: In(1)
    nd: In(1)
    a: In(signed(16))
    b: In(signed(16))
    sel: In(2)
    k: In(unsigned(4))
    rdy: Out(1)
    out_sum: Out(signed(18))
    prod: Out(signed(32))
    rom: Out(signed(16))
    rot: Out(signed(18))
    flags: Out(3)

    def elaborate(self, platform):
        m = Module()
        m.submodules.stage = stage = Stage()
        s1 = Signal(signed(17))
        d1 = Signal(signed(17))
        sh = Signal(signed(16))
        v1 = Signal()
        p = Signal(signed(32))
        r = Signal(signed(16))
        table = Array([Const(v, signed(16)) for v in (1234, -4321, 32767, -32768)])
        m.d.comb += [
            stage.x.eq(self.a),
            stage.y.eq(self.b << 2),
            stage.z.eq(self.a - self.b),
            stage.k.eq(self.k),
            self.rot.eq(stage.xo),
        ]
        with m.If(self.ce):
            m.d.sync += [
                s1.eq(self.a + self.b),
                d1.eq(self.a - self.b),
                sh.eq(self.a >> self.sel),
                v1.eq(self.nd),
                p.eq(self.a * self.b),
                r.eq(table[self.sel]),
                self.out_sum.eq(Mux(v1, s1 + (sh >> 3), d1 - sh)),
                self.rdy.eq(v1),
                self.prod.eq(p),
                self.flags.eq(Const(0, 3) | (self.a < self.b) | ((self.a < 0) << 1)
                              | ((-self.a == self.b) << 2)),
            ]
            with m.Switch(self.sel):
                with m.Case(0):
                    m.d.sync += self.rom.eq(r + 1)
                with m.Case(1):
                    m.d.sync += self.rom.eq(-5)
                with m.Case(2):
                    m.d.sync += self.rom.eq(r)
                with m.Default():
                    m.d.sync += self.rom.eq(r ^ 0x5555)
        return m


# -- testbenches: the same stimulus, written once for each language ------------------------------

def stimulus(ports, seed=5, cycles=CYCLES):
    rng = random.Random(seed)
    corners = {}
    vectors = []
    for cycle in range(cycles):
        row = {}
        for p in ports:
            if p.direction != "input" or p.name == "clk":
                continue
            if p.name in ("rst", "sclr"):           # resets: at the start, then rarely
                row[p.name] = 1 if (cycle < 2 and p.name == "rst") or rng.random() < 0.02 else 0
            elif p.name == "ce":
                row[p.name] = 1 if rng.random() < 0.8 else 0
            elif p.width > 2 and rng.random() < 0.2:
                c = corners.setdefault(p.width, [0, 1, (1 << p.width) - 1,
                                                 1 << (p.width - 1), (1 << (p.width - 1)) - 1])
                row[p.name] = rng.choice(c)
            else:
                row[p.name] = rng.getrandbits(p.width)
        vectors.append(row)
    return vectors


def _bits(value, width):
    return format(value, f"0{width}b")


def verilog_tb(ports, vectors, top=TOP):
    ins = [p for p in ports if p.direction == "input"]
    outs = [p for p in ports if p.direction == "output"]
    decl = lambda p, kind: f"  {kind} [{p.width - 1}:0] {p.name};"  # noqa: E731
    lines = ["`timescale 1ns/1ps", "module tb;"]
    lines += [decl(p, "reg") for p in ins] + [decl(p, "wire") for p in outs]
    conns = ", ".join(f".{p.name}({p.name})" for p in ports)
    fmt = " ".join("%b" for _ in outs)
    lines += [f"  {top} dut({conns});", "  initial begin", "    clk = 0;"]
    for row in vectors:
        lines += [f"    {n} = {p.width}'b{_bits(row[n], p.width)};"
                  for p in ins if (n := p.name) in row]
        lines += ["    #5 clk = 1;",
                  f"    #1 $display(\"O {fmt}\", {', '.join(p.name for p in outs)});",
                  "    #4 clk = 0;"]
    lines += ["    $finish(0);", "  end", "endmodule", ""]
    return "\n".join(lines)


def vhdl_tb(ports, vectors, top=TOP):
    ins = [p for p in ports if p.direction == "input"]
    outs = [p for p in ports if p.direction == "output"]

    def vtype(p):
        return "std_logic" if p.width == 1 else \
            f"{'signed' if p.signed else 'unsigned'}({p.width - 1} downto 0)"

    def lit(p, value):
        return f"'{value}'" if p.width == 1 else f'"{_bits(value, p.width)}"'

    def show(p):
        return (f"bits(std_logic_vector'(0 => {p.name}))" if p.width == 1
                else f"bits(std_logic_vector({p.name}))")

    lines = ["library ieee;", "use ieee.std_logic_1164.all;", "use ieee.numeric_std.all;",
             "use std.textio.all;", "entity tb is", "end entity tb;",
             "architecture sim of tb is"]
    clk_init = " := '0'"
    lines += [f"  signal {p.name} : {vtype(p)}{clk_init if p.name == 'clk' else ''};"
              for p in ports]
    lines += ["  function bits(v : std_logic_vector) return string is",
              "    variable s : string(1 to v'length);",
              "    variable n : integer := 1;",
              "  begin",
              "    for i in v'range loop",
              "      s(n) := std_logic'image(v(i))(2);",
              "      n := n + 1;",
              "    end loop;",
              "    return s;",
              "  end function;",
              "begin",
              f"  dut: entity work.{top} port map ("
              + ", ".join(f"{p.name} => {p.name}" for p in ports) + ");",
              "  process",
              "    variable l : line;",
              "  begin"]
    shown = ' & " " & '.join(show(p) for p in outs)
    for row in vectors:
        lines += [f"    {p.name} <= {lit(p, row[p.name])};" for p in ins if p.name in row]
        lines += ["    wait for 5 ns;", "    clk <= '1';", "    wait for 1 ns;",
                  f'    write(l, string\'("O ") & {shown});', "    writeline(output, l);",
                  "    wait for 4 ns;", "    clk <= '0';"]
    lines += ["    wait;", "  end process;", "end architecture sim;", ""]
    return "\n".join(lines)


def run_ok(argv, cwd):
    proc = subprocess.run(argv, cwd=cwd, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, f"{argv[0]} failed:\n{proc.stdout}\n{proc.stderr}"
    return proc.stdout


def _outputs(stdout):
    return [line[2:].lower() for line in stdout.splitlines() if line.startswith("O ")]


def simulate_verilog(verilog_text, tb_text, workdir):
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "design.v").write_text(verilog_text)
    (workdir / "tb.v").write_text(tb_text)
    run_ok(["iverilog", "-g2005", "-o", "sim.vvp", "-s", "tb", "design.v", "tb.v"], workdir)
    return _outputs(run_ok(["vvp", "-n", "sim.vvp"], workdir))


def simulate_vhdl(vhdl_text, tb_text, workdir):
    workdir.mkdir(parents=True, exist_ok=True)
    (workdir / "design.vhd").write_text(vhdl_text)
    (workdir / "tb.vhd").write_text(tb_text)
    flags = ["--std=93c", "--workdir=."]
    run_ok(["ghdl", "-a", *flags, "design.vhd", "tb.vhd"], workdir)
    run_ok(["ghdl", "-e", *flags, "tb"], workdir)
    return _outputs(run_ok(["ghdl", "-r", *flags, "tb", "--ieee-asserts=disable-at-0"], workdir))
