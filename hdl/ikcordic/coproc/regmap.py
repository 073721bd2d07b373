"""The co-processor's register map, defined once: the IO module's hardware, the bus
testbench, the docs (`gen/regmap.md`), `gen/regmap.json` and the C header all come from here.

Word addresses on the host bus (GAB); data (GDB) is ``bus_width`` = max(16, width) bits.
Fixed-point registers hold two's complement codes in the configuration's format (Q3.12 by
default: metres for positions, radians for angles, plain numbers for rotation entries).
On the AXI4-Lite and Wishbone wrappers (``coproc.bridge``) a register is one 32-bit word:
its bits in the low bits, fixed-point registers sign-extended (:attr:`Register.signed`).

The float windows (:class:`FloatRegister`, from :data:`WIDE_BASE` on) show the inputs and
results as IEEE-754 binary32 and binary64, converted in hardware (:mod:`ikcordic.coproc.floatio`):
on the native bus a pattern is 16 bits per address, least significant first; on a 32-bit bus
each word from WIDE_BASE on holds two of those (:func:`bus32_word`).
"""

from __future__ import annotations

import enum
import json
from dataclasses import asdict, dataclass, field

from ikcordic import __version__
from ikcordic.cores.fixed import CoreConfig
from ikcordic.ik.schedule import Schedule
from ikcordic.ik.solvers import ORTHO_TOL_LSB
from ikcordic.branches import N_BRANCHES, branch_label
from ikcordic.model.float_ik import FAILED, Status
from ikcordic.robot import N_JOINTS

__all__ = ["SOL_BASE", "SOL_STRIDE", "WIDE_BASE", "FLOAT_BASES", "INPUT_ERR_BASE", "FLOAT_INPUTS",
           "FLOAT_RESULTS", "FloatRegister", "bus32_word", "native_of_word", "Register", "RegisterMap", "Reg", "StatusBit", "ControlBit", "IrqBit", "ErrCode",
           "STATUS_BITS", "CONTROL_BITS", "IRQ_BITS", "ERR_CODES", "ID_MAGIC", "version_word", "config_word", "CONFIG_CHECK_BIT", "NODE_ERR_BASE", "POSE_BASE", "CURRENT_BASE",
           "RESULT_BASE", "TERM_BASE", "VALUE_BASE", "MISUSE", "status_word", "status_of_word",
           "build_register_map"]

ID_MAGIC = 0x1C0D


def version_word() -> int:
    """The VERSION register: major << 8 | minor of the generator."""
    major, minor = (int(x) for x in __version__.split(".")[:2])
    return (major << 8) | minor


#: CONFIG's bit that says the co-processor checks its results (``coproc.top``'s ``check``).
CONFIG_CHECK_BIT = 15


def config_word(cfg: CoreConfig, check: bool = False) -> int:
    """The CONFIG register: width << 8 | frac of the fixed-point format, and bit 15 set when
    the co-processor checks its results (STATUS.CHECKED)."""
    return (cfg.width << 8) | cfg.frac | (int(check) << CONFIG_CHECK_BIT)


class Reg(enum.IntEnum):
    """The fixed registers' word addresses (the blocks follow: POSE_BASE ... VALUE_BASE)."""
    ID = 0x00
    VERSION = 0x01
    CONFIG = 0x02
    ROBOT_CRC = 0x03
    CONTROL = 0x04
    STATUS = 0x05
    ERR_CODE = 0x06
    CYCLES = 0x07
    IRQ_ENABLE = 0x08
    IRQ_PENDING = 0x09
    SOL_CHOSEN = 0x36
    SOL_VALID = 0x37
    SOL_SINGULAR = 0x38
    SOL_LIMITS = 0x39


POSE_BASE, CURRENT_BASE, RESULT_BASE, TERM_BASE, VALUE_BASE = 0x10, 0x1C, 0x30, 0x40, 0x100
#: SOL_B<b>_Q<n> (branch b's joint n, 1..6) is at SOL_BASE + SOL_STRIDE * b + n - 1.
SOL_BASE, SOL_STRIDE = 0x50, 8

