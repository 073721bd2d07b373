"""ikcordic.tools.faults and rtlsim.fault_sites: the campaign's sites and plan (no simulator;
sim/test_faults.py runs a campaign)."""

import re
from pathlib import Path

import pytest

from ikcordic.cores.fixed import CoreConfig
from ikcordic.robot import Robot
from ikcordic.rtlsim.fault_sites import LOCATIONS, ROM_REGISTERS, design_sites, location_of
from ikcordic.tools import faults

GEN = Path(__file__).resolve().parents[2] / "gen" / "verilog"


@pytest.fixture(scope="module")
def top_text():
    return (GEN / "ikcordic_top.v").read_text()


def _campaign(top_text, n=60, seed=3, stuck=True):
    return faults.Campaign(Robot.load("paper"), CoreConfig(), n, seed, stuck, top_text)


def test_every_register_of_every_module_is_a_site_or_a_memory(top_text):
    """Counted another way: each ``always @(posedge clk)`` block writes one register, or is
    one of a memory's two ports (write, registered read); each module is instantiated once."""
    s = design_sites(top_text, "ikcordic_top")
    blocks = len(re.findall(r"always @\(posedge clk\)", top_text))
    assert len(s.flops) + 2 * len(s.memories) == blocks
    assert {"io.to_fixed.small", "io.to_fixed.dist"} <= {f.name for f in s.flops}
    assert len({f.path for f in s.flops}) == len(s.flops)
    assert {f.location for f in s.flops} == set(LOCATIONS)
    # the register file is the IO's local__file__*; the cores' outputs are flip-flops
    assert s.bits("register file") == 17 * sum(f.path[-1].startswith("local__file__")
                                               for f in s.flops)     # 16 bits and parity
    names = {f.name for f in s.flops}
    assert {"cordic.x_out", "arith.r_out", "cm.chooser.bmax0", "io.h_px"} <= names
    assert {f"cm.{r}" for r in ROM_REGISTERS} <= names


def test_locations_inside_the_wrappers_are_those_of_the_top():
    for design in ("ikcordic_axil", "ikcordic_wb"):
        s = design_sites((GEN / f"{design}.v").read_text(), design)
        core = {f.path[1:]: f.location for f in s.flops if f.path[0] == "coproc"}
        top = {f.path: f.location for f in design_sites((GEN / "ikcordic_top.v").read_text(),
                                                        "ikcordic_top").flops}
        common = core.keys() & top.keys()      # the wrappers' IO has the adapter's lines
        assert {core[k] for k in core.keys() - common} == {"IO"}
        assert all(core[k] == top[k] for k in common) and len(common) > 380
        assert all(f.location == "IO" for f in s.flops if f.path[0] != "coproc")
    assert location_of(("cm", "rom_word")) == "ROM"
    assert location_of(("io", "local__file__3")) == "register file"


def test_the_plan_is_the_seeds_and_spreads_the_upsets_over_the_locations(top_text):
    c = _campaign(top_text)
    a, b = faults.plan(c), faults.plan(_campaign(top_text))
    assert a == b
    assert faults.plan(_campaign(top_text, seed=4)) != a
    upsets = [r for r in a if r["kind"] in ("seu", "rom")]
    assert len(upsets) == 60
    assert {loc: sum(r["location"] == loc for r in upsets) for loc in LOCATIONS} == \
        {loc: 12 for loc in LOCATIONS}
    cycles = c.top.cycles - 1          # End is seen after edge cycles - 1 (sim/cocotb_check.py)
    for r in upsets:
        assert 0 <= r["cycle"] < cycles
        assert len(r["pose"]) == 12 and len(r["current"]) == 6
    # ROM: the word's own value (or parity) is what the ROM register must hold then
    for r in (r for r in upsets if r["kind"] == "rom"):
        word = int(r["site"].split()[2])
        assert r["cycle"] == word - 1 and word >= 1
        u = c.top.ucode
        assert r["expect"] == (u.parity(word) if r["path"][1] == "rom_parity" else u.packed(word))
    stuck = [r for r in a if r["kind"] == "stuck"]
    assert len(stuck) == 2 * (3 * 16 + 2 + 16 + 2)          # every core output bit at 0 and 1
    assert sum(r["kind"] == "none" for r in a) == faults.CONTROLS


def test_bad_counts_are_refused(top_text):
    with pytest.raises(ValueError, match="upsets must be >= 0"):
        _campaign(top_text, n=-1)
    assert faults.main(["-n", "-5", "--no-stuck"]) == 2
