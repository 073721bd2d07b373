"""cocotb driver for the co-processor's host bus (GAB/GDB, cs/rd/wr, hold) and its IK sequence.

The host side of `ikcordic.coproc.top`: an access raises ``cs`` with ``rd`` or ``wr`` for at least
1 + ``wait_states`` cycles and until ``hold`` is seen low at a rising edge, then drops the
strobe for one cycle; a read's data is taken at that edge. ``wait_states`` models the AT91's
programmable wait states (the paper ran with three). A float window's read and an input's
last-part write hold the host longer (``slow``: ``floatwin.slow_accesses``, for the bus-rule
check).
"""

from __future__ import annotations

from cocotb.triggers import FallingEdge, ReadOnly, RisingEdge
from cocotb.utils import get_sim_time

from ikcordic.branches import N_BRANCHES
from ikcordic.coproc.regmap import (
    CURRENT_BASE,
    POSE_BASE,
    RESULT_BASE,
    SOL_BASE,
    SOL_STRIDE,
    ControlBit,
    Reg,
    StatusBit,
)
from ikcordic.robot import N_JOINTS


def raw_bits(handle) -> str:
    """A signal's bits as the simulator's string of 0/1/X/Z/U characters.

    The one place that reads the simulator's binary string directly (cocotb's private
    ``_handle``): ``handle.value`` builds a LogicArray per read, which made the scoreboards,
    which read every occupied register every clock, ~1.5x slower."""
    return handle._handle.get_signal_val_binstr()


def read_bits(handle) -> int | None:
    """The raw bit pattern of a signal as an int, or None if any bit is X/Z/U."""
    try:
        return int(raw_bits(handle), 2)
    except ValueError:
        return None


def _bits(handle) -> int:
    return int(raw_bits(handle), 2)


class RegisterHost:
    """What a host does with the co-processor's registers, whatever the bus: solve a pose.
    A bus supplies ``write``, ``read``, ``start`` and ``wait_end``."""

    width: int

    async def read_signed(self, addr: int) -> int:
        v = await self.read(addr) & ((1 << self.width) - 1)
        return v - (1 << self.width) if v >> (self.width - 1) else v

    async def solve(self, pose_codes, current_codes, use_pin: bool = False,
                    timeout: int = 100_000) -> dict:
        """Write pose and current joints, Start, wait for End or Err, read status and joints."""
        for i, c in enumerate(pose_codes):
            await self.write(POSE_BASE + i, int(c))
        for i, c in enumerate(current_codes):
            await self.write(CURRENT_BASE + i, int(c))
        await self.start(use_pin)
        await self.wait_end(timeout)
        return await self.results()

    async def wait_checked(self, timeout: int = 100_000) -> int:
        """After End on a co-processor with the check: poll STATUS until CHECKED or ERR;
        returns STATUS."""
        for _ in range(timeout):
            status = await self.read(Reg.STATUS)
            if status & (StatusBit.CHECKED.mask | StatusBit.ERR.mask):
                return status
        raise TimeoutError("neither CHECKED nor Err after End")

    async def results(self) -> dict:
        """STATUS, ERR_CODE, CYCLES and (after End) the joints and the chosen branch."""
        status = await self.read(Reg.STATUS)
        out = {"status": status, "err_code": await self.read(Reg.ERR_CODE),
               "cycles": await self.read(Reg.CYCLES), "joints": None, "branch": None}
        if status & StatusBit.DONE.mask:
            out["joints"] = [await self.read_signed(RESULT_BASE + i) for i in range(N_JOINTS)]
            out["branch"] = await self.read(Reg.SOL_CHOSEN)
        return out

    async def solutions(self) -> list[list[int]]:
        """Every branch's six joints (SOL_B<b>_Q<n>), as codes."""
        return [[await self.read_signed(SOL_BASE + SOL_STRIDE * b + i) for i in range(N_JOINTS)]
                for b in range(N_BRANCHES)]


