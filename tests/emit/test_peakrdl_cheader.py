"""peakrdl-cheader's C header of gen/ikcordic.rdl (both address maps) against our own
gen/ikcordic_regs.h: compiled together by gcc, every register at the same byte offset (ours:
word address x IKC_REG_STRIDE, 2 native, 4 on the 32-bit wrappers; theirs: the member's
offset in the map's struct), the same named bits, widths and error-code values, and the
access our header states equal to the access of the fields the header was made from.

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
from ikcordic.emit.systemrdl import BUS32, NATIVE, RDL_FILE, native_stride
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


def test_same_registers_offsets_bits_and_widths(theirs):
    out, _ = theirs
    text = OURS.read_text()
    for top in (NATIVE, BUS32):
        members = struct_members((out / f"{top}.h").read_text(), top)
        assert sorted(members) == sorted(our_registers(text)), top
    assert run_comparison(out, text, strides()) == []


def test_access_in_our_header_is_the_rdl_fields_access(theirs):
    _, roots = theirs
    ours = our_registers(OURS.read_text())
    for top, root in roots.items():
        for reg in root.registers():
            acc = {field_access(f) for f in reg.fields() if f.inst_name != "SEXT"}
            assert acc == {ours[reg.inst_name][1]}, (top, reg.inst_name, acc)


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
    assert bad_text.count("\n") == text.count("\n") and bad_text != text
    bad = run_comparison(tmp_path, bad_text, strides())
    assert any("POSE_PY" in b for b in bad) and any("STATUS.DONE" in b for b in bad), bad
