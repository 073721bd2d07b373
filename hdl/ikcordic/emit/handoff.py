"""Vendor-flow handoff: a FuseSoC core description and a UCF template for an XC3S2000.

The top-level ports come from the Verilog text itself (:func:`parse_ports`), so the handoff
describes exactly the module that was emitted, whatever Amaranth component produced it. The
parser reads only what Amaranth's Verilog back end writes: a non-ANSI header
``module top(a, b, ...);`` followed by ``input``/``output`` declarations (ANSI headers are read
too).

Target part: XC3S2000 in the FG676 package, speed grade -4 (``xc3s2000-4fg676``): FG676 is
the mid-size package of the XC3S2000 (489 user I/Os; FG456 and FG900 also exist), and -4 is
the standard commercial speed grade, the slower of the two, so timing met there also holds on
a -5 part. Change ``PART`` (or edit the generated ``.core``) for another board.
"""

import re
from dataclasses import dataclass

from ikcordic.emit.tool import EmitError

__all__ = ["Port", "PART", "parse_ports", "fusesoc_core", "ucf_template"]

PART = {"family": "spartan3", "device": "xc3s2000", "package": "fg676", "speed": -4}


@dataclass(frozen=True)
class Port:
    name: str
    direction: str   # "input", "output" or "inout"
    width: int
    signed: bool = False


def _strip(text: str) -> str:
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"\(\*.*?\*\)", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


_DECL = re.compile(r"(input|output|inout)\b\s*(?:(?:wire|reg|logic)\b\s*)?(signed\b\s*)?"
                   r"(?:\[\s*(-?\d+)\s*:\s*(-?\d+)\s*\]\s*)?(.*)\Z", re.S)
_NAME = re.compile(r"\\?([A-Za-z_][A-Za-z0-9_$]*)")


def _decl(text: str):
    """(direction, width, signed, rest) of a port declaration, or None."""
    d = _DECL.match(text.strip())
    if not d:
        return None
    direction, signed, msb, lsb, rest = d.groups()
    width = abs(int(msb) - int(lsb)) + 1 if msb is not None else 1
    return direction, width, bool(signed), rest


def _name(text: str) -> str:
    n = _NAME.match(text.strip().split("=")[0].strip())
    if not n:
        raise EmitError("ports", f"cannot read a port name in {text.strip()!r}")
    return n.group(1)


def parse_ports(verilog_text: str, top: str) -> list[Port]:
    """The ports of module ``top``, in header order."""
    text = _strip(verilog_text)
    m = re.search(r"\bmodule\s+" + re.escape(top) + r"\s*(?:#\s*\(.*?\)\s*)?\((.*?)\)\s*;"
                  r"(.*?)\bendmodule\b", text, flags=re.S)
    if not m:
        raise EmitError("ports", f"no module {top!r} in the Verilog text")
    header, body = m.group(1), m.group(2)
    ports = []
    if re.search(r"\b(input|output|inout)\b", header):       # ANSI header
        current = None
        for item in header.split(","):
            d = _decl(item)
            if d:
                current = d[:3]
                item = d[3]
            if current is None:
                raise EmitError("ports", f"module {top}: port {item.strip()!r} has no direction")
            ports.append(Port(_name(item), *current))
        return ports
    decls = {}
    for stmt in body.split(";"):
        d = _decl(stmt)
        if d:
            for item in d[3].split(","):
                decls[_name(item)] = Port(_name(item), *d[:3])
    order = [_name(n) for n in header.split(",") if n.strip()]
    missing = [n for n in order if n not in decls]
    if missing or not order:
        raise EmitError("ports", f"module {top}: no declaration for port(s) "
                        f"{', '.join(missing) or '(none found)'}")
    return [decls[n] for n in order]


