"""The system simulation (`make system`): PicoRV32 running the firmware programs against the
co-processor ((a) software; (b) README.md's driver, polling and interrupt-driven, on each bus),
on a few poses chosen for what they exercise, and the testbench's refusals.

One Verilator build of each system (cached, shared with `make system`); about a minute each
the first time."""

import re
from pathlib import Path

import numpy as np
import pytest

from ikcordic.coproc.regmap import Reg
from ikcordic.model import float_ik
from ikcordic.model.circle import circle_poses
from ikcordic.model.fk import JOINT_COLUMNS, POSE_COLUMNS, fk, pose_to_vector
from ikcordic.robot import Robot
from ikcordic.rtlsim import host_system as sysim
from ikcordic.tools import system as experiment
from ikcordic.tools.csvio import format_number, write_table

REPO = Path(__file__).resolve().parents[1]
WAIT_STATES = 3
BUSES = sysim.BUSES


def _poses():
    """(pose vectors, q0, what each should give in (a) and (b)); followed point to point."""
    robot = Robot.load("paper")
    p, R, q0 = circle_poses(robot, points=400)
    v = list(pose_to_vector(p[:2], R[:2]))
    # Far from the circle (the wrist flips), then theta5 = 0 near it: wrist singular, then,
    # after three poses without joints, one near it again. No two branches of these poses
    # are equally near the current joints (where one rounding would decide, float and C
    # could differ), but for the singular wrist's own flip. (From the singular wrist's
    # theta5 = 0, a pose whose largest joint distance is theta5's would be such a tie: its
    # wrist flip and its shoulder flip are both |theta5| away.)
    for q in ([1.13, -0.61, 0.47, 0.83, 1.27, -1.91], [1.17, -0.58, 0.52, 0.79, 0.0, -1.86]):
        v.append(pose_to_vector(*fk(robot, np.array([q])))[0])
    near = pose_to_vector(*fk(robot, np.array([[1.15, -0.6, 0.5, -2.2, 0.4, 1.3]])))[0]
    unreachable = v[0].copy()
    unreachable[0] = 3.5                    # 3.5 m out: beyond l2 + l3
    not_rotation = v[0].copy()
    not_rotation[3:6] *= 1.1                # |n| = 1.1
    too_far = v[0].copy()
    too_far[0] = 9.0                        # does not fit Q3.12: never sent to the hardware
    v += [unreachable, not_rotation, too_far, near]
    a = ["ok", "ok", "ok", "wrist_singular", "unreachable", "invalid", "unreachable", "ok"]
    b = ["ok", "ok", "ok", "wrist_singular", "unreachable", "invalid", "invalid", "ok"]
    return np.array(v), q0, a, b


@pytest.fixture(scope="module")
def doc(tmp_path_factory):
    try:
        sysim.toolchain_check()
    except sysim.SystemSimError as e:
        pytest.fail(str(e))
    out = tmp_path_factory.mktemp("system")
    v, q0, _, _ = _poses()
    rows = [[format_number(x) for x in r] + ([format_number(x) for x in q0] if i == 0
                                             else [""] * 6) for i, r in enumerate(v)]
    write_table(str(out / "poses.csv"), list(POSE_COLUMNS + JOINT_COLUMNS), rows)
    return experiment.run_programs(out / "poses.csv", out, WAIT_STATES, REPO,
                                   host_alone=False, progress=False, buses=BUSES), out


VARIANTS = [(bus, api, driver) for bus in BUSES for api in sysim.APIS
            for driver in experiment.DRIVERS]
#: The accesses an IK makes per API: (input writes, joint reads) and whether each is a float
#: window's 32-bit word (two native accesses) or a register
ACCESSES = {"double": (36, 12, True), "float": (18, 6, True), "fixed": (18, 6, False)}


