"""The writer of one entity: the netlist module's ports and cells, named, then written."""

from ikcordic.emit.tool import EmitError
from ikcordic.emit.vhdl.cases import Cases
from ikcordic.emit.vhdl.cells import CellTemplates
from ikcordic.emit.vhdl.exprs import Expressions, simplify
from ikcordic.emit.vhdl.instances import Instances
from ikcordic.emit.vhdl.layout import wrap_line
from ikcordic.emit.vhdl.memories import Memories
from ikcordic.emit.vhdl.naming import (Namer, derived_names, is_anonymous,
                                       is_vhdl_identifier)
from ikcordic.emit.vhdl.netlist import (FF_TYPES, MEM, cell_output, init_bits, param,
                                        public_nets, register_nets)
from ikcordic.emit.vhdl.registers import Registers
from ikcordic.emit.vhdl.text import Text


class Writer(Expressions, CellTemplates, Cases, Registers, Memories, Instances, Text):
    """One netlist module as one VHDL entity. The parts (each in its own module) share the
    state set up here; :meth:`build` returns the text."""

    def __init__(self, module: dict, top: str, annotate: dict | None = None,
                 entities: dict | None = None, source: str | None = None):
        self.top = top
        self.source = source      # the Verilog module, if its name is not the entity's
        # kept submodule -> (its entity, its Writer's ports, their Verilog names)
        self.entities = entities or {}
        self.instances = {}    # instance cell name -> (label, entity, [(port, actual)])
        self.inst_sigs = {}    # signal at an instance port -> (width, signed)
        self.annotate = annotate or {}   # register name -> describe(value) for its ROM
        self.rom_of = {}       # bits of a register's D input -> the register's name
        self.cell_of = {}      # signal name -> the cell that drives it
        self.mod = module
        self.names = Namer([top, *(e[0] for e in self.entities.values())])
        self.decls = []        # (name, width, init or None)
        self.comb = []         # (signal, statement text)
        self.ff_groups = {}    # control key -> list of (name, reset value, d expression)
        self.need_xor = False
        self.need_bit = False
        self._reads = None     # while a statement is written: the signals it reads
        self.deps = {}         # comb signal -> the signals its statement reads
        self.ff_deps = {}      # register -> the signals its D input reads
        self.ffs = set()       # register signal names (and block-RAM read data)
        self.mems = []         # (array name, type name, depth, width, init rows, process text)
        self.driver = {}       # bit id -> ("sig", name, index) | ("pvec", name, index, signed)
        #                                 | ("pbit", name)
        self.net_bits = {}     # signal of a register net -> the net's bits
        self.sig_width = {}    # signal driven by a cell -> its width
        self._ports()

    # -- ports ---------------------------------------------------------------------------------
    def _ports(self):
        self._port_names()
        self.ports = []
        vhdl_name = {v: k for k, v in self.verilog_port.items()}
        for vname, port in self.mod["ports"].items():
            name = vhdl_name.get(vname, vname)
            if port["direction"] not in ("input", "output"):
                raise EmitError("vhdl", f"port {name}: {port['direction']} ports are not "
                                "supported")
            self.names.reserve(name)
            width, signed = len(port["bits"]), bool(port.get("signed"))
            self.ports.append((name, port["direction"], width, signed, port["bits"]))
            if port["direction"] == "input":
                for i, bit in enumerate(port["bits"]):
                    if isinstance(bit, int):
                        self.driver[bit] = (("pbit", name) if width == 1
                                            else ("pvec", name, i, signed))

    def _port_names(self):
        """``verilog_port``: port name in the VHDL -> in the Verilog. A kept submodule's ports
        are nobody's interface: a name Amaranth made up for a port that is an expression
        (port$2$0) gets a legal spelling; the top's must be kept."""
        ports = self.mod["ports"]
        self.verilog_port = {}
        if self.source is not None:
            for n in ports:
                if is_vhdl_identifier(n):
                    self.names.reserve(n)
            for n in ports:
                self.verilog_port[n if is_vhdl_identifier(n) else self.names.claim(n)] = n
        bad = [n for n in ports
               if not is_vhdl_identifier(n) and n not in self.verilog_port.values()]
        if bad:
            raise EmitError(
                "vhdl", f"module {self.top}: port name(s) {', '.join(bad)} are not legal VHDL "
                "identifiers (letters, digits and single inner underscores, starting with a "
                "letter, not a reserved word); the VHDL must keep the Verilog port names, so "
                "rename them in the Amaranth design (a stream member at the top level comes out "
                "as 'x__payload': give the top flat members instead)")
        seen = {}
        for n in ports:
            if n.lower() in seen:
                raise EmitError("vhdl", f"module {self.top}: ports {seen[n.lower()]} and {n} "
                                "differ only in case, which VHDL does not distinguish")
            seen[n.lower()] = n

    # -- the netlist ---------------------------------------------------------------------------
    def build(self) -> str:
        cells = self.mod["cells"]
        outputs = [(cname, cells[cname], cell_output(cname, cells[cname]))
                   for cname in sorted(cells) if cells[cname]["type"] not in self.entities]
        self._name_outputs(outputs)
        insts = [(c, cells[c]) for c in sorted(cells) if cells[c]["type"] in self.entities]
        for cname, cell in insts:
            self._instance_outputs(cname, cell)
        for cname, cell in insts:
            self._instance_inputs(cname, cell)
        for cname, cell, out in outputs:
            self._write_cell(cname, cell)
        return self._text()

    def _name_outputs(self, outputs):
        """Name every cell output (public names before generated ones) and declare it."""
        netnames = self.mod["netnames"]
        port_bits = {tuple(p[4]): p[0] for p in self.ports}
        # A readable name for a cell output is a public net with exactly those bits.
        by_bits = {}
        for name, net in public_nets(netnames, self.mod["ports"]):
            by_bits.setdefault(tuple(net["bits"]), name)
        init = init_bits(netnames)
        reg_nets = register_nets(outputs, netnames, by_bits, self.mod["ports"])
        named = []
        for cname, cell, out in outputs:
            bits = tuple(cell["connections"][out])
            public = by_bits.get(bits) or reg_nets.get(cname, (None,))[0]
            named.append((public is None, public or "", cname, cell, out, bits))
        named.sort(key=lambda t: t[:3])
        # the logic that computes a named register's next value is named after it
        d_of = {tuple(c["connections"]["D"]): c for cn, c, _ in outputs
                if c["type"] in FF_TYPES and cn not in reg_nets}
        derived = derived_names(outputs, by_bits, port_bits,
                                {c: n for c, (n, _) in reg_nets.items()})
        net_sig = {}     # register net -> its signal
        for anonymous, public, cname, cell, out, bits in named:
            if cname in reg_nets:
                self._register_slices(cell, *reg_nets[cname], net_sig, netnames, init)
                continue
            if cell["type"] == MEM and not public:
                public = param(cell, "MEMID").lstrip("\\") + "_rdata"
            sig = self._signal_name(cname, cell, public, bits, port_bits, d_of, derived)
            self._declare(cname, cell, sig, bits, init)

    def _signal_name(self, cname, cell, public, bits, port_bits, d_of, derived) -> str:
        """The source's name; else a port's it feeds or comes from, the register's it computes
        the next value of, one derived from its reader; else a generated one."""
        is_ff = cell["type"] in FF_TYPES
        ff = d_of.get(bits)
        if public:
            return self.names.claim(public)
        if bits in port_bits:
            return self.names.claim(port_bits[bits] + ("_reg" if is_ff else "_int"))
        if not is_ff and ff is not None and not is_anonymous(ff.get("_sig", "r0")):
            return self.names.claim(ff["_sig"] + "_next")
        if cname in derived:
            return self.names.claim(derived[cname])
        return self.names.fresh("r" if is_ff else "t")

    def _declare(self, cname, cell, sig, bits, init):
        """``sig`` drives the cell's output bits; declared with the register's initial value
        if every bit has one."""
        is_ff = cell["type"] in FF_TYPES
        cell["_sig"] = sig
        self.cell_of[sig] = cell
        if is_ff and sig in self.annotate:
            self.rom_of[tuple(cell["connections"]["D"])] = sig
        self.sig_width[sig] = len(bits)
        for i, b in enumerate(bits):
            if not isinstance(b, int):
                raise EmitError("vhdl", f"cell {cname} drives a constant")
            # a 1-bit signal is a std_logic, read like a 1-bit port
            self.driver[b] = ("pbit", sig) if len(bits) == 1 else ("sig", sig, i)
        value = None
        if is_ff and all(isinstance(b, int) and b in init for b in bits):
            value = "".join(init[b] for b in reversed(bits))
        self.decls.append((sig, len(bits), value))

    def _write_cell(self, cname: str, cell: dict):
        if cell["type"] in FF_TYPES:
            self.ffs.add(cell["_sig"])
            self._ff(cname, cell)
        elif cell["type"] == MEM:
            self.ffs.add(cell["_sig"])
            self._mem(cname, cell)
        else:
            with self.reading() as reads:
                stmt = self._selected(cell) if cell["type"] == "$pmux" else None
                if not stmt:
                    expr = simplify(self._comb_assigned(cname, cell))
                    sep = "\n      " if expr.startswith("--") else " "
                    stmt = f"  {cell['_sig']} <={sep}{expr};"
            self.deps[cell["_sig"]] = reads
            self.comb.append((cell["_sig"], wrap_line(stmt)))
