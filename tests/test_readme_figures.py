"""The README's cycle and latency figures, parsed out of its text and compared with the design.

Each figure is found by the sentence or table row that states it; if the README is edited to
a wrong number, or the design changes (schedule, microcode, a core's pipeline), this fails
and names the figure. If a phrase is reworded, the pattern here must follow it (the failure
says which one was not found).
"""

from __future__ import annotations

import re
import subprocess
import sys
from functools import cache
from pathlib import Path

import pytest

from ikcordic.coproc.chooser import CHOOSE_CYCLES
from ikcordic.coproc.top import IKCoprocessor
from ikcordic.cores.arith import Arith
from ikcordic.cores.cordic import Cordic
from ikcordic.cores.fixed import CoreConfig, Fixed
from ikcordic.emit.generate import UCF_CLOCK_MHZ
from ikcordic.ik.schedule import READ_AHEAD
from ikcordic.robot import Robot

REPO = Path(__file__).resolve().parent.parent
README = (REPO / "README.md").read_text(encoding="utf-8")


@cache
def top() -> IKCoprocessor:
    """The default configuration's co-processor (the README's timing section is for it)."""
    return IKCoprocessor(Robot.load("paper"), CoreConfig())


def find(pattern: str, what: str, flags: int = 0) -> re.Match:
    m = re.search(pattern, README, flags)
    assert m, f"README: the {what} was not found (pattern {pattern!r}): reworded? update " \
              f"tests/test_readme_figures.py"
    return m


def test_two_arith_variant_figures():
    """The schedule section's second-arithmetic-core variant: its schedule and Start -> End."""
    from ikcordic.cores.units import units
    m = find(r"units=units\(arith=2\)\)`.*?schedules in \*\*(\d+)\*\* cycles, \*\*(\d+)\*\* "
             r"Start → End", "two-arith variant's figures", re.S)
    t = IKCoprocessor(Robot.load("paper"), CoreConfig(), units=units(arith=2))
    assert (int(m[1]), int(m[2])) == (t.schedule.length, t.cycles), \
        f"README: two-arith variant {m[1]}/{m[2]}, the design's {t.schedule.length}/{t.cycles}"


def test_schedule_table():
    """### Schedule and timing (default Q3.12 configuration): bound, microcode, Start -> End."""
    find(r"### Schedule and timing \(default Q3\.12 configuration\)", "schedule section")
    assert CoreConfig().fmt.name == "Q3.12"
    t = top()
    m = find(r"\| critical-path lower bound \(operand load (\d+), CORDIC (\d+) \+ 1, arith (\d+) "
             r"\+ 1 per node\) \| (\d+) \|", "lower-bound row")
    assert int(m[1]) == READ_AHEAD, f"README: operand load {m[1]} in the bound row, the " \
        f"schedule's READ_AHEAD is {READ_AHEAD}"
    assert int(m[2]) == t.cores['cordic'].latency, f"README: CORDIC latency {m[2]} in the bound row, " \
        f"the design's is {t.cores['cordic'].latency}"
    assert int(m[3]) == t.cores['arith'].latency, f"README: arith latency {m[3]} in the bound row, " \
        f"the design's is {t.cores['arith'].latency}"
    assert int(m[4]) == t.schedule.bound, f"README: lower bound {m[4]}, schedule.bound is " \
        f"{t.schedule.bound}"
    m = find(r"\| scheduled microcode \| \*\*(\d+)\*\* \(([\d.]+) × the bound\) \|",
             "microcode row")
    assert int(m[1]) == t.schedule.length, f"README: microcode {m[1]} cycles, schedule.length " \
        f"is {t.schedule.length}"
    ratio = t.schedule.length / t.schedule.bound
    assert m[2] == f"{ratio:.{len(m[2].split('.')[1])}f}", \
        f"README: {m[2]} x the bound, the design's is {ratio:.4f}"
    m = find(r"\| Start → End \(latch \+ microcode \+ choose \+ finish\) \| \*\*(\d+)\*\* \(([\d.]+) µs at "
             r"(\d+) MHz", "Start -> End row")
    assert int(m[1]) == t.cycles, f"README: Start -> End {m[1]} cycles, IKCoprocessor.cycles " \
        f"is {t.cycles}"
    assert t.cycles == 1 + t.schedule.length + CHOOSE_CYCLES + 1   # latch, microcode, choose, finish
    assert float(m[3]) == UCF_CLOCK_MHZ, f"README: {m[3]} MHz, the UCF's clock is {UCF_CLOCK_MHZ}"
    us = t.cycles / UCF_CLOCK_MHZ
    assert m[2] == f"{us:.{len(m[2].split('.')[1])}f}", f"README: {m[2]} µs, {t.cycles} cycles " \
        f"at {UCF_CLOCK_MHZ:g} MHz are {us:.3f} µs"


