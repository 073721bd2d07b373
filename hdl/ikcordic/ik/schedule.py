"""List scheduling of a data-flow graph onto the pipelined cores, and register allocation.

Timing model (what the CM hardware implements): a node issued in cycle t presents its
operands on the core's inputs with ``nd`` during cycle t, from the CM's operand registers.
Those were loaded on the edge that ends cycle t - 1 (``READ_AHEAD``) from the register file or,
for a result due in cycle t - 1, straight from the core output that carries it (forwarding).
The core raises ``rdy`` in cycle t + L (L = the core's ``latency``) and the CM writes the
result into the register file on that clock edge, so a dependent node can issue in cycle
t + L + 1 (forwarded). Nothing issues in cycle 0: its operands would have to be loaded on the
edge that latches the host's inputs. The cores are the execution units of ``cores.units``:
at most one issue per unit per cycle; each completes at most one operation per cycle, so the
only constraint is each unit's issue slot. A node may issue on any unit of its kind.

The lower bound is the graph's critical path with L + 1 cycles per node (plus the first
cycle); the list scheduler picks, each cycle and for each unit, the ready node with the
longest path to the end (a background node, ``dataflow.Node.background``, only when no other
node is ready for that unit).

Register allocation: a value occupies a register of the file from the edge that writes it
(the input latch at Start, or its result's rdy edge) until the last cycle the file is read
for it (the read-ahead cycle of its last consumer that does not take it forwarded, or the
FINISH cycle for joints and flags); a value nobody reads from the file needs no register.
Registers are shared by values whose live ranges do not overlap (left-edge interval
colouring), choosing among the free registers the one that adds the fewest new connections
(a new core output on its write multiplexer, a new register on a reading port's operand
multiplexer), so the file and the multiplexers are sized by the live values, not by all
values. Every value the CM produces (but the graph's ``untraced``) is also written into the
trace (``trace``: its row, in the order the CM writes them), which the host reads back for
debug.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ikcordic.cores.units import DEFAULT_UNITS, Unit
from ikcordic.ik.dataflow import Graph, Node

__all__ = ["Schedule", "schedule", "lower_bound", "READ_AHEAD", "INPUT_LATCH"]

#: Cycles between loading a node's operand registers and its issue.
READ_AHEAD = 1
#: The write source of the host's inputs (latched at Start).
INPUT_LATCH = "latch"


@dataclass
class Schedule:
    graph: Graph
    units: tuple[Unit, ...]        # the execution units, in the table's order
    latency: dict[str, int]        # unit name -> pipeline latency
    issue: dict[str, int]          # node name -> issue cycle
    unit: dict[str, str]           # node name -> the unit it issues on
    length: int                    # cycles from the first cycle to the last write, inclusive
    #: value name -> register-file index, for the values read from the file
    registers: dict[str, int]
    bound: int                     # critical-path lower bound in the same cycles
    critical_path: list[str]       # node names along the bound
    #: (node name, argument position) of the operands taken forwarded from a core output
    forwarded: set = field(default_factory=set)
    #: value name -> (cycle of the write, last cycle the file is read for it)
    live: dict = field(default_factory=dict)
    #: produced value name -> trace row (0, 1, ... in the order the CM writes them)
    trace: dict = field(default_factory=dict)

    def ready(self, node: Node) -> int:
        """Cycle in which the node's results are written (rdy of its core)."""
        return self.issue[node.name] + self.latency[self.unit[node.name]]

    def __post_init__(self):
        self._by_name = {u.name: u for u in self.units}

    def unit_of(self, node: Node) -> Unit:
        return self._by_name[self.unit[node.name]]

    def result_ports(self, node: Node) -> tuple[str, ...]:
        """The unit outputs that carry the node's results (``node.outs`` order)."""
        return self.unit_of(node).result_ports

    @property
    def write_ports(self) -> tuple[str, ...]:
        """Every unit output that can write a result, in the trace's order within a cycle."""
        return tuple(p for u in self.units for p in u.result_ports)

    def issues_at(self, cycle: int) -> dict[str, Node]:
        """Unit name -> the node issued on it in ``cycle``."""
        return {self.unit[n.name]: n for n in self.graph.nodes if self.issue[n.name] == cycle}

    def writes_at(self, cycle: int) -> dict[str, Node]:
        return {self.unit[n.name]: n for n in self.graph.nodes if self.ready(n) == cycle}

    @property
    def ik_length(self) -> int:
        """Cycles to the last write of a node that is not in the background (the IK without
        the check's nodes; :attr:`length` when there are none)."""
        fg = [n for n in self.graph.nodes if not n.background]
        return max((self.ready(n) for n in fg), default=0) + 1 if fg else self.length

    @property
    def ratio(self) -> float:
        return self.length / self.bound

    @property
    def file_size(self) -> int:
        """Registers in the register file."""
        return max(self.registers.values(), default=-1) + 1

    def peak_live(self) -> int:
        """Most values held in the file at once (a lower bound of :attr:`file_size`)."""
        cycles = range(-1, self.length + 1)
        return max(sum(1 for w, last in self.live.values() if w < c <= last) for c in cycles)

    def source(self, node: Node, k: int) -> tuple[str, object]:
        """Where argument k of the node is read from: ("port", core output),
        ("const", name) or ("reg", register index)."""
        arg = node.args[k]
        if arg in self.graph.consts:
            return ("const", arg)
        if (node.name, k) in self.forwarded:
            prod = self.graph.producer()[arg]
            return ("port", self.result_ports(prod)[prod.outs.index(arg)])
        return ("reg", self.registers[arg])