class HostBus(RegisterHost):
    def __init__(self, dut, width: int, wait_states: int = 0, period_ns: int | None = None,
                 slow=()):
        self.dut, self.width, self.wait_states = dut, width, wait_states
        self.slow = dict(slow or {})
        self.period_ns = period_ns
        self.clk = dut.clk
        self.accesses = 0
        self.cycles = 0
        for s in (dut.cs, dut.rd, dut.wr, dut.start):
            s.value = 0
        dut.gab.value = 0
        dut.gdb_w.value = 0

    @property
    def edge(self) -> int:
        """The number of the last rising clock edge: from the simulation time when the clock
        period is known (no edge goes uncounted), else the edges this driver waited for."""
        if self.period_ns:
            return int(get_sim_time(unit="ns") // self.period_ns)
        return self.cycles

    async def tick(self, n: int = 1):
        for _ in range(n):
            await RisingEdge(self.clk)
            self.cycles += 1

    async def access(self, addr: int, write: bool, data: int = 0, *,
                     wait_states: int | None = None, idle: bool = True,
                     check=None) -> tuple[int, int]:
        """One access: strobe up now (call it after a falling edge), down at the falling edge
        after ``1 + wait_states`` cycles with ``hold`` low, then (``idle``) one idle cycle.
        ``check(ok, message)``, if given, is told whether ``hold`` was high in the first
        cycle and low from the second (the bus rules; later by the ``slow`` cycles of the
        address). Returns (the number of the access's first rising edge,
        counted by this driver, and the data on ``gdb_r`` when ``hold`` is seen low)."""
        d = self.dut
        ws = self.wait_states if wait_states is None else wait_states
        d.gab.value = addr
        d.cs.value = 1
        if write:
            d.gdb_w.value = data & ((1 << len(d.gdb_w)) - 1)
            d.wr.value = 1
        else:
            d.rd.value = 1
        await ReadOnly()
        if check:
            check(raw_bits(d.hold) == "1", f"hold low in the first cycle at 0x{addr:03X}")
        long = self.slow.get(addr, (0, 0))[1 if write else 0]
        held, first_edge, value = 0, None, None
        while True:
            await RisingEdge(self.clk)
            self.cycles += 1
            held += 1
            await ReadOnly()
            if first_edge is None:
                first_edge = self.edge
            if check and held <= long + 1:
                check(raw_bits(d.hold) == ("0" if held == long + 1 else "1"),
                      f"hold {'high' if held == long + 1 else 'low'} after {held} cycle(s) "
                      f"at 0x{addr:03X}")
            if held > max(ws, long) and not _bits(d.hold):
                value = _bits(d.gdb_r)
                break
            if held > 64:
                raise TimeoutError(f"hold stuck high on access to 0x{addr:03X}")
        await FallingEdge(self.clk)  # drop the strobe so that the next edge sees it low
        d.cs.value = d.rd.value = d.wr.value = 0
        if idle:
            await RisingEdge(self.clk)
            self.cycles += 1
        self.accesses += 1
        return first_edge, value

    async def _access(self, addr: int, write: bool, data: int = 0) -> int:
        return (await self.access(addr, write, data))[1]

    async def write(self, addr: int, value: int) -> None:
        await self._access(addr, True, value)

    async def read(self, addr: int) -> int:
        return await self._access(addr, False)

    async def start(self, use_pin: bool = False) -> None:
        """Start by the pin (one cycle) or by CONTROL.START."""
        if use_pin:
            self.dut.start.value = 1
            await self.tick()
            await FallingEdge(self.clk)
            self.dut.start.value = 0
        else:
            await self.write(Reg.CONTROL, ControlBit.START.mask)

    async def wait_end(self, timeout: int = 100_000) -> None:
        """Until the End or Err line is high (then at a falling edge)."""
        waited = 0
        while True:
            await ReadOnly()
            if _bits(self.dut.done) or _bits(self.dut.err):
                break
            await RisingEdge(self.clk)
            self.cycles += 1
            waited += 1
            if waited > timeout:
                raise TimeoutError("neither End nor Err after Start")
        await FallingEdge(self.clk)