#: Native addresses from here on are the float windows' 16-bit parts; on a 32-bit bus, word
#: WIDE_BASE + k holds native WIDE_BASE + 2k (bits 15:0) and WIDE_BASE + 2k + 1 (31:16).
WIDE_BASE = 0x200
#: Each format's window: value i (FLOAT_INPUTS, then FLOAT_RESULTS) at base + parts * i.
FLOAT_BASES = {"binary64": 0x200, "binary32": 0x340}
#: ERR_CODE INPUT_ERR_BASE + i: Start refused, input i (POSE_*, then CURRENT_Q*) holds a value
#: written through a float window that the format cannot hold (NaN, infinity, out of range).
INPUT_ERR_BASE = 0x020


def bus32_word(addr: int) -> int:
    """The 32-bit bus word of native address ``addr`` (a float window's part, or a register
    below WIDE_BASE: the same address)."""
    return addr if addr < WIDE_BASE else WIDE_BASE + (addr - WIDE_BASE) // 2


def native_of_word(word: int) -> int:
    """The native address of a 32-bit bus word (for a word from WIDE_BASE on, its bits 15:0;
    bits 31:16 are at the next address)."""
    return word if word < WIDE_BASE else WIDE_BASE + 2 * (word - WIDE_BASE)


class _Bit(enum.IntEnum):
    """A register bit by position, with its mask."""

    @property
    def mask(self) -> int:
        return 1 << self.value


class StatusBit(_Bit):
    """STATUS register bit positions."""
    BUSY = 0
    DONE = 1
    ERR = 2
    SHOULDER_SINGULAR = 3
    WRIST_SINGULAR = 4
    UNREACHABLE = 5
    INVALID = 6
    BUS_ERR = 7
    OUT_OF_LIMITS = 8
    INPUT_REFUSED = 9
    CHECKED = 10
    FK_RESIDUAL = 11
    TRACE_PARITY = 12


class ControlBit(_Bit):
    """CONTROL register bits (write 1 to act; reads as 0)."""
    START = 0
    CLEAR = 1


class IrqBit(_Bit):
    """IRQ_ENABLE and IRQ_PENDING bits: the events that can raise ``irq``."""
    DONE = 0
    ERR = 1
    CHECKED = 2


class ErrCode(enum.IntEnum):
    """ERR_CODE values; NODE_ERR_BASE + k is "node k of the IK data flow raised err"."""
    NONE = 0
    UNREACHABLE = 1
    INTERNAL = 2
    INVALID = 3
    OUT_OF_LIMITS = 4
    UCODE_PARITY = 5
    FILE_PARITY = 6
    CHECK_MISMATCH = 7
    FK_RESIDUAL = 8


NODE_ERR_BASE = 0x100

