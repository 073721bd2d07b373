"""VHDL names: what is legal, what is taken, and the names the writer gives signals."""

import re

from ikcordic.emit.vhdl.netlist import FF_TYPES

# VHDL-93 reserved words, plus those VHDL-2008 (and PSL) added, so the output also analyses
# with --std=08.
VHDL_RESERVED = frozenset("""
abs access after alias all and architecture array assert attribute begin block body buffer bus
case component configuration constant disconnect downto else elsif end entity exit file for
function generate generic group guarded if impure in inertial inout is label library linkage
literal loop map mod nand new next nor not null of on open or others out package port postponed
procedure process pure range record register reject rem report return rol ror select severity
signal shared sla sll sra srl subtype then to transport type unaffected units until use variable
wait when while with xnor xor
assert assume assume_guarantee context cover default fairness force parameter property protected
release restrict restrict_guarantee sequence strong vmode vprop vunit
""".split())

# Names the generated text uses from std/ieee (or declares itself): a signal of the same name
# would hide them.
TAKEN = frozenset("""
ieee std work std_logic std_ulogic std_logic_vector std_logic_1164 numeric_std signed unsigned
resize shift_left shift_right to_integer to_unsigned to_signed rising_edge falling_edge natural
integer boolean bit character string true false ikc_reduce_xor ikc_bit
""".split())

_IDENT = re.compile(r"[A-Za-z](?:_?[A-Za-z0-9])*\Z")

# The generated names: t<n> for a combinational net, r<n> for a register.
_ANON = re.compile(r"[tr]\d+")

# Suffixes a derived name may already end in (the operator of the cell it was derived from).
_OP_SUFFIXES = re.compile(
    r"(_(add|sub|mul|mux|pmux|eq|ne|lt|le|gt|ge|and|or|xor|not|neg|shl|shr|sshl|sshr|shift|"
    r"shiftx|pos|logic_not|logic_and|logic_or|reduce_or|reduce_and|reduce_bool|reduce_xor))+$")


def is_vhdl_identifier(name: str) -> bool:
    """A legal VHDL basic identifier that is not a reserved word."""
    return bool(_IDENT.match(name)) and name.lower() not in VHDL_RESERVED


def is_anonymous(name: str) -> bool:
    """A generated name (``t3``, ``r12``), not one from the source."""
    return bool(_ANON.fullmatch(name))


def entity_name(module: str) -> str:
    """The VHDL entity of a kept submodule: ``ikcordic_top.cordic`` -> ``ikcordic_top_cordic``."""
    return re.sub(r"[^A-Za-z0-9]+", "_", module).strip("_")


def natural(name: str):
    """Sort key that puts t2 before t10."""
    return [int(p) if p.isdigit() else p.lower() for p in re.split(r"(\d+)", name)]


class Namer:
    """The names of one entity, compared as VHDL compares them (without case)."""

    def __init__(self, taken=()):
        self.used = {n.lower() for n in VHDL_RESERVED | TAKEN}
        self.used.update(n.lower() for n in taken)
        self.counter = 0

    def reserve(self, name: str):
        self.used.add(name.lower())

    def claim(self, base: str) -> str:
        """A new legal name as close to ``base`` as the names already used allow."""
        name = re.sub(r"[^A-Za-z0-9]+", "_", base).strip("_")
        if not name or not name[0].isalpha():
            name = "n_" + name if name else "n"
        name = re.sub(r"_+", "_", name)
        if name.lower() in VHDL_RESERVED or name.lower() in TAKEN:
            name += "_s"
        candidate, k = name, 2
        while candidate.lower() in self.used:
            candidate, k = f"{name}_{k}", k + 1
        self.reserve(candidate)
        return candidate

    def fresh(self, prefix: str) -> str:
        """The next unused generated name ``<prefix><n>``."""
        while True:
            self.counter += 1
            name = f"{prefix}{self.counter}"
            if name.lower() not in self.used:
                self.reserve(name)
                return name


def derived_names(outputs, by_bits, port_bits, reg_names=None) -> dict:
    """Names for anonymous combinational nets, from the one cell that reads them: the
    ``$add`` feeding register ``s03_x`` becomes ``s03_x_add`` (repeated up the chain of
    single readers). A net read by several cells keeps a generated name. ``reg_names``:
    registers that are part of a register net, by the net's name."""
    out_of = {cname: tuple(cell["connections"][o]) for cname, cell, o in outputs}
    readers = _readers(outputs)
    cells = {cname: cell for cname, cell, _ in outputs}
    name = dict(reg_names or {})
    for cname, bits in out_of.items():
        public = by_bits.get(bits) or port_bits.get(bits)
        if public:
            name[cname] = public
    derived = {}
    for _ in range(64):                      # a pass per level of the longest chain
        changed = False
        for cname, bits in out_of.items():
            if cname in name or cells[cname]["type"] in FF_TYPES:
                continue
            rs = set().union(*(readers.get(b, set()) for b in bits if isinstance(b, int)))
            if len(rs) != 1:
                continue
            (reader,) = rs
            if reader not in name:
                continue
            op = cells[cname]["type"].lstrip("$")
            name[cname] = derived[cname] = f"{_OP_SUFFIXES.sub('', name[reader])}_{op}"
            changed = True
        if not changed:
            break
    return derived


def _readers(outputs) -> dict:
    """Net bit -> the cells that read it."""
    readers = {}
    for cname, cell, o in outputs:
        for port, bits in cell["connections"].items():
            if port != o:
                for b in bits:
                    if isinstance(b, int):
                        readers.setdefault(b, set()).add(cname)
    return readers
