"""Reusable cocotb testbench parts for every ikcordic core with the CE/ND/RDY/SCLR handshake.

A core is described to the testbench by a :class:`CoreSpec`: which stimulus field goes to
which input port, which model attribute is expected on which output port, and the core
object itself, whose ``latency``, ``stage_registers()`` and ``model()`` give everything else.
Nothing here knows a latency or a register name.

Split as cocotb's own examples do:

* stall/stream generators (:func:`ce_pattern`, :func:`nd_pattern`, :func:`sclr_schedule`)
  decide *when* things happen;
* :class:`Driver` turns one cycle's decision and the next sample into pin values;
* :class:`Monitor` reads the pins and the stage registers back into plain integers;
* :class:`Scoreboard` keeps a shadow of the pipeline (which sample sits at which depth, as
  ``ce`` freezes it and ``sclr`` flushes it) and compares, after every clock edge, ``rdy``,
  the outputs, ``err`` and every stage register of every occupied depth with ``model()``,
  bit for bit.

Timing: one coroutine per clock, resumed on the *falling* edge. Every register is clocked on
the rising edge, so at the falling edge the state after the last rising edge is settled on
every simulator (Verilator updates registers inside the rising-edge callback, Icarus after
it; at the falling edge the difference is gone), and inputs written there are sampled at the
next rising edge. One trigger per cycle keeps Python overhead low.
"""

from __future__ import annotations

import itertools
import time
from dataclasses import dataclass, field
from typing import Callable, Iterator

import cocotb
import numpy as np
from cocotb.clock import Clock
from cocotb.triggers import FallingEdge

from ikcordic.rtlsim.bus import read_bits

CLOCK_NS = 10


