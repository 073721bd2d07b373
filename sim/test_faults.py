"""A short fault-injection campaign (``ikcordic.tools.faults``, `make faults` runs the long one)
on the committed `ikcordic_top` in Verilator, sharing sim/test_top.py's build."""

import numpy as np
import pytest

from ikcordic.cores.fixed import CoreConfig
from ikcordic.ik.inputs import CURRENT_INPUTS, POSE_INPUTS
from ikcordic.robot import Robot
from ikcordic.tools import faults

from . import harness

CFG = CoreConfig()
#: upsets in make test (30 per location), plus every stuck-at fault of the core outputs
SHORT = 150


def _build(check=False):
    build_dir = harness.BUILD_ROOT / "ikcordic_top" / "verilator" / (
        harness.config_id(CFG) + ("-check" if check else ""))
    build_dir.mkdir(parents=True, exist_ok=True)
    src = harness.hdl_source("ikcordic_top", "verilator", CFG, build_dir, check=check)
    return src, build_dir


@pytest.fixture(scope="module")
def short():
    src, build_dir = _build()
    return faults.run_campaign(Robot.load("paper"), CFG, SHORT, 11, verilog=src.read_text(),
                               build=(src, build_dir), progress=False)


@pytest.fixture(scope="module")
def checked():
    src, build_dir = _build(check=True)
    return faults.run_campaign(Robot.load("paper"), CFG, SHORT, 12, verilog=src.read_text(),
                               build=(src, build_dir), progress=False, check=True)


def test_with_the_check_no_upset_gives_a_silent_wrong_result(checked):
    """The self-check's goal: every upset is masked (the host gets the fault-free joints) or
    detected (Err), or the computation never ends (a host's time-out sees it)."""
    c, records, s = checked
    assert c.top.check and not s["failures"], s["failures"][:3]
    assert s["upsets"] == SHORT
    upsets = [r for r in records if r["kind"] in ("seu", "rom")]
    assert not [r for r in upsets if r["outcome"] == "silent wrong"]
    assert sum(r["outcome"] == "detected" for r in upsets) > SHORT // 4


def test_with_the_check_its_forward_kinematics_catches_stuck_core_outputs(checked):
    """A stuck bit makes both computations wrong the same way: the forward kinematics of the
    joints against the pose is what sees it (ERR_CODE FK_RESIDUAL), for most of them."""
    from ikcordic.coproc.regmap import ErrCode
    _, records, s = checked
    stuck = [r for r in records if r["kind"] == "stuck"]
    fk = [r for r in stuck if r["outcome"] == "detected" and r["err_code"] == ErrCode.FK_RESIDUAL]
    assert len(fk) > len(stuck) // 4, s["err_codes"][faults.STUCK]


def test_the_campaigns_own_checks_pass(short):
    """Fault-free control runs give the bit-exact model's joints; every injection took (the
    register read back flipped; a ROM upset's register held that word when it was due)."""
    c, records, s = short
    assert not s["failures"], s["failures"][:3]
    assert len(records) == len(faults.plan(c))
    assert s["upsets"] == SHORT
    assert sum(s["counts"]["control"].values()) == faults.CONTROLS


def test_every_microcode_rom_upset_is_detected(short):
    """The microcode words' parity: no upset of a stored ROM bit goes unnoticed."""
    _, records, s = short
    rom = [r for r in records if r["location"] == "ROM"]
    assert len(rom) == SHORT // len(faults.LOCATIONS)
    assert all(r["outcome"] == "detected" for r in rom), \
        [r for r in rom if r["outcome"] != "detected"][:3]


def test_outcomes_are_consistent(short):
    _, records, s = short
    for r in records:       # (a detected run's ERR_CODE may be NONE: an upset of Err itself)
        if r["outcome"] == "silent wrong":
            assert r["joint_rad"] > 0
    assert sum(sum(c.values()) for c in s["counts"].values()) == len(records)
    print(faults.table(s))


def test_a_wrong_joint_nothing_flags_is_silent_wrong():
    """The campaign sees a silent wrong result: a joint register flipped after End, before
    the host reads it, is classified so, with the tool-point distance it causes."""
    src, build_dir = _build()
    c = faults.Campaign(Robot.load("paper"), CFG, 0, 5, False, src.read_text())
    runs = faults.plan(c)[:2]
    for r, bit in zip(runs, (12, 3)):
        r.update(kind="seu", location="CM", path=["cm", "local__status__joints__1"], bit=bit,
                 cycle=c.top.cycles + 2, site=f"joint 2 bit {bit}")
    records = faults.classify(c, runs, faults.simulate(c, runs, build=(src, build_dir),
                                                       progress=False))
    assert [r["outcome"] for r in records] == ["silent wrong"] * 2
    lsb = CFG.fmt.lsb
    assert records[0]["joint_rad"] == pytest.approx(2 ** 12 * lsb)
    assert records[1]["joint_rad"] == pytest.approx(2 ** 3 * lsb)
    assert records[0]["tool_mm"] > 1


def test_a_flipped_chosen_joint_is_detected_up_to_the_cycle_before_finish():
    """The register-file parity of the chosen branch's joints: a bit of one flipped in a
    CHOOSE cycle (after the last write, before FINISH) ends with Err FILE_PARITY. FINISH
    selects the chosen branch's parity as each branch's was checked a cycle earlier (off its
    critical path), so a flip in the FINISH cycle itself is the documented window: it comes
    out silent wrong, the wrong joint written."""
    from ikcordic.coproc.regmap import ErrCode
    from ikcordic.ik.solvers import FixedSolver
    src, build_dir = _build()
    c = faults.Campaign(Robot.load("paper"), CFG, 0, 5, False, src.read_text())
    runs = faults.plan(c)[:3]
    top, regs = c.top, c.top.schedule.registers
    codes = {k: np.array([r["pose"][i] for r in runs]) for i, k in enumerate(POSE_INPUTS)}
    codes.update({k: np.array([r["current"][i] for r in runs])
                  for i, k in enumerate(CURRENT_INPUTS)})
    branch = FixedSolver(c.robot, CFG).solve_codes(codes, np.ones(3, bool)).branch
    finish = top.cycles - 2                      # FINISH's cycle: End is seen after its edge
    for r, b, cycle in zip(runs, branch, (finish - 2, finish - 1, finish)):
        reg = regs[top.graph.solutions[b][1]]    # the chosen branch's q2
        r.update(kind="seu", location="register file", path=["io", f"local__file__{reg}"],
                 bit=7, cycle=cycle, site=f"file {reg} bit 7")
    records = faults.classify(c, runs, faults.simulate(c, runs, build=(src, build_dir),
                                                       progress=False))
    assert [r["outcome"] for r in records] == ["detected", "detected", "silent wrong"]
    assert [r["err_code"] for r in records[:2]] == [ErrCode.FILE_PARITY] * 2
    assert records[2]["joint_rad"] == pytest.approx(2 ** 7 * CFG.fmt.lsb)
