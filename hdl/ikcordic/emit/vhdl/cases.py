"""``$pmux`` cells: a case decode as a selected signal assignment, otherwise a ``when ... else``
chain; either with a comment per ROM word where the writer was told what the words mean."""

import re

from ikcordic.emit.vhdl.netlist import const_value, is_const, param


class Cases:
    """Part of the writer. ``rom_of`` maps the bits of a register's D input to the register's
    name, for the registers ``annotate`` describes; the ``$pmux`` driving those bits is the
    ROM whose words get a comment."""

    def _rom_comment(self, rom: str, at, alt) -> str | None:
        """The comment on one alternative of ROM ``rom`` (at address ``at`` if known), if the
        alternative is a constant word."""
        if not (rom and is_const(alt)):
            return None
        where = f"{rom} {at}: " if at is not None else f"{rom}: "
        return f"-- {where}{self.annotate[rom](const_value(alt))}"

    def _pmux_chain(self, cell: dict) -> str:
        """A vector ``$pmux`` as a ``when ... else`` chain."""
        conn = cell["connections"]
        w = param(cell, "WIDTH")
        rom = self.rom_of.get(tuple(conn["Y"]))
        parts = []
        for k, s in enumerate(conn["S"]):
            alt = conn["B"][k * w:(k + 1) * w]
            comment = self._rom_comment(rom, self._compared_with(s) if rom else None, alt)
            if comment:
                parts.append(comment)
            parts.append(f"{self.vec(alt)} when {self.bit(s)} = '1' else")
        return "\n      ".join(parts + [self.vec(conn["A"])])

    def _cell_of_bit(self, bit):
        d = self.driver.get(bit)
        return self.cell_of.get(d[1]) if d and d[0] == "pbit" else None

    def _decoded(self, bit):
        """(subject bits, values) if ``bit`` is "subject == one of values" for constants:
        ``$eq`` with a constant, ``$logic_not`` (== 0), or a ``$reduce_or`` of such terms on
        one subject (a case with several choices); None otherwise."""
        cell = self._cell_of_bit(bit)
        if cell is None:
            return None
        ports, t = cell["connections"], cell["type"]
        if t == "$logic_not":
            return tuple(ports["A"]), [0]
        if t == "$reduce_or":
            terms = [self._decoded(b) for b in ports["A"]]
            if not terms or None in terms or len({subj for subj, _ in terms}) != 1:
                return None
            return terms[0][0], [v for _, vs in terms for v in vs]
        if t != "$eq" or param(cell, "A_SIGNED", 0) or param(cell, "B_SIGNED", 0):
            return None
        const = [p for p in ("A", "B") if is_const(ports[p])]
        if len(const) != 1:
            return None
        subject, value = ports["B" if const[0] == "A" else "A"], "".join(ports[const[0]])
        if len(value) > len(subject) or "x" in value or "z" in value:
            return None
        return tuple(subject), [int(value[::-1], 2)]

    def _selected(self, cell: dict) -> str | None:
        """A ``$pmux`` whose selects each compare one whole signal with constants (an address
        decode, a case ROM) as a selected signal assignment (``with s select``): its choices
        exclude each other, which a ``when ... else`` chain does not tell a synthesis tool
        (XST would build a priority chain). None if the form does not apply."""
        conn = cell["connections"]
        decoded = [self._decoded(s) for s in conn["S"]]
        if None in decoded or len({subj for subj, _ in decoded}) != 1:
            return None
        values = [v for _, vs in decoded for v in vs]
        if len(set(values)) != len(values):
            return None
        subject = decoded[0][0]
        name = self.vec(list(subject))
        if not re.fullmatch(r"[A-Za-z]\w*", name):     # VHDL-93: a locally static subtype
            return None
        w, one = len(subject), len(conn["Y"]) == 1
        rom = self.rom_of.get(tuple(conn["Y"]))
        width = param(cell, "WIDTH")
        lines = [f"  with {name} select {cell['_sig']} <="]
        for k, (_, vs) in enumerate(decoded):
            alt = conn["B"][k * width:(k + 1) * width]
            comment = self._rom_comment(rom, vs[0], alt)
            if comment:
                lines.append(f"      {comment}")
            text = self.bit(alt[0]) if one else self.vec(alt)
            lines.append(f"      {text} when " + " | ".join(f'"{v:0{w}b}"' for v in vs) + ",")
        other = self.bit(conn["A"][0]) if one else self.vec(conn["A"])
        lines.append(f"      {other} when others;")
        return "\n".join(lines)

    def _compared_with(self, bit) -> int | None:
        """The constant a select bit compares a signal with (the address of a ROM word)."""
        cell = self._cell_of_bit(bit)
        if cell is None or cell["type"] != "$eq":
            return None
        for port in ("A", "B"):
            if is_const(cell["connections"][port]):
                return const_value(cell["connections"][port])
        return None