# --------------------------------------------------------------------------- generators
def ce_pattern(rng: np.random.Generator, phase: int = 4000) -> Iterator[int]:
    """``ce`` values: phases of no stall, random stalls, short periodic stalls, long freezes.

    Changing phase every ``phase`` cycles makes one run cover back-to-back operation as well
    as every kind of stall.
    """
    while True:
        kind = int(rng.integers(4))
        if kind == 0:
            yield from itertools.repeat(1, phase)
        elif kind == 1:
            yield from (rng.random(phase) < 0.7).astype(int).tolist()
        elif kind == 2:
            yield from itertools.islice(itertools.cycle([1, 1, 0, 1]), phase)
        else:
            for _ in range(phase // 64):
                yield from itertools.repeat(0, int(rng.integers(1, 16)))
                yield from itertools.repeat(1, int(rng.integers(1, 48)))


def nd_pattern(rng: np.random.Generator, phase: int = 3000) -> Iterator[int]:
    """``nd`` values: back-to-back samples, random gaps and single bubbles."""
    while True:
        kind = int(rng.integers(3))
        if kind == 0:
            yield from itertools.repeat(1, phase)
        elif kind == 1:
            yield from (rng.random(phase) < 0.6).astype(int).tolist()
        else:
            yield from itertools.islice(itertools.cycle([1, 1, 1, 0]), phase)


def sclr_schedule(rng: np.random.Generator, every: int = 5000) -> Iterator[int]:
    """``sclr`` pulses (1 or 2 cycles) at random points, about once per ``every`` cycles."""
    while True:
        yield from itertools.repeat(0, int(rng.integers(every // 2, every * 3 // 2)))
        yield from itertools.repeat(1, int(rng.integers(1, 3)))


# --------------------------------------------------------------------------- core description
@dataclass
class CoreSpec:
    """How the testbench talks to one core.

    ``inputs`` maps an input port to the stimulus field it takes; ``outputs`` maps an output
    port to the attribute of ``core.model(...)``'s result expected there (``err`` included).
    ``model_args`` lists the stimulus fields in the order ``core.model`` takes them.
    """

    core: object
    inputs: dict[str, str]
    outputs: dict[str, str]
    model_args: list[str]

    def run_model(self, stim: dict[str, np.ndarray]):
        return self.core.model(*(stim[k] for k in self.model_args))


@dataclass
class Expected:
    """``model()`` results as Python ints, masked to each register's width (bit patterns)."""

    outputs: dict[str, list[int]]
    stages: dict[str, list[int]]

    @classmethod
    def build(cls, spec: CoreSpec, stim, widths: dict[str, int]) -> "Expected":
        res = spec.run_model(stim)

        def bits(name, arr):
            return (np.asarray(arr, dtype=np.int64) & ((1 << widths[name]) - 1)).tolist()

        outputs = {port: bits(port, getattr(res, attr)) for port, attr in spec.outputs.items()}
        shapes = getattr(spec.core, "stage_register_shapes", dict)()
        stages = {}
        for depth in spec.core.stage_registers():
            for name in depth:
                if name not in res.stages:
                    raise KeyError(f"model() gives no value for stage register {name!r}")
                if name in shapes:  # the model must fit the register, not be cut to fit
                    _check_fits(name, res.stages[name], *shapes[name], widths[name])
                stages[name] = bits(name, res.stages[name])
        return cls(outputs, stages)


def _check_fits(name: str, values, width: int, is_signed: bool, sim_width: int) -> None:
    if sim_width != width:
        raise AssertionError(f"{name}: {sim_width} bits in the simulator, {width} declared")
    v = np.asarray(values, dtype=np.int64)
    lo, hi = (-(1 << (width - 1)), (1 << (width - 1)) - 1) if is_signed else (0, (1 << width) - 1)
    if v.size and (v.min() < lo or v.max() > hi):
        raise AssertionError(f"model value of {name} outside its {width}-bit range")


# --------------------------------------------------------------------------- driver / monitor
class Driver:
    """Puts one cycle's control values and, with ``nd``, the next sample on the pins.

    Without ``nd`` the data inputs carry a different sample of the stimulus (garbage to the
    core), so a core that samples them without ``nd`` is caught.
    """

    def __init__(self, dut, spec: CoreSpec, stim: dict[str, np.ndarray],
                 rng: np.random.Generator):
        self.ce, self.nd, self.sclr = dut["ce"], dut["nd"], dut["sclr"]
        self.ports = [(dut[port], stim[fld].astype(np.int64).tolist())
                      for port, fld in spec.inputs.items()]
        self.n = len(next(iter(stim.values())))
        self.rng = rng

    def drive(self, ce: int, sclr: int, nd: int, index: int | None) -> None:
        self.ce.value = ce
        self.sclr.value = sclr
        self.nd.value = nd
        if index is None:
            index = int(self.rng.integers(self.n))
        for handle, values in self.ports:
            handle.value = values[index]


class Monitor:
    """Reads ``rdy``, the outputs and chosen stage registers back as bit patterns."""

    def __init__(self, dut, spec: CoreSpec):
        self.rdy = dut["rdy"]
        self.outputs = {port: dut[port] for port in spec.outputs}
        self.stage_handles: list[list[tuple[str, object]]] = []
        for d, names in enumerate(spec.core.stage_registers()):
            row = []
            for name in names:
                try:
                    row.append((name, dut[name]))
                except (KeyError, AttributeError) as exc:
                    raise AssertionError(
                        f"stage register {name!r} (depth {d}) is not visible in the "
                        f"simulator hierarchy") from exc
            self.stage_handles.append(row)
        self.widths = {port: len(h) for port, h in self.outputs.items()}
        self.widths.update({name: len(h) for row in self.stage_handles for name, h in row})

    def outputs_now(self) -> dict[str, int | None]:
        return {port: read_bits(h) for port, h in self.outputs.items()}

    def stage_now(self, depth: int) -> list[tuple[str, int | None]]:
        return [(name, read_bits(h)) for name, h in self.stage_handles[depth]]


# --------------------------------------------------------------------------- scoreboard
@dataclass
class Stats:
    accepted: int = 0
    delivered: int = 0
    flushed: int = 0
    cycles: int = 0
    stage_checks: int = 0
    delivered_index: list[int] = field(default_factory=list)


class Scoreboard:
    """Shadow pipeline + bit-exact comparison with ``model()``.

    ``slots[d]`` is the index of the sample at depth d (None for a bubble). The last depth,
    ``latency - 1``, is the output rank: ``rdy`` must be high exactly while it holds a sample,
    and ``err`` low while it does not. :meth:`edge` advances the shadow exactly as the
    handshake contract says the hardware advances.
    """

    MAX_REPORTS = 30

    def __init__(self, spec: CoreSpec, expected: Expected, log):
        self.latency = spec.core.latency
        self.slots: list[int | None] = [None] * self.latency
        self.expected = expected
        self.errors: list[str] = []
        self.stats = Stats()
        self.log = log

    def edge(self, ce: int, sclr: int, nd: int, index: int | None) -> None:
        """Advance the shadow by one rising edge with these input values."""
        if sclr:  # the contract: sclr clears whether or not ce is high
            # (the output rank's sample was delivered when it got there)
            self.stats.flushed += sum(s is not None for s in self.slots[:-1])
            if nd and ce:
                self.stats.flushed += 1  # offered on the clearing edge: dropped too
            self.slots = [None] * self.latency
            return
        if not ce:
            return
        self.slots = [index if nd else None] + self.slots[:-1]
        if self.slots[-1] is not None:
            self.stats.delivered += 1
            self.stats.delivered_index.append(self.slots[-1])

    def fail(self, msg: str) -> None:
        if len(self.errors) < self.MAX_REPORTS:
            self.log.error(msg)
        self.errors.append(msg)

    def check(self, cycle: int, monitor: Monitor) -> None:
        """Compare the state after the last edge with the shadow."""
        outs = monitor.outputs_now()
        rdy = read_bits(monitor.rdy)
        if rdy is None or any(v is None for v in outs.values()):
            self.fail(f"cycle {cycle}: X/Z on an output: rdy={rdy} {outs}")
            return
        out = self.slots[-1]
        if rdy != (out is not None):
            self.fail(f"cycle {cycle}: rdy={rdy}, expected {int(out is not None)} "
                      f"(sample {out}); latency or rdy timing wrong")
        if out is not None:
            for port, got in outs.items():
                want = self.expected.outputs[port][out]
                if got != want:
                    self.fail(f"cycle {cycle}: sample {out}: {port}={got:#x}, model {want:#x}")
        elif outs.get("err"):
            self.fail(f"cycle {cycle}: err high without rdy")
        for depth, sample in enumerate(self.slots):
            if sample is None:
                continue
            for name, got in monitor.stage_now(depth):
                self.stats.stage_checks += 1
                want = self.expected.stages[name][sample]
                if got != want:
                    self.fail(f"cycle {cycle}: sample {sample} at depth {depth}: {name}="
                              f"{'X' if got is None else hex(got)}, model {want:#x}")

    def result(self) -> None:
        if self.errors:
            raise ScoreboardError(self.errors)


class ScoreboardError(AssertionError):
    """Mismatches found by the scoreboard; ``errors`` holds every message."""

    def __init__(self, errors: list[str]):
        super().__init__(f"{len(errors)} mismatches; first: {errors[0]}")
        self.errors = errors


# --------------------------------------------------------------------------- the test loop
async def run_stream(dut, spec: CoreSpec, stim: dict[str, np.ndarray], seed: int,
                     *, stalls: bool = True, sclr_every: int | None = 5000,
                     tamper: Callable[[Expected], None] | None = None) -> Stats:
    """Send every sample of ``stim`` through the core and check everything on every cycle.

    ``tamper`` lets a test corrupt one expected value to prove the scoreboard can fail.
    Returns the statistics; raises AssertionError on any mismatch.
    """
    if len(spec.core.stage_registers()) != spec.core.latency:
        raise AssertionError(f"stage_registers() has {len(spec.core.stage_registers())} "
                             f"depths but latency is {spec.core.latency}")
    rng = np.random.default_rng(seed)
    driver = Driver(dut, spec, stim, rng)
    monitor = Monitor(dut, spec)
    expected = Expected.build(spec, stim, monitor.widths)
    if tamper is not None:
        tamper(expected)
    board = Scoreboard(spec, expected, dut._log)

    ce_gen = ce_pattern(rng) if stalls else itertools.repeat(1)
    nd_gen = nd_pattern(rng) if stalls else itertools.repeat(1)
    sclr_gen = sclr_schedule(rng, sclr_every) if sclr_every else itertools.repeat(0)

    cocotb.start_soon(Clock(dut["clk"], CLOCK_NS, unit="ns").start())
    # Synchronous reset with ce low: reset must not depend on ce.
    dut["rst"].value = 1
    driver.drive(0, 0, 0, None)
    for _ in range(3):
        await FallingEdge(dut["clk"])
    dut["rst"].value = 0

    t0 = time.perf_counter()
    n, nxt, cycle = driver.n, 0, 0
    drain = 0
    while drain <= board.latency + 2:
        await FallingEdge(dut["clk"])
        board.check(cycle, monitor)
        if len(board.errors) > 200:
            break
        ce, sclr = next(ce_gen), next(sclr_gen)
        nd = next(nd_gen) if nxt < n else 0
        index = nxt if nd else None
        driver.drive(ce, sclr, nd, index)
        board.edge(ce, sclr, nd, index)
        if nd and ce:
            nxt += 1
            board.stats.accepted += 1
        if nxt >= n:
            drain += ce  # keep clocking until the last sample is out
        cycle += 1
    board.stats.cycles = cycle
    elapsed = time.perf_counter() - t0
    s = board.stats
    dut._log.info(
        "%d samples sent, %d delivered, %d flushed by sclr, %d cycles, %d stage-register "
        "checks, %.1f s, %.0f samples/s", s.accepted, s.delivered, s.flushed, s.cycles,
        s.stage_checks, elapsed, s.accepted / elapsed)
    board.result()
    assert s.accepted == n, "not every sample was sent"
    assert s.delivered + s.flushed == s.accepted, \
        f"{s.accepted} accepted but {s.delivered} delivered + {s.flushed} flushed"
    return s


# --------------------------------------------------------------------------- shared tests
async def back_to_back(dut, spec: CoreSpec, stim: dict[str, np.ndarray]) -> None:
    """No stalls and no gaps: one new sample on every clock, and nothing lost."""
    stats = await run_stream(dut, spec, stim, seed=2, stalls=False, sclr_every=None)
    n = len(next(iter(stim.values())))
    assert stats.cycles <= n + spec.core.latency + 4, "the core did not take a sample per clock"


async def scoreboard_catches_wrong_model(dut, spec: CoreSpec, stim: dict[str, np.ndarray],
                                         port: str) -> None:
    """Flip one bit of one expected output (``port``, sample 5) and one bit of one expected
    mid-pipeline register (sample 7): the scoreboard must report exactly those two."""
    mid = spec.core.stage_registers()[spec.core.latency // 2][0]

    def tamper(expected):
        expected.outputs[port][5] ^= 1
        expected.stages[mid][7] ^= 1 << 2

    try:
        await run_stream(dut, spec, stim, seed=3, stalls=False, sclr_every=None, tamper=tamper)
    except ScoreboardError as exc:
        text = "\n".join(exc.errors)
        assert len(exc.errors) == 2, text
        assert f"sample 5: {port}" in text and "sample 7 at depth" in text and mid in text, text
    else:
        raise AssertionError("the scoreboard accepted a wrong model value")
