"""The paper's published figures, defined once (not measured here): the benches and
``make system`` compare against them, and the host clock of the paper's experiment is also the
clock of ours (PicoRV32 at the same frequency), the UCF's constraint and ``make fpga``'s
default constraint.
"""

from __future__ import annotations

__all__ = ["CLOCK_MHZ", "PAPER"]

#: The host clock of the paper's experiment (AT91M40800), MHz.
CLOCK_MHZ = 48.0
#: The paper's published figures: the co-processor's period and the software IK on the host
#: (ms), its operation count, host clock and bus wait states, and its accuracy claim (mm).
PAPER = {"period_ms": 7.5, "software_ms": 17.6, "ops": 43, "clock_mhz": CLOCK_MHZ,
         "wait_states": 3, "accuracy_mm": 3.0}
