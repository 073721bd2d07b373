"""CM, the control module: the microcode that steps the cores through the scheduled IK.

The microcode is derived from the schedule (`ikcordic.ik.schedule`), one word per cycle of the
RUN state. A word says what to issue to each core in that cycle (mode/ori or op code), which
operands to load for the next issue (each operand port has its own multiplexer over exactly
the registers, forwarded core outputs and constants it ever reads, and the word holds its
select), which core result is due in that cycle (with the error policy and the node number
for the error code) and where the results go: the trace, and the register file's register
the allocation gave the value (``ikcordic.ik.schedule``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from amaranth.hdl import Shape
from amaranth.lib import data

from ikcordic.branches import N_BRANCHES
from ikcordic.cores.arith import Op as ArithOp
from ikcordic.cores.cordic import Function, Mode, Ori
from ikcordic.ik.dataflow import ON_ERR
from ikcordic.ik.schedule import INPUT_LATCH, READ_AHEAD, WRITE_PORTS, Schedule

__all__ = ["POLICY", "OPERANDS", "micro_layout", "Microcode", "microcode"]

#: Error policy codes in the microcode (see dataflow.ON_ERR).
POLICY = {name: i for i, name in enumerate(ON_ERR)}

#: The operand ports: word field -> (core, core input port of the graph's op.ports).
OPERANDS = {"c_x": ("cordic", "x"), "c_y": ("cordic", "y"), "c_z": ("cordic", "z"),
            "a_a": ("arith", "a"), "a_b": ("arith", "b"), "a_c": ("arith", "c")}
_CORE_KEY = {"cordic": "c", "arith": "a"}


def _bits(n: int) -> int:
    return max(1, (n - 1).bit_length())


def micro_layout(sel_bits: dict[str, int], reg_bits: int, node_bits: int,
                 write_ports: list[str], branches: int = N_BRANCHES) -> data.StructLayout:
    """``sel_bits``: operand field -> width (its multiplexer's select); ``write_ports``: the
    core outputs that write results (a trace enable each, and a register-file write enable and
    destination where some value of that port is kept in the file)."""
    op_bits = Shape.cast(ArithOp).width     # the core's whole op port (a narrower field would
    #                                         leave a constant bit and an anonymous port)
    # mode and ori apart, and op not next to them: adjacent bits driving adjacent core ports
    # would merge into one anonymous port of the core's instance in the generated HDL
    fields = {"c_nd": 1, "c_mode": 1, "c_x": sel_bits["c_x"], "c_ori": 1,
              "c_y": sel_bits["c_y"], "c_z": sel_bits["c_z"],
              "a_nd": 1, "a_a": sel_bits["a_a"], "a_op": op_bits,
              "a_b": sel_bits["a_b"], "a_c": sel_bits["a_c"],
              "c_due": 1, "c_pol": 2, "c_node": node_bits,
              "a_due": 1, "a_pol": 2, "a_node": node_bits}
    for p in write_ports:
        fields.update({f"{p}_tr": 1, f"{p}_we": 1, f"{p}_dst": reg_bits})
    fields["dist_bm"] = branches       # the arith result is a joint distance of these branches
    return data.StructLayout(fields)


@dataclass
class Microcode:
    """Word t (RUN cycle t) issues to the cores in cycle t, selects the operands of the issue
    in cycle t + READ_AHEAD (loaded into the operand registers at the end of cycle t), checks
    the results due in cycle t and says where they are written: the trace (``<port>_tr``) and
    the register file (``<port>_we``, ``<port>_dst``), and, for a joint distance, the
    branches whose largest distance the chooser updates with it (``dist_bm``)."""
    words: list[dict]
    layout: data.StructLayout
    #: operand field -> the multiplexer's inputs in select order: ("reg", index),
    #: ("const", name) or ("port", core output)
    sources: dict[str, list[tuple]]
    #: core outputs that write results
    write_ports: list[str]
    #: register-file index -> the core outputs (or INPUT_LATCH) that write it
    writers: list[list[str]]
    reg_bits: int
    node_bits: int
    node_names: list[str] = field(default_factory=list)

    def __len__(self) -> int:
        return len(self.words)

    def describe(self, packed: int) -> str:
        """A word (as the ROM holds it, packed by :attr:`layout`) in words: what it issues
        to each core, the operands it loads for the next issue, the results due and where
        they go (the generated VHDL's ROM comments)."""
        f = {name: (packed >> fld.offset) & ((1 << fld.width) - 1) for name, fld in self.layout}

        def src(key):
            kind, what = self.sources[key][f[key]] if f[key] < len(self.sources[key]) \
                else ("const", "?")
            return f"r{what}" if kind == "reg" else str(what)
        parts = []
        if f["c_nd"]:
            parts.append(f"cordic {Function((Mode(f['c_mode']), Ori(f['c_ori']))).label}")
        if f["a_nd"]:
            parts.append(f"arith {ArithOp(f['a_op']).name.lower()}")
        parts.append("next operands cordic (" + ", ".join(src(k) for k in ("c_x", "c_y", "c_z"))
                     + "), arith (" + ", ".join(src(k) for k in ("a_a", "a_b", "a_c")) + ")")
        for core, key in (("cordic", "c"), ("arith", "a")):
            if f[f"{key}_due"]:
                parts.append(f"{core} result due: {self.node_names[f[f'{key}_node']]} "
                             f"({ON_ERR[f[f'{key}_pol']]})")
        for p in self.write_ports:
            dest = (["trace"] if f[f"{p}_tr"] else []) + \
                ([f"r{f[f'{p}_dst']}"] if f[f"{p}_we"] else [])
            if p == "r_out" and f["dist_bm"]:
                dest.append("distance of branches " + ",".join(
                    str(b) for b in range(N_BRANCHES) if f["dist_bm"] >> b & 1))
            if dest:
                parts.append(f"{p} -> {' + '.join(dest)}")
        return "; ".join(parts)


def _operand_sources(sched: Schedule, zero: str) -> dict[str, list[tuple]]:
    """Each operand port's multiplexer inputs: what it ever reads (unused arith ports read the
    constant ``zero``), registers first, then core outputs, then constants."""
    used = {key: set() for key in OPERANDS}
    for node in sched.graph.nodes:
        k = _CORE_KEY[node.op.core]
        for i, p in enumerate(node.op.ports):
            used[f"{k}_{p}"].add(sched.source(node, i))
        if node.op.core == "arith":
            for p in set("abc") - set(node.op.ports):
                used[f"a_{p}"].add(("const", zero))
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
    ports_used = {p for v in sched.trace for p in [_port_of(producer[v], v)]}
    write_ports = [p for ps in WRITE_PORTS.values() for p in ps if p in ports_used]
    layout = micro_layout({k: _bits(len(s)) for k, s in sources.items()}, reg_bits, node_bits,
                          write_ports)
    empty = {k: 0 for k in layout.members}
    zero_sel = {k: s.index(("const", zero)) for k, s in sources.items() if ("const", zero) in s}
    words = [dict(empty, **zero_sel) for _ in range(sched.length)]
    writers: list[set] = [set() for _ in range(sched.file_size)]
    for v in graph.inputs:
        if v in regs:
            writers[regs[v]].add(INPUT_LATCH)
    index = {n.name: i for i, n in enumerate(graph.nodes)}
    dist_of = {}                     # distance value -> mask of the branches it belongs to
    for b, ds in enumerate(graph.distances):
        for v in ds:
            dist_of[v] = dist_of.get(v, 0) | (1 << b)
    for v in dist_of:
        if _port_of(producer[v], v) != "r_out":
            raise ValueError(f"joint distance {v} must come from the arithmetic core")
    for node in graph.nodes:
        t = sched.issue[node.name]
        k = _CORE_KEY[node.op.core]
        w, sel = words[t], words[t - READ_AHEAD]
        if node.op.core == "cordic":
            mode, ori = node.op.value.value
            w.update(c_nd=1, c_mode=mode, c_ori=ori)
        else:
            w.update(a_nd=1, a_op=node.op.value.value)
        for i, p in enumerate(node.op.ports):
            sel[f"{k}_{p}"] = sources[f"{k}_{p}"].index(sched.source(node, i))
        d = words[sched.ready(node)]
        d.update({f"{k}_due": 1, f"{k}_pol": POLICY[node.on_err], f"{k}_node": index[node.name]})
        if node.outs[0] in dist_of and node.op.core == "arith":
            d["dist_bm"] = dist_of[node.outs[0]]
        for port, out in zip(WRITE_PORTS[node.op.core], node.outs):
            if out is None:
                continue
            d[f"{port}_tr"] = 1
            if out in regs:
                d.update({f"{port}_we": 1, f"{port}_dst": regs[out]})
                writers[regs[out]].add(port)
    order = write_ports + [INPUT_LATCH]
    return Microcode(words=words, layout=layout, sources=sources, write_ports=write_ports,
                     writers=[sorted(s, key=order.index) for s in writers],
                     reg_bits=reg_bits, node_bits=node_bits,
                     node_names=[n.name for n in graph.nodes])


def _port_of(node, value) -> str:
    return WRITE_PORTS[node.op.core][node.outs.index(value)]
