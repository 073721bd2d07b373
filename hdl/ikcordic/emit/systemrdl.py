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
"""

from __future__ import annotations

from dataclasses import dataclass

from ikcordic import __version__
from ikcordic.branches import N_BRANCHES
from ikcordic.coproc.regmap import (CONTROL_BITS, ERR_CODES, ID_MAGIC, IRQ_BITS, NODE_ERR_BASE,
                                    STATUS_BITS, ErrCode, Reg, RegisterMap, version_word)

__all__ = ["NATIVE", "BUS32", "Field", "fields", "ERR_ENUM", "native_stride", "rdl_text", "reset_values", "RDL_FILE"]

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
    lines = [f"addrmap {name} {{", f"    name = {_s('ikcordic co-processor, ' + desc)};",
             f"    desc = {_s('Generated from ikcordic.coproc.regmap by ikcordic ' + __version__ + ' (make generate); do not edit. ' + rm.cfg.fmt.name + ' registers; a register at word address a is at byte address ' + str(stride) + ' a.')};",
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
