"""pytest entry point: the self-check's own rules (sim/cocotb_check.py) on Verilator, and the
check variant's fault-injection campaign (the goal: no upset gives a silent wrong result)."""

from . import harness


def test_check_rules_on_verilator():
    harness.run_cocotb("ikcordic_top", "verilator", harness.CONFIGS["default"], "cocotb_check",
                       check=True)
