"""CM, the control module: the microcode that steps the cores through the scheduled IK.

The microcode is derived from the schedule (`ikcordic.ik.schedule`), one word per cycle of the
RUN state. A word says what to issue to each core in that cycle (operands as register-file
indices, mode/ori or op code) and which core result is due in that cycle, with the error
policy and the node number for the error code. Where each result is written is not in the
word: every value has its own register, written from a fixed core output in a fixed cycle,
so the write enables decode the cycle counter and the data paths need no multiplexers.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from amaranth.hdl import Shape
from amaranth.lib import data

from ikcordic.cores.arith import Op as ArithOp
from ikcordic.cores.cordic import Function, Mode, Ori
from ikcordic.ik.dataflow import ON_ERR
from ikcordic.ik.schedule import Schedule

__all__ = ["POLICY", "micro_layout", "Microcode", "microcode"]

#: Error policy codes in the microcode (see dataflow.ON_ERR).
POLICY = {name: i for i, name in enumerate(ON_ERR)}


def micro_layout(reg_bits: int, node_bits: int) -> data.StructLayout:
    op_bits = Shape.cast(ArithOp).width     # the core's whole op port (a narrower field would
    #                                         leave a constant bit and an anonymous port)
    # mode and ori apart, and op not next to them: adjacent bits driving adjacent core ports
    # would merge into one anonymous port of the core's instance in the generated HDL
    return data.StructLayout({
        "c_nd": 1, "c_mode": 1, "c_x": reg_bits, "c_ori": 1,
        "c_y": reg_bits, "c_z": reg_bits,
        "a_nd": 1, "a_a": reg_bits, "a_op": op_bits,
        "a_b": reg_bits, "a_c": reg_bits,
        "c_due": 1, "c_pol": 2, "c_node": node_bits,
        "a_due": 1, "a_pol": 2, "a_node": node_bits,
    })


@dataclass
class Microcode:
    words: list[dict]
    layout: data.StructLayout
    #: (cycle, core output port, register index) for every value: core output -> register
    writes: list[tuple[int, str, int]]
    reg_bits: int
    node_bits: int
    #: register-file index -> value name, node index -> node name (for :meth:`describe`)
    reg_names: list[str] = field(default_factory=list)
    node_names: list[str] = field(default_factory=list)

    def __len__(self) -> int:
        return len(self.words)

    def describe(self, packed: int) -> str:
        """A word (as the ROM holds it, packed by :attr:`layout`) in words: what it issues
        to each core and which result is due (the generated VHDL's ROM comments)."""
        f = {name: (packed >> fld.offset) & ((1 << fld.width) - 1) for name, fld in self.layout}
        reg = lambda i: self.reg_names[i] if i < len(self.reg_names) else str(i)  # noqa: E731
        parts = []
        if f["c_nd"]:
            fn = Function((Mode(f["c_mode"]), Ori(f["c_ori"]))).label
            parts.append(f"cordic {fn}({reg(f['c_x'])}, {reg(f['c_y'])}, {reg(f['c_z'])})")
        if f["a_nd"]:
            op = ArithOp(f["a_op"]).name.lower()
            parts.append(f"arith {op}({reg(f['a_a'])}, {reg(f['a_b'])}, {reg(f['a_c'])})")
        for core, key in (("cordic", "c"), ("arith", "a")):
            if f[f"{key}_due"]:
                parts.append(f"{core} result due: {self.node_names[f[f'{key}_node']]} "
                             f"({ON_ERR[f[f'{key}_pol']]})")
        return "; ".join(parts) or "nothing issued or due"


def _bits(n: int) -> int:
    return max(1, (n - 1).bit_length())


def microcode(sched: Schedule, zero: str = "zero") -> Microcode:
    """Microcode words for cycles 0 .. length-1 of the schedule."""
    graph, regs = sched.graph, sched.registers
    reg_bits = _bits(len(regs))
    node_bits = _bits(len(graph.nodes))
    zero_reg = regs[zero]   # unused operand ports read the constant 0
    empty = {k: 0 for k in micro_layout(reg_bits, node_bits).members}
    words = [dict(empty) for _ in range(sched.length)]
    writes = []
    index = {n.name: i for i, n in enumerate(graph.nodes)}
    for node in graph.nodes:
        t = sched.issue[node.name]
        w = words[t]
        if node.op.core == "cordic":
            mode, ori = node.op.value.value
            w.update(c_nd=1, c_mode=mode, c_ori=ori,
                     c_x=regs[node.args[0]], c_y=regs[node.args[1]], c_z=regs[node.args[2]])
            d = words[sched.ready(node)]
            d.update(c_due=1, c_pol=POLICY[node.on_err], c_node=index[node.name])
            for port, out in zip(("x_out", "y_out", "z_out"), node.outs):
                if out is not None:
                    writes.append((sched.ready(node), port, regs[out]))
        else:
            ports = dict.fromkeys("abc", zero_reg)
            for p, arg in zip(node.op.ports, node.args):
                ports[p] = regs[arg]
            w.update(a_nd=1, a_op=node.op.value.value,
                     a_a=ports["a"], a_b=ports["b"], a_c=ports["c"])
            d = words[sched.ready(node)]
            d.update(a_due=1, a_pol=POLICY[node.on_err], a_node=index[node.name])
            writes.append((sched.ready(node), "r_out", regs[node.outs[0]]))
    names = [""] * len(regs)
    for name, i in regs.items():
        names[i] = name
    return Microcode(words=words, layout=micro_layout(reg_bits, node_bits), writes=writes,
                     reg_bits=reg_bits, node_bits=node_bits, reg_names=names,
                     node_names=[n.name for n in graph.nodes])

