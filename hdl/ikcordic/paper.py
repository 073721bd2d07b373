"""The paper's published figures, defined once (not measured here): the benches and
``make system`` compare against them, and the host clock of the paper's experiment is also the
clock of ours (PicoRV32 at the same frequency), the UCF's constraint and ``make fpga``'s
default constraint.
"""

from __future__ import annotations

__all__ = ["CLOCK_MHZ"]

#: The host clock of the paper's experiment (AT91M40800), MHz.
CLOCK_MHZ = 48.0
