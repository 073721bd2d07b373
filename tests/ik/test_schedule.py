"""List schedule of the IK graph on the execution units, and the register map derived from it."""

import json

import pytest

from ikcordic.coproc.regmap import build_register_map
from ikcordic.cores.fixed import CoreConfig, Fixed
from ikcordic.cores.units import DEFAULT_UNITS, units
from ikcordic.ik.equations import build_ik_graph
from ikcordic.ik.schedule import READ_AHEAD, schedule
from ikcordic.robot import Robot

ROBOT = Robot.load("paper")
#: the paper's two cores, and a variant with a second arithmetic core
UNIT_SETS = {"default": DEFAULT_UNITS, "two_arith": units(arith=2)}


def latencies(cfg, us=DEFAULT_UNITS):
    return {u.name: u.kind.component(cfg).latency for u in us}


@pytest.mark.parametrize("us", list(UNIT_SETS))
@pytest.mark.parametrize("cfg", [CoreConfig(), CoreConfig(Fixed(18, 14), 20, 5)],
                         ids=["default", "w18"])
def test_schedule_is_legal_and_near_the_bound(cfg, us):
    g = build_ik_graph(ROBOT)
    lat = latencies(cfg, UNIT_SETS[us])
    s = schedule(g, lat, UNIT_SETS[us])
    prod = g.producer()
    per_cycle = {}
    for n in g.nodes:
        t = s.issue[n.name]
        # one issue per unit per cycle, on a unit of the node's kind
        u = s.unit_of(n)
        assert u.kind.name == n.op.core
        assert (t, u.name) not in per_cycle, (n.name, per_cycle.get((t, u.name)))
        per_cycle[(t, u.name)] = n.name
        # operands written (rdy cycle of the producer) strictly before the issue, and
        # loaded READ_AHEAD cycles before it (nothing before the cycle after the latch)
        assert t >= READ_AHEAD
        for a in n.args:
            if a in prod:
                assert t >= s.ready(prod[a]) + 1, (n.name, a)
    assert s.length == max(s.ready(n) for n in g.nodes) + 1
    assert s.bound <= s.length <= 1.2 * s.bound
    if cfg == CoreConfig():
        assert s.length <= 250


@pytest.mark.parametrize("us", list(UNIT_SETS))
@pytest.mark.parametrize("cfg", [CoreConfig(), CoreConfig(Fixed(18, 14), 20, 5)],
                         ids=["default", "w18"])
def test_shared_registers_hold_every_operand(cfg, us):
    """Replay the register file cycle by cycle as the CM writes it (inputs at the latch,
    results on their rdy edge, wherever the allocation put them): every operand read from the
    file finds its value there, every forwarded one is on its core output in the read cycle,
    and FINISH finds the joints and flags; the file is as small as the live values allow."""
    g = build_ik_graph(ROBOT)
    s = schedule(g, latencies(cfg, UNIT_SETS[us]), UNIT_SETS[us])
    prod = g.producer()
    held = {s.registers[v]: v for v in g.inputs if v in s.registers}   # after the latch edge
    assert len(held) == len([v for v in g.inputs if v in s.registers])
    writes = {}
    for n in g.nodes:
        for port, out in zip(s.result_ports(n), n.outs):
            if out is not None:
                writes.setdefault(s.ready(n), []).append((port, out))
    reads = {}
    for n in g.nodes:
        for k, a in enumerate(n.args):
            reads.setdefault(s.issue[n.name] - READ_AHEAD, []).append((n, k, a))
    for cycle in range(s.length):
        on_ports = {port: v for port, v in writes.get(cycle, [])}
        for n, k, a in reads.get(cycle, []):
            kind, what = s.source(n, k)
            if a in g.consts:
                assert (kind, what) == ("const", a)
            elif kind == "port":
                assert on_ports.get(what) == a, (cycle, n.name, a, what)
            else:
                assert kind == "reg" and held.get(what) == a, (cycle, n.name, a, held.get(what))
        for port, v in writes.get(cycle, []):       # the rdy edge at the end of the cycle
            if v in s.registers:
                held[s.registers[v]] = v
    for v in g.outputs:                              # what FINISH reads
        assert held.get(s.registers[v]) == v, v
    # peak live values <= file size <= a little above it; far fewer than all the values
    assert s.peak_live() <= s.file_size <= s.peak_live() + 2
    values = len(g.inputs) + sum(o is not None for n in g.nodes for o in n.outs)
    assert s.file_size < values / 3, (s.file_size, values)
    # every produced value has its own trace row, in the order the CM writes them
    order = sorted(s.trace, key=s.trace.get)
    assert sorted(s.trace.values()) == list(range(len(s.trace)))
    assert set(order) == set(prod)
    cycles = [s.ready(prod[v]) for v in order]
    assert cycles == sorted(cycles)


def test_bound_is_a_real_path():
    g = build_ik_graph(ROBOT)
    lat = latencies(CoreConfig())
    s = schedule(g, lat)
    nodes = {n.name: n for n in g.nodes}
    prod = g.producer()
    path = s.critical_path
    # consecutive nodes of the path are producer -> consumer, and the cycles add up
    for a, b in zip(path, path[1:]):
        assert any(prod.get(arg) is nodes[a] for arg in nodes[b].args), (a, b)
    assert s.bound == READ_AHEAD + sum(lat[nodes[k].op.core] + 1 for k in path)


def test_register_map_is_consistent():
    cfg = CoreConfig()
    s = schedule(build_ik_graph(ROBOT), latencies(cfg))
    rm = build_register_map(s, cfg, ROBOT.constants_checksum())
    addrs = [r.addr for r in rm.registers]
    assert len(addrs) == len(set(addrs))
    assert max(addrs) < (1 << rm.addr_bits)
    names = {r.name for r in rm.registers}
    for required in ("ID", "STATUS", "CONTROL", "ERR_CODE", "POSE_PX", "POSE_AZ",
                     "CURRENT_Q1", "CURRENT_Q6", "JOINT_Q1", "JOINT_Q6", "TERM_H1", "TERM_H8"):
        assert required in names
    doc = json.loads(rm.to_json())
    assert {r["name"] for r in doc["registers"]} == names
    header = rm.to_c_header()
    assert "#define IKC_POSE_PX 0x010u" in header and "IKC_STATUS_DONE" in header
    assert "| 0x030 | JOINT_Q1 | ro | Q3.12 |" in rm.to_markdown()


def test_a_second_arith_unit_takes_issues_and_shortens_the_schedule():
    """The variant with two arithmetic cores: both take issues, the schedule is no longer
    than on one (the default's tail queues for its one arith slot), and the bound is the same
    (a unit adds slots, not speed)."""
    g = build_ik_graph(ROBOT)
    one = schedule(g, latencies(CoreConfig()))
    two_units = UNIT_SETS["two_arith"]
    two = schedule(g, latencies(CoreConfig(), two_units), two_units)
    used = {two.unit[n.name] for n in g.nodes}
    assert used == {u.name for u in two_units}
    assert two.bound == one.bound
    assert two.length <= one.length
    assert two.write_ports == ("x_out", "y_out", "z_out", "r_out", "arith1_r_out")


def test_schedule_refuses_a_graph_without_its_units():
    g = build_ik_graph(ROBOT)
    only_arith = tuple(u for u in DEFAULT_UNITS if u.kind.name == "arith")
    with pytest.raises(ValueError, match="no execution unit for the graph's cordic ops"):
        schedule(g, latencies(CoreConfig(), only_arith), only_arith)