def fusesoc_core(top: str, verilog_files: list[str], vhdl_files: list[str],
                 constraint_file: str = "ikcordic.ucf", version: str = "0.1.0",
                 description: str = "CORDIC inverse-kinematics co-processor (generated)",
                 more: list[tuple[str, str, str, str]] = ()) -> str:
    """A FuseSoC CAPI2 core: the generated sources and ISE targets for the XC3S2000.

    File names are relative to the core file (FuseSoC resolves them that way), for example
    ``verilog/ikcordic_top.v``. Targets: ``default`` (Verilog sources), ``ise`` (Verilog + UCF)
    and ``ise_vhdl`` (VHDL + UCF), both for ``xc3s2000-4fg676``. ``more``: further designs
    (toplevel, Verilog file, VHDL file, UCF), each with the targets ``<name>``,
    ``ise_<name>`` and ``ise_<name>_vhdl``, where name is the toplevel without the core's
    name prefix (``ikcordic_axil``: ``axil``, ``ise_axil``, ``ise_axil_vhdl``).
    """
    def files(names):
        return "".join(f"      - {n}\n" for n in names)

    tool = (f"    tools:\n      ise:\n        family: {PART['family']}\n"
            f"        device: {PART['device']}\n        package: {PART['package']}\n"
            f"        speed: {PART['speed']}\n")

    def filesets(suffix, verilog, vhdl, ucf):
        return (f"  rtl_verilog{suffix}:\n    file_type: verilogSource\n    files:\n" +
                files(verilog) +
                f"  rtl_vhdl{suffix}:\n    file_type: vhdlSource-93\n    files:\n" + files(vhdl) +
                f"  constraints{suffix}:\n    file_type: UCF\n    files:\n" + files([ucf]))

    def targets(name, suffix, toplevel):
        ise = f"ise_{name}" if name else "ise"
        return (f"  {name or 'default'}:\n    filesets: [rtl_verilog{suffix}]\n"
                f"    toplevel: {toplevel}\n"
                f"  {ise}:\n    description: Xilinx ISE (XST), Verilog sources\n"
                f"    default_tool: ise\n    filesets: [rtl_verilog{suffix}, constraints{suffix}]\n"
                f"    toplevel: {toplevel}\n" + tool +
                f"  {ise}_vhdl:\n    description: Xilinx ISE (XST), VHDL sources\n"
                f"    default_tool: ise\n    filesets: [rtl_vhdl{suffix}, constraints{suffix}]\n"
                f"    toplevel: {toplevel}\n" + tool)

    prefix = top.split("_")[0] + "_"
    names = [(t[len(prefix):] if t.startswith(prefix) else t) for t, *_ in more]
    return (
        "CAPI=2:\n"
        f"# Generated by ikcordic; regenerate instead of editing. Part: {PART['device']}"
        f"{PART['speed']}{PART['package']}.\n"
        f"name: ikcordic:ikcordic:{top}:{version}\n"
        f"description: {description}\n\n"
        "filesets:\n" + filesets("", verilog_files, vhdl_files, constraint_file) +
        "".join(filesets(f"_{n}", [v], [h], u) for n, (_, v, h, u) in zip(names, more)) +
        "\ntargets:\n" + targets("", "", top) +
        "".join(targets(n, f"_{n}", t) for n, (t, *_) in zip(names, more))
    )


def ucf_template(top: str, ports: list[Port], clock: str = "clk",
                 clock_mhz: float = 50.0) -> str:
    """A UCF template: one commented ``LOC`` line per port bit, a PERIOD on the clock.

    The pin numbers are left for the board designer (``LOC = "?"``, commented out); the clock
    constraint is live so that timing is checked from the first ISE run.
    """
    names = {p.name for p in ports}
    if clock not in names:
        raise EmitError("ucf", f"module {top} has no clock port {clock!r}")
    period = 1000.0 / clock_mhz
    out = [f"# UCF template for {top} on {PART['device']}{PART['speed']}{PART['package']}; "
           "generated by ikcordic.",
           "# Uncomment each LOC and give it the board's pin; add IOSTANDARD as the bank needs.",
           "",
           f'NET "{clock}" TNM_NET = "{clock}";',
           f'TIMESPEC "TS_{clock}" = PERIOD "{clock}" {period:g} ns HIGH 50%;',
           ""]
    for p in ports:
        out.append(f"# {p.name}: {p.direction}, {p.width} bit{'s' if p.width > 1 else ''}"
                   f"{', signed' if p.signed else ''}")
        if p.width == 1:
            out.append(f'# NET "{p.name}" LOC = "?";')
        else:
            out += [f'# NET "{p.name}<{i}>" LOC = "?";' for i in range(p.width)]
    return "\n".join(out) + "\n"
