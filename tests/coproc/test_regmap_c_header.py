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


_SIM = ("static uint16_t regs[1u << 10];\n#define IKC_BASE regs\n"
        "#include <stdio.h>\n")
#: C helpers for the tests' main(): a pattern's 16-bit parts in the simulated registers
_PARTS = """
static int parts_are(unsigned a, const void *v, int n)
{ uint16_t w[4]; memcpy(w, v, 2 * n); for (int k = 0; k < n; k++) if (regs[a + k] != w[k]) return 0; return 1; }
static void put_parts(unsigned a, const void *v, int n)
{ uint16_t w[4]; memcpy(w, v, 2 * n); for (int k = 0; k < n; k++) regs[a + k] = w[k]; }
"""


def _readme_blocks():
    blocks = re.findall(r"```c\n(.*?)```", (REPO / "README.md").read_text(), re.S)
    assert len(blocks) >= 2, "README has no polling and interrupt-driven C examples"
    return [blocks[0].replace('#include "ikcordic_regs.h"', '#include "ikcordic_regs.h"\n' + _SIM,
                              1) + _PARTS, blocks[1], blocks[2]]


def test_readme_example_compiles_against_the_generated_header(tmp_path):
    """The polling driver in each format on a simulated register file (the 16-bit bus): the
    inputs land in their float window's parts (double, float) or in the registers (codes),
    Start is written, the joints come from the window's parts or the registers."""
    body = _readme_blocks()[0]
    body += """
int main(void) {
  double p[12] = {0}, c[6] = {0}, j[6] = {0}, one = 1.0;
  float pf[12] = {0}, cf[6] = {0}, jf[6] = {0}, half = 0.5f;
  ikc_word_t pq[12] = {0}, cq[6] = {0}, jq[6] = {0};
  p[0] = -0.25; c[5] = 3.0; pf[0] = 0.5f; pq[0] = 2048;
  regs[IKC_STATUS] = IKC_STATUS_DONE;
  put_parts(IKC_F64_JOINT_Q1, &one, 4); put_parts(IKC_F32_JOINT_Q1, &half, 2);
  regs[IKC_JOINT_Q1] = 4096;
  if (ikc_solve(p, c, j) != IKC_STATUS_DONE || j[0] != 1.0 || regs[IKC_CONTROL] != 1) return 1;
  if (!parts_are(IKC_F64_POSE_PX, &p[0], 4) || !parts_are(IKC_F64_CURRENT_Q6, &c[5], 4)) return 2;
  regs[IKC_CONTROL] = 0;
  if (ikc_solve_f(pf, cf, jf) != IKC_STATUS_DONE || jf[0] != 0.5f || regs[IKC_CONTROL] != 1) return 3;
  if (!parts_are(IKC_F32_POSE_PX, &pf[0], 2)) return 4;
  if (ikc_solve_q(pq, cq, jq) != IKC_STATUS_DONE || jq[0] != 4096 || regs[IKC_POSE_PX] != 2048) return 5;
  regs[IKC_STATUS] = IKC_STATUS_ERR; j[0] = 7.0;
  if (ikc_solve(p, c, j) != IKC_STATUS_ERR || j[0] != 7.0) return 6;   /* no joints on ERR */
  /* pipelined: the current joints, Start, then the next pose; none after the last */
  double nx[12] = {0}; float nxf[12] = {0}; ikc_word_t nxq[12] = {0};
  nx[0] = 2.5; c[5] = -1.5; nxf[0] = -0.75f; nxq[0] = 1024;
  regs[IKC_STATUS] = IKC_STATUS_DONE; regs[IKC_CONTROL] = 0; j[0] = 0;
  if (ikc_step(c, nx, j) != IKC_STATUS_DONE || j[0] != 1.0 || regs[IKC_CONTROL] != 1) return 7;
  if (!parts_are(IKC_F64_CURRENT_Q6, &c[5], 4) || !parts_are(IKC_F64_POSE_PX, &nx[0], 4)) return 8;
  nx[0] = 9.5;
  if (ikc_step(c, 0, j) != IKC_STATUS_DONE || parts_are(IKC_F64_POSE_PX, &nx[0], 4)) return 9;
  if (ikc_step_f(cf, nxf, jf) != IKC_STATUS_DONE || !parts_are(IKC_F32_POSE_PX, &nxf[0], 2)) return 10;
  if (ikc_step_q(cq, nxq, jq) != IKC_STATUS_DONE || regs[IKC_POSE_PX] != 1024 || jq[0] != 4096) return 11;
  return 0; }
"""
    exe = _compile(tmp_path, body)
    assert subprocess.run([str(exe)]).returncode == 0


def test_readme_interrupt_example_compiles_and_acknowledges(tmp_path):
    """The interrupt-driven variant: init enables DONE and ERR, start writes Start and forgets
    older events, the handler clears what is pending (write 1), finish returns STATUS."""
    first, second, _ = _readme_blocks()
    body = first + second + """
int main(void) {
  double p[12] = {0}, c[6] = {0}, j[6] = {0}, one = 1.0;
  (void)ikc_solve; (void)ikc_solve_f; (void)ikc_solve_q;
  (void)ikc_step; (void)ikc_step_f; (void)ikc_step_q;
  ikc_irq_init();
  if (regs[IKC_IRQ_ENABLE] != 3 || regs[IKC_IRQ_PENDING] != 3) return 1;
  p[0] = 0.5; ikc_write_inputs(p, c); ikc_events = 2; ikc_start();
  if (regs[IKC_CONTROL] != IKC_CONTROL_START || !parts_are(IKC_F64_POSE_PX, &p[0], 4)
      || ikc_events) return 3;
  regs[IKC_IRQ_PENDING] = IKC_IRQ_DONE; put_parts(IKC_F64_JOINT_Q1, &one, 4);
  regs[IKC_STATUS] = IKC_STATUS_DONE;
  ikc_irq_handler();
  if (ikc_events != IKC_IRQ_DONE) return 4;
  if (ikc_finish() != IKC_STATUS_DONE) return 5;
  ikc_read_joints(j);
  return j[0] == 1.0 ? 0 : 6; }
"""
    exe = _compile(tmp_path, body)
    assert subprocess.run([str(exe)]).returncode == 0


def test_readme_checked_example_waits_for_checked(tmp_path):
    """The self-check's driver: Start, then STATUS until CHECKED or ERR; the joints read only
    when CHECKED is set, never after an ERR."""
    first, _, third = _readme_blocks()
    body = first + third + """
int main(void) {
  double p[12] = {0}, c[6] = {0}, j[6] = {0}, one = 1.0;
  (void)ikc_solve; (void)ikc_solve_f; (void)ikc_solve_q; (void)ikc_wait;
  (void)ikc_step; (void)ikc_step_f; (void)ikc_step_q; (void)ikc_run;
  put_parts(IKC_F64_JOINT_Q1, &one, 4);
  regs[IKC_STATUS] = IKC_STATUS_DONE | IKC_STATUS_CHECKED;
  if (ikc_solve_checked(p, c, j) != (IKC_STATUS_DONE | IKC_STATUS_CHECKED) || j[0] != 1.0
      || regs[IKC_CONTROL] != IKC_CONTROL_START) return 1;
  if (!parts_are(IKC_F64_POSE_PX, &p[0], 4)) return 2;
  regs[IKC_STATUS] = IKC_STATUS_ERR; j[0] = 7.0;      /* a failed check: no joints */
  if (ikc_solve_checked(p, c, j) != IKC_STATUS_ERR || j[0] != 7.0) return 3;
  return 0; }
"""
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
