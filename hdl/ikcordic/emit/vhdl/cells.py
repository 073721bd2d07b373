"""Combinational cells as VHDL expressions, each with the cell's exact width and signedness
rules (registers: :mod:`registers`, memories: :mod:`memories`, case decodes: :mod:`cases`)."""

import re

from ikcordic.emit.tool import EmitError
from ikcordic.emit.vhdl.exprs import ext
from ikcordic.emit.vhdl.netlist import param

_BIT_OPS = {"$and": "and", "$or": "or", "$xor": "xor"}
_BITWISE = {"$and": "and", "$or": "or", "$xor": "xor", "$xnor": "xor"}
_SHIFTS = ("$shl", "$sshl", "$shr", "$sshr", "$shift", "$shiftx")
_COMPARE = {"$eq": "=", "$ne": "/=", "$lt": "<", "$le": "<=", "$gt": ">", "$ge": ">="}


def flag(cond: str, yw: int) -> str:
    """A ``yw``-bit 1 or 0 as ``cond`` holds."""
    return f"\"{'0' * (yw - 1)}1\" when {cond} else \"{'0' * yw}\""


class _Operands:
    """A cell's A and B inputs as expressions, with their widths and signedness."""

    def __init__(self, writer, cell: dict):
        conn = cell["connections"]
        self.yw = len(conn["Y"])
        self.aw, self.a_signed = len(conn["A"]), bool(param(cell, "A_SIGNED", 0))
        self.a = writer.vec(conn["A"])
        if "B" in conn and cell["type"] not in _UNARY:
            self.bw, self.b_signed = len(conn["B"]), bool(param(cell, "B_SIGNED", 0))
            self.b = writer.vec(conn["B"])

    def ea(self, width: int, signed=None) -> str:
        return ext(self.a, self.aw, self.a_signed if signed is None else signed, width)

    def eb(self, width: int, signed=None) -> str:
        return ext(self.b, self.bw, self.b_signed if signed is None else signed, width)


_UNARY = ("$pos", "$buf", "$not", "$neg", "$reduce_or", "$reduce_bool", "$logic_not",
          "$reduce_and", "$reduce_xor", "$reduce_xnor")


