"""A data-flow graph of core operations: the one description of the IK that the float
evaluation, the bit-exact evaluation and the co-processor's schedule are all derived from.

A graph is a list of nodes in topological order. Each node is one issue to a core:

========  =======  ===============================  =====================================
op        core     result                           outputs
========  =======  ===============================  =====================================
CROT      CORDIC   rotate (x, y) by z               x cos z - y sin z, y cos z + x sin z
CVEC      CORDIC   vector (x, y)                    sqrt(x^2 + y^2), z + atan2(y, x)
HVEC      CORDIC   hyperbolic vector (x, y)         sqrt(x^2 - y^2), z + atanh(y / x)
ADD/SUB   arith    a + b, a - b
NEG       arith    -a
MUL/MAC   arith    a * b, a * b + c
CNEG      arith    a if c >= 0 else -a              (the sign rule of a branch choice)
SEL       arith    a if c >= 0 else b               (choose between two results)
ASUB      arith    a - b wrapped into (-pi, pi]     (angle difference)
ADIST     arith    |a - b| wrapped, in [0, pi]      (angle distance)
========  =======  ===============================  =====================================

Values are named; names are what the hardware's debug registers and the scoreboards use.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

import numpy as np

from ikcordic.cores.arith import Op as ArithOp, arith_reference
from ikcordic.cores.cordic import Function
from ikcordic.cores.units import KINDS, UnitKind, kind_of

__all__ = ["Op", "Node", "Graph", "GraphBuilder", "ON_ERR"]


class Op(enum.Enum):
    """A graph operation, valued by what it is on its core: a CORDIC function (mode, ori) or
    the arithmetic core's op code. The one table from the graph to the hardware."""

    CROT = Function.CIRC_ROT
    CVEC = Function.CIRC_VEC
    HVEC = Function.HYP_VEC
    ADD = ArithOp.ADD
    SUB = ArithOp.SUB
    NEG = ArithOp.NEG
    MUL = ArithOp.MUL
    MAC = ArithOp.MAC
    CNEG = ArithOp.CNEG
    SEL = ArithOp.SEL
    ASUB = ArithOp.ASUB
    ADIST = ArithOp.ADIST

    @property
    def kind(self) -> UnitKind:
        """The kind of core that executes it (``cores.units``)."""
        return kind_of(self.value)

    @property
    def core(self) -> str:
        return self.kind.name

    @property
    def ports(self) -> str:
        """The core input ports the arguments go to, in order (others get 0)."""
        return self.kind.op_ports(self.value)

    @property
    def arity(self) -> int:
        return len(self.ports)


#: What a CORDIC ``err`` (input outside the core's domain, or saturation) means at a node:
#: ``fail``: the co-processor stops with Err and this node's error code;
#: ``unreachable``: no solution for this pose (status flag, Err, no joints written);
#: ``covered``: the result is only used where a tolerance test (a SEL) has already chosen
#: another value, e.g. the angle of a (0, 0) vector at a singularity.
ON_ERR = ("fail", "unreachable", "covered")


@dataclass(frozen=True)
class Node:
    name: str
    op: Op
    args: tuple[str, ...]
    #: Output value names. CORDIC: (x, y, z), None where unused; arith: (r,).
    outs: tuple[str | None, ...]
    on_err: str = "fail"
    doc: str = ""
    #: scheduled only into issue slots no other node wants (the check's nodes: they never
    #: delay the IK)
    background: bool = False