def test_the_readme_measuring_command_prints_the_table():
    """The `python -c ...` the README gives under the table prints bound, length, cycles."""
    m = find(r'Measured by `python -c "([^"`]+)"`', "measuring command")
    out = subprocess.run([sys.executable, "-c", m[1]], capture_output=True, text=True,
                         cwd=REPO, timeout=120, check=True).stdout.split()
    t = top()
    assert out == [str(t.schedule.bound), str(t.schedule.length), str(t.cycles)], out


def test_benchmark_highlights_row():
    m = find(r"\| co-processor, Start → End \| (\d+) cycles \| lower bound (\d+) \|",
             "benchmark highlights row")
    t = top()
    assert (int(m[1]), int(m[2])) == (t.cycles, t.schedule.bound), \
        f"README highlights: {m[1]} cycles, bound {m[2]}; the design: {t.cycles}, " \
        f"{t.schedule.bound}"


def test_block_diagram_figures():
    """The block diagram: microcode words, CORDIC ranks, arithmetic core ranks, format."""
    t = top()
    m = find(r"RUN \((\d+) words\)", "diagram's microcode length")
    assert int(m[1]) == len(t.ucode) == t.schedule.length, \
        f"README diagram: {m[1]} microcode words, the design has {len(t.ucode)}"
    m = find(r"\| CORDIC core \((\d+) ranks\)\s*\|", "diagram's CORDIC core")
    assert int(m[1]) == t.cores['cordic'].latency, \
        f"README diagram: CORDIC {m[1]} ranks, its latency is {t.cores['cordic'].latency}"
    m = find(r"\| arithmetic core \((\d+)\)\s*\|", "diagram's arithmetic core")
    assert int(m[1]) == t.cores['arith'].latency, \
        f"README diagram: arithmetic core {m[1]} ranks, its latency is {t.cores['arith'].latency}"


def test_cordic_latency_sentence():
    m = find(r"Latency (\d+) \(Q(\d+)\.(\d+), (\d+) iterations, (\d+) guard bits\)",
             "CORDIC core's latency sentence")
    int_bits, frac = int(m[2]), int(m[3])
    cfg = CoreConfig(Fixed(1 + int_bits + frac, frac), int(m[4]), int(m[5]))
    assert cfg == CoreConfig(), "the README states the default configuration's latency"
    assert int(m[1]) == Cordic(cfg).latency, \
        f"README: CORDIC latency {m[1]} at {m[0]}, Cordic(...).latency is {Cordic(cfg).latency}"


def test_arith_latency_sentence():
    m = find(r"\*\*Arithmetic core\*\*[^*]*?Latency (\d+)\.", "arithmetic core's latency",
             re.DOTALL)
    assert int(m[1]) == Arith(CoreConfig()).latency, \
        f"README: arith latency {m[1]}, Arith(...).latency is {Arith(CoreConfig()).latency}"


def _contract_rows():
    m = find(r"<!-- contract: generated[^\n]*-->\n(.*?)<!-- contract: end -->",
             "contract table", re.DOTALL)
    lines = [ln for ln in m[1].splitlines() if ln.startswith("|")]
    head = [c.strip() for c in lines[0].strip("|").split("|")]
    rows = [dict(zip(head, (c.strip() for c in ln.strip("|").split("|")))) for ln in lines[2:]]
    assert rows and {"W", "F", "iter", "guard", "latency"} <= set(head), head
    return rows


