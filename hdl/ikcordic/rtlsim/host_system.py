"""The system simulation: PicoRV32 running the firmware of ``firmware/`` with the co-processor
on its bus (``sim/system/``), built with Verilator and run from Python.

- :func:`build_firmware` compiles the two programs (``firmware/Makefile``, Debian's RISC-V
  GCC and picolibc) into RAM images;
- :func:`build_model` makes the Verilator executable of ``sim/system/system_top.v`` with the
  committed ``gen/verilog/ikcordic_top.v`` and PicoRV32 from ``pythondata-cpu-picorv32``
  (once per set of sources, in a directory named by their hash);
- :func:`run` loads a program and a job (:func:`write_job`), clocks the system to the
  firmware's exit and parses the testbench's log (``sim/system/harness.cpp``) into a
  :class:`Run`: per pose the status, the CPU's cycle count of the IK call, the joints, and
  the co-processor's bus accesses during the call.

The memory map is ``firmware/memmap.h``'s (:func:`memory_map`), the record layout
``firmware/system.h``'s.
"""

from __future__ import annotations

import hashlib
import importlib.metadata
import json
import re
import shutil
import struct
import subprocess
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ikcordic.coproc.floatwin import READ_WAIT, WRITE_WAIT
from ikcordic.rtlsim.run import build_environment, setup_verilator
from ikcordic.robot import N_JOINTS

__all__ = ["SystemSimError", "Access", "Pose", "Run", "CROSS_GCC", "APIS", "DRIVERS",
           "coproc_program",
           "PROGRAMS", "defines",
           "BUSES", "memory_map", "toolchain_check", "build_firmware", "build_model", "write_job",
           "read_log", "run"]

#: Program (b)'s APIs: the README's ikc_solve() (double, binary64 through the float windows),
#: ikc_solve_f() (float, binary32) and ikc_solve_q() (the fixed-point codes).
APIS = ("double", "float", "fixed")


#: Program (b)'s drivers, each with its firmware's name suffix (firmware/Makefile): the README's
#: ikc_solve*() polling STATUS; ikc_start()/ikc_irq_handler()/ikc_finish() on the interrupt;
#: ikc_step*(), pipelined (the next pose written while the co-processor works).
DRIVERS = {"polling": "", "irq": "_irq", "pipelined": "_pipe"}


def coproc_program(api: str, driver: str) -> str:
    """Program (b)'s firmware for one API and driver (firmware/Makefile builds it)."""
    return f"ik_coproc_{api}{DRIVERS[driver]}"


PROGRAMS = ("ik_soft", *(coproc_program(a, d) for a in APIS for d in DRIVERS))
#: The co-processor's place in the system: "native", PicoRV32's own bus and sim/system/
#: ikc_bridge.v to the paper's bus; "axil", picorv32_axi and the AXI4-Lite wrapper
#: ikcordic_axil behind sim/system/axil_decoder.v.
BUSES = ("native", "axil")
CROSS_GCC = "riscv64-unknown-elf-gcc"
PICOLIBC_SPECS = Path("/usr/lib/picolibc/riscv64-unknown-elf/picolibc.specs")
#: struct job of firmware/system.h up to the poses: magic, poses, links[4], q0[6]
JOB_HEADER = struct.Struct(f"<II4d{N_JOINTS}d")


class SystemSimError(RuntimeError):
    """The system cannot be built or a run failed; the message says what and where."""


#: Per bus: the top module and its Verilog sources in sim/system/, the co-processor from gen/
SYSTEMS = {"native": ("system_top", ("system_top.v", "ikc_bridge.v"), "ikcordic_top.v"),
           "axil": ("system_axil_top", ("system_axil_top.v", "axil_decoder.v", "axil_ram.v"),
                    "ikcordic_axil.v")}
#: The host-bus strobe the testbench checks (its +wait_states): the bridge's wait states on
#: the native bus; ikcordic_axil's own bridge holds it for two edges (one wait state).
WRAPPER_WAIT_STATES = {"axil": 1}