def kind_latency(units, latency: dict[str, int]) -> dict[str, int]:
    """Kind name -> the shortest latency of its units (what a node of the kind can take)."""
    out: dict[str, int] = {}
    for u in units:
        out[u.kind.name] = min(out.get(u.kind.name, latency[u.name]), latency[u.name])
    return out


def lower_bound(graph: Graph, latency: dict[str, int]) -> tuple[int, list[str]]:
    """``latency``: kind name -> latency."""
    step = {kind: lat + 1 for kind, lat in latency.items()}
    bound, path = graph.critical_path(step)
    return READ_AHEAD + bound, path


def _writes(graph: Graph, sched: Schedule):
    """(cycle, unit output, value) of every result, in trace order."""
    out = []
    for n in graph.nodes:
        for port, v in zip(sched.result_ports(n), n.outs):
            if v is not None:
                out.append((sched.ready(n), port, v))
    order = {p: i for i, p in enumerate(sched.write_ports)}
    return sorted(out, key=lambda w: (w[0], order[w[1]]))


def _live_ranges(graph: Graph, sched: Schedule) -> tuple[dict, set]:
    """Live range of every value read from the file, and the forwarded operands."""
    prod = graph.producer()
    write = {v: -1 for v in graph.inputs}
    write.update({v: c for c, _, v in _writes(graph, sched)})
    last: dict[str, int] = {}
    forwarded = set()
    for n in graph.nodes:
        read = sched.issue[n.name] - READ_AHEAD
        for k, a in enumerate(n.args):
            if a in graph.consts:
                continue
            if a in prod and sched.ready(prod[a]) == read:
                forwarded.add((n.name, k))
            else:
                last[a] = max(last.get(a, -1), read)
    for v in graph.outputs:
        last[v] = sched.length                       # read by FINISH
    return {v: (write[v], last[v]) for v in write if v in last}, forwarded


def _allocate(graph: Graph, sched: Schedule) -> dict[str, int]:
    """Left-edge colouring of the live ranges, preferring the free register that needs the
    fewest new multiplexer inputs."""
    writer = {v: INPUT_LATCH for v in graph.inputs}
    writer.update({v: p for _, p, v in _writes(graph, sched)})
    readers: dict[str, set] = {}
    for n in graph.nodes:
        for k, (p, a) in enumerate(zip(n.op.ports, n.args)):
            if (n.name, k) not in sched.forwarded and a not in graph.consts:
                readers.setdefault(a, set()).add((sched.unit[n.name], p))
    free_at: list[int] = []            # register -> cycle after which it is free
    writers: list[set] = []
    port_regs: dict[tuple, set] = {}
    regs = {}
    for v, (w, last) in sorted(sched.live.items(), key=lambda kv: (kv[1][0], kv[1][1])):
        mine = readers.get(v, set())

        def cost(r):
            return ((writer[v] not in writers[r])
                    + sum(r not in port_regs.get(p, ()) for p in mine), r)
        free = [r for r in range(len(free_at)) if free_at[r] <= w]
        if free:
            r = min(free, key=cost)
        else:
            r = len(free_at)
            free_at.append(0)
            writers.append(set())
        free_at[r] = last
        writers[r].add(writer[v])
        for p in mine:
            port_regs.setdefault(p, set()).add(r)
        regs[v] = r
    return regs


def schedule(graph: Graph, latency: dict[str, int],
             units: tuple[Unit, ...] = DEFAULT_UNITS) -> Schedule:
    """``latency``: unit name -> its pipeline latency. Each unit of ``units`` takes one issue
    per cycle; a node goes to the first free unit of its kind."""
    missing = {n.op.core for n in graph.nodes} - {u.kind.name for u in units}
    if missing:
        raise ValueError(f"no execution unit for the graph's {', '.join(sorted(missing))} ops")
    by_kind = kind_latency(units, latency)
    step = {kind: lat + 1 for kind, lat in by_kind.items()}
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
    earliest = {n.name: READ_AHEAD for n in graph.nodes}
    issue: dict[str, int] = {}
    on: dict[str, str] = {}
    pending = list(graph.nodes)
    cycle = READ_AHEAD
    while pending:
        taken = set()
        for n in sorted(pending, key=lambda n: (n.background, -tail[n.name],
                                                graph.nodes.index(n))):
            free = [u for u in units if u.kind.name == n.op.core and u.name not in taken]
            if not free or earliest[n.name] > cycle:
                continue
            if any(a in producer and producer[a].name not in issue for a in n.args):
                continue
            unit = free[0]
            issue[n.name], on[n.name] = cycle, unit.name
            taken.add(unit.name)
            for c in consumers[n.name]:
                earliest[c.name] = max(earliest[c.name], cycle + latency[unit.name] + 1)
        pending = [n for n in pending if n.name not in issue]
        cycle += 1
    length = max(issue[n.name] + latency[on[n.name]] for n in graph.nodes) + 1
    bound, path = lower_bound(graph, by_kind)
    sched = Schedule(graph=graph, units=tuple(units), latency=dict(latency), issue=issue,
                     unit=on, length=length, registers={}, bound=bound, critical_path=path)
    sched.live, sched.forwarded = _live_ranges(graph, sched)
    sched.registers = _allocate(graph, sched)
    traced = [v for _, _, v in _writes(graph, sched) if v not in graph.untraced]
    sched.trace = {v: i for i, v in enumerate(traced)}
    return sched
