"""The local bus between the CM and the IO (paper Fig. 8, where the CM reaches the IO's
registers over LAB/LDB/LCB), as a wiring signature seen from the CM.

- ``start`` (in): a Start request, decoded by the IO (the pin's rising edge or a write of
  CONTROL.START); ``refused`` (in): the Start must be refused, input ``refused_input``
  holds a value a float window refused;
- ``latch`` (out): the CM takes the Start: the IO copies the host's inputs into the register
  file and into the VALUE_* registers; ``relatch`` (out): the check's second computation
  begins: the IO copies the VALUE_* inputs (what the first one computed with) into the file;
- ``file`` (in): the register file (the values the schedule keeps, shared by live range),
  and ``file_parity`` (in), each register's parity bit, written with it (the register and its
  bit hold an even number of ones), which the CM checks where the computation reads it;
- ``results`` (out): per unit output that writes results (``Microcode.write_ports``): the
  value, its register-file write (``file_en``, ``file_addr``) and its write into that output's
  bank of the trace RAM (``trace_en``, ``trace_addr``);
- ``status`` (out): the CM's registers the host reads: busy/done/err, ERR_CODE, CYCLES, the
  STATUS flags, JOINT_Q*, SOL_CHOSEN and the SOL_* masks.
"""

from __future__ import annotations

from amaranth.hdl import signed
from amaranth.lib import wiring
from amaranth.lib.wiring import In, Out

from ikcordic.branches import N_BRANCHES
from ikcordic.coproc.regmap import FLOAT_INPUTS
from ikcordic.robot import N_JOINTS

__all__ = ["FLAGS", "SOL", "ResultPort", "Status", "LocalBus"]

#: The STATUS flags the CM decides (each a :class:`ikcordic.coproc.regmap.StatusBit`).
FLAGS = ("SHOULDER_SINGULAR", "WRIST_SINGULAR", "UNREACHABLE", "INVALID", "OUT_OF_LIMITS",
         "INPUT_REFUSED", "FK_RESIDUAL")
#: The per-branch registers written at End (SOL_CHOSEN and the masks).
SOL = ("SOL_CHOSEN", "SOL_VALID", "SOL_SINGULAR", "SOL_LIMITS")


class ResultPort(wiring.Signature):
    """One unit output's result writes."""

    def __init__(self, width: int, file_size: int, trace_depth: int):
        super().__init__({"data": Out(signed(width)),
                          "file_en": Out(1), "file_addr": Out(range(max(file_size, 1))),
                          "trace_en": Out(1), "trace_addr": Out(range(trace_depth))})


class Status(wiring.Signature):
    """What the CM decides and the host reads (register names in lower case)."""

    def __init__(self, width: int):
        super().__init__({
            "busy": Out(1), "done": Out(1), "err": Out(1), "checked": Out(1),
            "err_code": Out(16), "cycles": Out(16),
            **{k.lower(): Out(1) for k in FLAGS},
            **{k.lower(): Out(range(N_BRANCHES) if k == "SOL_CHOSEN" else N_BRANCHES)
               for k in SOL},
            "joints": Out(signed(width)).array(N_JOINTS),
        })


class LocalBus(wiring.Signature):
    """The CM's side; the IO takes ``.flip()``. ``write_ports``: the unit outputs that write
    results; ``trace_base``, ``trace_depth``: the trace RAM's first used row and its depth."""

    def __init__(self, width: int, file_size: int, write_ports, trace_base: int,
                 trace_depth: int, check: bool = False):
        self.width, self.file_size = width, file_size
        self.write_ports = tuple(write_ports)
        self.trace_base, self.trace_depth = trace_base, trace_depth
        port = ResultPort(width, file_size, trace_depth)
        super().__init__({
            "start": In(1), "refused": In(1), "refused_input": In(range(len(FLOAT_INPUTS))),
            "latch": Out(1), "relatch": Out(1),
            "file": In(signed(width)).array(file_size),
            "file_parity": In(1).array(file_size),
            "results": Out(wiring.Signature({p: Out(port) for p in self.write_ports})),
            "status": Out(Status(width)),
            # with the check: the joints FINISH writes, which the relatch copies into the
            # forward-kinematics check's inputs
            **({"check_joints": Out(signed(width)).array(N_JOINTS)} if check else {}),
        })
