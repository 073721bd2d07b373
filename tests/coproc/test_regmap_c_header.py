"""The generated C header compiles, and the README's host example compiles against it."""

import re
import shutil
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def _compile(tmp_path, body: str):
    gcc = shutil.which("gcc") or shutil.which("cc")
    if gcc is None:
        pytest.fail("no C compiler on PATH (make test installs gcc)")
    src = tmp_path / "host.c"
    src.write_text(body)
    r = subprocess.run([gcc, "-std=c99", "-Wall", "-Wextra", "-Werror", "-I", str(REPO / "gen"),
                        "-o", str(tmp_path / "host"), str(src), "-lm"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return tmp_path / "host"


def test_readme_example_compiles_against_the_generated_header(tmp_path):
    blocks = re.findall(r"```c\n(.*?)```", (REPO / "README.md").read_text(), re.S)
    assert blocks, "README has no C example"
    static_regs = "static uint16_t regs[512];\n#define IKC_BASE regs\n"
    body = blocks[0].replace('#include "ikcordic_regs.h"',
                             '#include "ikcordic_regs.h"\n' + static_regs, 1)
    body += ("\nint main(void) { double p[12] = {0}, c[6] = {0}, j[6];\n"
             "  regs[IKC_STATUS] = IKC_STATUS_DONE; regs[IKC_JOINT_Q1] = 4096;\n"
             "  uint16_t st = ikc_solve(p, c, j);\n"
             "  return (st == IKC_STATUS_DONE && j[0] == 1.0 && regs[IKC_CONTROL] == 1) ? 0 : 1; }\n")
    exe = _compile(tmp_path, body)
    assert subprocess.run([str(exe)]).returncode == 0


def test_readme_interrupt_example_compiles_and_acknowledges(tmp_path):
    """The interrupt-driven variant: init enables DONE and ERR, start writes the inputs and
    Start (nothing for a pose that does not fit), the handler clears what is pending (write
    1), finish returns STATUS with the joints after DONE."""
    blocks = re.findall(r"```c\n(.*?)```", (REPO / "README.md").read_text(), re.S)
    assert len(blocks) >= 2, "README has no interrupt-driven C example"
    static_regs = "static uint16_t regs[512];\n#define IKC_BASE regs\n"
    body = blocks[0].replace('#include "ikcordic_regs.h"',
                             '#include "ikcordic_regs.h"\n' + static_regs, 1) + blocks[1]
    body += ("\nint main(void) { double p[12] = {0}, c[6] = {0}, j[6]; (void)ikc_solve;\n"
             "  ikc_irq_init();\n"
             "  if (regs[IKC_IRQ_ENABLE] != 3 || regs[IKC_IRQ_PENDING] != 3) return 1;\n"
             "  p[0] = 9.0; if (ikc_start(p, c) || regs[IKC_CONTROL]) return 2;\n"
             "  p[0] = 0.5; if (!ikc_start(p, c) || regs[IKC_CONTROL] != IKC_CONTROL_START\n"
             "      || regs[IKC_POSE_PX] != 2048 || ikc_events) return 3;\n"
             "  regs[IKC_IRQ_PENDING] = IKC_IRQ_DONE; regs[IKC_JOINT_Q1] = 4096;\n"
             "  regs[IKC_STATUS] = IKC_STATUS_DONE;\n"
             "  ikc_irq_handler();\n"
             "  if (ikc_events != IKC_IRQ_DONE) return 4;\n"
             "  if (ikc_finish(j) != IKC_STATUS_DONE || j[0] != 1.0) return 5;\n"
             "  j[0] = 0; regs[IKC_STATUS] = IKC_STATUS_ERR;\n"
             "  return ikc_finish(j) == IKC_STATUS_ERR && j[0] == 0 ? 0 : 6; }\n")
    exe = _compile(tmp_path, body)
    assert subprocess.run([str(exe)]).returncode == 0


def test_header_conversion_matches_the_python_rounding(tmp_path):
    import numpy as np

    from ikcordic.cores.fixed import Q3_12
    xs = [0.0, 1.0, -1.0, 0.5 / 4096, -0.5 / 4096, 1.5 / 4096, -1.5 / 4096, 3.14159, -7.99,
          7.9999, 8.5, -9.0]
    body = ('#include <stdio.h>\n#include "ikcordic_regs.h"\nint main(void) {\n'
            f"  const double xs[] = {{{', '.join(repr(x) for x in xs)}}};\n"
            f"  for (int i = 0; i < {len(xs)}; i++) {{ int ok = 1;\n"
            '    int c = ikc_to_fixed(xs[i], &ok); printf("%d %d\\n", c, ok); }\n'
            '  return 0; }\n')
    exe = _compile(tmp_path, body)
    out = subprocess.run([str(exe)], capture_output=True, text=True).stdout.split("\n")
    got = [tuple(map(int, line.split())) for line in out if line]
    want = [(int(Q3_12.to_code(x)), int(not Q3_12.overflows(x))) for x in xs]
    assert got == want
    assert np.all([g[1] == 0 for g in got[-2:]])


def test_header_sol_macro_matches_the_sol_registers(tmp_path):
    """IKC_SOL(b, n) is the address of SOL_B<b>_Q<n> for every branch and joint."""
    checks = " && ".join(f"IKC_SOL({b}, {n}) == IKC_SOL_B{b}_Q{n}"
                         for b in range(8) for n in range(1, 7))
    body = ('#include "ikcordic_regs.h"\n'
            f"int main(void) {{ return ({checks}) && IKC_BRANCHES == 8u ? 0 : 1; }}\n")
    exe = _compile(tmp_path, body)
    assert subprocess.run([str(exe)]).returncode == 0


def test_c_names_are_the_enum_member_names():
    """Every C macro of a bit or an error code is IKC_<GROUP>_<enum member name>: editing a
    description in coproc/regmap.py never renames the C API."""
    from ikcordic.coproc.regmap import ControlBit, ErrCode, IrqBit, StatusBit
    header = (REPO / "gen" / "ikcordic_regs.h").read_text()
    defined = set(re.findall(r"^#define (IKC_(?:STATUS|CONTROL|IRQ|ERRCODE)_\w+) "
                             r"(?:\(1u << \d+\)|\d+u)$", header, re.M))   # bits, codes
    want = {f"IKC_{group}_{m.name}" for group, enum in (("STATUS", StatusBit),
            ("CONTROL", ControlBit), ("IRQ", IrqBit), ("ERRCODE", ErrCode)) for m in enum}
    assert defined == want
