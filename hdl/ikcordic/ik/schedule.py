"""List scheduling of a data-flow graph onto the two pipelined cores, and register allocation.

Timing model (what the CM hardware implements): a node issued in cycle t presents its
operands, read from the register file, on the core's inputs with ``nd`` during cycle t; the
core raises ``rdy`` in cycle t + L (L = the core's ``latency``) and the CM writes the result
into the register file on that clock edge, so a dependent node can issue in cycle t + L + 1.
At most one CORDIC issue and one arithmetic issue per cycle; since each core completes at
most one operation per cycle, three register-file write ports (CORDIC x and y/z, arith r)
and six read ports (three per core) are always enough, and the only constraint is the
issue slot of each core.

The lower bound is the graph's critical path with L + 1 cycles per node; the list scheduler
picks, each cycle and for each core, the ready node with the longest path to the end.

Register allocation gives every value its own register (pose, current joints, constants,
every node output): nothing is ever overwritten during a computation, so the host can read
back every intermediate for debug, and the scoreboards check every write.
"""

from __future__ import annotations

from dataclasses import dataclass

from ikcordic.ik.dataflow import Graph, Node

__all__ = ["Schedule", "schedule", "lower_bound"]


@dataclass
class Schedule:
    graph: Graph
    latency: dict[str, int]        # core -> pipeline latency
    issue: dict[str, int]          # node name -> issue cycle
    length: int                    # cycles from the first issue to the last write, inclusive
    registers: dict[str, int]      # value name -> register index
    bound: int                     # critical-path lower bound in the same cycles
    critical_path: list[str]       # node names along the bound

    def ready(self, node: Node) -> int:
        """Cycle in which the node's results are written (rdy of its core)."""
        return self.issue[node.name] + self.latency[node.op.core]

    def issues_at(self, cycle: int) -> dict[str, Node]:
        return {n.op.core: n for n in self.graph.nodes if self.issue[n.name] == cycle}

    def writes_at(self, cycle: int) -> dict[str, Node]:
        return {n.op.core: n for n in self.graph.nodes if self.ready(n) == cycle}

    @property
    def ratio(self) -> float:
        return self.length / self.bound


def lower_bound(graph: Graph, latency: dict[str, int]) -> tuple[int, list[str]]:
    step = {core: lat + 1 for core, lat in latency.items()}
    return graph.critical_path(step)


def _allocate(graph: Graph) -> dict[str, int]:
    names = list(graph.inputs) + list(graph.consts)
    names += [o for n in graph.nodes for o in n.outs if o is not None]
    return {name: i for i, name in enumerate(names)}


def schedule(graph: Graph, latency: dict[str, int]) -> Schedule:
    step = {core: lat + 1 for core, lat in latency.items()}
    producer = graph.producer()
    consumers: dict[str, list[Node]] = {n.name: [] for n in graph.nodes}
    for n in graph.nodes:
        for a in n.args:
            if a in producer:
                consumers[producer[a].name].append(n)
    # Priority: longest path (in cycles) from the node's issue to the end of the graph.
    tail: dict[str, int] = {}
    for n in reversed(graph.nodes):
        tail[n.name] = step[n.op.core] + max((tail[c.name] for c in consumers[n.name]),
                                             default=0)
    earliest = {n.name: 0 for n in graph.nodes}
    issue: dict[str, int] = {}
    pending = list(graph.nodes)
    cycle = 0
    while pending:
        taken = set()
        for n in sorted(pending, key=lambda n: (-tail[n.name], graph.nodes.index(n))):
            core = n.op.core
            if core in taken or earliest[n.name] > cycle:
                continue
            if any(a in producer and producer[a].name not in issue for a in n.args):
                continue
            issue[n.name] = cycle
            taken.add(core)
            for c in consumers[n.name]:
                earliest[c.name] = max(earliest[c.name], cycle + step[core])
        pending = [n for n in pending if n.name not in issue]
        cycle += 1
    length = max(issue[n.name] + latency[n.op.core] for n in graph.nodes) + 1
    bound, path = graph.critical_path(step)
    return Schedule(graph=graph, latency=dict(latency), issue=issue, length=length,
                    registers=_allocate(graph), bound=bound, critical_path=path)