_STATUS_DOCS = {
    StatusBit.BUSY: ("a computation is running (Start .. End/Err; with the check, "
                     "to CHECKED or Err)"),
    StatusBit.DONE: "the last computation ended normally (mirrors the End line)",
    StatusBit.ERR: "the last computation ended with an error (mirrors the Err line); see ERR_CODE",
    StatusBit.SHOULDER_SINGULAR: "wrist centre on the base axis: theta1 kept at the current value",
    StatusBit.WRIST_SINGULAR: "sin(theta5) ~ 0: theta4 kept at the current value",
    StatusBit.UNREACHABLE: "the pose is out of reach: no joints written",
    StatusBit.INVALID: ("the rotation part is not a rotation (|n.n-1|, |o.o-1|, |n.o| or a "
                        "component of |a - n x o| above the pose-check tolerance, "
                        f"{ORTHO_TOL_LSB} LSB): Err, no joints written"),
    StatusBit.OUT_OF_LIMITS: "every branch violates the joint limits: Err, no joints written",
    StatusBit.INPUT_REFUSED: ("an input holds a value a float window refused (NaN, infinity, "
                              "beyond the format): Err a cycle after Start, ERR_CODE 0x020 + the "
                              "input's index, nothing computed, no joints written"),
    StatusBit.BUS_ERR: ("sticky: a bus access the map refuses (read of an undefined or "
                        "write-only address, write to a read-only or undefined one, a write "
                        "with missing byte lanes on AXI4-Lite/Wishbone) or Start while busy; "
                        "cleared by CONTROL.CLEAR"),
    StatusBit.CHECKED: ("the joints of the last computation are checked (a co-processor built "
                        "with the check, CONFIG bit 15: it computed them a second time, from "
                        "the inputs it latched, and got the same bits, and their forward "
                        "kinematics is within its bound of the pose); until then, and if "
                        "the check fails (Err, ERR_CODE CHECK_MISMATCH or FK_RESIDUAL, DONE "
                        "cleared), a result is not checked"),
    StatusBit.FK_RESIDUAL: ("the check's forward kinematics of the joints is off the pose by "
                            "more than its bound (a co-processor built with the check): Err, "
                            "ERR_CODE FK_RESIDUAL, DONE cleared; the joints and the residuals "
                            "(VALUE_FK_E_*) stay readable"),
    StatusBit.TRACE_PARITY: ("sticky: a read of VALUE_*, TERM_* or SOL_B* (the trace RAM, "
                             "whose words carry a parity bit) found a flipped bit: that value "
                             "is not to be trusted (the JOINT_Q* registers are not in the "
                             "trace); cleared by CONTROL.CLEAR"),
}
#: STATUS bits for the documents: name -> (bit, meaning).
STATUS_BITS = {b.name: (b.value, _STATUS_DOCS[b]) for b in StatusBit}
_CONTROL_DOCS = {
    ControlBit.START: "start a computation on the pose and current joints written so far",
    ControlBit.CLEAR: "clear STATUS.BUS_ERR and STATUS.TRACE_PARITY",
}
_IRQ_DOCS = {
    IrqBit.DONE: "a computation ended normally (End rose)",
    IrqBit.ERR: "a computation ended with an error (Err rose)",
    IrqBit.CHECKED: "a computation's joints were checked (STATUS.CHECKED rose)",
}
#: CONTROL bits for the documents: name (the enum member's, as everywhere) -> (bit, meaning).
CONTROL_BITS = {b.name: (b.value, _CONTROL_DOCS[b]) for b in ControlBit}
#: IRQ bits for the documents.
IRQ_BITS = {b.name: (b.value, _IRQ_DOCS[b]) for b in IrqBit}
_ERR_DOCS = {ErrCode.NONE: "none", ErrCode.UNREACHABLE: "unreachable pose",
             ErrCode.INTERNAL: "internal: core result out of step", ErrCode.INVALID: "invalid pose",
             ErrCode.OUT_OF_LIMITS: "out of limits: no branch inside the joint limits",
             ErrCode.UCODE_PARITY: ("microcode parity: a word the CM read (ROM or its register) "
                                    "has a flipped bit; no joints written"),
             ErrCode.FILE_PARITY: ("register-file parity: a register the computation read (an "
                                   "operand, a chosen joint, a flag) has a flipped bit; no "
                                   "joints written"),
             ErrCode.CHECK_MISMATCH: ("check failed: the second computation of the same inputs "
                                      "(co-processor with the check) gave other joints, "
                                      "another branch or an error: the joints are not valid, "
                                      "DONE cleared"),
             ErrCode.FK_RESIDUAL: ("check failed: the forward kinematics of the joints is off "
                                   "the commanded pose by more than the bound the accuracy "
                                   "contract allows (co-processor with the check; residuals "
                                   "in VALUE_FK_E_*): the joints are not valid, DONE cleared")}
ERR_CODES = {int(c): _ERR_DOCS[c] for c in ErrCode}

#: The one map between the golden model's status flags and the STATUS register's result bits
#: (after End or Err; BUSY and BUS_ERR are not results).
_FLAG_BITS = ((Status.SHOULDER_SINGULAR, StatusBit.SHOULDER_SINGULAR),
              (Status.WRIST_SINGULAR, StatusBit.WRIST_SINGULAR),
              (Status.UNREACHABLE, StatusBit.UNREACHABLE), (Status.INVALID, StatusBit.INVALID),
              (Status.OUT_OF_LIMITS, StatusBit.OUT_OF_LIMITS),
              (Status.FK_RESIDUAL, StatusBit.FK_RESIDUAL))
#: STATUS bits that mean the inputs could not be taken: the golden model's "invalid"
_REFUSED_BITS = (StatusBit.INPUT_REFUSED,)


def status_word(status: int) -> int:
    """STATUS (without BUSY, BUS_ERR) at the end of a computation with this outcome:
    DONE with the singular flags when solved, ERR with the reason otherwise."""
    status = Status(int(status))
    word = sum(b.mask for flag, b in _FLAG_BITS if status & flag)
    failed = status & FAILED
    return word | (StatusBit.ERR.mask if failed else StatusBit.DONE.mask)


