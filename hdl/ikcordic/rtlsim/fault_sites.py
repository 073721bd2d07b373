"""Where an upset can land in a generated design: every flip-flop bit and every bit of the
microcode ROM, each with the block it belongs to (the fault-injection campaign's sites,
``ikcordic.tools.faults``).

Read from the generated Verilog itself, not from the Python that generated it, so that a
flip-flop the generator adds without saying so is a site too. Amaranth's Verilog writes
every flip-flop as ``always @(posedge clk)`` followed by ``name <= ...;`` and declares it
``reg [w-1:0] name = init;`` (a name that is a Verilog keyword escaped, ``\\small``, which
the simulator's handle names without the backslash); an instance is ``\\<module>  <name> (``. The CM's
``rom_word``/``rom_parity`` are the block RAM's output register: their bits are not
counted as flip-flops but as the ROM's stored bits (one per word and bit, injected when that
word is read), as an upset in a DP16KD's array shows.

Block memories (the trace RAM: written by the CM, read only by the host's VALUE_* reads,
never by the computation; each has a write block and a registered read block) are listed
apart (:attr:`Sites.memories`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

__all__ = ["LOCATIONS", "FlipFlop", "Sites", "design_sites", "location_of"]

#: The campaign's locations, the paper's blocks: the CORDIC and arithmetic cores, the IO's
#: register file, the CM (FSM, microcode word, chooser, status), the microcode ROM, and the
#: rest of the IO (host registers, bus decode, float windows, interrupt, bus bridges).
LOCATIONS = ("core", "register file", "CM", "ROM", "IO")

#: The CM's ROM output registers (``coproc.cm._rom``): ROM bits, not CM flip-flops.
ROM_REGISTERS = ("rom_word", "rom_parity")

_MODULE = re.compile(r"^module (\S+)\s*\(", re.M)
_INSTANCE = re.compile(r"^  (\\\S+|[A-Za-z_]\w*)\s+([A-Za-z_]\w*) \($", re.M)
_REG = re.compile(r"^  reg (?:signed )?(?:\[(\d+):(\d+)\] )?(\\\S+|[A-Za-z_]\w*)( \[\d+:\d+\])? *[;=]",
                  re.M)
_FLOP = re.compile(r"^  always @\(posedge \w+\)\n    (\\\S+|[A-Za-z_]\w*)\s+<=", re.M)


@dataclass(frozen=True)
class FlipFlop:
    #: instance names from the top down, then the register's name
    path: tuple[str, ...]
    width: int
    location: str

    @property
    def name(self) -> str:
        return ".".join(self.path)


@dataclass
class Sites:
    flops: list[FlipFlop]
    #: the memories (path, width, depth): not injected (see the module docstring)
    memories: list[tuple[tuple[str, ...], int, int]] = field(default_factory=list)

    def bits(self, location: str) -> int:
        return sum(f.width for f in self.flops if f.location == location)


def location_of(path: tuple[str, ...]) -> str:
    """The block of a flip-flop, by its instance path in an ``ikcordic_top`` (wrappers: the
    path below their ``coproc`` instance; the wrapper's own flip-flops are IO)."""
    if path[0] == "coproc" and len(path) > 2:
        path = path[1:]
    head = path[0] if len(path) > 1 else None
    if head in ("cordic", "arith") or (head and head.startswith(("cordic", "arith"))):
        return "core"
    if head == "cm":
        return "ROM" if path[-1] in ROM_REGISTERS else "CM"
    if head == "io" and path[-1].startswith(("local__file__", "local__file_parity__")):
        return "register file"
    return "IO"


def _modules(text: str) -> dict[str, str]:
    starts = [(m.group(1), m.start()) for m in _MODULE.finditer(text)]
    out = {}
    for k, (name, at) in enumerate(starts):
        end = starts[k + 1][1] if k + 1 < len(starts) else len(text)
        out[name.lstrip("\\")] = text[at:end]
    return out


def design_sites(text: str, top: str) -> Sites:
    """The flip-flops and memories of ``top`` in the Verilog ``text``, with instance paths."""
    modules = _modules(text)
    if top not in modules:
        raise ValueError(f"module {top!r} is not in the Verilog")
    flops, memories = [], []

    def walk(module: str, prefix: tuple[str, ...]):
        body = modules[module]
        widths, mems = {}, {}
        for m in _REG.finditer(body):
            hi, lo, name, depth = m.groups()
            w = int(hi) - int(lo) + 1 if hi is not None else 1
            if depth:
                a, b = (int(x) for x in re.findall(r"\d+", depth))
                mems[name] = (w, abs(a - b) + 1)
            else:
                widths[name] = w
        for name in dict.fromkeys(_FLOP.findall(body)):
            path = prefix + (name.lstrip("\\"),)     # an escaped name (a keyword: \small)
            flops.append(FlipFlop(path, widths[name], location_of(path)))
        for name, (w, depth) in mems.items():
            memories.append((prefix + (name,), w, depth))
        for m in _INSTANCE.finditer(body):
            kind, inst = m.group(1).lstrip("\\"), m.group(2)
            if kind in modules:
                walk(kind, prefix + (inst,))

    walk(top, ())
    return Sites(flops, memories)
