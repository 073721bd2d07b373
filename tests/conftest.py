"""The tests mirror the package: tests/cores, tests/ik, tests/coproc, tests/model, tests/emit,
tests/tools; what concerns the whole (the accuracy contract, the README's figures) sits here.
The shared helpers (kinhelp.py) live in this folder."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