class CellTemplates:
    """Part of the writer: the right-hand side of a combinational cell's statement."""

    def _comb_assigned(self, cname: str, cell: dict) -> str:
        """The right-hand side for the cell's output signal: an unsigned expression, or for a
        1-bit output a std_logic one (a conditional form keeps its alternatives as bits)."""
        conn = cell["connections"]
        if len(conn["Y"]) != 1:
            return self._comb(cname, cell)
        bitwise = self._one_bit(cell)
        if bitwise is not None:
            return bitwise
        expr = self._comb(cname, cell)
        is_flag = re.fullmatch(r'"1" when (.*) else "0"', expr, flags=re.S)
        if is_flag:
            return f"'1' when {is_flag.group(1)} else '0'"
        if " when " in expr:
            raise EmitError("vhdl", f"cell {cname} ({cell['type']}): a conditional 1-bit "
                            "expression")
        self.need_bit = True
        return f"ikc_bit({expr})"

    def _one_bit(self, cell: dict) -> str | None:
        """A 1-bit mux, not or and/or/xor of single bits, written on std_logic."""
        conn, t = cell["connections"], cell["type"]
        if t == "$mux":
            return (f"{self.bit(conn['B'][0])} when {self.bit(conn['S'][0])} = '1' else "
                    f"{self.bit(conn['A'][0])}")
        if t == "$pmux":
            parts = [f"{self.bit(b)} when {self.bit(sel)} = '1' else"
                     for b, sel in zip(conn["B"], conn["S"])]
            return "\n      ".join(parts + [self.bit(conn["A"][0])])
        a = conn.get("A", [])
        if t == "$not" and len(a) == 1:
            return f"not {self.bit(a[0])}"
        if t in _BIT_OPS and len(a) == 1 and len(conn["B"]) == 1:
            return f"{self.bit(a[0])} {_BIT_OPS[t]} {self.bit(conn['B'][0])}"
        return None

    def _comb(self, cname: str, cell: dict) -> str:
        t = cell["type"]
        conn = cell["connections"]
        if t == "$mux":
            sel = self.bit(conn["S"][0])
            return f"{self.vec(conn['B'])} when {sel} = '1' else {self.vec(conn['A'])}"
        if t == "$pmux":
            return self._pmux_chain(cell)
        ops = _Operands(self, cell)
        if t in _UNARY:
            return self._unary(t, ops)
        if t in ("$logic_and", "$logic_or"):
            op = "and" if t == "$logic_and" else "or"
            return flag(f"({ops.a} /= 0) {op} ({ops.b} /= 0)", ops.yw)
        if t in _BITWISE:
            return self._bitwise(t, ops)
        if t in _SHIFTS:
            return self._shift(cname, t, ops)
        if ops.a_signed != ops.b_signed:
            raise EmitError("vhdl", f"cell {cname} ({t}) mixes signed and unsigned operands")
        if t in ("$add", "$sub", "$mul"):
            return self._arith(t, ops)
        if t in _COMPARE:
            width = max(ops.aw, ops.bw)
            ea, eb = ops.ea(width), ops.eb(width)
            if ops.a_signed:
                ea, eb = f"signed({ea})", f"signed({eb})"
            return flag(f"{ea} {_COMPARE[t]} {eb}", ops.yw)
        raise EmitError("vhdl", f"unsupported cell {cname} of type {t}")

    def _unary(self, t: str, ops: _Operands) -> str:
        a, aw, yw = ops.a, ops.aw, ops.yw
        if t in ("$pos", "$buf"):
            return ops.ea(yw)
        if t == "$not":
            return f"not {ops.ea(yw)}"
        if t == "$neg":
            return f"to_unsigned(0, {yw}) - {ops.ea(yw)}"
        if t in ("$reduce_or", "$reduce_bool"):
            return flag(f"{a} /= 0", yw)
        if t == "$logic_not":
            return flag(f"{a} = 0", yw)
        if t == "$reduce_and":
            return flag(f"{a} = unsigned'(\"{'1' * aw}\")", yw)
        self.need_xor = True                                # $reduce_xor, $reduce_xnor
        return flag(f"ikc_reduce_xor({a}) = '{1 if t == '$reduce_xor' else 0}'", yw)

    @staticmethod
    def _bitwise(t: str, ops: _Operands) -> str:
        width = max(ops.aw, ops.bw, ops.yw)
        expr = f"{ops.ea(width)} {_BITWISE[t]} {ops.eb(width)}"
        if t == "$xnor":
            expr = f"not ({expr})"
        return ext(f"({expr})", width, False, ops.yw) if width != ops.yw else expr

    @staticmethod
    def _shift(cname: str, t: str, ops: _Operands) -> str:
        if ops.b_signed:
            raise EmitError("vhdl", f"cell {cname} ({t}) has a signed shift amount")
        if ops.bw > 30:
            raise EmitError("vhdl", f"cell {cname} ({t}) has a {ops.bw}-bit shift amount")
        if t in ("$shift", "$shiftx") and ops.a_signed:
            raise EmitError("vhdl", f"cell {cname} ({t}) shifts a signed value")
        width = max(ops.aw, ops.yw)
        ea = ops.ea(width)
        n = f"to_integer({ops.b})"
        if t in ("$shl", "$sshl"):
            expr = f"shift_left({ea}, {n})"
        elif t == "$sshr" and ops.a_signed:
            expr = f"unsigned(shift_right(signed({ea}), {n}))"
        else:
            expr = f"shift_right({ea}, {n})"
        return ext(expr, width, False, ops.yw)

    @staticmethod
    def _arith(t: str, ops: _Operands) -> str:
        a, b, aw, bw, yw = ops.a, ops.b, ops.aw, ops.bw, ops.yw
        if t in ("$add", "$sub"):
            width = max(aw, bw, yw)
            op = "+" if t == "$add" else "-"
            expr = f"{ops.ea(width)} {op} {ops.eb(width)}"
            return ext(f"({expr})", width, False, yw) if width != yw else expr
        if ops.a_signed:                                     # $mul
            prod = f"signed({a}) * signed({b})"
            if yw <= aw + bw:
                return ext(f"unsigned({prod})", aw + bw, False, yw)
            return f"unsigned(resize({prod}, {yw}))"
        return ext(f"({a} * {b})", aw + bw, False, yw)
