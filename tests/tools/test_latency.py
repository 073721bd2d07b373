"""ikcordic.tools.latency: where one IK's cycles go."""

from ikcordic.coproc.top import IKCoprocessor, describe
from ikcordic.cores.units import units
from ikcordic.ik.schedule import READ_AHEAD
from ikcordic.robot import Robot
from ikcordic.tools import latency


def _check(desc):
    s = desc.schedule
    chain = latency.ending_chain(s)
    # the chain is a chain: each node reads what the one before it wrote
    prod = s.graph.producer()
    args = {n.name: n.args for n in s.graph.nodes}
    for a, b in zip(chain, chain[1:]):
        assert a.node in {prod[x].name for x in args[b.node] if x in prod}
    assert not [x for x in args[chain[0].node] if x in prod]      # it starts at the inputs
    # ... and it ends the schedule: its cycles and waits are the schedule's length
    assert READ_AHEAD + sum(st.cycles + st.waited for st in chain) == s.length
    assert all(st.waited >= 0 for st in chain)
    # the bound: the longest path's cycles with no wait
    path = latency.bound_path(s)
    assert READ_AHEAD + sum(st.cycles for st in path) == s.bound <= s.length
    return chain


def test_the_chain_adds_up_to_the_schedule_and_the_cm_to_start_to_end():
    robot = Robot.load("paper")
    desc = describe(robot)
    _check(desc)
    assert sum(latency.cm_cycles(len(desc.ucode)).values()) == IKCoprocessor(
        robot, description=desc).cycles


def test_two_arithmetic_units_wait_less():
    one = _check(describe(Robot.load("paper")))
    two = _check(describe(Robot.load("paper"), units=units(arith=2)))
    assert sum(st.waited for st in two) < sum(st.waited for st in one)


def test_the_command_prints_the_figures_and_refuses_bad_options(capsys):
    assert latency.main(["--mhz", "100"]) == 0
    out = capsys.readouterr().out
    desc = describe(Robot.load("paper"))
    cycles = sum(latency.cm_cycles(len(desc.ucode)).values())
    assert f"bound {desc.schedule.bound} cycles" in out
    assert f"Start -> End {cycles} cycles" in out
    assert f"{cycles / 100:.3f} us per IK" in out
    assert latency.main(["--width", "3"]) == 2
    assert "error:" in capsys.readouterr().err
    assert latency.main(["--arith", "0"]) == 2
    assert latency.main(["--mhz", "0"]) == 2 and latency.main(["--mhz", "-5"]) == 2
    assert "--mhz" in capsys.readouterr().err
