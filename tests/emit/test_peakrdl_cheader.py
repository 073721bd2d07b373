"""peakrdl-cheader's C header of gen/ikcordic.rdl (both address maps) against our own
gen/ikcordic_regs.h: compiled together by gcc, every register at the same byte offset (ours:
word address x IKC_REG_STRIDE, 2 native, 4 on the 32-bit wrappers; theirs: the member's
offset in the map's struct), the same named bits, widths and error-code values, and the
access our header states equal to the access of the fields the header was made from.

The float windows too: ours ``IKC_F64_<REG>`` / ``IKC_F32_<REG>`` is the native address of a
window's first 16-bit part, ``IKC_WORD(a, n)`` the 32-bit bus word n of the window at a;
peakrdl-cheader handles the 64-bit registers (a ``uint64_t`` member; it states no access
width, so nothing in its header says a 64-bit register is accessed as two 32-bit words, low
first, or as four 16-bit parts). Compared: each window's member at the byte offset of every
part (native) or word (32-bit bus) of ours, its size and its field's width the pattern's; on
a native bus wider than 16 bits, where a window is one register ``<window>_P<k>`` per part,
each part's (a wider configuration, built here, since gen/ is 16 bits wide).

Naming differences (docs in README.md, "What comes out"): ours ``IKC_<REG>`` is a word
address and ``IKC_STATUS_<BIT>`` / ``IKC_CONTROL_<BIT>`` / ``IKC_IRQ_<BIT>`` are masks;
peakrdl-cheader's registers are members ``<REG>`` of ``ikcordic_native_t`` /
``ikcordic_bus32_t`` (byte offsets) and a field is
``IKCORDIC_<MAP>__<REG>__<FIELD>_bm`` / ``_bp`` / ``_bw`` / ``_reset`` (one set for
IRQ_ENABLE and one for IRQ_PENDING where ours has one IKC_IRQ_*); it writes no access (ours
is in a comment) and no enum (our IKC_ERRCODE_* values are checked against the SystemRDL
enum instead)."""

import re
import shutil
import subprocess
from pathlib import Path

import pytest

from ikcordic.coproc.top import IKCoprocessor
from ikcordic.emit.systemrdl import BUS32, NATIVE, RDL_FILE, native_stride, rdl_text
from ikcordic.robot import Robot

from rdlcheck import compile_rdl, field_access

GEN = Path(__file__).resolve().parents[2] / "gen"
OURS = GEN / "ikcordic_regs.h"

try:                      # a test dependency: missing, this fails instead of skipping
    from peakrdl_cheader.exporter import CHeaderExporter
except ImportError as exc:
    pytest.fail(f"peakrdl-cheader is missing ({exc}): it is a test dependency, install it "
                "with .venv/bin/python -m pip install -e '.[test]' (make test does)",
                pytrace=False)

REG_RE = re.compile(r"^#define IKC_(\w+) 0x([0-9A-Fa-f]+)u  /\* (\S+) (\S+) \*/$", re.M)
BIT_RE = re.compile(r"^#define IKC_(STATUS|CONTROL|IRQ)_(\w+) \(1u << (\d+)\)$", re.M)
ERR_RE = re.compile(r"^#define IKC_ERRCODE_(\w+) (0x[0-9A-Fa-f]+|\d+)u\b", re.M)
FLOAT_RE = re.compile(r"^#define IKC_(F(?:32|64)_\w+) 0x([0-9A-Fa-f]+)u  "
                      r"/\* (\S+) binary(\d+) of (\w+) \*/$", re.M)
PART = 16        # bits of a window per native address (regmap.py: "16 bits each")


@pytest.fixture(scope="module")
def theirs(tmp_path_factory):
    """Both address maps compiled, and peakrdl-cheader's header of each."""
    out = tmp_path_factory.mktemp("cheader")
    roots, msgs = compile_rdl(GEN / RDL_FILE, (NATIVE, BUS32))
    assert msgs == []
    for top, root in roots.items():
        CHeaderExporter().export(root, str(out / f"{top}.h"))
    return out, roots


def our_registers(text):
    return {m[1]: (int(m[2], 16), m[3], m[4]) for m in REG_RE.finditer(text)}


def our_floats(text):
    """name -> (native address, access, pattern bits) of our header's float windows."""
    return {m[1]: (int(m[2], 16), m[3], int(m[4])) for m in FLOAT_RE.finditer(text)}


