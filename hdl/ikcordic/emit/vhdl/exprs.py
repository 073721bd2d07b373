"""VHDL expressions for netlist bits and SigSpecs, by what drives each bit."""

import re
from contextlib import contextmanager

from ikcordic.emit.tool import EmitError
from ikcordic.emit.vhdl.netlist import const_text

_DOUBLE_CAST = re.compile(r"(?<![A-Za-z0-9_])signed\(unsigned\(([A-Za-z][A-Za-z0-9_]*"
                          r"(?:\(\d+ downto \d+\))?)\)\)")


def simplify(expr: str) -> str:
    """``signed(unsigned(a))`` of a signed port (or a slice of one) is just ``a``."""
    return _DOUBLE_CAST.sub(r"\1", expr)


def ext(expr: str, width: int, signed: bool, to: int) -> str:
    """Extend (by sign or zero) or truncate an unsigned expression to ``to`` bits."""
    if width == to:
        return expr
    lit = re.fullmatch(r"unsigned'\(\"([01]+)\"\)", expr)
    if lit:
        bits = lit.group(1)
        fill = bits[0] if signed else "0"
        bits = bits.rjust(to, fill)[-to:]
        return f"unsigned'(\"{bits}\")"
    if signed and to > width:
        return f"unsigned(resize(signed({expr}), {to}))"
    return f"resize({expr}, {to})"


def port_type(width: int, signed: bool) -> str:
    if width == 1:
        return "std_logic"
    return f"{'signed' if signed else 'unsigned'}({width - 1} downto 0)"


class Expressions:
    """Part of the writer: reading net bits. ``driver`` maps a bit to what drives it:
    ``("sig", name, index)``, ``("pvec", name, index, signed)`` (a vector port, or a signal of
    a port's type) or ``("pbit", name)`` (a std_logic); while a statement is written
    (:meth:`reading`) the signals it reads are collected."""

    @contextmanager
    def reading(self):
        """Collect the signals the expressions built inside read, into the set yielded."""
        self._reads = reads = set()
        try:
            yield reads
        finally:
            self._reads = None

    def bit(self, b) -> str:
        """A std_logic expression for one bit."""
        if isinstance(b, str):
            return f"'{const_text(b, 1)}'"
        d = self._drv(b)
        if d[0] == "pbit":
            return d[1]
        return f"{d[1]}({d[2]})"

    def _drv(self, b):
        try:
            d = self.driver[b]
        except KeyError:
            raise EmitError("vhdl", f"module {self.top}: net bit {b} has no driver") from None
        if self._reads is not None and d[0] in ("sig", "pbit"):
            self._reads.add(d[1])
        return d

    def vec(self, bits) -> str:
        """An unsigned expression of length len(bits) for a Yosys SigSpec (LSB first)."""
        runs = self._runs(bits)
        pieces = [self._piece(r, len(runs) > 1) for r in reversed(runs)]
        if len(pieces) == 1:
            kind, text = pieces[0]
            if kind == "vec":
                return text
            if kind == "lit":
                return f"unsigned'({text})"
            return f"unsigned'(0 => {text})"
        return "unsigned'(" + " & ".join(t for _, t in pieces) + ")"

    def _runs(self, bits) -> list:
        """The SigSpec as runs, LSB first: ``[kind, name, lo, hi, signed]`` of consecutive
        bits of one signal, ``["const", text]`` or ``["pbit", name]``."""
        runs = []
        for b in bits:
            if isinstance(b, str):
                c = const_text(b, 1)
                if runs and runs[-1][0] == "const":
                    runs[-1][1] = c + runs[-1][1]
                else:
                    runs.append(["const", c])
                continue
            d = self._drv(b)
            if d[0] == "pbit":
                runs.append(["pbit", d[1]])
                continue
            kind, name, index = d[0], d[1], d[2]
            last = runs[-1] if runs else None
            if last and last[0] == kind and last[1] == name and self._follows(name, last[3], b,
                                                                               index):
                last[3] += 1
            else:
                runs.append([kind, name, index, index, d[3] if kind == "pvec" else False])
        return runs

    def _piece(self, run, several: bool) -> tuple[str, str]:
        """One run as ``(kind, text)``: a literal, an element or a vector (slice)."""
        if run[0] == "const":
            return "lit", f'"{run[1]}"'
        if run[0] == "pbit":
            return "elem", run[1]
        kind, name, lo, hi, signed = run
        full = lo == 0 and hi == self._width_of(kind, name) - 1
        if lo == hi and not full and several:
            return "elem", f"{name}({lo})"
        text = name if full else f"{name}({hi} downto {lo})"
        if kind == "pvec" and signed:
            text = f"unsigned({text})"
        return "vec", text

    def _follows(self, name: str, at: int, bit, index: int) -> bool:
        """Bit ``bit`` (driven as ``name(index)``) is ``name(at + 1)``: the next index, or in a
        register net (:func:`netlist.register_nets`) the next bit of the net, which may repeat
        one."""
        net = self.net_bits.get(name)
        return index == at + 1 or (net is not None and at + 1 < len(net) and net[at + 1] == bit)

    def _width_of(self, kind, name):
        if kind == "pvec":
            if name in self.inst_sigs:
                return self.inst_sigs[name][0]
            return next(p[2] for p in self.ports if p[0] == name)
        return self.sig_width[name]
