"""A register map as a tool we did not write compiled it (systemrdl-compiler), compared with
ikcordic.coproc.regmap register by register. Shared by tests/emit/test_systemrdl.py (the
SystemRDL we emit), test_peakrdl_cheader.py and test_ipxact.py (our IP-XACT read back by
peakrdl-ipxact's importer).

The expectation is written here from regmap.py's public data (registers, float windows, bit
dictionaries, the configuration), not from the emitter's code: what each register's fields
must be. A float window (``rm.floats``) whose parts are byte-contiguous in the map (the 32-bit
bus, whose words each hold two parts, and the 16-bit native bus) is one register over the
whole pattern, accessed in bus words; on a wider native bus, where each part is a 32-bit
register of its own, it is one register ``<window>_P<k>`` per part.
"""

from __future__ import annotations

from pathlib import Path

from ikcordic.branches import N_BRANCHES
from ikcordic.coproc.regmap import (CONTROL_BITS, INPUT_ERR_BASE, IRQ_BITS, STATUS_BITS,
                                    ErrCode, Reg, RegisterMap, bus32_word)

_NAMED = {Reg.STATUS.name: STATUS_BITS, Reg.CONTROL.name: CONTROL_BITS,
          Reg.IRQ_ENABLE.name: IRQ_BITS, Reg.IRQ_PENDING.name: IRQ_BITS}
_MASKS = {Reg.SOL_VALID.name, Reg.SOL_SINGULAR.name, Reg.SOL_LIMITS.name}
SEXT = "SEXT"


class Messages:
    """A systemrdl-compiler message printer that keeps every message."""

    def __init__(self):
        from systemrdl.messages import MessagePrinter

        outer = self
        self.msgs: list[tuple[str, str]] = []

        class _P(MessagePrinter):
            def print_message(self, severity, text, src_ref):
                outer.msgs.append((severity.name, text))
        self.printer = _P()


def compile_rdl(path: Path, tops: tuple[str, ...]):
    """Compile with every warning enabled; returns ({top: root node}, messages)."""
    from systemrdl import RDLCompiler
    from systemrdl import warnings as W
    m = Messages()
    rdlc = RDLCompiler(message_printer=m.printer, warning_flags=W.ALL)
    rdlc.compile_file(str(path))
    return {t: rdlc.elaborate(t).top for t in tops}, m.msgs


def expected_fields(rm: RegisterMap, r, regwidth: int, bus32: bool) -> dict[str, tuple]:
    """name -> (lsb, msb, access) of register ``r`` as regmap.py defines it."""
    if r.name in _NAMED:
        return {k: (b, b, r.access) for k, (b, _) in _NAMED[r.name].items()}
    if r.name in _MASKS:
        return {"BRANCH": (0, N_BRANCHES - 1, r.access)}
    if r.signed:
        out = {"VALUE": (0, rm.cfg.width - 1, r.access)}
        if bus32:
            out[SEXT] = (rm.cfg.width, regwidth - 1, "ro")
        return out
    return {"VALUE": (0, 15, r.access)}


def field_access(f) -> str:
    """regmap.py's access name of a compiled field."""
    from systemrdl.rdltypes import OnWriteType
    if f.is_sw_readable and f.is_sw_writable:
        ow = f.get_property("onwrite")
        return "rw1c" if ow == OnWriteType.woclr else "rw" if ow is None else f"rw/{ow.name}"
    return "ro" if f.is_sw_readable else "wo"


def expected_windows(rm: RegisterMap, stride: int, bus32: bool) -> dict[str, tuple]:
    """name -> (byte address, width, fields, the register shown, its input index or None) of
    every float window register of a map."""
    out = {}
    for f in rm.floats:
        bits = f.ieee.bits
        part = bits // f.parts
        if bus32 or stride * 8 == part:     # parts byte-contiguous: one register
            addr = 4 * bus32_word(f.addr) if bus32 else stride * f.addr
            out[f.name] = (addr, bits, {"VALUE": (0, bits - 1, f.access)}, f.of, f.input_index)
        else:
            for k in range(f.parts):
                out[f"{f.name}_P{k}"] = (stride * (f.addr + k), 8 * stride,
                                         {"PART": (0, part - 1, f.access)}, f.of, f.input_index)
    return out


def mismatches(root, rm: RegisterMap, stride: int, regwidth: int, bus32: bool,
               accesswidth: bool = True) -> list[str]:
    """Every difference between a compiled address map and regmap.py (empty: they agree).
    ``accesswidth``: check that every register is accessed in bus words (8 stride bits); an
    IP-XACT import has none to check (1685-2014 has no access width: the importer makes it
    the register's size)."""
    out: list[str] = []
    from systemrdl.node import RegNode
    regs = {n.inst_name: n for n in root.descendants(unroll=True) if isinstance(n, RegNode)}
    want = {r.name: (stride * r.addr, regwidth, expected_fields(rm, r, regwidth, bus32))
            for r in rm.registers}
    windows = expected_windows(rm, stride, bus32)
    want.update({name: w[:3] for name, w in windows.items()})
    for name in sorted(set(regs) - set(want)):
        out.append(f"{name}: not in regmap.py")
    for name in sorted(set(want) - set(regs)):
        out.append(f"{name}: missing")
    for name in sorted(set(want) & set(regs)):
        (byte, width, exp), node = want[name], regs[name]
        addr = node.absolute_address - root.absolute_address
        if addr != byte:
            out.append(f"{name}: byte address 0x{addr:X}, regmap.py 0x{byte:X}")
        if node.size * 8 != width:
            out.append(f"{name}: {node.size * 8} bits wide, expected {width}")
        if accesswidth and node.get_property("accesswidth") != 8 * stride:
            out.append(f"{name}: accessed in {node.get_property('accesswidth')} bits, "
                       f"the bus in {8 * stride}")
        got = {f.inst_name: (f.lsb, f.msb, field_access(f)) for f in node.fields()}
        if got != exp:
            out.append(f"{name}: fields {got}, regmap.py {exp}")
        if name in windows:        # the description names the register shown, the refusal code
            _, _, _, of, index = windows[name]
            desc = " ".join(f.get_property("desc") or "" for f in node.fields())
            code = None if index is None else f"ERR_CODE 0x{INPUT_ERR_BASE + index:03X}"
            for text in (of, code):
                if text and text not in desc:
                    out.append(f"{name}: description lacks {text!r}")
        if name == Reg.ERR_CODE.name:
            enum = node.get_child_by_name("VALUE").get_property("encode")
            got_enum = {m.name: m.value for m in enum} if enum else {}
            exp_enum = {c.name: int(c) for c in ErrCode}
            if got_enum != exp_enum:
                out.append(f"{name}: enum {got_enum}, regmap.py {exp_enum}")
    return out
