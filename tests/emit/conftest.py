"""Fixtures of the back end's tests: the stand-in design (tests/standin.py), its VHDL, and its
simulation under Icarus and GHDL, made once for all of tests/emit."""

import shutil

import pytest
from amaranth.back import verilog

from ikcordic.emit import parse_ports, verilog_to_vhdl

from standin import TOP, Standin, simulate_verilog, simulate_vhdl, stimulus, verilog_tb, vhdl_tb


@pytest.fixture(scope="session")
def simulators():
    """Debian's iverilog and ghdl are test dependencies (make test installs them): missing,
    these tests fail rather than skip."""
    missing = [t for t in ("iverilog", "ghdl") if not shutil.which(t)]
    if missing:
        pytest.fail(f"needs Debian's {' and '.join(missing)}: run make simulators (make test "
                    f"installs them)")


@pytest.fixture(scope="session")
def design(simulators):
    v = verilog.convert(Standin(), name=TOP, emit_src=False)
    ports = parse_ports(v, TOP)
    return {"verilog": v, "ports": ports, "vhdl": verilog_to_vhdl(v, TOP)}


@pytest.fixture(scope="session")
def sims(design, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("emit_sim")
    vectors = stimulus(design["ports"])
    ref = simulate_verilog(design["verilog"], verilog_tb(design["ports"], vectors), tmp / "iv")
    got = simulate_vhdl(design["vhdl"], vhdl_tb(design["ports"], vectors), tmp / "ghdl")
    return {"verilog": ref, "vhdl": got, "vectors": vectors, "tmp": tmp}
