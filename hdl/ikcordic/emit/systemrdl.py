"""SystemRDL 2.0 of the register map (``gen/ikcordic.rdl``), written from
:class:`ikcordic.coproc.regmap.RegisterMap`: the register map stays the one source.

Two address maps in one file, the same registers at the same word addresses:

``ikcordic_native``
    the co-processor's own bus (``ikcordic_top``): one register per word of ``bus_width``
    bits; SystemRDL addresses are byte addresses, so a register at word address a is at byte
    ``STRIDE * a`` with the stride of the C header's ``IKC_REG_STRIDE`` (2 on the paper's
    16-bit bus; a wider configuration has 32-bit registers, stride 4).
``ikcordic_bus32``
    the AXI4-Lite and Wishbone wrappers (``ikcordic_axil``, ``ikcordic_wb``): one register per
    32-bit word, byte address 4 a (``IKC_REG_STRIDE 4``); a fixed-point register's upper bits
    read as its sign (field ``SEXT``, read-only), every other register's as 0.

Fields: a fixed-point register has one field ``VALUE`` (the code, two's complement, with the
PeakRDL fixed-point properties ``is_signed`` and ``fracwidth`` declared as user properties);
a ``uint16`` register one field ``VALUE``; STATUS, CONTROL, IRQ_ENABLE and IRQ_PENDING one
field per named bit (``STATUS_BITS`` ...), SOL_VALID/SINGULAR/LIMITS one field ``BRANCH``,
bit b for branch b. Access: ro -> ``sw = r``, rw -> ``sw = rw``, wo -> ``sw = w`` (CONTROL's
bits are ``singlepulse``), rw1c -> ``sw = rw; onwrite = woclr`` with ``hwset``. ERR_CODE's
field has the :class:`~ikcordic.coproc.regmap.ErrCode` values as an enum (a node error
NODE_ERR_BASE + k is in the description). Reset values: the constants (ID, VERSION, CONFIG,
ROBOT_CRC) and 0 for everything the reset clears; none for what is read from the trace RAM
or latched inputs and constants (VALUE_*, TERM_*, SOL_B*), which a reset does not define.

The float windows (``RegisterMap.floats``: F64_<reg>, F32_<reg>, IEEE-754 views of register
<reg>, converted in hardware) follow the registers, one field over the pattern with access
``rw`` (an input: the last part's write converts) or ``ro`` (a result) and the reset of the
register shown (0, the pattern of +0.0; none for a window of a trace-RAM register, SOL_B*):
a window reads its register converted, so its reset is defined (and systemrdl-compiler warns
of a writable field without one).

- ``ikcordic_bus32``: one register of the pattern's width (``regwidth`` 64 or 32,
  ``accesswidth = 32``) at byte 4 ``bus32_word(a)`` for the window at native address a,
  field ``VALUE``;
- ``ikcordic_native`` on the 16-bit bus (stride 2): its parts are byte-contiguous, so one
  register as on the 32-bit bus, ``accesswidth = 16``, at byte 2 a;
- ``ikcordic_native`` on a wider bus (stride 4): a native address is a 32-bit register with
  its 16-bit part in bits 15:0, so one register ``<window>_P<k>`` per part k (P0 least
  significant) at byte 4 (a + k), field ``PART``; one register over all the parts would
  claim the bits between them.
"""

from __future__ import annotations

from dataclasses import dataclass

from ikcordic import __version__
from ikcordic.branches import N_BRANCHES
from ikcordic.coproc.regmap import (CONTROL_BITS, ERR_CODES, ID_MAGIC, INPUT_ERR_BASE, IRQ_BITS,
                                    NODE_ERR_BASE, STATUS_BITS, WIDE_BASE, ErrCode,
                                    FloatRegister, Reg, RegisterMap, bus32_word, version_word)

__all__ = ["NATIVE", "BUS32", "Field", "fields", "WindowReg", "window_registers", "ERR_ENUM",
           "native_stride", "rdl_text", "reset_values", "RDL_FILE"]

NATIVE, BUS32 = "ikcordic_native", "ikcordic_bus32"
RDL_FILE = "ikcordic.rdl"
ERR_ENUM = "ikc_err_code_e"
_BIT_FIELDS = {Reg.STATUS.name: STATUS_BITS, Reg.CONTROL.name: CONTROL_BITS,
               Reg.IRQ_ENABLE.name: IRQ_BITS, Reg.IRQ_PENDING.name: IRQ_BITS}
_BRANCH_MASKS = (Reg.SOL_VALID.name, Reg.SOL_SINGULAR.name, Reg.SOL_LIMITS.name)


def native_stride(rm: RegisterMap) -> int:
    """Bytes from one register to the next on the native bus (a power-of-two register)."""
    return 2 if rm.bus_width <= 16 else 4


