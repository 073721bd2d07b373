"""Flip-flop cells as XST's flip-flop templates: one clocked process per set of controls
(clock, reset, enable), synchronous reset over enable as Amaranth means it."""

from ikcordic.emit.tool import EmitError
from ikcordic.emit.vhdl.netlist import const_text, param

_WITH_EN = ("$dffe", "$sdffe", "$sdffce", "$adffe")
_WITH_SRST = ("$sdff", "$sdffe", "$sdffce")
_WITH_ARST = ("$adff", "$adffe")


class Registers:
    """Part of the writer: ``ff_groups`` maps a register's controls to the assignments
    ``(target, reset value, d expression)`` of the process that has them."""

    def _ff(self, cname: str, cell: dict):
        key, reset = self._controls(cname, cell)
        group = tuple(sorted(key.items()))
        sig = cell["_sig"]
        with self.reading() as reads:
            assigns = self._ff_assignments(cell, sig, reset)
        self.ff_deps.setdefault(sig, set()).update(reads)
        self.ff_groups.setdefault(group, []).extend(assigns)

    def _controls(self, cname: str, cell: dict):
        """The register's controls, ``{"clk": (signal, polarity), "en": ..., "srst": ...,
        "order": ..., "arst": ...}``, and its reset value (bits, MSB first) or None."""
        t = cell["type"]
        conn = cell["connections"]
        width = param(cell, "WIDTH")

        def ctrl(port, pol):
            bit = conn[port][0]
            if isinstance(bit, str):
                raise EmitError("vhdl", f"cell {cname} ({t}): constant {port}")
            return (self.bit(bit), "1" if param(cell, pol) else "0")

        key = {"clk": ctrl("CLK", "CLK_POLARITY")}
        if t in _WITH_EN:
            key["en"] = ctrl("EN", "EN_POLARITY")
        reset = None
        if t in _WITH_SRST:
            key["srst"] = ctrl("SRST", "SRST_POLARITY")
            key["order"] = "en_first" if t == "$sdffce" else "rst_first"
            reset = const_text(str(cell["parameters"]["SRST_VALUE"]), width)
        if t in _WITH_ARST:
            key["arst"] = ctrl("ARST", "ARST_POLARITY")
            reset = const_text(str(cell["parameters"]["ARST_VALUE"]), width)
        return key, reset

    def _ff_assignments(self, cell: dict, sig: str, reset) -> list:
        """The register's own signal, or for part of a register net a slice of the net's
        signal per run of bits (:meth:`_register_slices`)."""
        conn = cell["connections"]
        width = param(cell, "WIDTH")
        if "_slices" not in cell:
            d = self.bit(conn["D"][0]) if width == 1 else self.vec(conn["D"])
            return [(sig, reset, d)]
        assigns = []
        for lo, js in cell["_slices"]:
            r = reset and "".join(reset[width - 1 - j] for j in reversed(js))
            if len(js) == 1:
                target = f"{sig}({lo})"
            elif len(js) == self.sig_width[sig]:
                target = sig
            else:
                target = f"{sig}({lo + len(js) - 1} downto {lo})"
            d = (self.bit(conn["D"][js[0]]) if len(js) == 1
                 else self.vec([conn["D"][j] for j in js]))
            assigns.append((target, r, d))
        return assigns

    def _register_slices(self, cell: dict, net: str, places: list, net_sig: dict,
                         netnames: dict, init: dict):
        """Register ``cell`` as part of the signal of register net ``net``
        (:func:`netlist.register_nets`), declared once, with its initial value if every bit
        has one; ``places``: the net's bit index for each bit of the register, first
        occurrence."""
        bits = netnames[net]["bits"]
        if net not in net_sig:
            net_sig[net] = sig = self.names.claim(net)
            self.sig_width[sig] = len(bits)
            value = ("".join(init[b] for b in reversed(bits))
                     if all(b in init for b in bits) else None)
            self.decls.append((sig, len(bits), value))
            self.net_bits[sig] = bits
        sig = net_sig[net]
        cell["_sig"] = sig
        for b, i in zip(cell["connections"]["Q"], places):
            self.driver[b] = ("sig", sig, i)
        # each bit of the net from the register bit that drives it: per run of the net's bits
        # this register drives, (net lo, the register bit of each)
        q = {b: j for j, b in enumerate(cell["connections"]["Q"])}
        runs = []
        for i, b in enumerate(bits):
            if b in q:
                if runs and runs[-1][0] + len(runs[-1][1]) == i:
                    runs[-1][1].append(q[b])
                else:
                    runs.append((i, [q[b]]))
        cell["_slices"] = runs


def process(key: dict, regs: list) -> list[str]:
    """The clocked process of the registers ``regs`` (``(target, reset, d)``) that share the
    controls ``key`` (:meth:`Registers._controls`)."""
    clk, clk_pol = key["clk"]
    edge = f"{'rising' if clk_pol == '1' else 'falling'}_edge({clk})"
    sens = [clk] + ([key["arst"][0]] if "arst" in key else [])
    text = [f"  process ({', '.join(sens)}) is", "  begin"]
    if "arst" in key:
        sig, pol = key["arst"]
        text += [f"    if {sig} = '{pol}' then"] + _assign("      ", regs, _reset)
        text += [f"    elsif {edge} then"]
    else:
        text += [f"    if {edge} then"]
    text += _clocked_body(key, regs, "      ")
    text += ["    end if;", "  end process;"]
    return text


def _clocked_body(key: dict, regs: list, ind: str) -> list[str]:
    """What happens at the clock edge: synchronous reset and enable, in the cell's order."""
    en = key.get("en")
    srst = key.get("srst")
    i2 = ind + "  "
    if srst and en and key["order"] == "en_first":
        return ([f"{ind}if {en[0]} = '{en[1]}' then", f"{i2}if {srst[0]} = '{srst[1]}' then"]
                + _assign(i2 + "  ", regs, _reset) + [f"{i2}else"]
                + _assign(i2 + "  ", regs, _data) + [f"{i2}end if;", f"{ind}end if;"])
    if srst:
        text = [f"{ind}if {srst[0]} = '{srst[1]}' then"] + _assign(i2, regs, _reset)
        if en:
            text += [f"{ind}elsif {en[0]} = '{en[1]}' then"] + _assign(i2, regs, _data)
        else:
            text += [f"{ind}else"] + _assign(i2, regs, _data)
        return text + [f"{ind}end if;"]
    if en:
        return ([f"{ind}if {en[0]} = '{en[1]}' then"] + _assign(i2, regs, _data)
                + [f"{ind}end if;"])
    return _assign(ind, regs, _data)


def _assign(ind: str, regs: list, value_of) -> list[str]:
    return [f"{ind}{n} <= {value_of(r, d)};" for n, r, d in regs]


def _reset(r, d) -> str:
    return f"'{r}'" if len(r) == 1 else f'"{r}"'


def _data(r, d) -> str:
    return d
