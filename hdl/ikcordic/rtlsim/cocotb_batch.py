"""cocotb module behind `ikcordic ik --model rtl`: a host that feeds a batch of poses to the
simulated co-processor over its bus, as the paper's AT91 did, and records what it reads back.

The job (JSON, path in $IKCORDIC_RTL_JOB) holds the pose and current-joint codes, which rows
to send, ``follow``, ``all`` (also read every branch's joints and masks), ``check`` (a
co-processor with the self-check: after End wait for CHECKED or Err, then the final STATUS and
ERR_CODE and the registers at the addresses ``residuals``; joints only if checked), the bus
(``native`` with its wait states, or a wrapper's: ``axil``,
``wb``, with the register map's signed addresses and data width); one JSON line per row is
appended to the job's ``out`` file as soon as the row is done (the caller shows progress
from it). ``bus_cycles``: edges from before the first input write to after the last joint
read.
"""

import json
import os

import cocotb
from cocotb.clock import Clock
from cocotb.triggers import ClockCycles, FallingEdge

from ikcordic.coproc.regmap import Reg, StatusBit
from ikcordic.rtlsim.bus import HostBus
from ikcordic.rtlsim.std_bus import HOSTS

PERIOD_NS = 10


@cocotb.test()
async def rtl_batch(dut):
    job = json.loads(open(os.environ["IKCORDIC_RTL_JOB"]).read())
    cocotb.start_soon(Clock(dut.clk, PERIOD_NS, unit="ns").start())
    dut.rst.value = 1
    if job["bus"] == "native":
        bus = HostBus(dut, job["width"], job["wait_states"], period_ns=PERIOD_NS)
        await ClockCycles(dut.clk, 3)
    else:                  # not at time 0 (std_bus.host_for)
        await ClockCycles(dut.clk, 1)
        bus = HOSTS[job["bus"]](dut, job["width"], job["bus_width"], job["signed"],
                                period_ns=PERIOD_NS)
        await ClockCycles(dut.clk, 2)
    await FallingEdge(dut.clk)
    dut.rst.value = 0
    followed = job["current"][0] if job["current"] else None   # --follow starts from row 1's
    with open(job["out"], "w") as out:
        for pose, current, send in zip(job["poses"], job["current"], job["send"]):
            row = {"sent": bool(send)}
            if send:
                start = bus.edge
                got = await bus.solve(pose, followed if job["follow"] else current)
                if job.get("check") and got["joints"] is not None:
                    got["status"] = await bus.wait_checked()
                    got["err_code"] = await bus.read(Reg.ERR_CODE)
                    got["residuals"] = [await bus.read_signed(a) for a in job["residuals"]]
                    if not got["status"] & StatusBit.CHECKED.mask:
                        got["joints"] = None            # not to be used
                row.update(got, bus_cycles=bus.edge - start)
                if job.get("all") and got["joints"] is not None:
                    row["solutions"] = await bus.solutions()
                    row["sol_valid"] = await bus.read(Reg.SOL_VALID)
                    row["sol_singular"] = await bus.read(Reg.SOL_SINGULAR)
                if got["joints"] is not None:
                    followed = got["joints"]
            out.write(json.dumps(row) + "\n")
            out.flush()
