"""The execution units: the one table of the cores the CM issues to.

A :class:`UnitKind` describes a core once: its Amaranth component, its operation enum, the
input ports an operation reads, the result ports it writes, the control fields an issue sets
and how its model evaluates one operation. A :class:`Unit` is one instance of a kind in a
co-processor. Everything that used to spell "one CORDIC, one arith" is derived from a tuple of
units: the scheduler's issue slots and write ports (``ik.schedule``), the microcode word's
fields (``coproc.microcode``), the CM's core drive, result capture and error checks
(``coproc.cm``), the trace banks, the outcome rules (``coproc.outcome``) and the reports.

Adding a second instance of a kind is one more entry (:func:`units`); adding a kind is one
more :class:`UnitKind` in :data:`KINDS`.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Callable

import numpy as np
from amaranth.hdl import Shape

from ikcordic.cores.arith import Arith, Op as ArithOp
from ikcordic.cores.cordic import Cordic, Function, Mode, Ori

__all__ = ["UnitKind", "Unit", "KINDS", "CORDIC", "ARITH", "DEFAULT_UNITS", "units",
           "kind_of"]


@dataclass(frozen=True)
class UnitKind:
    name: str                        # the graph's ``Op.core``; the first unit's name
    title: str                       # for reports
    key: str                         # microcode field prefix of the first unit of the kind
    component: type                  # the Amaranth component, built as component(cfg)
    ops: type[enum.Enum]             # the core's operation enum (a graph Op's value)
    operands: tuple[str, ...]        # input ports (the component's ``<p>_in``)
    results: tuple[str, ...]         # result ports, in the trace's order within a cycle
    controls: tuple[tuple[str, int], ...]   # (port, width) an issue sets besides nd
    #: the microcode word's fields of an issue, in layout order: nd, the controls and the
    #: operand selects (interleaved: adjacent bits driving adjacent ports of the core would
    #: merge into one anonymous port of the core's instance in the generated HDL)
    layout: tuple[str, ...]
    control_values: Callable[[enum.Enum], dict[str, int]]   # op -> control field values
    op_ports: Callable[[enum.Enum], str]    # op -> the operand ports its arguments go to
    label: Callable[[dict[str, int]], str]  # control field values -> the op's name
    #: (core, op, operands by port, n) -> (results in ``results`` order, err, stages)
    evaluate: Callable


def _cordic_eval(core, f: Function, ops: dict, n: int):
    r = core.model(ops["x"], ops["y"], ops["z"], np.full(n, f.mode), np.full(n, f.ori))
    return (r.x, r.y, r.z), r.err, r.stages


def _arith_eval(core, op: ArithOp, ops: dict, n: int):
    r = core.model(np.full(n, op.value), ops["a"], ops["b"], ops["c"])
    return (r.r,), r.err, r.stages


#: The arithmetic core's ports per op, in argument order (others read 0); the condition of
#: CNEG and SEL is always port c.
ARITH_PORTS = {ArithOp.ADD: "ab", ArithOp.SUB: "ab", ArithOp.NEG: "a", ArithOp.MUL: "ab",
               ArithOp.MAC: "abc", ArithOp.CNEG: "ac", ArithOp.SEL: "abc", ArithOp.ASUB: "ab",
               ArithOp.ADIST: "ab"}

CORDIC = UnitKind(
    name="cordic", title="CORDIC core", key="c", component=Cordic, ops=Function,
    operands=("x", "y", "z"), results=("x_out", "y_out", "z_out"),
    controls=(("mode", 1), ("ori", 1)),
    layout=("nd", "mode", "x", "ori", "y", "z"),
    control_values=lambda f: {"mode": int(f.mode), "ori": int(f.ori)},
    op_ports=lambda f: "xyz",
    label=lambda c: Function((Mode(c["mode"]), Ori(c["ori"]))).label,
    evaluate=_cordic_eval)

ARITH = UnitKind(
    name="arith", title="arithmetic core", key="a", component=Arith, ops=ArithOp,
    operands=("a", "b", "c"), results=("r_out",),
    # the core's whole op port (a narrower field would leave a constant bit and an
    # anonymous port)
    controls=(("op", Shape.cast(ArithOp).width),),
    layout=("nd", "a", "op", "b", "c"),
    control_values=lambda op: {"op": op.value},
    op_ports=lambda op: ARITH_PORTS[op],
    label=lambda c: ArithOp(c["op"]).name.lower(),
    evaluate=_arith_eval)

#: Every kind of core, in issue-priority order (a CORDIC err is reported before an arith
#: one due in the same cycle).
KINDS = (CORDIC, ARITH)


def kind_of(op_value: enum.Enum) -> UnitKind:
    """The kind whose operation enum ``op_value`` belongs to."""
    for k in KINDS:
        if isinstance(op_value, k.ops):
            return k
    raise TypeError(f"{op_value!r} is no core's operation")


@dataclass(frozen=True)
class Unit:
    """One core of a co-processor. The first unit of a kind is named after it and keeps the
    core's port names for its results (``x_out``, ``r_out``); the n-th (n >= 1) is
    ``<kind><n>`` with results ``<kind><n>_<port>`` and microcode fields ``<key><n>_*``."""
    name: str
    kind: UnitKind
    key: str

    @property
    def prefix(self) -> str:
        """What the unit's result ports and its distance field are prefixed with."""
        return "" if self.name == self.kind.name else f"{self.name}_"

    @property
    def result_ports(self) -> tuple[str, ...]:
        return tuple(self.prefix + p for p in self.kind.results)

    @property
    def dist_field(self) -> str:
        """The microcode field marking a joint-distance result with its branches."""
        return f"{self.prefix}dist_bm"

    def field(self, name: str) -> str:
        """A microcode field of this unit's issue or result (``c_nd``, ``a1_due``)."""
        return f"{self.key}_{name}"


def units(**count: int) -> tuple[Unit, ...]:
    """Units of every kind in :data:`KINDS` order, ``count[kind name]`` of each (default 1;
    every kind needs at least one): ``units(arith=2)`` is a CORDIC core and two arithmetic
    cores."""
    unknown = set(count) - {k.name for k in KINDS}
    if unknown:
        raise ValueError(f"unknown unit kind(s) {', '.join(sorted(unknown))}; "
                         f"known: {', '.join(k.name for k in KINDS)}")
    out = []
    for k in KINDS:
        n = count.get(k.name, 1)
        if not isinstance(n, int) or n < 1:
            raise ValueError(f"{k.name}: need at least one unit, got {n!r}")
        out += [Unit(k.name if i == 0 else f"{k.name}{i}", k, k.key if i == 0 else f"{k.key}{i}")
                for i in range(n)]
    return tuple(out)


#: One CORDIC core and one arithmetic core, as in the paper's Fig. 8.
DEFAULT_UNITS = units()
