"""gen/ikcordic.rdl (ikcordic.emit.systemrdl): compiled by systemrdl-compiler (Accellera's
SystemRDL 2.0 reference compiler, not ours) with every warning enabled and no message, and
its two address maps compared with ikcordic.coproc.regmap register by register: address,
width, access width, fields, access, the error-code enum, the float windows (one 64- or 32-bit
register each, one per 16-bit part on a native bus wider than 16 bits). The comparison is
shown to fail on mistakes (mutations of the file, and of the register map)."""

import dataclasses
import re
from pathlib import Path

import pytest

from ikcordic.coproc.top import IKCoprocessor
from ikcordic.emit.systemrdl import BUS32, NATIVE, RDL_FILE, native_stride, rdl_text
from ikcordic.robot import Robot

from rdlcheck import compile_rdl, mismatches

try:                      # a test dependency: missing, this fails instead of skipping
    import systemrdl  # noqa: F401
except ImportError as exc:
    pytest.fail(f"systemrdl-compiler is missing ({exc}): it is a test dependency, install it "
                "with .venv/bin/python -m pip install -e '.[test]' (make test does)",
                pytrace=False)

GEN = Path(__file__).resolve().parents[2] / "gen"


@pytest.fixture(scope="module")
def regmap():
    return IKCoprocessor(Robot.load("paper")).regmap


def maps(rm):
    """(top, stride, regwidth, bus32) of both address maps."""
    s = native_stride(rm)
    return [(NATIVE, s, 8 * s, False), (BUS32, 4, 32, True)]


def check(path, rm) -> tuple[list[str], list]:
    roots, msgs = compile_rdl(path, (NATIVE, BUS32))
    out = []
    for top, stride, width, bus32 in maps(rm):
        out += [f"{top}: {m}" for m in mismatches(roots[top], rm, stride, width, bus32)]
    return out, msgs


def test_gen_rdl_compiles_without_a_message_and_equals_the_register_map(regmap):
    bad, msgs = check(GEN / RDL_FILE, regmap)
    assert msgs == [], msgs
    assert bad == [], "\n".join(bad)


def test_gen_rdl_is_what_the_register_map_emits(regmap):
    robot = Robot.load("paper")
    assert (GEN / RDL_FILE).read_text() == rdl_text(regmap, robot.constants_checksum()), \
        "gen/ is stale: run make generate"


def test_constants_and_resets(regmap):
    roots, _ = compile_rdl(GEN / RDL_FILE, (BUS32,))
    regs = {r.inst_name: r for r in roots[BUS32].registers()}
    from ikcordic.coproc.regmap import ID_MAGIC, version_word
    value = lambda n: regs[n].get_child_by_name("VALUE").get_property("reset")  # noqa: E731
    assert value("ID") == ID_MAGIC and value("VERSION") == version_word()
    assert value("CONFIG") == (regmap.cfg.width << 8) | regmap.cfg.frac
    assert value("ROBOT_CRC") == Robot.load("paper").constants_checksum()
    assert not regs["ID"].get_child_by_name("VALUE").is_hw_writable   # a constant
    assert value("POSE_PX") == 0 and value("VALUE_PX") is None          # trace/latches: none
    # a float window reads its register converted: reset to 0, it reads +0.0 (pattern 0)
    assert value("F64_POSE_PX") == 0 and value("F32_JOINT_Q1") == 0
    assert value("F64_SOL_B0_Q1") is None


def _block(text: str, reg: str, top: str) -> tuple[int, int]:
    """The span of register ``reg``'s block in address map ``top``."""
    start = text.index(f"addrmap {top} {{")
    end = text.index(f"}} {reg} @", start)
    return text.rindex("    reg {", start, end), end


def _in_block(reg, old, new, top=NATIVE):
    def mutate(text):
        a, b = _block(text, reg, top)
        assert old in text[a:b], (reg, old)
        return text[:a] + text[a:b].replace(old, new, 1) + text[b:]
    return mutate


def _move(reg, word, top=NATIVE):
    def mutate(text):
        return re.sub(rf"(\}} {reg} @ )0x[0-9A-F]+", lambda m: f"{m[1]}0x{2 * word:X}",
                      text, count=1) if top == NATIVE else text
    return mutate