def _before_start(api, driver):
    """(input writes before Start, values among them): all 18 inputs, or, pipelined, the 6
    current joints (the pose was written during the computation before)."""
    writes, _, _ = ACCESSES[api]
    return (writes, 18) if driver != "pipelined" else (writes // 3, 6)


def _variant(d, bus, api, driver):
    (v,) = [v for v in d["variants"] if (v["bus"], v["api"], v["driver"]) == (bus, api, driver)]
    return v


def test_all_programs_pass_their_checks(doc):
    d, _ = doc
    assert d["checks"]["problems"] == []
    assert [(v["bus"], v["api"], v["driver"]) for v in d["variants"]] == VARIANTS
    assert all(v["csv_identical_to_fixed_model"] for v in d["variants"])
    assert d["software"]["max_rad_from_float_model"] <= 1e-9
    assert d["software"]["statuses_equal_float_model"]


def test_statuses_are_what_the_poses_are(doc):
    d, _ = doc
    _, _, want_a, want_b = _poses()
    assert d["software"]["per_pose_status"] == want_a
    for v in d["variants"]:
        assert v["per_pose_status"] == want_b, v["label"]


def test_joints_reach_the_poses(doc):
    """FK of the programs' joints against the commanded tool points (an independent judge
    of the joints, beside the models they are compared with)."""
    d, _ = doc
    assert d["software"]["tool_point_error"]["max_mm"] < 1e-6
    assert d["software"]["tool_point_error"]["solved"] == 5
    for v in d["variants"]:
        assert v["tool_point_error"]["max_mm"] < 1.0
        assert v["tool_point_error"]["solved"] == 5


@pytest.mark.parametrize("api", sysim.APIS)
@pytest.mark.parametrize("driver", experiment.DRIVERS)
def test_bus_timing_and_breakdown(doc, api, driver):
    """On the native bus each access's strobe is 1 + wait states edges long (a float
    window's word: two strobes with an edge between; a read's part, and a value's last part's
    write, as long as hold keeps them). A read holds the CPU to its end: 1 (decode) + the
    strobes + 1 (ready) clocks. A write is posted: the bridge answers it the clock after it
    takes it, which it does at once, or the edge after the access before it is over (its
    last strobe's edges and the edge without strobe); the writes of the breakdown are those
    clocks. Start -> End is the co-processor's own cycle count; a pose that does not fit is
    refused (the float APIs: the co-processor's Err at Start; the codes API: never sent);
    every part of the period is positive and they add up to the call. Polling reads STATUS
    until DONE; the interrupt-driven driver reads it once, after its handler has read
    IRQ_PENDING."""
    from ikcordic.coproc.floatwin import READ_WAIT, WRITE_WAIT, slow_accesses
    from ikcordic.coproc.top import describe
    d, out = doc
    c = _variant(d, "native", api, driver)
    program = sysim.coproc_program(api, driver)
    run = sysim.read_log(out / f"{program}-native.log", program, REPO)
    slow = slow_accesses(describe(Robot.load("paper")).regmap)
    per_access = WAIT_STATES + 3
    _, reads, wide = ACCESSES[api]
    writes, _ = _before_start(api, driver)
    # a float part's read holds the strobe until hold drops
    per_read = 2 * max(1 + WAIT_STATES, 2 + READ_WAIT) + 3 if wide else per_access
    inputs, _ = experiment.io_addresses()
    bd = c["per_pose_breakdown"]
    status = c["per_pose_status"]
    prev = None
    for i, (st, pose) in enumerate(zip(status, run.poses)):
        if i == 6 and not wide:             # not sent: not started (pipelined: the next pose)
            assert bd["writes"][i] is None
            assert not [a for a in pose.accesses if a.address == Reg.CONTROL or not a.write]
            assert driver == "pipelined" or not pose.accesses
            continue
        held, started = 0, False
        for a in pose.accesses:
            if a.write:
                # the strobe (of a float word, its last part's): a value's last part holds
                # it for the conversion
                long = slow.get(a.address, (0, 0))[1]
                assert a.strobe_edges == max(1 + WAIT_STATES, 2 + long if long else 0)
                free = prev.strobe_first + prev.strobe_edges + 1 if prev else a.valid
                assert a.ready == max(a.valid, free) + 1, (i, a)
                if not started and (a.address in inputs or a.address == Reg.CONTROL):
                    held += a.cycles
                started = started or a.address == Reg.CONTROL
            prev = a
        assert bd["writes"][i] == held
        assert held >= 2 * (writes + 1)
        solved = st in ("ok", "wrist_singular")
        assert bd["reads"][i] == (reads * per_read if solved else 0)
        assert bd["computing"][i] >= (c["coproc_cycles"] if solved else 1)
        assert bd["driver"][i] > 0
        assert (bd["writes"][i] + bd["computing"][i] + bd["reads"][i] + bd["driver"][i]
                == c["per_pose_cycles"][i])
    assert WRITE_WAIT > 0       # (else the strobe check above would not see the hold)
    assert c["coproc_cycles"] in c["start_to_end_cycles"]
    assert c["bus_err_poses"] == 0 and c["bus_rule_violations"] == 0
    if driver == "irq":
        assert c["polls_mean"] == 1
        # the writes and Start, IRQ_PENDING read and write-1-to-clear, STATUS, the joint
        # reads (solved poses)
        assert c["accesses_per_ik"] in ([writes + 4, writes + 4 + reads],
                                        [writes + 4 + reads])
        assert 0 < c["irq_to_handler_cycles_mean"] < 400
    else:
        assert c["irq_to_handler_cycles_mean"] is None
        assert c["polls_mean"] > 1 if driver == "polling" else c["polls_mean"] >= 1
        if driver == "pipelined":           # the next pose's writes fill most of the wait
            assert c["polls_mean"] < _variant(d, "native", api, "polling")["polls_mean"]
    # The software IK is the slower one by far on this CPU (the paper: 2.3x).
    assert c["speedup"] > 2


@pytest.mark.parametrize("api", sysim.APIS)
@pytest.mark.parametrize("driver", experiment.DRIVERS)
def test_axil_timing_and_breakdown(doc, api, driver):
    """picorv32_axi through the decoder to ikcordic_axil: a read holds the CPU 4 clocks (the
    wrapper takes the request at once, its native access is 2 edges, the response the clock
    after), a write 5 (its address and data are buffered first; docs/bus_wrappers.md), a
    float window's word 3 more (a second native access after an edge without strobe) and a
    read of one READ_WAIT more; the same Start -> End, the same accesses (but for the number
    of polls), no SLVERR."""
    from ikcordic.coproc.floatwin import READ_WAIT, WRITE_WAIT
    d, _ = doc
    c, native = _variant(d, "axil", api, driver), _variant(d, "native", api, driver)
    _, reads, wide = ACCESSES[api]
    writes, values = _before_start(api, driver)
    bd = c["per_pose_breakdown"]
    for i, st in enumerate(c["per_pose_status"]):
        if i == 6 and not wide:
            assert bd["writes"][i] is None
            continue
        # a value's last part holds the host WRITE_WAIT cycles more
        assert bd["writes"][i] == (writes * (8 if wide else 5)
                                   + (values * WRITE_WAIT if wide else 0) + 5)
        assert bd["reads"][i] == (reads * (7 + 2 * READ_WAIT if wide else 4)
                                  if st in ("ok", "wrist_singular") else 0)
        assert (bd["writes"][i] + bd["computing"][i] + bd["reads"][i] + bd["driver"][i]
                == c["per_pose_cycles"][i])
    assert c["start_to_end_cycles"] == native["start_to_end_cycles"]   # End, and Err early
    assert c["coproc_cycles"] in c["start_to_end_cycles"]
    if driver == "irq":                     # polls depend on the access timing, the rest not
        assert c["accesses_per_ik"] == native["accesses_per_ik"]
    assert abs(c["polls_mean"] - native["polls_mean"]) <= 1
    assert c["bus_err_poses"] == 0 and c["bus_rule_violations"] == 0
    # the same firmware: its own clocks are the same on either bus, only the waits differ
    # (the native bridge posts writes, AXI4-Lite waits for each write's response)
    assert c["breakdown_cycles_mean"]["driver"] == native["breakdown_cycles_mean"]["driver"]
    assert c["breakdown_cycles_mean"]["writes"] > native["breakdown_cycles_mean"]["writes"]


def test_firmware_constants_are_the_golden_models():
    src = (REPO / "firmware/ik_soft.c").read_text()
    defs = dict(re.findall(r"^#define (\w+) (\S+)", src, re.M))
    for name in ("ORTHO_TOL", "REACH_TOL", "WRIST_SINGULAR_TOL", "SHOULDER_SINGULAR_TOL"):
        assert float(defs[name]) == getattr(float_ik, name), name
    for flag in ("WRIST_SINGULAR", "SHOULDER_SINGULAR", "UNREACHABLE", "INVALID"):
        assert int(defs[f"ST_{flag}"].rstrip("u")) == int(float_ik.Status[flag]), flag
    assert float(defs["PI"]) == np.pi


def test_firmware_build_refuses_a_readme_without_the_host_code(tmp_path):
    sysim.toolchain_check()
    readme = tmp_path / "README.md"
    readme.write_text("# no host example here\n")
    import subprocess
    r = subprocess.run(["make", "-s", "-C", str(REPO / "firmware"), f"O={tmp_path / 'fw'}",
                        f"GEN={REPO / 'gen'}", f"README={readme}"],
                       capture_output=True, text=True)
    assert r.returncode != 0
    assert "has no 'static uint16_t ikc_solve(' in a C block of its section" in r.stderr


def test_soft_float_check_sees_what_a_function_reaches(doc):
    """The check that keeps soft-float off the driver's path can fail: the software IK's
    main() reaches libgcc's double routines and libm; the README's driver reaches none."""
    _, out = doc
    fw = out / "firmware"
    fns = experiment.readme_functions(fw / "ikc_host.inc")
    assert {"ikc_solve", "ikc_solve_f", "ikc_solve_q", "ikc_start", "ikc_step"} <= fns
    soft = experiment.soft_float_reached(fw / "ik_soft.elf", {"main"})
    assert {"__muldf3", "__adddf3", "sqrt", "atan2"} <= soft
    for api in sysim.APIS:
        assert experiment.soft_float_reached(
            fw / "check" / f"{sysim.coproc_program(api, 'polling')}.elf", fns) == set()


@pytest.fixture(scope="module")
def whole_system(doc):
    """{bus: the Verilator model} (built by the doc fixture's run, reused here)."""
    from ikcordic.rtlsim.run import locked
    models = {}
    for bus in BUSES:
        d = experiment.model_dir(True, WAIT_STATES, bus)
        with locked(d):
            models[bus] = sysim.build_model(REPO, d, WAIT_STATES, bus=bus)
    return models


# Hand-assembled RV32I: what the testbench must catch and name.
LUI_T0 = lambda upper: (upper << 12) | (5 << 7) | 0x37          # lui t0, upper
J_SELF = 0x0000006F                                              # j .
LW_T0 = 0x0002A283                                               # lw t0, 0(t0)
# (program, what the testbench says on the native bus, on AXI4-Lite)
PROGRAMS = {
    "unmapped": ([LUI_T0(0x30000), 0x0002A023, J_SELF], "unmapped address 0x30000000", None),
    "unmapped read": ([LUI_T0(0x30000), LW_T0, J_SELF], "unmapped address 0x30000000", None),
    "byte store to the co-processor": ([LUI_T0(0x10000), 0x00028023, J_SELF],
                                       "does not cover the low halfword", "answered an access "
                                       "with SLVERR"),
    "read of an undefined register": ([LUI_T0(0x10000), 0x3FC2A283, J_SELF], None,
                                      "answered an access with SLVERR"),
    "read of the result port": ([LUI_T0(0x20000), LW_T0, J_SELF], "unmapped address 0x20000000",
                                "unmapped address 0x20000000"),
    "illegal instruction": ([0x00000000], "the CPU trapped", None),
    "no exit": ([J_SELF], "time-out", None),
}


# (bus, program, message) where the program is an error on that bus
CASES = [(bus, name, msg) for name, (_, native, axil) in PROGRAMS.items()
         for bus, msg in (("native", native), ("axil", axil or native)) if msg]


@pytest.mark.parametrize("bus,name,message", CASES, ids=[f"{b}-{n}" for b, n, _ in CASES])
def test_the_testbench_stops_and_says_why(whole_system, tmp_path, bus, name, message):
    exe = whole_system[bus]
    words = PROGRAMS[name][0]
    image = tmp_path / "prog.hex"
    image.write_text("@0\n" + "".join(f"{w:08X}\n" for w in words))
    job = tmp_path / "job.hex"
    sysim.write_job(job, REPO, (0.45, 1.0, 0.9, 0.18), np.zeros(6), np.zeros((1, 12)))
    with pytest.raises(sysim.SystemSimError, match=message):
        sysim.run(exe, image, job, tmp_path / "log", expect=1, max_cycles=5000, root=REPO,
                  bus=bus)


def test_a_malformed_job_is_refused_by_the_firmware(whole_system, doc, tmp_path):
    _, out = doc
    job = tmp_path / "job.hex"
    base = sysim.memory_map(REPO)["JOB_BASE"] // 4
    job.write_text(f"@{base:X}\n00000000\n00000001\n")   # no magic
    with pytest.raises(sysim.SystemSimError, match="exited with 1 .the job is malformed"):
        sysim.run(whole_system["native"], out / "firmware/ik_soft.hex", job, tmp_path / "log",
                  expect=0, root=REPO)
