"""List schedule of the IK graph on the two cores, and the register map derived from it."""

import json

import pytest

from ikcordic.coproc.regmap import build_register_map
from ikcordic.cores.arith import Arith
from ikcordic.cores.cordic import Cordic
from ikcordic.cores.fixed import CoreConfig, Fixed
from ikcordic.ik.equations import build_ik_graph
from ikcordic.ik.schedule import READ_AHEAD, WRITE_PORTS, schedule
from ikcordic.robot import Robot

ROBOT = Robot.load("paper")


def latencies(cfg):
    return {"cordic": Cordic(cfg).latency, "arith": Arith(cfg).latency}


@pytest.mark.parametrize("cfg", [CoreConfig(), CoreConfig(Fixed(18, 14), 20, 5)],
                         ids=["default", "w18"])
def test_schedule_is_legal_and_near_the_bound(cfg):
    g = build_ik_graph(ROBOT)
    lat = latencies(cfg)
    s = schedule(g, lat)
    prod = g.producer()
    per_cycle = {}
    for n in g.nodes:
        t = s.issue[n.name]
        # one issue per core per cycle
        assert (t, n.op.core) not in per_cycle, (n.name, per_cycle.get((t, n.op.core)))
        per_cycle[(t, n.op.core)] = n.name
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


@pytest.mark.parametrize("cfg", [CoreConfig(), CoreConfig(Fixed(18, 14), 20, 5)],
                         ids=["default", "w18"])
def test_shared_registers_hold_every_operand(cfg):
    """Replay the register file cycle by cycle as the CM writes it (inputs at the latch,
    results on their rdy edge, wherever the allocation put them): every operand read from the
    file finds its value there, every forwarded one is on its core output in the read cycle,
    and FINISH finds the joints and flags; the file is as small as the live values allow."""
    g = build_ik_graph(ROBOT)
    s = schedule(g, latencies(cfg))
    prod = g.producer()
    held = {s.registers[v]: v for v in g.inputs if v in s.registers}   # after the latch edge
    assert len(held) == len([v for v in g.inputs if v in s.registers])
    writes = {}
    for n in g.nodes:
        for port, out in zip(WRITE_PORTS[n.op.core], n.outs):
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