def status_of_word(word: int) -> Status:
    """The inverse of :func:`status_word`: the golden model's status of a STATUS reading."""
    flags = Status(0)
    for flag, b in _FLAG_BITS:
        if word & b.mask:
            flags |= flag
    if word & StatusBit.DONE.mask:
        return flags & (Status.SHOULDER_SINGULAR | Status.WRIST_SINGULAR)
    if flags & Status.INVALID or any(word & b.mask for b in _REFUSED_BITS):
        return Status.INVALID
    if flags & Status.UNREACHABLE:
        return Status.UNREACHABLE
    if flags & Status.OUT_OF_LIMITS:
        return Status.OUT_OF_LIMITS
    if flags & Status.FK_RESIDUAL:
        return Status.FK_RESIDUAL
    return Status.ERROR


#: What the co-processor does when the host misbehaves (tested in sim/cocotb_top.py and fuzzed
#: in sim/cocotb_fuzz.py against sim/bus_model.py).
MISUSE = [
    ("Start while busy (pin edge or CONTROL.START)",
     "ignored; sets BUS_ERR; the running computation is not disturbed"),
    ("Start with no new inputs", "computes again on the inputs as they are: the same result"),
    ("write of the pose or current joints while busy",
     "allowed: inputs are latched at Start, the write goes to the next computation"),
    ("read of JOINT_Qn or SOL_CHOSEN/VALID/SINGULAR/LIMITS while busy", "returns the previous "
     "computation's (they change only at End)"),
    ("read of SOL_B<b>_Q<n> while busy or after Err", "as VALUE_* (they are read from the "
     "trace RAM): the running computation's values as far as written"),
    ("read of an undefined address", "returns 0; sets BUS_ERR"),
    ("write to a read-only or undefined address", "ignored; sets BUS_ERR"),
    ("reset (rst) in mid-computation", "back to the reset state at once: STATUS 0, End and "
     "Err low, all registers 0 except the trace (a block RAM has no reset: VALUE_* and TERM_* "
     "of produced values keep what was last written, up to the reset), no End or Err "
     "afterwards; the next Start works normally"),
    ("read of VALUE_* or TERM_* while busy",
     "returns the trace as far as the running computation has written it: values not yet "
     "produced read as the previous computation left them, and a read in the cycle the value "
     "is written may return either; read them after End/Err (the access timing is that of "
     "every register)"),
    ("read of VALUE_* or TERM_* after Err",
     "values produced up to the cycle the error stopped the CM are this computation's, later "
     "ones the previous computation's"),
    ("Err in mid-computation (unreachable pose, a core error)",
     "the cores' pipelines are flushed (sclr) in the same cycle, so a Start right after Err "
     "sees no stale result"),
    ("rotation that is not a rotation", f"Err, ERR_CODE 3, STATUS.INVALID (tolerance "
     f"{ORTHO_TOL_LSB} LSB per residual, decided at the end of the computation; a pose that "
     "makes a core raise err first ends with that error instead), no joints written"),
    ("current joint beyond pi in magnitude", "taken modulo 2 pi (the arithmetic core wraps it "
     "once); beyond 3 pi, in a format that holds such a code, Err with the code of the node "
     "that wraps it"),
    ("AXI4-Lite or Wishbone: an access that sets BUS_ERR (any row above that does)",
     "the same, answered with SLVERR (AXI) or ERR (Wishbone) instead of OKAY / ACK"),
    ("AXI4-Lite or Wishbone: a write without every byte lane of the register's bits strobed "
     "(lanes 0 and 1 for 16-bit data)", "ignored; sets BUS_ERR; SLVERR / ERR"),
    ("host wait states, strobe held longer than needed",
     "any number works; a write takes effect once per access"),
]


@dataclass(frozen=True)
class Register:
    name: str
    addr: int
    access: str       # "ro", "rw", "wo"; "rw1c": read, and a 1 written clears that bit
    format: str       # "Q3.12" (fixed point), "uint16", "bits"
    doc: str

    @property
    def signed(self) -> bool:
        """A two's complement fixed-point code (sign-extended on a 32-bit bus)."""
        return self.format.startswith("Q")

    @property
    def readable(self) -> bool:
        return self.access != "wo"


