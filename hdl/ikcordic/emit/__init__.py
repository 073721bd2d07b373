"""HDL back end: what goes from Amaranth's Verilog to an FPGA engineer's toolchain.

Everything here is a pure function of text: Verilog in, VHDL / report / handoff text out.

- :func:`verilog_to_vhdl` -- VHDL-93 (``ieee.numeric_std``) of an Amaranth Verilog module,
  checked by analysing and elaborating it with GHDL.
- :func:`spartan3_report`, :func:`format_report` -- Yosys ``synth_xilinx -family xc3s`` figures
  against an XC3S2000.
- :func:`parse_ports`, :func:`fusesoc_core`, :func:`ucf_template` -- the vendor-flow handoff.

Every failure of an external tool raises :class:`EmitError`, which carries the tool's name and
its log. See ``docs/hdl_backend.md`` for the route and its reasons.
"""

import importlib

from ikcordic.emit.tool import (  # noqa: F401  (re-exported: the package's error and tool runner)
    DESIGN_FILE,
    EmitError,
    find_tool,
    kill_children,
    run_tool,
    run_yosys,
)

# The modules' public functions, imported on first use (PEP 562) so that importing the package
# imports none of its modules, and no module that imports the package is imported back by it.
_LAZY = {
    "verilog_to_vhdl": "vhdl",
    "XC3S2000": "synth", "spartan3_report": "synth", "format_report": "synth",
    "Port": "handoff", "parse_ports": "handoff", "fusesoc_core": "handoff",
    "ucf_template": "handoff",
}


def __getattr__(name: str):
    if name in _LAZY:
        value = getattr(importlib.import_module(f"{__name__}.{_LAZY[name]}"), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


__all__ = [
    "EmitError",
    "verilog_to_vhdl",
    "XC3S2000", "spartan3_report", "format_report",
    "Port", "parse_ports", "fusesoc_core", "ucf_template",
]