def _sources(root: Path, bus: str = "native") -> dict[str, Path]:
    if bus not in SYSTEMS:
        raise SystemSimError(f"bus {bus!r}: use one of {', '.join(SYSTEMS)}")
    _, verilog, coproc = SYSTEMS[bus]
    files = {f"rtl{i}": root / "sim/system" / v for i, v in enumerate(verilog)}
    files.update({"harness": root / "sim/system/harness.cpp",
                  "include": root / "sim/system/system.vh",
                  "coproc": root / "gen/verilog" / coproc,
                  "memmap": root / "firmware/memmap.h"})
    missing = [str(p) for p in files.values() if not p.is_file()]
    if missing:
        raise SystemSimError(f"not found: {', '.join(missing)} (run from the repository's root, "
                             f"or give its path)")
    try:
        import pythondata_cpu_picorv32 as pico
    except ImportError:
        raise SystemSimError("the PyPI package pythondata-cpu-picorv32 is not installed "
                             "(make .venv/.installed installs it)") from None
    files["cpu"] = Path(pico.data_location) / "picorv32.v"
    return files


def defines(path: Path) -> tuple[dict[str, int], dict[str, str]]:
    """The integer ``#define NAME VALUE`` lines of a firmware header (decimal or 0x hex, with
    an optional u) and the comment after each: ({NAME: value}, {NAME: comment})."""
    values, notes = {}, {}
    for m in re.finditer(r"^#define (\w+)\s+(0x[0-9A-Fa-f]+|\d+)u?\b[ \t]*(?:/\*\s*(.*?)\s*\*/)?",
                         path.read_text(), re.M):
        values[m[1]] = int(m[2], 0)
        notes[m[1]] = m[3] or ""
    return values, notes


def memory_map(root: Path) -> dict[str, int]:
    """firmware/memmap.h's ``SYS_NAME`` values -> {"RAM_BASE": ..., ...}."""
    out = {k[4:]: v for k, v in defines(root / "firmware/memmap.h")[0].items()
           if k.startswith("SYS_")}
    need = {"RAM_BASE", "RAM_BYTES", "JOB_BASE", "IKC_BASE", "IKC_STRIDE", "IKC_IRQ",
            "IRQ_VECTOR", "RESULT_BASE"}
    if not need <= out.keys():
        raise SystemSimError(f"firmware/memmap.h lacks {', '.join(sorted(need - out.keys()))}")
    if out["IKC_STRIDE"] != 4:
        raise SystemSimError(f"firmware/memmap.h: SYS_IKC_STRIDE {out['IKC_STRIDE']}, but both "
                             f"buses of sim/system put one register per 32-bit word (4)")
    if not 3 <= out["IKC_IRQ"] <= 31:
        raise SystemSimError(f"firmware/memmap.h: SYS_IKC_IRQ {out['IKC_IRQ']}: use 3..31 "
                             f"(PicoRV32 keeps lines 0-2 for itself)")
    return out


def _firmware(root: Path) -> dict:
    """firmware/system.h's numbers (magics, record size, marks) and exit codes with their
    meanings."""
    values, notes = defines(root / "firmware/system.h")
    need = {"JOB_MAGIC", "RESULT_MAGIC", "RECORD_WORDS", "MARK_BEGIN", "MARK_END"}
    if not need <= values.keys():
        raise SystemSimError(f"firmware/system.h lacks {', '.join(sorted(need - values.keys()))}")
    return {**values, "exit": {v: notes[k] for k, v in values.items() if k.startswith("EXIT_")}}


def toolchain_check() -> None:
    """Refuse, naming the Debian packages, when the RISC-V compiler or picolibc is missing."""
    if shutil.which(CROSS_GCC) is None or not PICOLIBC_SPECS.is_file():
        raise SystemSimError(f"{CROSS_GCC} or picolibc is missing: apt-get install "
                             f"gcc-riscv64-unknown-elf picolibc-riscv64-unknown-elf (make system "
                             f"installs them when run as root)")


