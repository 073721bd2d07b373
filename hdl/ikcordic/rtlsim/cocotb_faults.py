"""cocotb module behind ``make faults`` (``ikcordic.tools.faults``): one computation per run on
the simulated co-processor, with one fault injected into it, and what a host then reads.

The job (JSON, path in $IKCORDIC_FAULTS_JOB) holds the runs; each has the pose and current
joints (codes) and a fault:

- ``{"kind": "none"}``: a fault-free control run;
- ``{"kind": "seu", "path": [...], "bit": b, "cycle": k}``: bit b of the flip-flop at
  ``path`` flipped in cycle k, between the k-th and the next rising edge after the Start
  edge (edge 0, where the CM sees Start); the flip-flop holds the flipped value until the
  design next writes it: a single-event upset. (At a falling edge: read just after a rising
  edge, Verilator's VPI still shows the value before it, and a write then would replace
  what the edge stored.)
- ``{"kind": "rom", "path": [...], "bit": b, "cycle": k, "expect": w}``: a stored ROM bit:
  the ROM's output register flipped in the cycle it holds the word that bit belongs to
  (``expect``: the word it must hold then, checked, so the timing is not assumed);
- ``{"kind": "stuck", "path": [...], "bit": b, "value": v}``: bit b of a core output held at
  v from the Start edge to the end of the computation (rewritten after every edge).

Each run starts from a reset (so no fault outlives its run), writes the pose and current
joints over the native bus, pulses the Start pin, injects, waits for End or Err (at most
``timeout`` edges), then reads STATUS, ERR_CODE and, after End, JOINT_Q1..6. With ``check``
(a co-processor that checks its results) the host enables the interrupt for CHECKED and Err,
waits for it instead (an interrupt with neither CHECKED nor ERR in STATUS is acknowledged
and waited past, as the README's driver does), and reads the joints only when
STATUS.CHECKED is set. One JSON line
per run goes to the job's ``out`` file. An injection that did not take (the register read back
without the flipped bit) is reported, not ignored.
"""

import json
import os

import cocotb
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, FallingEdge, ReadOnly, RisingEdge

from ikcordic.coproc.regmap import RESULT_BASE, IrqBit, Reg, StatusBit
from ikcordic.robot import N_JOINTS
from ikcordic.rtlsim.bus import HostBus, read_bits

PERIOD_NS = 10


def _handle(dut, path):
    h = dut
    for name in path:
        h = getattr(h, name)
    return h


async def _flip(handle, bit: int, want=None) -> str | None:
    """Flip one bit of a register now (between two rising edges: the flip-flops hold what
    the last edge gave them, and the next edge computes from the flipped bit); an error text
    if it did not take."""
    value = read_bits(handle)
    if value is None:
        return f"{handle._path} holds X before the flip"
    if want is not None and value != want:
        return f"{handle._path} = {value:#x} when the flip was due, expected {want:#x}"
    handle.value = value ^ (1 << bit)
    await ReadOnly()
    if read_bits(handle) != value ^ (1 << bit):
        return f"the flip of {handle._path} bit {bit} did not take"
    return None


async def _stuck(dut, handle, bit: int, value: int, state: dict):
    """Hold one bit at every falling edge (what every following rising edge samples) until
    ``state['end']``; called at a falling edge."""
    mask = 1 << bit
    while not state["end"]:
        v = read_bits(handle)
        if v is not None:
            handle.value = (v & ~mask) | (mask if value else 0)
        await FallingEdge(dut.clk)


async def _wait_end(dut, timeout: int, check: bool) -> int | None:
    """Edges until End or Err is high (called between edges), or with the check the ``irq``
    line (enabled for CHECKED and ERR); None after ``timeout``."""
    for k in range(timeout):
        await ReadOnly()
        if (read_bits(dut.irq) if check else read_bits(dut.done) or read_bits(dut.err)):
            return k
        await RisingEdge(dut.clk)
    return None


@cocotb.test()
async def faults(dut):
    job = json.loads(open(os.environ["IKCORDIC_FAULTS_JOB"]).read())
    cocotb.start_soon(Clock(dut.clk, PERIOD_NS, unit="ns").start())
    bus = HostBus(dut, job["width"], 0, period_ns=PERIOD_NS)
    timeout, check = job["timeout"], job["check"]
    with open(job["out"], "w") as out:
        for run in job["runs"]:
            fault = run["fault"]
            await FallingEdge(dut.clk)
            dut.rst.value = 1
            await ClockCycles(dut.clk, 2)
            await FallingEdge(dut.clk)
            dut.rst.value = 0
            if check:
                await bus.write(Reg.IRQ_ENABLE, IrqBit.CHECKED.mask | IrqBit.ERR.mask)
            for i, c in enumerate(run["pose"] + run["current"]):
                await bus.write((job["pose_base"] if i < 12 else job["current_base"] - 12) + i,
                                int(c))
            await FallingEdge(dut.clk)
            dut.start.value = 1
            await RisingEdge(dut.clk)                  # the Start edge: edge 0
            row, state, kind = {}, {"end": False}, fault["kind"]
            await FallingEdge(dut.clk)
            dut.start.value = 0
            if kind == "stuck":
                cocotb.start_soon(_stuck(dut, _handle(dut, fault["path"]), fault["bit"],
                                         fault["value"], state))
            cycle = fault.get("cycle", 0)
            if kind in ("seu", "rom"):
                if cycle:
                    await ClockCycles(dut.clk, cycle)
                    await FallingEdge(dut.clk)      # the middle of cycle `cycle`
                row["inject_error"] = await _flip(_handle(dut, fault["path"]), fault["bit"],
                                                  fault.get("expect"))
                await FallingEdge(dut.clk)
            ended = await _wait_end(dut, timeout - cycle, check)
            if ended is not None:
                ended += cycle
            await FallingEdge(dut.clk)
            status = await bus.read(Reg.STATUS)
            done = StatusBit.CHECKED.mask if check else StatusBit.DONE.mask
            while check and ended is not None and not status & (done | StatusBit.ERR.mask):
                # an interrupt with neither CHECKED nor Err: acknowledge it, wait again
                await bus.write(Reg.IRQ_PENDING, (1 << len(IrqBit)) - 1)
                more = await _wait_end(dut, timeout - ended, check)
                ended = None if more is None else ended + more + 1
                await FallingEdge(dut.clk)
                status = await bus.read(Reg.STATUS)
            state["end"] = True
            row["ended"] = ended
            row.update(status=status, err_code=await bus.read(Reg.ERR_CODE), joints=None)
            if ended is not None and status & done:
                row["joints"] = [await bus.read_signed(RESULT_BASE + i) for i in range(N_JOINTS)]
            if not row.get("inject_error"):
                row.pop("inject_error", None)
            out.write(json.dumps(row) + "\n")
            out.flush()