def window_members(name: str, bits: int, top: str, s: int) -> list[tuple[str, int, str]]:
    """(member, byte offset in it, the same byte offset from our header) for every part (a
    native map) or word (the 32-bit map) of window ``name``."""
    if top == BUS32:
        return [(name, 4 * n, f"IKC_WORD(IKC_{name}, {n}) * 4u") for n in range(bits // 32)]
    if 8 * s == PART:               # the parts byte-contiguous: one register
        return [(name, s * k, f"(IKC_{name} + {k}) * {s}u") for k in range(bits // PART)]
    return [(f"{name}_P{k}", 0, f"(IKC_{name} + {k}) * {s}u") for k in range(bits // PART)]


def expected_members(text: str, top: str, s: int) -> list[str]:
    floats = [m for name, (_, _, bits) in our_floats(text).items()
              for m in dict.fromkeys(m for m, _, _ in window_members(name, bits, top, s))]
    return sorted(list(our_registers(text)) + floats)


def struct_members(header: str, top: str) -> list[str]:
    body = re.search(r"typedef struct __attribute__ \(\(__packed__\)\) \{(.*?)\} " + top + "_t;",
                     header, re.S)[1]
    return [m for m in re.findall(r"\buint\d+_t (\w+)(?:\[|;)", body)
            if not m.startswith("RESERVED_")]


def c_program(ours_text: str, stride: dict) -> str:
    regs = our_registers(ours_text)
    bits = [(m[1], m[2]) for m in BIT_RE.finditer(ours_text)]
    lines = ['#include <stddef.h>', '#include <stdio.h>', '#include "ikcordic_regs.h"',
             f'#include "{NATIVE}.h"', f'#include "{BUS32}.h"', "int main(void) {"]
    for top, s in stride.items():
        t, p = f"{top}_t", top.upper()
        for name in regs:
            lines.append(f'  printf("reg {top} {name} %lu %lu\\n", (unsigned long)offsetof({t}, '
                         f'{name}), (unsigned long)(IKC_{name} * {s}u));')
        for reg, bit in bits:
            for r in (("IRQ_ENABLE", "IRQ_PENDING") if reg == "IRQ" else (reg,)):
                lines.append(f'  printf("bit {top} {r}.{bit} %lu %lu\\n", (unsigned long)'
                             f'{p}__{r}__{bit}_bm, (unsigned long)IKC_{reg}_{bit});')
        for name, (_, _, pattern) in our_floats(ours_text).items():
            members = window_members(name, pattern, top, s)
            for member, off, expr in members:
                lines.append(f'  printf("window {top} {member}+{off} %lu %lu\\n", (unsigned long)'
                             f'(offsetof({t}, {member}) + {off}u), (unsigned long)({expr}));')
            whole = len({m for m, _, _ in members}) == 1     # one register over the pattern
            field, size = ("VALUE", pattern) if whole else ("PART", PART)
            for member in dict.fromkeys(m for m, _, _ in members):
                lines.append(f'  printf("window-bits {top} {member} %d %d\\n", '
                             f'{p}__{member}__{field}_bw, {size});')
                if whole:
                    lines.append(f'  printf("window-size {top} {member} %lu %lu\\n", (unsigned '
                                 f'long)sizeof((({t} *)0)->{member}), {pattern // 8}ul);')
        lines.append(f'  printf("width {top} %d %d\\n", {p}__POSE_PX__VALUE_bw, IKC_WIDTH);')
        lines.append(f'  printf("branches {top} %d %d\\n", {p}__SOL_VALID__BRANCH_bw, '
                     f'(int)IKC_BRANCHES);')
        lines.append(f'  for (unsigned b = 0; b < IKC_BRANCHES; b++) printf("sol {top} %u %lu '
                     f'%lu\\n", b, (unsigned long)offsetof({t}, SOL_B0_Q1) + {s}u * (IKC_SOL(b, 1) '
                     f'- IKC_SOL_B0_Q1), (unsigned long)(IKC_SOL(b, 1) * {s}u));')
    return "\n".join(lines + ["  return 0;", "}", ""])


def run_comparison(tmp: Path, ours_text: str, stride: dict) -> list[str]:
    """Compile and run the program; every line whose two numbers differ."""
    gcc = shutil.which("gcc") or shutil.which("cc")
    if gcc is None:
        pytest.fail("no C compiler on PATH (make test installs gcc)")
    (tmp / "ikcordic_regs.h").write_text(ours_text)
    (tmp / "cmp.c").write_text(c_program(ours_text, stride))
    r = subprocess.run([gcc, "-std=gnu11", "-Wall", "-Werror", "-I", str(tmp), "-o",
                        str(tmp / "cmp"), str(tmp / "cmp.c"), "-lm"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-3000:]
    out = subprocess.run([str(tmp / "cmp")], capture_output=True, text=True, check=True).stdout
    rows = [line.split() for line in out.splitlines()]
    assert len(rows) > 600
    return [" ".join(x) for x in rows if x[-1] != x[-2]]


def strides():
    rm = IKCoprocessor(Robot.load("paper")).regmap
    return {NATIVE: native_stride(rm), BUS32: 4}


def same_members(out: Path, text: str, stride: dict) -> None:
    """peakrdl-cheader's struct members are our header's registers and windows."""
    for top, s in stride.items():
        members = struct_members((out / f"{top}.h").read_text(), top)
        assert sorted(members) == expected_members(text, top, s), top


def same_access(roots: dict, text: str) -> None:
    """The access our header states is that of the fields the header was made from."""
    ours = {name: acc for name, (_, acc, _) in our_registers(text).items()}
    ours |= {name: acc for name, (_, acc, _) in our_floats(text).items()}
    for top, root in roots.items():
        for reg in root.registers():
            name = reg.inst_name
            if name not in ours:        # a window's part on a wide native bus: <window>_P<k>
                name = re.fullmatch(r"(F(?:32|64)_\w+)_P\d", name)[1]
            acc = {field_access(f) for f in reg.fields() if f.inst_name != "SEXT"}
            assert acc == {ours[name]}, (top, reg.inst_name, acc)


def test_same_registers_offsets_bits_and_widths(theirs):
    out, _ = theirs
    text = OURS.read_text()
    same_members(out, text, strides())
    assert run_comparison(out, text, strides()) == []


def test_access_in_our_header_is_the_rdl_fields_access(theirs):
    same_access(theirs[1], OURS.read_text())


def test_a_wider_configuration(tmp_path):
    """18 bits: stride 4 natively, where a window is one register per part."""
    from ikcordic.contract import default_config
    robot = Robot.load("paper")
    rm = IKCoprocessor(robot, default_config(18)).regmap
    (tmp_path / RDL_FILE).write_text(rdl_text(rm, robot.constants_checksum()))
    roots, msgs = compile_rdl(tmp_path / RDL_FILE, (NATIVE, BUS32))
    assert msgs == []
    for top, root in roots.items():
        CHeaderExporter().export(root, str(tmp_path / f"{top}.h"))
    stride = {NATIVE: native_stride(rm), BUS32: 4}
    assert stride[NATIVE] == 4
    text = rm.to_c_header()
    same_members(tmp_path, text, stride)
    same_access(roots, text)
    assert run_comparison(tmp_path, text, stride) == []


def test_error_codes_are_the_rdl_enum(theirs):
    _, roots = theirs
    # IKC_ERRCODE_NODE_BASE and _INPUT_BASE: the bases of the node and input codes, not codes
    ours = {int(m[2], 0) for m in ERR_RE.finditer(OURS.read_text())
            if not m[1].endswith("_BASE")}
    enum = roots[BUS32].find_by_path("ERR_CODE.VALUE").get_property("encode")
    assert ours == {m.value for m in enum}


def test_the_comparison_fails_on_a_wrong_address(theirs, tmp_path):
    out, _ = theirs
    for h in out.glob("*.h"):
        shutil.copy(h, tmp_path)
    text = OURS.read_text()
    a = our_registers(text)["POSE_PY"][0]
    bad_text = text.replace(f"#define IKC_POSE_PY 0x{a:03X}u", f"#define IKC_POSE_PY 0x{a + 1:03X}u")
    bad_text = bad_text.replace("#define IKC_STATUS_DONE (1u << 1)", "#define IKC_STATUS_DONE (1u << 2)")
    w = our_floats(text)["F64_POSE_PY"][0]
    bad_text = bad_text.replace(f"#define IKC_F64_POSE_PY 0x{w:03X}u",
                                f"#define IKC_F64_POSE_PY 0x{w + 2:03X}u")
    assert bad_text.count("\n") == text.count("\n") and bad_text != text
    bad = run_comparison(tmp_path, bad_text, strides())
    for what in ("reg ikcordic_native POSE_PY", "STATUS.DONE", f"window {NATIVE} F64_POSE_PY+",
                 f"window {BUS32} F64_POSE_PY+"):
        assert any(what in b for b in bad), (what, bad)
