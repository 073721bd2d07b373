"""Deliberate mistakes made consistently in the RTL and its model, and the tests that catch
them (``make mutate``).

A mistake written into both the RTL and its bit-exact ``model()`` passes every bit-exactness
test; only a judge written apart from the fixed-point code can see it: the float references
of tests/test_contract.py (CORDIC against the exact functions, fixed IK against the float
golden model, every number of the committed accuracy table) and tests/ik/test_solvers.py (all
six joints and the orientation). Each mutation below is applied to a copy of the package
(``hdl/ikcordic``), the judge tests run against the copy (PYTHONPATH puts it first), and
the mutation counts as caught when they fail. Exit status 0 when every mutation is caught.

    .venv/bin/python tests/mutations.py [NAME ...]      # make mutate: all of them
"""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
JUDGES = ["tests/test_contract.py", "tests/ik/test_solvers.py"]

#: name -> (what it does, [(file under hdl/ikcordic, old text, new text), ...])
MUTATIONS = {
    "truncate-x-out": (
        "x_out/y_out truncated instead of rounded (the audit's example)",
        [("cores/cordic.py", "xv, fx = hw_saturate((wx + 1) >> 1, W)",
          "xv, fx = hw_saturate(wx >> 1, W)"),
         ("cores/cordic.py", "yv, fy = hw_saturate((wy + 1) >> 1, W)",
          "yv, fy = hw_saturate(wy >> 1, W)"),
         ("cores/cordic_model.py", "xo, fx = saturate(_shift_by(MX, t), fmt)",
          "xo, fx = saturate(MX >> t, fmt)"),
         ("cores/cordic_model.py", "yo, fy = saturate(_shift_by(MY, t), fmt)",
          "yo, fy = saturate(MY >> t, fmt)")]),
    "atan-table-truncated": (
        "ArcTan/ArcTanh table entries truncated instead of rounded",
        [("cores/cordic_tables.py", "return int(math.floor(theta * (1 << frac) + 0.5))",
          "return int(math.floor(theta * (1 << frac)))")]),
    "gain-constant-one-off": (
        "the post-normalisation constant 1/K one code too large",
        [("cores/cordic_plan.py", "            self.const.append(code)\n",
          "            self.const.append(code + 1)\n")]),
    "no-hyperbolic-repeats": (
        "hyperbolic iterations 4, 13, 40 not repeated",
        [("cores/cordic_tables.py", "    out, k = [], 4\n    while k <= last:",
          "    out, k = [], 4\n    while False:")]),
    "18-bit-normalise-window": (
        "the original wide-word bug: an 18-bit post-normalise operand at every width",
        [("cores/cordic_plan.py", "self.mult_width = max(MULT_WIDTH, W + 2)", "self.mult_width = MULT_WIDTH")]),
    "angle-bits-fixed": (
        "the angle path not widened with the integer bits (the other wide-word bug)",
        [("cores/cordic_tables.py", "return cfg.frac + cfg.guard_bits + max(0, cfg.fmt.int_bits - _ANGLE_INT_BITS)",
          "return cfg.frac + cfg.guard_bits")]),
    "arith-truncates": (
        "the arithmetic core truncates its results instead of rounding them",
        [("cores/arith.py", "        r, over = saturate(round_shift(total, f), fmt)\n",
          "        r, over = saturate(total >> f, fmt)\n"),
         ("cores/arith.py", "        half = (1 << f) >> 1\n", "        half = 0\n")]),
    "theta6-sign": (
        "theta6 from (n'_y, o'_y) instead of (n'_y, -o'_y): wrong orientation, same tool point",
        [("ik/equations.py", "O = A(Op.CNEG, \"wrist_o\", A(Op.NEG, \"minus_ob_y\", oby), u4)",
          "O = A(Op.CNEG, \"wrist_o\", oby, u4)")]),
}


def apply(pkg: Path, edits) -> None:
    for rel, old, new in edits:
        path = pkg / rel
        text = path.read_text(encoding="utf-8")
        if text.count(old) != 1:
            raise SystemExit(f"mutation no longer applies: {rel} has {text.count(old)} of {old!r}")
        path.write_text(text.replace(old, new), encoding="utf-8")


def run(name: str) -> tuple[bool, str]:
    """(caught, first failing test) for one mutation."""
    _, edits = MUTATIONS[name]
    with tempfile.TemporaryDirectory(prefix=f"mutant-{name}-") as tmp:
        shutil.copytree(ROOT / "hdl/ikcordic", Path(tmp) / "ikcordic",
                        ignore=shutil.ignore_patterns("__pycache__"))
        apply(Path(tmp) / "ikcordic", edits)
        env = dict(os.environ, PYTHONPATH=tmp)
        r = subprocess.run([sys.executable, "-m", "pytest", "-q", "-n", "2", "-p",
                            "no:cacheprovider", *JUDGES], cwd=ROOT, env=env,
                           capture_output=True, text=True)
        out = r.stdout + r.stderr
        assert f"{tmp}/ikcordic" in subprocess.run(
            [sys.executable, "-c", "import ikcordic; print(ikcordic.__file__)"], env=env,
            capture_output=True, text=True).stdout, "the mutant copy is not the one imported"
        failed = [ln.split(" ", 1)[1].split(" - ")[0] for ln in out.splitlines()
                  if ln.startswith("FAILED ")]
        return r.returncode != 0, ("\n           ".join(sorted(failed)) if failed
                                   else out.strip().splitlines()[-1])


def main(argv=None) -> int:
    names = (argv if argv is not None else sys.argv[1:]) or list(MUTATIONS)
    missed = []
    for name in names:
        if name not in MUTATIONS:
            print(f"unknown mutation {name!r}; one of {', '.join(MUTATIONS)}", file=sys.stderr)
            return 2
        caught, by = run(name)
        print(f"{'caught' if caught else 'MISSED'}  {name}: {MUTATIONS[name][0]}\n"
              f"        by {by}", flush=True)
        if not caught:
            missed.append(name)
    return 1 if missed else 0


if __name__ == "__main__":
    raise SystemExit(main())