def reset_values(rm: RegisterMap, robot_checksum: int) -> dict[str, int | None]:
    """Register name -> its value after reset, or None where the reset does not define it."""
    consts = {Reg.ID.name: ID_MAGIC, Reg.VERSION.name: version_word(),
              Reg.CONFIG.name: (rm.cfg.width << 8) | rm.cfg.frac,
              Reg.ROBOT_CRC.name: robot_checksum}
    out = {}
    for r in rm.registers:
        if r.name in consts:
            out[r.name] = consts[r.name]
        elif r.name.startswith(("VALUE_", "TERM_", "SOL_B")):
            out[r.name] = None
        else:
            out[r.name] = 0
    return out


def _s(text: str) -> str:
    """A SystemRDL string literal."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _access(access: str, constant: bool) -> list[str]:
    if access == "ro":
        return ["sw = r;", "hw = na;" if constant else "hw = w;"]
    if access == "rw":
        return ["sw = rw;", "hw = r;"]
    if access == "wo":
        return ["sw = w;", "hw = r;", "singlepulse;"]
    if access == "rw1c":
        return ["sw = rw;", "hw = r;", "onwrite = woclr;", "hwset;"]
    raise ValueError(f"register access {access!r} has no SystemRDL mapping")


@dataclass(frozen=True)
class Field:
    """One field of a register as both SystemRDL and IP-XACT write it."""
    name: str
    lsb: int
    width: int
    access: str                  # regmap.py's: ro, rw, wo, rw1c
    desc: str
    reset: int | None
    constant: bool = False       # hardware cannot change it (ID, VERSION, ...)
    signed_frac: int | None = None   # a two's complement fixed-point code: its fraction bits
    enum: bool = False           # takes ErrCode values


def fields(rm: RegisterMap, r, reset, regwidth: int, bus32: bool) -> list[Field]:
    """The fields of register ``r`` (the module docstring says which)."""
    fmt = rm.cfg.fmt.name
    if r.name in _BIT_FIELDS:
        return [Field(k, bit, 1, r.access, doc, None if reset is None else (reset >> bit) & 1)
                for k, (bit, doc) in _BIT_FIELDS[r.name].items()]
    if r.name in _BRANCH_MASKS:
        return [Field("BRANCH", 0, N_BRANCHES, r.access,
                      "bit b: branch b (b = 4 shoulder + 2 elbow + wrist)", reset)]
    if r.signed:
        out = [Field("VALUE", 0, rm.cfg.width, r.access,
                     f"{fmt} code: two's complement, {rm.cfg.frac} fraction bits", reset,
                     signed_frac=rm.cfg.frac)]
        if bus32:
            out.append(Field("SEXT", rm.cfg.width, regwidth - rm.cfg.width, "ro",
                             "the sign of VALUE, repeated (reads only; writes ignore it)",
                             None if reset is None else 0))
        return out
    constant = r.name in (Reg.ID.name, Reg.VERSION.name, Reg.CONFIG.name, Reg.ROBOT_CRC.name)
    return [Field("VALUE", 0, 16, r.access, r.doc, reset, constant,
                  enum=r.name == Reg.ERR_CODE.name)]


@dataclass(frozen=True)
class WindowReg:
    """A float window's register in one address map (the module docstring says which)."""
    name: str
    offset: int                  # byte address
    regwidth: int
    accesswidth: int
    desc: str
    field: Field


def _window_desc(rm: RegisterMap, f: FloatRegister, parts: str | None) -> str:
    """What a window's field does; ``parts`` names the units a host writes the pattern in
    (None: one access writes it all)."""
    head = f"IEEE-754 {f.format} pattern of {f.of}"
    if f.access == "ro":
        return f"{head}, read-only: a read converts {f.of} as it is (exact)"
    i = f.input_index
    write = (f"A write converts the pattern into {f.of}" if parts is None else
             f"Written as {parts} in order, least significant first, each after the one before "
             f"(out of order: BUS_ERR, nothing converted); the last one's write converts the "
             f"pattern into {f.of}")
    return (f"{head}. {write}. A value {rm.cfg.fmt.name} cannot hold (NaN, infinity, out of "
            f"range) is refused: {f.of} keeps its value and a Start ends with ERR, ERR_CODE "
            f"0x{INPUT_ERR_BASE + i:03X} (INPUT_ERR_BASE + {i}), until {f.of} is written "
            f"again (directly or through a window). A read converts {f.of} as it is (exact)")


def window_registers(rm: RegisterMap, bus32: bool, resets: dict) -> list[WindowReg]:
    """The float windows as registers of the 32-bit map (``bus32``) or of the native one."""
    stride = 4 if bus32 else native_stride(rm)
    out = []
    for f in rm.floats:
        bits = f.ieee.bits
        part = bits // f.parts
        # a window reads its register converted: one reset to 0 reads +0.0, pattern 0
        reset = None if resets[f.of] is None else 0
        tail = f"converted in hardware [{f.access}, {f.format}]"
        if bus32 or 8 * stride == part:            # the parts byte-contiguous: one register
            words = (None if bits == 8 * stride else f"its {bits // 32} words (32 bits each)"
                     if bus32 else f"its {f.parts} parts ({part} bits each, one per native "
                     "address)")
            desc = _window_desc(rm, f, words)
            out.append(WindowReg(f.name, 4 * bus32_word(f.addr) if bus32 else stride * f.addr,
                                 bits, 8 * stride, f"{f.doc}, {tail}",
                                 Field("VALUE", 0, bits, f.access, desc, reset)))
            continue
        names = f"its parts {f.name}_P0 .. _P{f.parts - 1}"
        for k in range(f.parts):
            desc = (f"Part {k} (bits {part * k + part - 1}:{part * k}) of the "
                    + _window_desc(rm, f, names))
            out.append(WindowReg(f"{f.name}_P{k}", stride * (f.addr + k), 8 * stride,
                                 8 * stride, f"{f.doc}, part {k}, {tail}",
                                 Field("PART", 0, part, f.access, desc, reset)))
    return out


