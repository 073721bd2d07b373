"""The check of the written VHDL: GHDL analyses and elaborates it as VHDL-93."""

import tempfile
from pathlib import Path

from ikcordic.emit.tool import run_tool


def check_with_ghdl(vhdl_text: str, top: str):
    """Raises :class:`ikcordic.emit.EmitError` if GHDL (``--std=93c``) rejects the text."""
    with tempfile.TemporaryDirectory(prefix="ikcordic-ghdl-") as tmp:
        tmp = Path(tmp)
        (tmp / f"{top}.vhd").write_text(vhdl_text)
        flags = ["--std=93c", "--workdir=."]
        run_tool("ghdl", ["-a", *flags, f"{top}.vhd"], tmp, f"analysing {top}.vhd")
        run_tool("ghdl", ["-e", *flags, top], tmp, f"elaborating {top}")