def _float_names() -> tuple[list[str], list[str]]:
    from ikcordic.ik.equations import CURRENT_INPUTS, POSE_INPUTS
    inputs = [f"POSE_{n.upper()}" for n in POSE_INPUTS] + \
        [f"CURRENT_Q{i + 1}" for i in range(len(CURRENT_INPUTS))]
    results = [f"JOINT_Q{i + 1}" for i in range(N_JOINTS)] + \
        [f"SOL_B{b}_Q{i + 1}" for b in range(N_BRANCHES) for i in range(N_JOINTS)]
    return inputs, results


#: The fixed-point registers the float windows show, in window order: the inputs (writable)
#: ...
FLOAT_INPUTS, FLOAT_RESULTS = _float_names()


@dataclass(frozen=True)
class FloatRegister:
    """An IEEE-754 view of the fixed-point register ``of``: ``parts`` native addresses from
    ``addr`` on (16 bits each, least significant first). Writable for an input: the last
    part's write converts the pattern into ``of`` (the parts in order, each after the one
    before it); reading any part converts ``of`` as it is."""
    name: str
    addr: int
    access: str       # "rw" (an input) or "ro"
    format: str       # "binary32" or "binary64"
    of: str
    doc: str

    @property
    def ieee(self):
        from ikcordic.coproc.floatio import BINARY32, BINARY64
        return {"binary32": BINARY32, "binary64": BINARY64}[self.format]

    @property
    def parts(self) -> int:
        return self.ieee.bits // 16

    @property
    def input_index(self) -> int | None:
        """Its index in FLOAT_INPUTS (the ERR_CODE offset of a refusal), None for a result."""
        return FLOAT_INPUTS.index(self.of) if self.of in FLOAT_INPUTS else None


