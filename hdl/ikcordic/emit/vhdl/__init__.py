"""Amaranth Verilog -> VHDL-93 (``ieee.numeric_std``), mechanical and checked.

Route (reasons in ``docs/hdl_backend.md``): Yosys reads the Verilog, flattens it and lowers it to
a word-level netlist of RTLIL cells (``$add``, ``$mul``, ``$sdffe`` ...), written as JSON
(:mod:`.netlist`); the writer (:mod:`.writer`) writes each cell as one VHDL statement with the
cell's exact width and signedness rules; GHDL then analyses and elaborates the result with
``--std=93c`` (:mod:`.ghdl`). Icarus's ``-tvhdl`` back end is not used: it translates a signed
``>>>`` into ``srl`` (a logical shift in numeric_std), emits signed products that do not
type-check, and needs ``buffer`` ports.

The VHDL keeps the Verilog's entity and port names and port order. Ports are ``std_logic`` (1
bit) or ``signed``/``unsigned`` as the Verilog declares them; internal signals are ``std_logic``
(1 bit) or ``unsigned``.

The writer's parts: :mod:`.naming` (legal and taken names, the names signals get),
:mod:`.exprs` (bits and SigSpecs as expressions), :mod:`.cells` (combinational cells),
:mod:`.cases` (``$pmux``: case decodes, ROM word comments), :mod:`.registers` (flip-flop
templates), :mod:`.memories` (block-RAM template), :mod:`.instances` (kept submodules),
:mod:`.layout` (statement order and grouping), :mod:`.text` (the entity's text).
"""

import re

from ikcordic.emit.tool import EmitError
from ikcordic.emit.vhdl import ghdl
from ikcordic.emit.vhdl.naming import VHDL_RESERVED, entity_name, is_vhdl_identifier
from ikcordic.emit.vhdl.netlist import kept_modules, read_netlist
from ikcordic.emit.vhdl.writer import Writer

__all__ = ["verilog_to_vhdl", "VHDL_RESERVED", "is_vhdl_identifier", "kept_modules",
           "entity_name"]


def verilog_to_vhdl(verilog_text: str, top: str, *, check: bool = True,
                    annotate: dict | None = None, keep=()) -> str:
    """VHDL-93 text of module ``top`` of ``verilog_text`` (Amaranth's Verilog output).

    The entity and its ports have the Verilog names, in the Verilog order. Registers keep their
    Amaranth names where those are legal VHDL; nets the source does not name are named after
    what they feed (``s03_x_add``), and only those read by several cells are ``t<n>``. Registers
    are written in XST's flip-flop templates (synchronous reset, then clock enable); a register's
    Amaranth ``init`` is its declaration's initial value, i.e. its power-up (INIT) value, the
    same as the Verilog ``reg r = ...``; the reset branch still does the resetting.

    ``keep`` names submodules (by their last name, e.g. ``cordic``) that stay entities of their
    own (:func:`kept_modules`, named by :func:`entity_name`), written before the top in the same
    file and instantiated by it; everything else is flattened into the top. ``make equiv``
    proves each of them on its own and the top around them.

    ``annotate`` maps a register's name to a function that describes a value of it: the case
    ROM feeding that register gets a comment per word (the co-processor's microcode).

    With ``check`` (the default) the result is analysed and elaborated by GHDL (``--std=93c``).
    Raises :class:`EmitError` if Yosys, the writer or GHDL rejects the design.
    """
    if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_$]*", top) or not is_vhdl_identifier(top):
        raise EmitError("vhdl", f"top module name {top!r} is not a legal VHDL identifier")
    kept = kept_modules(verilog_text, top, keep)
    modules = read_netlist(verilog_text, top, kept)
    entities, texts = {}, []
    for m in kept:
        writer = Writer(modules[m], entity_name(m), source=m)
        texts.append(writer.build())
        entities[m] = (writer.top, writer.ports, writer.verilog_port)
    texts.append(Writer(modules[top], top, annotate, entities).build())
    text = "\n".join(texts)
    if check:
        ghdl.check_with_ghdl(text, top)
    return text