@dataclass
class Graph:
    inputs: list[str]
    consts: dict[str, float]
    nodes: list[Node]
    #: per branch (``ikcordic.branches``), the value names of its six joints
    solutions: list[tuple[str, ...]]
    #: per branch, the value names of its six joint distances (the branch rule's inputs)
    distances: list[tuple[str, ...]]
    #: named intermediates exposed for checking (H1..H8, pwx, ...) -> value name
    terms: dict[str, str]
    #: status flag name -> value name; the flag is set where that value is < 0
    flags: dict[str, str] = field(default_factory=dict)
    #: per-branch flag name -> one value name per branch (bit b set where value b is < 0)
    masks: dict[str, list[str]] = field(default_factory=dict)
    #: produced values not written into the trace (no VALUE_* register: the check's
    #: intermediates, which would not fit the VALUE_* block)
    untraced: frozenset = frozenset()

    @property
    def outputs(self) -> list[str]:
        """The values read at the end of a computation (joints, flags, masks)."""
        out = [v for q in self.solutions for v in q]
        out += list(self.flags.values()) + [v for m in self.masks.values() for v in m]
        return list(dict.fromkeys(out))

    def producer(self) -> dict[str, Node]:
        return {o: n for n in self.nodes for o in n.outs if o is not None}

    def op_count(self) -> dict[str, int]:
        c = {k.name: 0 for k in KINDS}
        for n in self.nodes:
            c[n.op.core] += 1
        c["total"] = sum(c.values())
        return c

    def critical_path(self, latency: dict[str, int]) -> tuple[int, list[str]]:
        """Longest path in cycles from the inputs to the last result, with ``latency[core]``
        cycles per node (the schedule's lower bound), and the node names along it."""
        prod = self.producer()
        finish: dict[str, tuple[int, str | None]] = {}
        for n in self.nodes:
            start, via = 0, None
            for a in n.args:
                if a in prod and finish[prod[a].name][0] > start:
                    start, via = finish[prod[a].name][0], prod[a].name
            finish[n.name] = (start + latency[n.op.core], via)
        last = max(finish, key=lambda k: finish[k][0])
        path, k = [], last
        while k is not None:
            path.append(k)
            k = finish[k][1]
        return finish[last][0], path[::-1]

    def check(self) -> None:
        """Every argument is defined before use, names are unique, outputs exist."""
        defined = set(self.inputs) | set(self.consts)
        for n in self.nodes:
            if len(n.args) != n.op.arity:
                raise ValueError(f"node {n.name}: {n.op.name} takes {n.op.arity} arguments")
            if n.on_err not in ON_ERR:
                raise ValueError(f"node {n.name}: on_err must be one of {ON_ERR}")
            for a in n.args:
                if a not in defined:
                    raise ValueError(f"node {n.name}: argument {a!r} is not defined before it")
            for o in n.outs:
                if o is None:
                    continue
                if o in defined:
                    raise ValueError(f"node {n.name}: value {o!r} defined twice")
                defined.add(o)
        for name, v in {**self.terms, **self.flags}.items():
            if v not in defined:
                raise ValueError(f"{name} refers to undefined value {v!r}")
        for v in self.outputs + [d for ds in self.distances for d in ds]:
            if v not in defined:
                raise ValueError(f"output {v!r} is not defined")


class GraphBuilder:
    """Small DSL: each call adds one node and returns its output value name(s)."""

    def __init__(self):
        self.inputs: list[str] = []
        self.consts: dict[str, float] = {}
        self.nodes: list[Node] = []
        self.solutions: list[tuple[str, ...]] = []
        self.distances: list[tuple[str, ...]] = []
        self.terms: dict[str, str] = {}
        self.flags: dict[str, str] = {}
        self.masks: dict[str, list[str]] = {}
        self.untraced: set[str] = set()

    def input(self, *names: str) -> tuple[str, ...]:
        self.inputs.extend(names)
        return names

    def const(self, name: str, value: float) -> str:
        if name in self.consts and self.consts[name] != value:
            raise ValueError(f"constant {name} redefined")
        self.consts[name] = float(value)
        return name

    #: nodes added while this is set are background nodes (:attr:`Node.background`)
    background = False

    def _node(self, name, op, args, outs, on_err="fail", doc=""):
        self.nodes.append(Node(name, op, tuple(args), tuple(outs), on_err, doc,
                               self.background))

    # CORDIC
    def crot(self, x, y, z, outs, on_err="fail", doc=""):
        """Rotate (x, y) by z; ``outs`` names the (x, y) results."""
        self._node(f"{outs[0]}", Op.CROT, (x, y, z), (outs[0], outs[1], None), on_err, doc)
        return outs

    def cvec(self, x, y, z, outs, on_err="fail", doc=""):
        """Vector (x, y); ``outs`` names (magnitude, angle); either may be None."""
        name = outs[1] or outs[0]
        self._node(name, Op.CVEC, (x, y, z), (outs[0], None, outs[1]), on_err, doc)
        return outs

    def hvec(self, x, y, z, outs, on_err="fail", doc=""):
        name = outs[0] or outs[1]
        self._node(name, Op.HVEC, (x, y, z), (outs[0], None, outs[1]), on_err, doc)
        return outs

    # arithmetic
    def arith(self, op: Op, name: str, *args, on_err="fail", doc=""):
        self._node(name, op, args, (name,), on_err, doc)
        return name

    def build(self) -> Graph:
        g = Graph(list(self.inputs), dict(self.consts), list(self.nodes), list(self.solutions),
                  list(self.distances), dict(self.terms), dict(self.flags), dict(self.masks),
                  frozenset(self.untraced))
        g.check()
        return g