@dataclass
class RegisterMap:
    cfg: CoreConfig
    registers: list[Register]
    #: value name -> VALUE index (the VALUE_<name> registers are VALUE_BASE + index): the
    #: inputs as latched, the constants, then every value the CM produces in the order it
    #: writes them (the trace RAM's rows)
    values: dict[str, int]
    node_names: list[str]
    addr_bits: int
    bus_width: int
    floats: list[FloatRegister] = field(default_factory=list)

    def __getitem__(self, name: str) -> Register:
        for r in self.registers:
            if r.name == name:
                return r
        raise KeyError(name)

    def by_addr(self) -> dict[int, Register]:
        return {r.addr: r for r in self.registers}

    def float_parts(self) -> dict[int, tuple[FloatRegister, int]]:
        """Native address -> (the float register, which 16-bit part, 0 least significant)."""
        return {f.addr + k: (f, k) for f in self.floats for k in range(f.parts)}

    def float_named(self, name: str) -> FloatRegister:
        for f in self.floats:
            if f.name == name:
                return f
        raise KeyError(name)

    @property
    def trace_rows(self) -> dict[str, int]:
        """Produced value -> its row of the trace RAM (= its VALUE index)."""
        return {v: i for v, i in self.values.items() if i >= self._trace_base}

    # --- emitted documents -------------------------------------------------------------
    def to_json(self) -> str:
        doc = {
            "generator": f"ikcordic {__version__}",
            "format": self.cfg.fmt.name, "width": self.cfg.width, "frac": self.cfg.frac,
            "bus_width": self.bus_width, "addr_bits": self.addr_bits,
            "status_bits": {k: v[0] for k, v in STATUS_BITS.items()},
            "control_bits": {k: v[0] for k, v in CONTROL_BITS.items()},
            "irq_bits": {k: v[0] for k, v in IRQ_BITS.items()},
            "err_codes": {**{str(k): v for k, v in ERR_CODES.items()},
                          **{str(INPUT_ERR_BASE + i): f"input {n}: refused float"
                             for i, n in enumerate(FLOAT_INPUTS)},
                          **{str(NODE_ERR_BASE + i): f"err at node {n}"
                             for i, n in enumerate(self.node_names)}},
            "registers": [asdict(r) for r in self.registers],
            "wide_base": WIDE_BASE, "input_err_base": INPUT_ERR_BASE,
            "floats": [asdict(f) | {"parts": f.parts, "bus32_word": bus32_word(f.addr)}
                       for f in self.floats],
        }
        return json.dumps(doc, indent=2) + "\n"

    def to_markdown(self) -> str:
        fmt = self.cfg.fmt.name
        lines = [f"# ikcordic register map ({fmt}, {self.bus_width}-bit data, "
                 f"{self.addr_bits}-bit word address)", "",
                 f"Generated by ikcordic {__version__} (`make generate`); do not edit.", "",
                 "| address | name | access | format | description |",
                 "|---|---|---|---|---|"]
        cell = lambda text: text.replace("|", "\\|")   # a bare | would end the cell
        for r in self.registers:
            lines.append(f"| 0x{r.addr:03X} | {r.name} | {r.access} | {r.format} | "
                         f"{cell(r.doc)} |")
        lines += ["", "## Float windows (IEEE-754, converted in hardware)", "",
                  "Each is a view of a fixed-point register above. Native bus: 16 bits per "
                  "address, least significant first; an input's value is converted when its "
                  "last part is written, the parts written in order (another order sets "
                  "BUS_ERR and converts nothing). A value the format cannot hold (NaN, "
                  "infinity, beyond the format) leaves the register as it was and makes the "
                  f"next Start end with Err, ERR_CODE 0x{INPUT_ERR_BASE:03X} + the input's "
                  "index (the order below), until the input is written again. Reading converts "
                  "the register as it is (exact); a part's read takes two wait states more. "
                  f"32-bit bus: word 0x{WIDE_BASE:03X} + k holds native addresses "
                  f"0x{WIDE_BASE:03X} + 2k (bits 15:0) and the next (bits 31:16).", "",
                  "| address | 32-bit bus word | name | access | of |", "|---|---|---|---|---|"]
        for f in self.floats:
            words = bus32_word(f.addr)
            span = f"0x{words:03X}" + (f"-0x{words + f.parts // 2 - 1:03X}"
                                       if f.parts > 2 else "")
            lines.append(f"| 0x{f.addr:03X}-0x{f.addr + f.parts - 1:03X} | {span} | {f.name} | "
                         f"{f.access} | {f.of} |")
        lines += ["", "## STATUS bits", "", "| bit | name | meaning |", "|---|---|---|"]
        lines += [f"| {b} | {k} | {cell(d)} |" for k, (b, d) in STATUS_BITS.items()]
        lines += ["", "## CONTROL bits", "", "| bit | name | meaning |", "|---|---|---|"]
        lines += [f"| {b} | {k} | {d} |" for k, (b, d) in CONTROL_BITS.items()]
        lines += ["", "## IRQ_ENABLE and IRQ_PENDING bits", "",
                  "`irq` is high while `IRQ_PENDING & IRQ_ENABLE` is not 0. A pending bit is set "
                  "one cycle after its line (End, Err) rises, whether enabled or not, and stays "
                  "set until the host writes 1 to it (or reset); a new event in the same cycle "
                  "wins over the clear.", "",
                  "| bit | name | event |", "|---|---|---|"]
        lines += [f"| {b} | {k} | {d} |" for k, (b, d) in IRQ_BITS.items()]
        lines += ["", "## ERR_CODE", "", "| code | meaning |", "|---|---|"]
        lines += [f"| 0x{k:03X} | {v} |" for k, v in ERR_CODES.items()]
        lines += [f"| 0x{INPUT_ERR_BASE + i:03X} | Start refused: input {n} holds a refused "
                  "float (NaN, infinity or beyond the format) |"
                  for i, n in enumerate(FLOAT_INPUTS)]
        lines += [f"| 0x{NODE_ERR_BASE + i:03X} | err at data-flow node `{n}` |"
                  for i, n in enumerate(self.node_names)]
        lines += ["", "## Behaviour under misuse", "", "| the host does | the co-processor |",
                  "|---|---|"]
        lines += [f"| {cell(a)} | {cell(b)} |" for a, b in MISUSE]
        return "\n".join(lines) + "\n"

    def to_c_header(self) -> str:
        ctype = "int16_t" if self.bus_width <= 16 else "int32_t"
        g = "IKCORDIC_REGS_H"
        lo, hi = self.cfg.fmt.min_code, self.cfg.fmt.max_code
        out = [f"/* ikcordic register map: generated by ikcordic {__version__}; do not edit. */",
               f"#ifndef {g}", f"#define {g}", "", "#include <math.h>", "#include <stdint.h>", "",
               f"#define IKC_FRAC_BITS {self.cfg.frac}",
               f"#define IKC_WIDTH {self.cfg.width}",
               f"#define IKC_ID_MAGIC 0x{ID_MAGIC:04X}u",
               f"typedef {ctype} ikc_word_t;", "",
               "/* double -> register code with the hardware's rule: round half up, saturate.",
               "   *ok (if not NULL) is cleared when the value does not fit. */",
               "static inline ikc_word_t ikc_to_fixed(double x, int *ok)",
               "{",
               "    double c = floor(x * (double)(1L << IKC_FRAC_BITS) + 0.5);",
               f"    if (!(c >= {lo}.0 && c <= {hi}.0)) {{   /* also catches NaN */",
               "        if (ok) *ok = 0;",
               f"        return c > 0 ? {hi} : {lo};",
               "    }",
               "    return (ikc_word_t)c;",
               "}",
               "",
               "static inline double ikc_to_double(ikc_word_t c)",
               "{",
               "    return (double)c / (double)(1L << IKC_FRAC_BITS);",
               "}", ""]
        for r in self.registers:
            out.append(f"#define IKC_{r.name.upper()} 0x{r.addr:03X}u  /* {r.access} {r.format} */")
        out += ["", "/* Float windows: IEEE-754 views of the registers above, converted in hardware.",
                "   Native bus: 16 bits per address, least significant first. On a 32-bit bus,",
                "   word IKC_WORD(a, n) holds bits 32n+31..32n of the pattern at native a. */",
                f"#define IKC_WIDE_BASE 0x{WIDE_BASE:03X}u",
                "#define IKC_WORD(a, n) (IKC_WIDE_BASE + (((a) - IKC_WIDE_BASE) >> 1) + (n))"]
        for f in self.floats:
            out.append(f"#define IKC_{f.name} 0x{f.addr:03X}u  /* {f.access} {f.format} of "
                       f"{f.of} */")
        out.append("")
        for k, (b, _) in STATUS_BITS.items():
            out.append(f"#define IKC_STATUS_{k} (1u << {b})")
        for k, (b, _) in CONTROL_BITS.items():
            out.append(f"#define IKC_CONTROL_{k} (1u << {b})")
        for k, (b, _) in IRQ_BITS.items():
            out.append(f"#define IKC_IRQ_{k} (1u << {b})")
        for c in ErrCode:       # C names from the enum's, never from the descriptions
            out.append(f"#define IKC_ERRCODE_{c.name} {int(c)}u")
        out.append(f"#define IKC_ERRCODE_INPUT_BASE 0x{INPUT_ERR_BASE:03X}u  "
                   "/* + input index: a refused float */")
        out.append(f"#define IKC_ERRCODE_NODE_BASE 0x{NODE_ERR_BASE:03X}u  "
                   "/* + node index: see regmap.md */")
        out.append(f"#define IKC_BRANCHES {N_BRANCHES}u  /* b = 4 shoulder + 2 elbow + wrist */")
        out.append(f"#define IKC_SOL(b, n) (0x{SOL_BASE:03X}u + {SOL_STRIDE}u * (b) + (n) - 1u)"
                   "  /* SOL_B<b>_Q<n>, n = 1..6 */")
        out += ["", f"#endif /* {g} */", ""]
        return "\n".join(out)


