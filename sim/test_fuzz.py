"""pytest entry point: the seeded bus fuzz test (sim/cocotb_fuzz.py) as part of `make test`.

`make fuzz` runs the long one (FUZZ_N, default 10 000 transactions, on Verilator;
FUZZ_SEED picks the seed). A failure names the seed and the count to reproduce it.
"""

import os

import pytest

from . import harness

# Transactions per run in `make test` (Verilator is the fast one).
SHORT = {"verilator": 3000, "icarus": 800, "ghdl": 400}


def _run(sim, n, seed, extra=None):
    env = {"FUZZ_N": str(n), "FUZZ_SEED": str(seed), **(extra or {})}
    harness.run_cocotb("ikcordic_top", sim, harness.CONFIGS["default"], "cocotb_fuzz",
                       extra_env=env)


@pytest.mark.parametrize("sim", [s for s in harness.SIMULATORS if s in SHORT])
def test_fuzz_short(sim):
    _run(sim, SHORT[sim], int(os.environ.get("FUZZ_SEED", 6)))


def test_fuzz_catches_a_wrong_expectation():
    """The model told to expect a wrong STATUS after each Start: the run must fail."""
    with pytest.raises(AssertionError, match="cocotb tests failed"):
        _run("icarus", 300, 6, {"FUZZ_SABOTAGE": "1"})


@pytest.mark.skipif(not os.environ.get("FUZZ_LONG"),
                    reason="optional long bus fuzz (FUZZ_N transactions, about a minute): runs only with FUZZ_LONG=1, i.e. make fuzz")
def test_fuzz_long():
    _run(os.environ.get("FUZZ_SIM", "verilator"), int(os.environ.get("FUZZ_N", 10000)),
         int(os.environ.get("FUZZ_SEED", 1)))


# Accesses per wrapper in `make test` (FUZZ_STD_N, FUZZ_STD_SIM in `make fuzz-std`).
STD_SHORT = {"verilator": 1000, "icarus": 200, "ghdl": 100}
STD = {"axil": "ikcordic_axil", "wb": "ikcordic_wb"}


def _run_std(bus, sim, n, seed, extra=None):
    env = {"FUZZ_N": str(n), "FUZZ_SEED": str(seed), **(extra or {})}
    harness.run_cocotb(STD[bus], sim, harness.CONFIGS["default"], "cocotb_fuzz_std",
                       extra_env=env)


@pytest.mark.parametrize("sim", [s for s in harness.SIMULATORS if s in STD_SHORT])
@pytest.mark.parametrize("bus", list(STD))
def test_fuzz_std_short(bus, sim):
    _run_std(bus, sim, STD_SHORT[sim], int(os.environ.get("FUZZ_SEED", 6)))


@pytest.mark.parametrize("bus", list(STD))
def test_fuzz_std_catches_a_wrong_expectation(bus):
    with pytest.raises(AssertionError, match="cocotb tests failed"):
        _run_std(bus, "icarus", 200, 6, {"FUZZ_SABOTAGE": "1"})


@pytest.mark.skipif(not os.environ.get("FUZZ_LONG"),
                    reason="optional long wrapper fuzz: runs only with FUZZ_LONG=1, i.e. make fuzz")
@pytest.mark.parametrize("bus", list(STD))
def test_fuzz_std_long(bus):
    _run_std(bus, os.environ.get("FUZZ_SIM", "verilator"),
             int(os.environ.get("FUZZ_STD_N", os.environ.get("FUZZ_N", 10000))),
             int(os.environ.get("FUZZ_SEED", 1)))
