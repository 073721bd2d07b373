"""``$mem_v2`` cells as XST's inferred block-RAM template; any other memory is refused."""

from ikcordic.emit.tool import EmitError
from ikcordic.emit.vhdl.netlist import param


def _check_ports(what: str, cell: dict):
    """One write port and one synchronous read port on the same clock, neither transparent,
    no reset on the read port, one write enable for all bits."""
    p = lambda n, d=None: param(cell, n, d)  # noqa: E731
    conn = cell["connections"]
    if p("RD_PORTS") != 1 or p("WR_PORTS") != 1:
        raise EmitError("vhdl", f"{what}: only one read and one write port are supported")
    if not (p("RD_CLK_ENABLE") & 1) or p("RD_TRANSPARENCY_MASK", 0) or \
            any(isinstance(b, int) for b in conn["RD_ARST"] + conn["RD_SRST"]) or \
            "1" in str(p("RD_ARST", "0")) + str(p("RD_SRST", "0")):
        raise EmitError("vhdl", f"{what}: the read port must be synchronous, without reset "
                        "or transparency")
    if not (p("WR_CLK_ENABLE") & 1) or conn["RD_CLK"] != conn["WR_CLK"] or \
            p("RD_CLK_POLARITY") != p("WR_CLK_POLARITY"):
        raise EmitError("vhdl", f"{what}: read and write port must share one clock")
    if len(set(map(str, conn["WR_EN"]))) != 1:
        raise EmitError("vhdl", f"{what}: per-bit write enables are not supported")


def _rows(cell: dict) -> list[str]:
    """The memory's initial words (bits, MSB first), row 0 first, x and z as 0."""
    width, size = param(cell, "WIDTH"), param(cell, "SIZE")
    init = str(cell["parameters"].get("INIT", "0")).replace("x", "0").replace("z", "0")
    init = init.rjust(size * width, "0")
    return [init[len(init) - (i + 1) * width:len(init) - i * width] for i in range(size)]


def declarations(mems) -> list[str]:
    """The array type and the initialised array signal of each memory."""
    out = []
    for name, tname, depth, width, rows, _ in mems:
        out.append(f"  type {tname} is array (0 to {depth - 1}) of "
                   f"unsigned({width - 1} downto 0);")
        nonzero = [f'{i} => "{r}"' for i, r in enumerate(rows) if "1" in r]
        init = ", ".join(nonzero + ["others => (others => '0')"])
        out.append(f"  signal {name} : {tname} := ({init});")
    return out


class Memories:
    """Part of the writer: ``mems`` holds ``(array name, type name, depth, width, init rows,
    process text)`` per memory."""

    def _mem(self, cname: str, cell: dict):
        """A memory with one write port and one synchronous read port on the same clock,
        neither transparent: XST's (and Yosys's) inferred block-RAM template, a read before
        the write in one process (the read returns the old word, as the Verilog does)."""
        memid = param(cell, "MEMID")
        _check_ports(f"memory {cname} ({memid})", cell)
        width = param(cell, "WIDTH")
        depth = 1 << param(cell, "ABITS")  # every address the ports can present is in range
        rows = _rows(cell)
        name = self.names.claim(memid.lstrip("\\"))
        tname = self.names.claim(name + "_t")
        with self.reading() as reads:
            text = self._ram_process(cell, name)
        self.ff_deps[cell["_sig"]] = reads
        self.mems.append((name, tname, depth, width, rows, text))

    def _ram_process(self, cell: dict, name: str) -> list[str]:
        conn = cell["connections"]
        edge = f"{'rising' if param(cell, 'RD_CLK_POLARITY') else 'falling'}_edge"
        clk = self.bit(conn["RD_CLK"][0])

        def when(enable, stmt):     # an enable that is the constant 1 needs no test (and
            if enable == "1":       # '1' = '1' is ambiguous in VHDL)
                return [f"      {stmt}"]
            return [f"      if {self.bit(enable)} = '1' then", f"        {stmt}", "      end if;"]
        return [f"  process ({clk}) is", "  begin", f"    if {edge}({clk}) then",
                *when(conn["WR_EN"][0], f"{name}(to_integer({self.vec(conn['WR_ADDR'])})) <= "
                                        f"{self.vec(conn['WR_DATA'])};"),
                *when(conn["RD_EN"][0],
                      f"{cell['_sig']} <= {name}(to_integer({self.vec(conn['RD_ADDR'])}));"),
                "    end if;", "  end process;"]