def build_register_map(sched: Schedule, cfg: CoreConfig, robot_checksum: int) -> RegisterMap:
    from ikcordic.ik.equations import CURRENT_INPUTS, POSE_INPUTS
    graph = sched.graph
    fmt = cfg.fmt.name
    fixed_docs = {
        Reg.ID: ("ro", "uint16", f"0x{ID_MAGIC:04X}"),
        Reg.VERSION: ("ro", "uint16", "generator version, major << 8 | minor"),
        Reg.CONFIG: ("ro", "uint16", "width << 8 | frac of the fixed-point format"),
        Reg.ROBOT_CRC: ("ro", "uint16",
                        f"checksum of the robot constants built in (0x{robot_checksum:04X})"),
        Reg.CONTROL: ("wo", "bits", "START, CLEAR (write 1); reads as 0"),
        Reg.STATUS: ("ro", "bits", "BUSY, DONE, ERR, flags (see below)"),
        Reg.ERR_CODE: ("ro", "uint16", "why ERR was set (see below)"),
        Reg.CYCLES: ("ro", "uint16", "clock cycles from Start to End/Err"),
        Reg.IRQ_ENABLE: ("rw", "bits", "DONE, ERR: which pending events raise irq"),
        Reg.IRQ_PENDING: ("rw1c", "bits", "DONE, ERR events since last cleared; write 1 to "
                                          "clear (see below)"),
        Reg.SOL_CHOSEN: ("ro", "uint16", "the branch JOINT_Qn are (0..7, b = 4 shoulder + 2 "
                                         "elbow + wrist: see SOL_B*); updated only at End"),
        Reg.SOL_VALID: ("ro", "bits", "bit b: branch b is a solution (inside the joint limits); "
                                      "updated only at End"),
        Reg.SOL_SINGULAR: ("ro", "bits", "bit b: branch b's wrist is singular (sin theta5 ~ 0; "
                                         "the shoulder's is STATUS.SHOULDER_SINGULAR, for "
                                         "every branch); updated only at End"),
        Reg.SOL_LIMITS: ("ro", "bits", "bit b: branch b violates a joint limit; updated only "
                                       "at End"),
    }
    regs = [Register(r.name, int(r), *fixed_docs[r]) for r in Reg]
    units = {"p": "metres", "n": "unit vector n", "o": "unit vector o", "a": "unit vector a"}
    for i, name in enumerate(POSE_INPUTS):
        regs.append(Register(f"POSE_{name.upper()}", POSE_BASE + i, "rw", fmt,
                             f"pose {name} ({units[name[0]]}), latched at Start"))
    for i, name in enumerate(CURRENT_INPUTS):
        regs.append(Register(f"CURRENT_Q{i + 1}", CURRENT_BASE + i, "rw", fmt,
                             f"current joint {i + 1} (rad, modulo 2 pi), latched at Start; "
                             "the branch nearest it is chosen"))
    for i in range(N_JOINTS):
        regs.append(Register(f"JOINT_Q{i + 1}", RESULT_BASE + i, "ro", fmt,
                             f"solution joint {i + 1} (rad); updated only at End"))
    for b in range(N_BRANCHES):
        for i in range(N_JOINTS):
            regs.append(Register(
                f"SOL_B{b}_Q{i + 1}", SOL_BASE + SOL_STRIDE * b + i, "ro", fmt,
                f"branch {b} ({branch_label(b)}) joint {i + 1} (rad; = VALUE_"
                f"{graph.solutions[b][i].upper()}, read from the trace RAM)"))
    for i, (term, value) in enumerate(graph.terms.items()):
        regs.append(Register(f"TERM_{term.upper()}", TERM_BASE + i, "ro", fmt,
                             f"{term} of branch 0 (shoulder 0, elbow 0) of the last computation "
                             f"(debug; = VALUE_{value.upper()}, read from the trace RAM)"))
    values = {v: i for i, v in enumerate(list(graph.inputs) + list(graph.consts))}
    base = len(values)
    values.update({v: base + row for v, row in sched.trace.items()})
    for value, idx in values.items():
        what = ("input as latched at Start" if value in graph.inputs else
                "constant" if value in graph.consts else
                "data-flow value, from the trace RAM (rows in the order the CM writes them)")
        regs.append(Register(f"VALUE_{value.upper()}", VALUE_BASE + idx, "ro", fmt,
                             f"{what} (debug)"))
    floats = []
    for fmt_name, window in FLOAT_BASES.items():
        if fmt_name == "binary32" and cfg.width > 24:
            continue              # a code of more than 24 bits is not exact in binary32
        parts = {"binary32": 2, "binary64": 4}[fmt_name]
        short = "F32" if fmt_name == "binary32" else "F64"
        for i, of in enumerate(FLOAT_INPUTS + FLOAT_RESULTS):
            floats.append(FloatRegister(
                f"{short}_{of}", window + parts * i, "rw" if of in FLOAT_INPUTS else "ro",
                fmt_name, of, f"{of} as {fmt_name}"))
    top = max([r.addr for r in regs] + [f.addr + f.parts - 1 for f in floats])
    rm = RegisterMap(cfg=cfg, registers=regs, values=values,
                     node_names=[n.name for n in graph.nodes],
                     addr_bits=max(9, top.bit_length()), bus_width=max(16, cfg.width),
                     floats=floats)
    rm._trace_base = base
    return rm