def test_contract_table_latencies():
    """The latency column of the accuracy-contract table, row by row."""
    wrong = []
    for row in _contract_rows():
        cfg = CoreConfig(Fixed(int(row["W"]), int(row["F"])), int(row["iter"]),
                         int(row["guard"]))
        if int(row["latency"]) != Cordic(cfg).latency:
            wrong.append(f"{row['configuration']}: {row['latency']} (design: "
                         f"{Cordic(cfg).latency})")
    assert not wrong, "README contract table, CORDIC latency: " + "; ".join(wrong)


def test_a_wrong_figure_is_caught(monkeypatch):
    """The check itself: the README with the Start -> End figure off by one fails."""
    t = top()
    bad = README.replace(f"| **{t.cycles}** (", f"| **{t.cycles + 1}** (", 1)
    assert bad != README
    monkeypatch.setattr(sys.modules[__name__], "README", bad)
    with pytest.raises(AssertionError, match="Start -> End"):
        test_schedule_table()


def test_layout_names_every_module():
    """## Layout lists every module of the package (a folder's sub-package by its folder)."""
    layout = find(r"## Layout\n(.*?)\nOutside the package:", "Layout section", re.S)[1]
    pkg = REPO / "hdl" / "ikcordic"
    missing = []
    for path in sorted(pkg.rglob("*.py")):
        rel = path.relative_to(pkg)
        if rel.name in ("__init__.py", "__main__.py"):
            continue
        name = f"`{rel.parts[1]}/`" if len(rel.parts) > 2 else f"`{rel.name}`"
        if name not in layout:
            missing.append(str(rel))
    assert not missing, f"README ## Layout does not name: {', '.join(missing)}"


def test_float_window_waits():
    """The float windows' extra hold cycles, in the README and in docs/bus_wrappers.md's
    bridge timing (a word of a window: two native accesses with a cycle between them)."""
    from ikcordic.coproc.floatwin import READ_WAIT, WRITE_WAIT
    m = find(r"holds the host (\d+) cycles\s+more than a register's read "
             r"\(`floatwin.READ_WAIT`; the last part's write (\d+) more", "window waits")
    assert (int(m[1]), int(m[2])) == (READ_WAIT, WRITE_WAIT), m[0]
    doc = (REPO / "docs" / "bus_wrappers.md").read_text(encoding="utf-8")
    m = re.search(r"a float\s+window's read (\d+) more, the write of an input's last part (\d+) "
                  r"more\).*?between them: (\d+), the word with an input's last part (\d+), "
                  r"a\s+read of one (\d+)\)", doc, re.S)
    assert m, "docs/bus_wrappers.md: the bridge timing sentence was not found: reworded?"
    native = 2                      # a register's access: hold in the first of two cycles
    word = 2 * (native + 1)         # two accesses, each followed by the bridge's cycle
    assert [int(g) for g in m.groups()] == [READ_WAIT, WRITE_WAIT, word, word + WRITE_WAIT,
                                            word + 2 * READ_WAIT], m[0]


def test_float_converters_area():
    """The float converters' area in the README: each synthesised again from gen/verilog (as
    ``python -m ikcordic.tools.blockarea`` does), and its share of the top's LUT4 in
    gen/synth."""
    import json

    from ikcordic.tools.blockarea import FLOAT_CONVERTERS, block_area
    m = find(r"to the\s+code \(binary64 and binary32\) (\d+) LUT4 and (\d+) flip-flops on "
             r"Spartan-3, (\d+) LUT4 and (\d+) CCU2C\s+on ECP5; from the code \(both formats\) "
             r"(\d+) LUT4 and (\d+) flip-flops, (\d+) LUT4 and (\d+) CCU2C;\s+together about "
             r"(\d+) % of the top's ([\d ]+) Spartan-3 LUT4", "float converters' area")
    text = (REPO / "gen" / "verilog" / "ikcordic_top.v").read_text()
    got = []
    for module in FLOAT_CONVERTERS:
        r = block_area(text, module)
        got += [r["spartan3"]["lut4"], r["spartan3"]["ff"], r["ecp5"]["LUT4"],
                r["ecp5"]["CCU2C"]]
    assert [int(g) for g in m.groups()[:8]] == got, m[0]
    synth = json.loads((REPO / "gen" / "synth" / "ikcordic_top.json").read_text())
    lut4 = synth["resources"]["lut4"]["with_lutram"]
    assert int(m[10].replace(" ", "")) == lut4, m[0]
    assert int(m[9]) == round(100 * (got[0] + got[4]) / lut4), m[0]


