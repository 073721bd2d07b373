"""The LiteX SoC flow (ikcordic.flows.litex_soc): what runs in a few seconds. The simulation
itself (about a minute the first time) is `make litex`.

1. LiteX's builder puts gen/verilog/ikcordic_wb.v in the SoC's Verilog: every port of the
   module connected, the word address's low addr_bits on wb_adr_i, stb through the
   classic-to-pipelined gate (not the bus's stb as it is);
2. the region (base, size, io) in LiteX's csr.json and generated/mem.h, the interrupt line
   in csr.json and generated/soc.h, and that line really driven by the core's irq in the
   CPU's externalInterruptArray; another base is honoured, a misaligned one refused;
3. Verilator's lint of the SoC is clean, and fails on an instance with a port left out;
4. the firmware (README.md's driver against the builder's headers, LiteX's crt0) builds,
   starts at the ROM's address 0 and fits the ROM;
5. the UART lines to the CSV and its checks: lines made from `ikcordic ik --model fixed`'s
   own output pass, and one LSB off in a joint, a missing interrupt, an interrupt in the
   polling driver, BUS_ERR, a timeout, a missing end each fail;
6. a missing package or Debian library is named, with how to install it, without traceback.
"""

import json
import re
import shutil
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from ikcordic.emit import parse_ports
from ikcordic.flows import litex_soc
from ikcordic.flows.litex_soc import DEFAULT_BASE, LiteXFlowError

ROOT = Path(__file__).resolve().parents[2]
GEN = ROOT / "gen"
ADDR_BITS = json.loads((GEN / "regmap.json").read_text())["addr_bits"]


@pytest.fixture(scope="module")
def soc(tmp_path_factory):
    return litex_soc.build_soc(tmp_path_factory.mktemp("litex") / "soc")


def _instance(text: str, module: str) -> dict[str, str]:
    """Port -> connected expression of the one instance of ``module`` in LiteX's Verilog."""
    found = re.findall(rf"^{module}\s+\w+\s*\((.*?)\n\);", text, flags=re.S | re.M)
    assert len(found) == 1, f"{len(found)} instances of {module}"
    return dict(re.findall(r"\.(\w+)\s*\(([^()]*(?:\([^()]*\))?[^()]*)\)", found[0]))


def test_the_builder_instantiates_ikcordic_wb_with_every_port(soc):
    text = soc["verilog"].read_text()
    conns = _instance(text, "ikcordic_wb")
    ports = parse_ports((GEN / "verilog" / "ikcordic_wb.v").read_text(), "ikcordic_wb")
    assert set(conns) == {p.name for p in ports}
    assert all(v.strip() for v in conns.values())
    assert (GEN / "verilog" / "ikcordic_wb.v").resolve() in [p.resolve() for p in soc["sources"]]
    assert re.fullmatch(rf"\w+\[{ADDR_BITS - 1}:0\]", conns["wb_adr_i"].strip())
    # stb is the bus's cyc & stb gated by the request in flight (litex_ip.IKCordicWishbone)
    cyc, stb = conns["wb_cyc_i"].strip(), conns["wb_stb_i"].strip()
    m = re.search(rf"assign {re.escape(stb)} = \(\({re.escape(cyc)} & (\w+)\) & \(~(\w+)\)\);",
                  text)
    assert m, f"wb_stb_i ({stb}) is not ({cyc} & stb) & ~in_flight"
    assert m.group(1) != stb and re.search(rf"\b{m.group(2)} <= 1'd1;", text)


def test_the_region_and_the_interrupt_in_litex_maps_and_wiring(soc):
    doc = json.loads(soc["csr_json"].read_text())
    mem = doc["memories"]["ikcordic"]
    assert (mem["base"], mem["size"], mem["type"]) == (DEFAULT_BASE, 4 << ADDR_BITS, "io")
    loc = doc["constants"]["ikcordic_interrupt"]
    assert loc == soc["irq"] and loc not in (doc["constants"]["uart_interrupt"],
                                             doc["constants"]["timer0_interrupt"])
    gen = soc["generated"]
    assert f"#define IKCORDIC_BASE 0x{DEFAULT_BASE:08x}L" in (gen / "mem.h").read_text()
    assert f"#define IKCORDIC_INTERRUPT {loc}\n" in (gen / "soc.h").read_text()
    text = soc["verilog"].read_text()
    irq = _instance(text, "ikcordic_wb")["irq"].strip()
    array = _instance(text, "VexRiscv")["externalInterruptArray"].strip()
    assert re.search(rf"\b{array}\[{loc}\]\s*(<=|=)\s*{irq};", text), \
        f"the core's irq ({irq}) does not drive {array}[{loc}]"


def test_another_base_is_honoured_and_a_misaligned_one_refused(tmp_path):
    other = litex_soc.build_soc(tmp_path / "a", origin=0x9000_0000)
    assert json.loads(other["csr_json"].read_text())["memories"]["ikcordic"]["base"] == \
        0x9000_0000
    with pytest.raises(LiteXFlowError, match="(?s)builder failed.*aligned"):
        litex_soc.build_soc(tmp_path / "b", origin=DEFAULT_BASE + 0x400)


def test_verilator_lint_of_the_soc_is_clean(soc):
    log = litex_soc.lint(soc).read_text()
    assert "%Warning" not in log and "%Error" not in log