MUTATIONS = {
    "register moved": _move("ID", 0x0A),
    "rw made ro": _in_block("IRQ_ENABLE", "sw = rw;", "sw = r;"),
    "rw1c made rw": _in_block("IRQ_PENDING", "onwrite = woclr;", ""),
    "status bit moved": _in_block("STATUS", "DONE[1:1]", "DONE[14:14]"),
    "field narrower": _in_block("POSE_PX", "VALUE[15:0]", "VALUE[14:0]"),
    "sign extension dropped": _in_block("JOINT_Q1", "SEXT[31:16]", "SEXT[30:16]", BUS32),
    "enum value changed": lambda t: t.replace("OUT_OF_LIMITS = 4 {", "OUT_OF_LIMITS = 0x1f {", 1),
    "register dropped": lambda t: t[:_block(t, "CYCLES", BUS32)[0]]
    + t[t.index("\n", _block(t, "CYCLES", BUS32)[1]) + 1:],
    "float window moved": lambda t: t.replace("} F64_POSE_PY @ 0x808;",   # to free words 0x0A-B
                                              "} F64_POSE_PY @ 0x28;", 1),
    "float window accessed in 64 bits": _in_block("F64_POSE_PX", "accesswidth = 32;",
                                                  "accesswidth = 64;", BUS32),
    "float input made read-only": _in_block("F32_CURRENT_Q1", "sw = rw;", "sw = r;"),
    "wrong refusal code": _in_block("F64_POSE_PZ", "ERR_CODE 0x022", "ERR_CODE 0x023", BUS32),
}


@pytest.mark.parametrize("name", MUTATIONS)
def test_the_comparison_fails_on_a_mutated_rdl(name, regmap, tmp_path):
    text = MUTATIONS[name]((GEN / RDL_FILE).read_text())
    assert text != (GEN / RDL_FILE).read_text()
    path = tmp_path / "mutated.rdl"
    path.write_text(text)
    bad, msgs = check(path, regmap)
    assert msgs == [], msgs          # still valid SystemRDL: the comparison must catch it
    assert bad, f"mutation {name!r} not caught"


def test_the_comparison_fails_on_a_mutated_register_map(regmap):
    regs = list(regmap.registers)
    i = next(k for k, r in enumerate(regs) if r.name == "IRQ_ENABLE")
    regs[i] = dataclasses.replace(regs[i], access="ro")
    j = next(k for k, r in enumerate(regs) if r.name == "POSE_PY")
    regs[j] = dataclasses.replace(regs[j], addr=0x0B)
    floats = list(regmap.floats)
    floats[0] = dataclasses.replace(floats[0], addr=floats[0].addr + 2)
    other = dataclasses.replace(regmap, registers=regs, floats=floats)
    bad, _ = check(GEN / RDL_FILE, other)
    for name in ("IRQ_ENABLE", "POSE_PY", floats[0].name):
        assert any(b.split(": ")[1] == name for b in bad), (name, bad)


@pytest.mark.parametrize("width", (18, 28))
def test_a_wider_configuration_has_32_bit_native_registers(width, tmp_path):
    """... and a register per float part natively; 28 bits have no binary32 window."""
    from ikcordic.contract import default_config
    cfg = default_config(width)
    robot = Robot.load("paper")
    rm = IKCoprocessor(robot, cfg).regmap
    path = tmp_path / f"w{width}.rdl"
    path.write_text(rdl_text(rm, robot.constants_checksum()))
    assert native_stride(rm) == 4
    assert any(f.format == "binary32" for f in rm.floats) == (width <= 24)
    bad, msgs = check(path, rm)
    assert msgs == [] and bad == [], (msgs, bad)


def test_an_unknown_access_is_refused(regmap):
    regs = [dataclasses.replace(regmap.registers[0], access="rc")] + regmap.registers[1:]
    with pytest.raises(ValueError, match="access 'rc' has no SystemRDL mapping"):
        rdl_text(dataclasses.replace(regmap, registers=regs), 0)