def _row(name: str) -> str:
    return find(rf"\n\| 0x[0-9A-F]+(?:–0x[0-9A-F]+)? \| {name} \| [a-z0-9]+ \| ([^\n]*) \|\n",
                f"{name} row").group(1)


def test_register_table_bits_and_codes_are_the_register_maps():
    """The README's register-map summary names every STATUS bit, IRQ bit and fixed ERR_CODE
    of coproc/regmap.py at its position (the table is written by hand; this keeps it true)."""
    from ikcordic.coproc.regmap import CONFIG_CHECK_BIT, ErrCode, IrqBit, StatusBit
    status = re.findall(r"(\d+) ([A-Z_]+)", _row("STATUS"))
    assert [(int(b), n) for b, n in status] == [(b.value, b.name) for b in StatusBit]
    codes = re.findall(r"(?:^|, )(\d+) ([a-z -]+)", _row("ERR_CODE"))
    assert [int(c) for c, _ in codes] == [int(c) for c in ErrCode]
    for row in ("IRQ_ENABLE", "IRQ_PENDING"):
        bits = re.findall(r"bit (\d+) ([A-Z_]+)", _row(row))
        assert [(int(b), n) for b, n in bits] == [(b.value, b.name) for b in IrqBit]
    assert f"bit {CONFIG_CHECK_BIT}: built with the self-check" in _row("VERSION, CONFIG, ROBOT_CRC")


def test_self_check_timing_and_bounds_as_documented():
    """The self-check's End-to-CHECKED cycles (README, docs/faults.md) and its forward-
    kinematics bounds (docs/faults.md) are the design's."""
    from ikcordic.ik.fkcheck import fk_bounds
    robot = Robot.load("paper")
    checked = IKCoprocessor(robot, CoreConfig(), check=True)
    assert checked.cycles == top().cycles                  # End as without the check
    m = find(r"STATUS\.CHECKED rises (\d+) cycles after End", "End-to-CHECKED cycles")
    assert int(m.group(1)) == checked.check_cycles
    faults = (REPO / "docs" / "faults.md").read_text(encoding="utf-8")
    m = re.search(r"\(and its interrupt, IRQ bit 2\), (\d+) cycles after End", faults)
    assert m and int(m.group(1)) == checked.check_cycles
    m = re.search(r"the graph in that design \((\d+) CORDIC\s+rotations, (\d+) arithmetic", faults)
    more = {k: checked.graph.op_count()[k] - top().graph.op_count()[k] for k in ("cordic", "arith")}
    assert m and (int(m.group(1)), int(m.group(2))) == (more["cordic"], more["arith"])
    b, lsb = fk_bounds(robot), CoreConfig().fmt.lsb
    m = re.search(r"Q3\.12: ([\d.]+) LSB \(([\d.]+) mm\) and ([\d.]+) LSB \(([\d.]+)\)", faults)
    assert m, "docs/faults.md: the bounds' sentence"
    assert (float(m.group(1)), float(m.group(2)), float(m.group(3)), float(m.group(4))) == (
        round(b.position, 1), round(b.position * lsb * 1e3, 1), round(b.direction, 1),
        round(b.direction * lsb, 4))
    # README's `ik --check` bullet: the bounds the CLI's summary line prints
    m = find(r"over the bound \(([\d.]+) mm, ([\d.]+) for the paper's robot", "ik --check bounds")
    assert (m.group(1), m.group(2)) == (f"{b.position * lsb * 1e3:.2f}", f"{b.direction * lsb:.4f}")