def test_the_lint_fails_on_a_port_left_out(soc, tmp_path):
    text = soc["verilog"].read_text()
    bad, n = re.subn(r"^\s*\.irq\s*\(\w+\),\n", "", text, flags=re.M)
    assert n == 1
    gw = tmp_path / "gateware"
    gw.mkdir()
    (gw / "sim.v").write_text(bad)
    broken = {**soc, "gateware": gw, "verilog": gw / "sim.v"}
    with pytest.raises(LiteXFlowError, match="PINMISSING"):
        litex_soc.lint(broken)


def test_the_firmware_builds_from_the_readme_against_litex_headers(soc, tmp_path):
    poses = np.array([[1.0, 0.2, -0.8, -1, 0, 0, 0, -1, 0, 0, 0, 1]] * 2)
    rom = litex_soc.build_firmware(soc, tmp_path / "fw", np.zeros(6), poses)
    assert 0 < rom.stat().st_size <= 0x10000
    nm = subprocess.run(["riscv64-unknown-elf-nm", str(rom.with_suffix(".elf"))],
                        capture_output=True, text=True, check=True).stdout
    syms = {name: int(addr, 16) for addr, _, name in (ln.split() for ln in nm.splitlines()
                                                      if len(ln.split()) == 3)}
    assert syms["_start"] == 0 and {"isr", "trap_entry", "main"} <= set(syms)
    inc = (tmp_path / "fw" / "ikc_host.inc").read_text()
    assert '#line' in inc and "README.md" in inc and "ikc_finish(void)" in inc
    job = (tmp_path / "fw" / "job.h").read_text()
    assert "#define JOB_POSES 2u" in job and float(1.0).hex() in job


def _fixed_run(tmp_path, points=3):
    from ikcordic.model.fk import JOINT_COLUMNS, POSE_COLUMNS
    from ikcordic.tools.csvio import read_table
    circle, fixed = tmp_path / "circle.csv", tmp_path / "fixed.csv"
    for args in (["circle", "--points", str(points), "-o", str(circle)],
                 ["ik", "--model", "fixed", "--follow", "--quiet", str(circle), "-o",
                  str(fixed)]):
        subprocess.run([sys.executable, "-m", "ikcordic", *args], check=True)
    table = read_table(str(circle), required=POSE_COLUMNS, optional_groups=(JOINT_COLUMNS,))
    ref = read_table(str(fixed), required=JOINT_COLUMNS + ("status",))
    q, _ = ref.numbers(JOINT_COLUMNS)
    assert [row[ref.column_index("status")] for row in ref.rows] == ["ok"] * points
    return table, fixed, q


def _uart(q, irq_counts=None, end=True, status="0002"):
    n = len(q)
    lines = ["[clocker] loaded", f"IKC begin {n}"]
    for d in ("polling", "irq"):
        for i, qi in enumerate(q):
            k = (irq_counts or {}).get((d, i), 1 if d == "irq" else 0)
            st = status(d, i) if callable(status) else status
            hexq = " ".join(struct.pack(">d", x).hex() for x in qi)
            lines.append(f"IKC {d} {i} {st} {k} {hexq}")
    return "\n".join(lines + (["IKC end"] if end else [])) + "\n"


def test_uart_lines_to_the_csv_and_every_check_can_fail(tmp_path):
    table, fixed, q = _fixed_run(tmp_path)
    n = len(q)
    doc, problems = litex_soc._compare(litex_soc.parse_uart(_uart(q), n), table, fixed, tmp_path)
    assert problems == [] and all(v["csv_identical_to_fixed_model"] for v in doc.values())

    def problems_of(text):
        return litex_soc._compare(litex_soc.parse_uart(text, n), table, fixed, tmp_path)[1]

    off = q.copy()
    off[1, 2] += 2.0 ** -12                     # one LSB of Q3.12
    assert any("differs" in p for p in problems_of(_uart(off)))
    assert any("interrupts per started pose" in p
               for p in problems_of(_uart(q, irq_counts={("irq", 2): 0})))
    assert any("polling: an interrupt" in p
               for p in problems_of(_uart(q, irq_counts={("polling", 0): 1})))
    assert any("BUS_ERR" in p for p in problems_of(_uart(q, status="0082")))
    assert any("timeout" in p for p in problems_of(
        _uart(q, status=lambda d, i: "timeout" if (d, i) == ("irq", 1) else "0002")))
    assert any("end" in p for p in problems_of(_uart(q, end=False)))
    assert any("missing on the UART" in p
               for p in problems_of(_uart(q).replace("IKC polling 2 ", "IKC polling 9 ")))


def test_a_missing_package_is_named_without_traceback(monkeypatch, tmp_path, capsys):
    monkeypatch.setitem(litex_soc.PACKAGES, "no_such_module_ikc", "no-such-package")
    assert litex_soc.main(["--build-only", "-o", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "no-such-package" in err and "pip install -e '.[litex]'" in err
    assert "Traceback" not in err


def test_a_missing_debian_library_is_named(monkeypatch):
    """(Whatever else this machine lacks is named in the same list.)"""
    monkeypatch.setitem(litex_soc.SIM_HEADERS, "/nonexistent/ikc.h", "libikc-nothing-dev")
    with pytest.raises(LiteXFlowError, match=r"apt-get install [-\w ]*libikc-nothing-dev"):
        litex_soc.check_sim_libraries()


@pytest.mark.skipif(shutil.which("make") is None, reason="make is missing")
def test_make_help_lists_litex():
    out = subprocess.run(["make", "-s", "-C", str(ROOT), "help"], capture_output=True,
                         text=True).stdout
    assert re.search(r"^make litex ", out, flags=re.M)
