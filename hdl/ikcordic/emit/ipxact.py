"""IP-XACT (IEEE 1685-2014) components of the bus wrappers: ``gen/ipxact/ikcordic_axil.xml``
and ``gen/ipxact/ikcordic_wb.xml``, for Vivado's IP packager, Kactus2 or FuseSoC.

Each component has

- the ports of the generated Verilog's module header (``gen/verilog/<design>.v``, read by
  :func:`ikcordic.emit.handoff.parse_ports`), directions and vectors;
- one slave bus interface with its port map: AMBA4 AXI4-Lite (busType
  ``amba.com:AMBA4:AXI4-Lite:r0p0_0``, abstraction ``amba.com:AMBA4:AXI4-Lite_rtl:r0p0_0``,
  logical ports ACLK, AWADDR ... RREADY; ``rst`` is active high, not the bus's ARESETn, so it
  is left out of the map) or Wishbone B4 (busType ``opencores.org:interface:wishbone:b4``,
  abstraction ``opencores.org:interface:wishbone.absDef:b4``, logical ports named as the
  slave's signals in the B4 specification: CLK_I, RST_I, ADR_I, DAT_I, DAT_O, SEL_I, WE_I,
  STB_I, CYC_I, ACK_O, ERR_O, STALL_O). ``irq`` is a plain port;
- the memory map of the 32-bit address map (byte address 4 a, 32-bit registers), every
  register and field of :func:`ikcordic.emit.systemrdl.fields` with access, reset, the
  write-1-to-clear of IRQ_PENDING (modifiedWriteValue oneToClear) and the ERR_CODE values,
  then the float windows as in the SystemRDL's ``ikcordic_bus32``
  (:func:`ikcordic.emit.systemrdl.window_registers`): a binary64 window one register of size
  64 over two words (IP-XACT 2014 has no access width: the address block's width, 32, is
  the bus word), a binary32 one of size 32; on Wishbone, whose ``wb_adr_i`` is the word
  address, the bus interface's addressing is the word, stated in its description (IP-XACT's
  map stays in bytes);
- views and component instantiations for Verilog and VHDL over two file sets (paths relative
  to the XML file: ``../verilog/<design>.v``, ``../vhdl/<design>.vhd``);
- the configuration as parameters (WIDTH, FRAC, ITERATIONS, GUARD_BITS, ADDR_BITS, ROBOT):
  fixed when the HDL was generated (the Verilog has no parameters).

Written with the standard library's ElementTree in a fixed element order, so the bytes are a
function of the register map and the Verilog only.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

from ikcordic import __version__
from ikcordic.coproc.regmap import ERR_CODES, ErrCode, RegisterMap
from ikcordic.cores.fixed import CoreConfig
from ikcordic.emit import EmitError
from ikcordic.emit.handoff import parse_ports
from ikcordic.emit.systemrdl import Field, fields, reset_values, window_registers

__all__ = ["NS", "BUS", "ipxact_path", "component_xml"]

NS = "http://www.accellera.org/XMLSchema/IPXACT/1685-2014"
XSI = "http://www.w3.org/2001/XMLSchema-instance"
#: design -> (interface name, busType VLNV, abstractionType VLNV, physical -> logical)
BUS = {
    "ikcordic_axil": ("s_axil", ("amba.com", "AMBA4", "AXI4-Lite", "r0p0_0"),
                      ("amba.com", "AMBA4", "AXI4-Lite_rtl", "r0p0_0"),
                      lambda port: ("ACLK" if port == "clk" else
                                    port[len("s_axil_"):].upper()
                                    if port.startswith("s_axil_") else None)),
    "ikcordic_wb": ("wb", ("opencores.org", "interface", "wishbone", "b4"),
                    ("opencores.org", "interface", "wishbone.absDef", "b4"),
                    lambda port: ({"clk": "CLK_I", "rst": "RST_I"}.get(port) or
                                  (port[len("wb_"):].upper() if port.startswith("wb_")
                                   else None))),
}
#: Ports of a design that are in no bus interface, and why.
UNMAPPED = {"irq": "interrupt, high while IRQ_PENDING & IRQ_ENABLE is not 0",
            "rst": "synchronous reset, active high"}
_ACCESS = {"ro": "read-only", "rw": "read-write", "wo": "write-only", "rw1c": "read-write"}


def ipxact_path(design: str) -> str:
    return f"ipxact/{design}.xml"


def _el(parent, tag, text=None, **attrib):
    e = ET.SubElement(parent, f"{{{NS}}}{tag}", attrib)
    if text is not None:
        e.text = str(text)
    return e


def _vlnv(parent, tag, vlnv):
    e = ET.SubElement(parent, f"{{{NS}}}{tag}")
    for k, v in zip(("vendor", "library", "name", "version"), vlnv):
        e.set(k, v)
    return e


def _hex(v: int) -> str:
    return f"'h{v:X}"


def _bus_interface(root, design, ports):
    name, bus_type, abstraction, logical = BUS[design]
    bis = _el(root, "busInterfaces")
    bi = _el(bis, "busInterface")
    _el(bi, "name", name)
    word = design == "ikcordic_wb"
    _el(bi, "description", "the co-processor's registers, one per 32-bit word"
        + ("; wb_adr_i is the word address (register byte address / 4)" if word else
           "; byte addresses, the two low bits ignored"))
    _vlnv(bi, "busType", bus_type)
    ats = _el(bi, "abstractionTypes")
    at = _el(ats, "abstractionType")
    _vlnv(at, "abstractionRef", abstraction)
    pms = _el(at, "portMaps")
    for p in ports:
        log = logical(p.name)
        if log is None or (design == "ikcordic_axil" and p.name == "rst"):
            if p.name not in UNMAPPED:
                raise EmitError("ipxact", f"{design}: port {p.name} belongs to no bus "
                                          "interface and is not a known extra port")
            continue
        pm = _el(pms, "portMap")
        _el(_el(pm, "logicalPort"), "name", log)
        _el(_el(pm, "physicalPort"), "name", p.name)
    slave = _el(bi, "slave")
    _el(slave, "memoryMapRef", memoryMapRef="registers")


def _field(reg, f: Field):
    fe = _el(reg, "field")
    _el(fe, "name", f.name)
    _el(fe, "description", f.desc)
    _el(fe, "bitOffset", f.lsb)
    if f.reset is not None:
        _el(_el(_el(fe, "resets"), "reset"), "value", _hex(f.reset))
    _el(fe, "bitWidth", f.width)
    _el(fe, "volatile", "false" if f.constant or f.access in ("rw", "wo") else "true")
    _el(fe, "access", _ACCESS[f.access])
    if f.enum:
        evs = _el(fe, "enumeratedValues")
        for c in ErrCode:
            ev = _el(evs, "enumeratedValue")
            _el(ev, "name", c.name)
            _el(ev, "description", ERR_CODES[int(c)])
            _el(ev, "value", int(c))
    if f.access == "rw1c":
        _el(fe, "modifiedWriteValue", "oneToClear")


def _register(ab, name: str, desc: str, offset: int, size: int, flds: list[Field]):
    reg = _el(ab, "register")
    _el(reg, "name", name)
    _el(reg, "description", desc)
    _el(reg, "addressOffset", _hex(offset))
    _el(reg, "size", size)
    for f in flds:
        _field(reg, f)


def _memory_map(root, rm: RegisterMap, robot_checksum: int):
    resets = reset_values(rm, robot_checksum)
    mms = _el(root, "memoryMaps")
    mm = _el(mms, "memoryMap")
    _el(mm, "name", "registers")
    ab = _el(mm, "addressBlock")
    _el(ab, "name", "registers")
    _el(ab, "description", f"{rm.cfg.fmt.name} registers; register word address a is at "
                           "byte address 4 a, a float window at native address a at byte "
                           "address 4 bus32_word(a) (ikcordic.coproc.regmap)")
    _el(ab, "baseAddress", "0")
    _el(ab, "range", _hex(4 << rm.addr_bits))
    _el(ab, "width", "32")
    _el(ab, "usage", "register")
    for r in rm.registers:
        _register(ab, r.name, f"{r.doc} [{r.access}, {r.format}]", 4 * r.addr, 32,
                  fields(rm, r, resets[r.name], 32, True))
    for w in window_registers(rm, True, resets):
        _register(ab, w.name, w.desc, w.offset, w.regwidth, [w.field])
    _el(mm, "addressUnitBits", "8")


def _model(root, design, ports):
    model = _el(root, "model")
    views = _el(model, "views")
    for lang in ("verilog", "vhdl"):
        v = _el(views, "view")
        _el(v, "name", lang)
        _el(v, "envIdentifier", ":*Simulation:")
        _el(v, "envIdentifier", ":*Synthesis:")
        _el(v, "componentInstantiationRef", f"{lang}_implementation")
    insts = _el(model, "instantiations")
    for lang, language in (("verilog", "Verilog"), ("vhdl", "VHDL")):
        ci = _el(insts, "componentInstantiation")
        _el(ci, "name", f"{lang}_implementation")
        _el(ci, "language", language)
        _el(ci, "moduleName", design)
        if lang == "vhdl":
            _el(ci, "architectureName", "rtl")
        _el(_el(ci, "fileSetRef"), "localName", f"{lang}_files")
    pe = _el(model, "ports")
    for p in ports:
        port = _el(pe, "port")
        _el(port, "name", p.name)
        if p.name in UNMAPPED:
            _el(port, "description", UNMAPPED[p.name])
        wire = _el(port, "wire")
        _el(wire, "direction", {"input": "in", "output": "out", "inout": "inout"}[p.direction])
        if p.width > 1:
            vec = _el(_el(wire, "vectors"), "vector")
            _el(vec, "left", p.width - 1)
            _el(vec, "right", 0)


def _file_sets(root, design):
    fss = _el(root, "fileSets")
    for lang, path, ftype in (("verilog", f"../verilog/{design}.v", "verilogSource"),
                              ("vhdl", f"../vhdl/{design}.vhd", "vhdlSource-93")):
        fs = _el(fss, "fileSet")
        _el(fs, "name", f"{lang}_files")
        fe = _el(fs, "file")
        _el(fe, "name", path)
        _el(fe, "fileType", ftype)
        _el(fe, "logicalName", "work")


def _parameters(root, cfg: CoreConfig, rm: RegisterMap, robot_name: str):
    ps = _el(root, "parameters")
    values = [("WIDTH", cfg.width, "fixed-point width (bits)"),
              ("FRAC", cfg.frac, "fraction bits"),
              ("ITERATIONS", cfg.iterations, "CORDIC iterations"),
              ("GUARD_BITS", cfg.guard_bits, "CORDIC guard bits"),
              ("ADDR_BITS", rm.addr_bits, "register word address bits"),
              ("ROBOT", f'"{robot_name}"', "robot whose constants are built in")]
    for name, value, what in values:
        p = ET.SubElement(ps, f"{{{NS}}}parameter",
                          {"parameterId": name.lower(), "resolve": "immediate",
                           "type": "string" if isinstance(value, str) else "int"})
        _el(p, "name", name)
        _el(p, "description", f"{what}; fixed when the HDL was generated")
        _el(p, "value", value)


def component_xml(design: str, verilog: str, rm: RegisterMap, cfg: CoreConfig,
                  robot_name: str, robot_checksum: int) -> str:
    """The IP-XACT 1685-2014 component of ``design`` (a key of :data:`BUS`)."""
    if design not in BUS:
        raise EmitError("ipxact", f"no IP-XACT bus interface for design {design!r} "
                                  f"(known: {', '.join(BUS)})")
    ports = parse_ports(verilog, design)
    ET.register_namespace("ipxact", NS)
    ET.register_namespace("xsi", XSI)
    root = ET.Element(f"{{{NS}}}component",
                      {f"{{{XSI}}}schemaLocation": f"{NS} {NS}/index.xsd"})
    for tag, text in (("vendor", "ikcordic"), ("library", "ikcordic"), ("name", design),
                      ("version", __version__)):
        _el(root, tag, text)
    _bus_interface(root, design, ports)
    _memory_map(root, rm, robot_checksum)
    _model(root, design, ports)
    _file_sets(root, design)
    _el(root, "description", f"{design}: the ikcordic CORDIC inverse-kinematics co-processor "
                             f"behind {'AXI4-Lite' if design.endswith('axil') else 'Wishbone B4 (pipelined)'}, "
                             f"{cfg.fmt.name}, robot {robot_name}. Generated by ikcordic "
                             f"{__version__} (make generate); do not edit.")
    _parameters(root, cfg, rm, robot_name)
    ET.indent(root, "  ")
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            + ET.tostring(root, encoding="unicode") + "\n")