# --- float evaluation --------------------------------------------------------------------------

def eval_float(graph: Graph, inputs: dict[str, np.ndarray]) -> tuple[dict, dict]:
    """Evaluate with the true functions in float64, vectorised over N.

    Returns (values, errs): every value by name, and per CORDIC node the boolean mask where
    its input lies outside the core's documented domain (the same rules as the hardware's
    ``err``), with the result set to 0 there.
    """
    n = len(next(iter(inputs.values())))
    val = {k: np.asarray(v, dtype=np.float64) for k, v in inputs.items()}
    for k, c in graph.consts.items():
        val[k] = np.full(n, c)
    errs = {}
    for node in graph.nodes:
        a = [val[x] for x in node.args]
        op = node.op
        if op is Op.CROT:
            x, y, z = a
            err = np.abs(z) > np.pi
            r = (x * np.cos(z) - y * np.sin(z), y * np.cos(z) + x * np.sin(z), None)
        elif op is Op.CVEC:
            x, y, z = a
            err = (x == 0) & (y == 0)
            r = (np.hypot(x, y), None, z + np.arctan2(y, x))
        elif op is Op.HVEC:
            x, y, z = a
            err = (x <= 0) | (np.abs(y) >= x)
            xs = np.where(err, 1.0, x)
            ys = np.where(err, 0.0, y)
            r = (np.sqrt(xs * xs - ys * ys), None, z + np.arctanh(ys / xs))
        else:
            err = None
            r = (_arith_float(op, a),)
        if err is not None:
            errs[node.name] = err
        for name, v in zip(node.outs, r):
            if name is not None:
                val[name] = v if err is None else np.where(err, 0.0, v)
    return val, errs


def _arith_float(op: Op, a):
    """An arith op in float: the arithmetic core's own reference on the op's ports."""
    ports = dict(zip(op.ports, a))
    zero = np.zeros_like(a[0])
    return arith_reference(op.value.value, *(ports.get(p, zero) for p in "abc"))


# --- how graph ops map onto the cores (used by the bit-exact evaluation and the CM) -----------

def operands(node: Node, val: dict) -> dict[str, np.ndarray]:
    """The values on the node's core input ports (0 on the ports its op does not read)."""
    some = val[node.args[0]]
    out = {p: np.zeros_like(some) for p in node.op.kind.operands}
    for p, arg in zip(node.op.ports, node.args):
        out[p] = val[arg]
    return out


def const_codes(graph: Graph, fmt) -> dict[str, int]:
    """The graph's constants as codes; a constant the format cannot hold is an error."""
    codes = {}
    for k, v in graph.consts.items():
        if fmt.overflows(v):
            raise ValueError(f"constant {k} = {v!r} does not fit {fmt.name} "
                             f"(range {fmt.min_value} .. {fmt.max_value}); "
                             "use a wider format or more integer bits")
        codes[k] = int(fmt.to_code(v))
    return codes


def eval_fixed(graph: Graph, cores: dict, inputs: dict[str, np.ndarray],
               stages: bool = False) -> tuple[dict, dict, dict]:
    """Bit-exact evaluation: every node through its core's ``model()``, vectorised over N.
    ``cores``: kind name -> the core component whose model evaluates that kind's nodes.

    ``inputs`` are int64 codes. Returns (values, errs, node_stages): every value's code by
    name, per node the core's ``err``, and (with ``stages``) each node's pipeline registers.
    """
    n = len(next(iter(inputs.values())))
    val = {k: np.asarray(v, dtype=np.int64) for k, v in inputs.items()}
    fmt = next(iter(cores.values())).cfg.fmt
    for k, c in const_codes(graph, fmt).items():
        val[k] = np.full(n, c, dtype=np.int64)
    errs, node_stages = {}, {}
    for node in graph.nodes:
        kind = node.op.kind
        res, err, regs = kind.evaluate(cores[kind.name], node.op.value, operands(node, val), n)
        errs[node.name] = np.asarray(err, dtype=bool)
        if stages:
            node_stages[node.name] = regs
        for name, v in zip(node.outs, res):
            if name is not None:
                val[name] = np.asarray(v, dtype=np.int64)
    return val, errs, node_stages
