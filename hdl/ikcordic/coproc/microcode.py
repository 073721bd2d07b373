"""CM, the control module: the microcode that steps the cores through the scheduled IK.

The microcode is derived from the schedule (`ikcordic.ik.schedule`), one word per cycle of the
RUN state; its fields from the execution units (`ikcordic.cores.units`). A word says what to
issue to each unit in that cycle (its kind's controls: mode/ori, op code), which
operands to load for the next issue (each operand port has its own multiplexer over exactly
the registers, forwarded core outputs and constants it ever reads, and the word holds its
select), which core result is due in that cycle (with the error policy and the node number
for the error code) and where the results go: the trace, and the register file's register
the allocation gave the value (``ikcordic.ik.schedule``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from amaranth.lib import data

from ikcordic.branches import N_BRANCHES
from ikcordic.cores.units import Unit
from ikcordic.ik.dataflow import ON_ERR
from ikcordic.ik.schedule import INPUT_LATCH, READ_AHEAD, Schedule

__all__ = ["POLICY", "operand_fields", "micro_layout", "Microcode", "microcode"]

#: Error policy codes in the microcode (see dataflow.ON_ERR).
POLICY = {name: i for i, name in enumerate(ON_ERR)}


def operand_fields(units) -> dict[str, tuple[Unit, str]]:
    """The operand ports: word field (``c_x``, ``a_b``, ...) -> (unit, core input port)."""
    return {u.field(p): (u, p) for u in units for p in u.kind.operands}


def _bits(n: int) -> int:
    return max(1, (n - 1).bit_length())


def micro_layout(units, sel_bits: dict[str, int], reg_bits: int, node_bits: int,
                 write_ports: list[str], dist_units, branches: int = N_BRANCHES
                 ) -> data.StructLayout:
    """``sel_bits``: operand field -> width (its multiplexer's select); ``write_ports``: the
    unit outputs that write results (a trace enable each, and a register-file write enable
    and destination where some value of that port is kept in the file); ``dist_units``: the
    units whose results include joint distances (a branch mask each)."""
    fields = {}
    for u in units:                    # the issue: nd, controls, operand selects
        widths = {"nd": 1, **dict(u.kind.controls)}
        for name in u.kind.layout:
            fields[u.field(name)] = widths.get(name) or sel_bits[u.field(name)]
    for u in units:                    # the result due
        fields.update({u.field("due"): 1, u.field("pol"): 2, u.field("node"): node_bits})
    for p in write_ports:
        fields.update({f"{p}_tr": 1, f"{p}_we": 1, f"{p}_dst": reg_bits})
    for u in dist_units:               # the result is a joint distance of these branches
        fields[u.dist_field] = branches
    return data.StructLayout(fields)


@dataclass
class Microcode:
    """Word t (RUN cycle t) issues to the units in cycle t, selects the operands of the issue
    in cycle t + READ_AHEAD (loaded into the operand registers at the end of cycle t), checks
    the results due in cycle t and says where they are written: the trace (``<port>_tr``) and
    the register file (``<port>_we``, ``<port>_dst``), and, for a joint distance, the
    branches whose largest distance the chooser updates with it (``<unit>dist_bm``)."""
    words: list[dict]
    layout: data.StructLayout
    units: tuple[Unit, ...]
    #: operand field -> the multiplexer's inputs in select order: ("reg", index),
    #: ("const", name) or ("port", unit output)
    sources: dict[str, list[tuple]]
    #: unit outputs that write results
    write_ports: list[str]
    #: register-file index -> the unit outputs (or INPUT_LATCH) that write it
    writers: list[list[str]]
    reg_bits: int
    node_bits: int
    node_names: list[str] = field(default_factory=list)
    #: the units whose results include joint distances (each has a ``dist_field``)
    dist_units: tuple[Unit, ...] = ()

    def __len__(self) -> int:
        return len(self.words)

    def packed(self, t: int) -> int:
        """Word t as the ROM holds it."""
        return self.layout.const(self.words[t]).as_bits()

    def parity(self, t: int) -> int:
        """Word t's parity bit, stored beside it: the word and its bit have an even number of
        ones, so one flipped bit in either shows."""
        return bin(self.packed(t)).count("1") & 1

    @property
    def operands(self) -> dict[str, tuple[Unit, str]]:
        return operand_fields(self.units)

    def describe(self, packed: int) -> str:
        """A word (as the ROM holds it, packed by :attr:`layout`) in words: what it issues
        to each unit, the operands it loads for the next issue, the results due and where
        they go (the generated VHDL's ROM comments)."""
        f = {name: (packed >> fld.offset) & ((1 << fld.width) - 1) for name, fld in self.layout}

        def src(key):
            kind, what = self.sources[key][f[key]] if f[key] < len(self.sources[key]) \
                else ("const", "?")
            return f"r{what}" if kind == "reg" else str(what)
        parts = []
        for u in self.units:
            if f[u.field("nd")]:
                controls = {c: f[u.field(c)] for c, _ in u.kind.controls}
                parts.append(f"{u.name} {u.kind.label(controls)}")
        parts.append("next operands " + ", ".join(
            f"{u.name} (" + ", ".join(src(u.field(p)) for p in u.kind.operands) + ")"
            for u in self.units))
        for u in self.units:
            if f[u.field("due")]:
                parts.append(f"{u.name} result due: {self.node_names[f[u.field('node')]]} "
                             f"({ON_ERR[f[u.field('pol')]]})")
        dist = {p: u.dist_field for u in self.dist_units for p in u.result_ports}
        for p in self.write_ports:
            dest = (["trace"] if f[f"{p}_tr"] else []) + \
                ([f"r{f[f'{p}_dst']}"] if f[f"{p}_we"] else [])
            if p in dist and f[dist[p]]:
                dest.append("distance of branches " + ",".join(
                    str(b) for b in range(N_BRANCHES) if f[dist[p]] >> b & 1))
            if dest:
                parts.append(f"{p} -> {' + '.join(dest)}")
        return "; ".join(parts)


def _operand_sources(sched: Schedule, zero: str) -> dict[str, list[tuple]]:
    """Each operand port's multiplexer inputs: what it ever reads (ports an op does not read
    take the constant ``zero``), registers first, then unit outputs, then constants."""
    used = {key: set() for key in operand_fields(sched.units)}
    for node in sched.graph.nodes:
        u = sched.unit_of(node)
        for i, p in enumerate(node.op.ports):
            used[u.field(p)].add(sched.source(node, i))
        for p in set(u.kind.operands) - set(node.op.ports):
            used[u.field(p)].add(("const", zero))
    order = {"reg": 0, "port": 1, "const": 2}
    return {key: sorted(s, key=lambda v: (order[v[0]], str(v[1]).zfill(4)))
            for key, s in used.items()}


def microcode(sched: Schedule, zero: str = "zero") -> Microcode:
    """Microcode words for cycles 0 .. length-1 of the schedule."""
    graph, regs = sched.graph, sched.registers
    reg_bits = _bits(max(sched.file_size, 1))
    node_bits = _bits(len(graph.nodes))
    sources = _operand_sources(sched, zero)
    producer = graph.producer()
    ports_used = {_port_of(sched, producer[v], v) for v in sched.trace}
    write_ports = [p for p in sched.write_ports if p in ports_used]
    dist_of = {}                     # distance value -> mask of the branches it belongs to
    for b, ds in enumerate(graph.distances):
        for v in ds:
            dist_of[v] = dist_of.get(v, 0) | (1 << b)
    for v in dist_of:
        if len(sched.result_ports(producer[v])) != 1:
            raise ValueError(f"joint distance {v} must come from a unit with one result")
    dist_names = {sched.unit[producer[v].name] for v in dist_of}
    dist_units = tuple(u for u in sched.units if u.name in dist_names)
    layout = micro_layout(sched.units, {k: _bits(len(s)) for k, s in sources.items()},
                          reg_bits, node_bits, write_ports, dist_units)
    empty = {k: 0 for k in layout.members}
    zero_sel = {k: s.index(("const", zero)) for k, s in sources.items() if ("const", zero) in s}
    words = [dict(empty, **zero_sel) for _ in range(sched.length)]
    writers: list[set] = [set() for _ in range(sched.file_size)]
    for v in graph.inputs:
        if v in regs:
            writers[regs[v]].add(INPUT_LATCH)
    index = {n.name: i for i, n in enumerate(graph.nodes)}
    for node in graph.nodes:
        t = sched.issue[node.name]
        u = sched.unit_of(node)
        w, sel = words[t], words[t - READ_AHEAD]
        w[u.field("nd")] = 1
        w.update({u.field(c): v for c, v in u.kind.control_values(node.op.value).items()})
        for i, p in enumerate(node.op.ports):
            sel[u.field(p)] = sources[u.field(p)].index(sched.source(node, i))
        d = words[sched.ready(node)]
        d.update({u.field("due"): 1, u.field("pol"): POLICY[node.on_err],
                  u.field("node"): index[node.name]})
        if node.outs[0] in dist_of:
            d[u.dist_field] = dist_of[node.outs[0]]
        for port, out in zip(u.result_ports, node.outs):
            if out is None:
                continue
            if out in sched.trace:
                d[f"{port}_tr"] = 1
            if out in regs:
                d.update({f"{port}_we": 1, f"{port}_dst": regs[out]})
                writers[regs[out]].add(port)
    order = write_ports + [INPUT_LATCH]
    return Microcode(words=words, layout=layout, units=sched.units, sources=sources,
                     write_ports=write_ports,
                     writers=[sorted(s, key=order.index) for s in writers],
                     reg_bits=reg_bits, node_bits=node_bits,
                     node_names=[n.name for n in graph.nodes], dist_units=dist_units)


def _port_of(sched: Schedule, node, value) -> str:
    return sched.result_ports(node)[node.outs.index(value)]