def _hex_words(data: bytes, word_address: int = 0) -> str:
    """$readmemh text of little-endian 32-bit words, starting at ``word_address``."""
    data += b"\0" * (-len(data) % 4)
    words = struct.unpack(f"<{len(data) // 4}I", data)
    return f"@{word_address:X}\n" + "".join(f"{w:08X}\n" for w in words)


def build_firmware(root: Path, out: Path) -> dict[str, Path]:
    """The programs (PROGRAMS) as $readmemh images; returns {program: hex file}."""
    toolchain_check()
    out.mkdir(parents=True, exist_ok=True)
    cmd = ["make", "-s", "-C", str(root / "firmware"), f"O={out.resolve()}",
           f"GEN={(root / 'gen').resolve()}", f"README={(root / 'README.md').resolve()}",
           f"PROGRAMS={' '.join(PROGRAMS)}"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode:
        raise SystemSimError(f"building the firmware failed:\n{r.stdout}{r.stderr}")
    images = {}
    for prog in PROGRAMS:
        hexfile = out / f"{prog}.hex"
        hexfile.write_text(_hex_words((out / f"{prog}.bin").read_bytes()))
        images[prog] = hexfile
    return images


def _host_bus_params(root: Path) -> dict[str, int]:
    """The co-processor's host-bus widths for the system tops, from the register map it was
    generated with (gen/regmap.json)."""
    doc = json.loads((root / "gen" / "regmap.json").read_text())
    return {"IKC_ADDR_BITS": doc["addr_bits"], "IKC_DATA_BITS": doc["bus_width"],
            "IKC_WIDE_BASE": doc["wide_base"]}


def build_model(root: Path, out: Path, wait_states: int = 3, coproc: bool = True,
                bus: str = "native") -> Path:
    """The Verilator executable of the system (reused while its inputs are unchanged). With
    ``coproc=False`` the host alone (no co-processor on the bus): for programs that never
    touch it, cycle for cycle the same as the whole system and many times faster to
    simulate."""
    if not 0 <= wait_states <= 7:
        raise SystemSimError(f"wait states {wait_states}: use 0..7 (what the co-processor is "
                             f"tested for)")
    files = _sources(root, bus)
    if bus != "native" and not coproc:
        raise SystemSimError("the host alone exists on the native bus only")
    mm = memory_map(root)
    setup_verilator()
    params = {"RAM_BASE": mm["RAM_BASE"], "RAM_BYTES": mm["RAM_BYTES"],
              "IKC_BASE": mm["IKC_BASE"], "RESULT_BASE": mm["RESULT_BASE"],
              "IRQ_VECTOR": mm["IRQ_VECTOR"], "IKC_IRQ": mm["IKC_IRQ"],
              "WAIT_STATES": wait_states, "COPROC": int(coproc),
              **_host_bus_params(root)}
    if not coproc:
        del files["coproc"]
    digest = hashlib.sha256(b"".join(p.read_bytes() for p in files.values()) + repr(
        (params, importlib.metadata.version("verilator"))).encode()).hexdigest()
    # one directory per set of sources: two checkouts with different designs (or a test run
    # beside make bench) each keep their own executable instead of rebuilding one under the
    # other's feet
    out = out / digest[:16]
    exe = out / "obj" / "Vsystem_top"
    stamp = out / ".build-stamp"
    if exe.is_file() and stamp.is_file() and stamp.read_text() == digest:
        return exe
    out.mkdir(parents=True, exist_ok=True)
    stamp.unlink(missing_ok=True)
    shutil.rmtree(out / "obj", ignore_errors=True)     # no dependency files of older sources
    cmd = ["verilator", "--cc", "--exe", "--build", "-O3", "--x-assign", "fast",
           "--x-initial", "fast", "--noassert", "-Wno-fatal", "-Wno-lint", "-Wno-style",
           "--top-module", SYSTEMS[bus][0], "--prefix", "Vsystem_top", "--Mdir",
           str(out / "obj"), "-o", "Vsystem_top", "-j", "2",
           f"-I{files['include'].resolve().parent}"]
    cmd += [f"-G{k}={v}" for k, v in params.items()]
    # absolute paths: Verilator's makefile names the sources relative to its --Mdir
    cmd += [str(p.resolve()) for k, p in files.items() if k.startswith("rtl")]
    cmd += [str(files[k].resolve()) for k in ("cpu",) + ("coproc",) * coproc + ("harness",)]
    log = out / "build.log"
    with build_environment("verilator"), open(log, "w") as fh:
        r = subprocess.run(cmd, stdout=fh, stderr=subprocess.STDOUT)
    if r.returncode or not exe.is_file():
        raise SystemSimError(f"building the system with Verilator failed (log: {log})")
    for f in (out / "obj").iterdir():        # the objects (about 140 MB): only the executable
        if f != exe and f.is_file():         # is kept, a rebuild starts from nothing anyway
            f.unlink()
    stamp.write_text(digest)
    return exe


def write_job(path: Path, root: Path, links, q0, pose_vectors) -> None:
    """The job of firmware/system.h: links l1..l4, q0 and (N, 12) pose vectors, as a $readmemh
    image placed at SYS_JOB_BASE."""
    mm = memory_map(root)
    v = np.ascontiguousarray(pose_vectors, dtype="<f8").reshape(-1, 12)
    room = (mm["RAM_BASE"] + mm["RAM_BYTES"] - mm["JOB_BASE"] - JOB_HEADER.size) // 96
    if len(v) > room:
        raise SystemSimError(f"{len(v)} poses do not fit the job area: at most {room} per run")
    magic = _firmware(root)["JOB_MAGIC"]
    data = JOB_HEADER.pack(magic, len(v), *map(float, links), *map(float, q0)) + v.tobytes()
    path.write_text(_hex_words(data, (mm["JOB_BASE"] - mm["RAM_BASE"]) // 4))


@dataclass
class Access:
    """One co-processor access seen from the CPU: its request first seen at edge ``valid``,
    its answer at edge ``ready``; on the host bus, the strobe from edge ``strobe_first`` for
    ``strobe_edges`` edges."""
    valid: int
    ready: int
    write: bool
    address: int
    data: int
    strobe_edges: int
    strobe_first: int

    @property
    def cycles(self) -> int:
        """Clocks the CPU waited for the access (mem_valid high)."""
        return self.ready - self.valid + 1


@dataclass
class Pose:
    index: int
    status: int
    cycles: int                 # the CPU's cycle counter around the IK call
    q: np.ndarray               # (6,), NaN where there is no solution
    begin: int = 0              # edges of the marks around the call
    end: int = 0
    accesses: list = field(default_factory=list)
    done: list = field(default_factory=list)    # edges the done line rose, during the call
    err: list = field(default_factory=list)
    irq: list = field(default_factory=list)     # edges the irq line rose, during the call


@dataclass
class Run:
    program: str
    poses: list
    exit_code: int | None
    edges: int                  # clock edges to the exit
    violations: list            # (edge, text): host-bus rules broken
    fatal: str | None           # why the run stopped early, if it did
    seconds: float = 0.0

    @property
    def q(self) -> np.ndarray:
        return np.array([p.q for p in self.poses]).reshape(-1, N_JOINTS)

    @property
    def status(self) -> np.ndarray:
        return np.array([p.status for p in self.poses], dtype=np.int64)

    @property
    def cycles(self) -> np.ndarray:
        return np.array([p.cycles for p in self.poses], dtype=np.int64)


def _parse(program: str, text: str, fw: dict) -> Run:
    words, violations, fatal, exit_code, last = [], [], None, None, 0
    marks, accesses, done, err, irq = [], [], [], [], []
    for line in text.splitlines():
        kind, rest = line[:1], line[2:].split(" ", 1)
        edge = int(rest[0])
        last = max(last, edge)
        arg = rest[1] if len(rest) > 1 else ""
        if kind == "R":
            words.append(int(arg, 16))
        elif kind == "M":
            marks.append((edge, int(arg, 16)))
        elif kind == "X":
            exit_code = int(arg, 16)
        elif kind == "A":
            ready, rw, addr, data, edges, first = arg.split()
            accesses.append(Access(edge, int(ready), rw == "w", int(addr, 16), int(data, 16),
                                   int(edges), int(first)))
        elif kind == "D":
            done.append(edge)
        elif kind == "E":
            err.append(edge)
        elif kind == "I":
            irq.append(edge)
        elif kind == "V":
            violations.append((edge, arg))
        elif kind == "F":
            fatal = arg
    poses = []
    size = fw["RECORD_WORDS"]
    if len(words) >= 2 and words[0] == fw["RESULT_MAGIC"]:
        body = words[2:]
        for k in range(len(body) // size):
            w = body[k * size:(k + 1) * size]
            q = np.array(struct.unpack(f"<{N_JOINTS}d", struct.pack(f"<{2 * N_JOINTS}I", *w[3:])))
            poses.append(Pose(index=w[0], status=w[1], cycles=w[2], q=q))
        # Group the bus events by the marks around each call.
        begins = [e for e, m in marks if m == fw["MARK_BEGIN"]]
        ends = [e for e, m in marks if m == fw["MARK_END"]]
        for p, b, e in zip(poses, begins, ends):
            p.begin, p.end = b, e
            p.accesses = [a for a in accesses if b <= a.valid <= e]
            p.done = [d for d in done if b <= d <= e]
            p.err = [d for d in err if b <= d <= e]
            p.irq = [d for d in irq if b <= d <= e]
    return Run(program, poses, exit_code, last, violations, fatal)


def read_log(log: Path, program: str, root: Path = Path(".")) -> Run:
    """A testbench log as :func:`run` reads it (without its checks)."""
    return _parse(program, log.read_text(), _firmware(root))


def run(exe: Path, image: Path, job: Path, log: Path, *, expect: int, program: str = "",
        wait_states: int = 3, max_cycles: int | None = None, root: Path = Path("."),
        bus: str = "native") -> Run:
    """One program over a job of ``expect`` poses; raises SystemSimError when the run does
    not end by the firmware's exit with code 0, breaks a bus rule or does not return one
    record per pose. ``max_cycles``: by default 2 million per pose (the software IK takes
    under half a million), so that a hung program ends in minutes."""
    fw = _firmware(root)
    if max_cycles is None:
        max_cycles = 1_000_000 + 2_000_000 * expect
    cmd = [str(exe), f"+firmware={image}", f"+job={job}", f"+log={log}",
           f"+max_cycles={max_cycles}", f"+bus={bus}",
           f"+wait_states={WRAPPER_WAIT_STATES.get(bus, wait_states)}",
           f"+wide_base={_host_bus_params(root)['IKC_WIDE_BASE']}",
           f"+wide_wait={max(READ_WAIT, WRITE_WAIT)}"]
    t = time.perf_counter()
    r = subprocess.run(cmd, capture_output=True, text=True)
    seconds = time.perf_counter() - t
    if not log.is_file():
        raise SystemSimError(f"{program}: the simulation wrote no log (exit {r.returncode}): "
                             f"{r.stderr.strip()}")
    res = _parse(program or image.stem, log.read_text(), fw)
    res.seconds = seconds
    problems = []
    if res.fatal:
        problems.append(f"stopped: {res.fatal}")
    if res.violations:
        e, what = res.violations[0]
        problems.append(f"{len(res.violations)} host-bus rule(s) broken, first at edge {e}: "
                        f"{what}")
    if res.exit_code not in (None, 0):
        problems.append(f"the firmware exited with {res.exit_code} "
                        f"({fw['exit'].get(res.exit_code) or 'unknown code'})")
    elif res.exit_code is None and not res.fatal:
        problems.append("the simulation ended without the firmware's exit")
    if not problems and ([p.index for p in res.poses] != list(range(expect))
                         or any(not p.end for p in res.poses)):
        problems.append(f"{len(res.poses)} records for {expect} poses, or marks missing")
    if r.returncode and not problems:
        problems.append(f"the simulator exited with {r.returncode}: {r.stderr.strip()}")
    if problems:
        raise SystemSimError(f"{res.program}: " + "; ".join(problems) + f" (log: {log})")
    return res