def _field(f: Field) -> list[str]:
    body = _access(f.access, f.constant) + [f"desc = {_s(f.desc)};"]
    if f.signed_frac is not None:
        body += ["is_signed = true;", f"fracwidth = {f.signed_frac};"]
    if f.enum:
        body.append(f"encode = {ERR_ENUM};")
    rst = f" = 0x{f.reset:X}" if f.reset is not None else ""
    return ["field {", *("    " + b for b in body),
            f"}} {f.name}[{f.lsb + f.width - 1}:{f.lsb}]{rst};"]


def _fields(rm: RegisterMap, r, reset, regwidth: int, bus32: bool) -> list[str]:
    return [line for f in fields(rm, r, reset, regwidth, bus32) for line in _field(f)]


def _enum() -> list[str]:
    lines = [f"enum {ERR_ENUM} {{"]
    for c in ErrCode:
        lines.append(f"    {c.name} = {int(c)} {{ desc = {_s(ERR_CODES[int(c)])}; }};")
    return lines + ["};"]


def _addrmap(rm: RegisterMap, name: str, regwidth: int, stride: int, bus32: bool,
             resets: dict, desc: str) -> list[str]:
    where = (f"4 (0x{WIDE_BASE:X} + (a - 0x{WIDE_BASE:X}) / 2), a word holding two 16-bit parts"
             if bus32 else "2 a, one register over its 16-bit parts" if stride == 2 else
             "4 (a + k) for its 16-bit part k, a register <window>_P<k> each (bits 15:0)")
    about = (f"Generated from ikcordic.coproc.regmap by ikcordic {__version__} (make generate); "
             f"do not edit. {rm.cfg.fmt.name} registers; a register at word address a is at byte "
             f"address {stride} a. The float windows (F64_*, F32_*): the one at native address a "
             f"is at byte address {where}.")
    lines = [f"addrmap {name} {{", f"    name = {_s('ikcordic co-processor, ' + desc)};",
             f"    desc = {_s(about)};",
             f"    default regwidth = {regwidth};", f"    default accesswidth = {regwidth};",
             ""]
    for r in rm.registers:
        doc = r.doc
        if r.name == Reg.ERR_CODE.name:
            doc += (f"; 0x{NODE_ERR_BASE:03X} + k: data-flow node k raised err "
                    f"(k = 0..{len(rm.node_names) - 1}, see regmap.md)")
        body = [f"name = {_s(r.name)};", f"desc = {_s(f'{doc} [{r.access}, {r.format}]')};"]
        body += _fields(rm, r, resets[r.name], regwidth, bus32)
        lines += ["    reg {", *("        " + b for b in body),
                  f"    }} {r.name} @ 0x{stride * r.addr:X};"]
    for w in window_registers(rm, bus32, resets):
        body = [f"name = {_s(w.name)};", f"desc = {_s(w.desc)};",
                f"regwidth = {w.regwidth};", f"accesswidth = {w.accesswidth};", *_field(w.field)]
        lines += ["    reg {", *("        " + b for b in body),
                  f"    }} {w.name} @ 0x{w.offset:X};"]
    return lines + ["};", ""]


def rdl_text(rm: RegisterMap, robot_checksum: int) -> str:
    """The SystemRDL file: the error-code enum, user properties, and both address maps."""
    resets = reset_values(rm, robot_checksum)
    stride = native_stride(rm)
    head = [f"// ikcordic register map as SystemRDL 2.0: generated by ikcordic {__version__} "
            "from ikcordic.coproc.regmap (make generate); do not edit.",
            f"// {NATIVE}: the native bus of ikcordic_top ({rm.bus_width}-bit data, "
            f"IKC_REG_STRIDE {stride}); {BUS32}: ikcordic_axil and ikcordic_wb "
            "(32-bit words, IKC_REG_STRIDE 4).",
            "",
            "// PeakRDL's fixed-point properties (as peakrdl-regblock defines them).",
            "property is_signed { type = boolean; component = field; };",
            "property fracwidth { type = longint unsigned; component = field; };",
            "", *_enum(), ""]
    native = _addrmap(rm, NATIVE, 8 * stride, stride, False, resets,
                      f"native {rm.bus_width}-bit bus (ikcordic_top)")
    bus32 = _addrmap(rm, BUS32, 32, 4, True, resets,
                     "32-bit AXI4-Lite / Wishbone wrappers (ikcordic_axil, ikcordic_wb)")
    return "\n".join(head + native + bus32)
