"""Instances of kept submodules (the cores inside the top): an entity instantiation each, its
ports mapped to signals of the ports' own types."""

from ikcordic.emit.tool import EmitError
from ikcordic.emit.vhdl.exprs import simplify
from ikcordic.emit.vhdl.layout import wrap_line


class Instances:
    """Part of the writer: ``entities`` maps a kept submodule to ``(its entity, its ports,
    their Verilog names)``; ``instances`` an instance cell to ``(label, entity, [(port,
    actual)])``; ``inst_sigs`` a signal at an instance port to ``(width, signed)``."""

    def _instance_outputs(self, cname: str, cell: dict):
        """A signal of the port's own type per output port of the instance, which drives the
        net bits the port drives; the instance's label is the Verilog instance name."""
        entity, ports, vport = self.entities[cell["type"]]
        label = self.names.claim(cname)
        actuals = []
        for pname, direction, width, signed, _ in ports:
            if direction != "output":
                continue
            sig = self.names.claim(f"{label}_{pname}")
            self.inst_sigs[sig] = (width, signed)
            self.ffs.add(sig)         # read like a register: from another block
            for i, b in enumerate(cell["connections"][vport.get(pname, pname)]):
                if not isinstance(b, int):
                    raise EmitError("vhdl", f"instance {cname}: output {pname} drives a "
                                    "constant")
                self.driver[b] = ("pbit", sig) if width == 1 else ("pvec", sig, i, signed)
            actuals.append((pname, sig))
        self.instances[cname] = (label, entity, actuals)

    def _instance_inputs(self, cname: str, cell: dict):
        """Each input port mapped to a signal: a 1-bit one read from a port or 1-bit signal
        directly (the clock must not pass through an assignment: a delta cycle later than the
        registers outside, the core would sample their new values), any other through a
        signal of the port's type assigned from the net (VHDL-93 maps names, not
        expressions)."""
        label, _, actuals = self.instances[cname]
        _, ports, vport = self.entities[cell["type"]]
        for pname, direction, width, signed, _ in ports:
            if direction != "input":
                continue
            bits = cell["connections"][vport.get(pname, pname)]
            if width == 1 and isinstance(bits[0], int) and self.driver.get(bits[0],
                                                                           ("",))[0] == "pbit":
                actuals.append((pname, self.bit(bits[0])))
                continue
            sig = self.names.claim(f"{label}_{pname}")
            self.inst_sigs[sig] = (width, signed)
            with self.reading() as reads:
                if width == 1:
                    expr = self.bit(bits[0])
                else:
                    expr = self.vec(bits)
                    expr = f"signed({expr})" if signed else expr
            self.deps[sig] = reads
            self.comb.append((sig, wrap_line(f"  {sig} <= {simplify(expr)};")))
            actuals.append((pname, sig))
        order = {p[0]: k for k, p in enumerate(ports)}
        actuals.sort(key=lambda a: order[a[0]])

    def _instantiations(self) -> list[str]:
        out = []
        for label, entity, actuals in self.instances.values():
            out += ["", f"  -- {label}: its own entity, {entity}",
                    f"  {label} : entity work.{entity}", "    port map ("]
            out.append(",\n".join(f"      {p} => {a}" for p, a in actuals))
            out.append("    );")
        return out
