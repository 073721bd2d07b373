"""Smoke test of `make bench` and `make report` at tiny sizes (no RTL simulation: those
paths are exercised by `make bench` itself and by the tests of ikcordic.rtlsim)."""

import json

from ikcordic.tools import bench

# Every field a reader of build/bench.json (docs/benchmarks.md) relies on.
FIELDS = {
    "machine": ["cpu", "cores", "cores_usable", "platform"],
    "tools": ["python", "numpy", "amaranth", "cocotb", "iverilog", "ghdl", "verilator"],
    "paper": ["period_ms", "software_ms", "ops", "clock_mhz", "wait_states", "accuracy_mm"],
    "float": ["poses", "poses_per_s", "goal_poses_per_s", "goal_met", "loop", "ik_lm", "ik_geo"],
    "fixed": ["poses_per_s", "follow_poses_per_s"],
    "rtl": ["cycles_start_to_end", "lower_bound", "cycles_over_bound", "schedule_length",
            "ops", "paper_ops", "ops_over_paper", "clock_mhz", "wait_states", "period", "sims"],
    "accuracy": ["circle", "cordic"],
    "resources": [],
    "check": ["cycles_to_end", "check_cycles", "cycles_to_checked", "spartan3", "routed"],
}


def test_bench_quick_writes_every_field(tmp_path, capsys):
    out = tmp_path / "bench.json"
    assert bench.main(["--quick", "--sims", "none", "-o", str(out)]) == 0
    d = json.loads(out.read_text())
    for section, keys in FIELDS.items():
        assert section in d, section
        for k in keys:
            assert k in d[section], f"{section}.{k}"
    assert d["quick"] is True
    assert d["float"]["loop"]["extrapolated_to"] == d["float"]["poses"]
    assert d["float"]["loop"]["poses_per_s"] > 0
    lm = d["float"]["ik_lm"]
    assert not lm["available"] or lm["poses_per_s"] > 0
    geo = d["float"]["ik_geo"]          # a test dependency: must be there
    assert geo["available"] and geo["poses_timed"] == d["float"]["poses"], geo
    assert geo["poses_per_s"] > 0 and geo["solutions_per_pose"] > 7
    assert d["rtl"]["cycles_start_to_end"] >= d["rtl"]["lower_bound"] > 0
    assert d["rtl"]["ops"]["total"] == d["rtl"]["ops"]["cordic"] + d["rtl"]["ops"]["arith"]
    circle = d["accuracy"]["circle"]
    assert circle["float"]["max_mm"] < 1e-6
    assert circle["fixed"]["max_mm"] < circle["paper_accuracy_mm"]
    assert set(d["accuracy"]["cordic"]) == {"circ-rot", "circ-vec", "hyp-vec", "hyp-rot"}
    ch = d["check"]                     # the self-check's End is the design's without it
    assert ch["cycles_to_end"] == d["rtl"]["cycles_start_to_end"]
    assert ch["cycles_to_checked"] == ch["cycles_to_end"] + ch["check_cycles"] > ch["cycles_to_end"]
    assert ch["spartan3"] is None and "quick" in ch["spartan3_reason"]
    table = capsys.readouterr().out
    assert "float IK, vectorised" in table and "CORDIC hyp-vec" in table
    assert "self-check (generate --check)" in table and "not measured" in table


def test_bench_check_rows_against_the_top_without_it():
    """The self-check's rows put its measured area beside the top's without it and its
    routed microseconds to End and to CHECKED (the formatting of what bench_check measured)."""
    ch = {"cycles_to_end": 210, "check_cycles": 255, "cycles_to_checked": 465,
          "spartan3": {"lut4": 1500, "ff": 600, "ramb16": 4, "mult18x18": 2},
          "routed": {"fmax_mhz": 50.0, "us_per_ik": 4.2, "us_to_checked": 9.3, "device": "ECP5",
                     "seed": 1, "source": "r.json"}}
    base = {"lut4": {"count": 1000}, "ff": {"count": 500}}
    text = "\n".join("  ".join(r) for r in bench._check_rows(ch, base))
    assert "End 210, CHECKED 465" in text and "1500 LUT4, 600 FF" in text
    assert "without: 1000 LUT4, 500 FF" in text and "1.50x the top's LUT4" in text
    assert "4.20 us to End, 9.30 us to CHECKED" in text


def test_report_quick_writes_reproducible_figures(tmp_path):
    from PIL import Image

    from ikcordic.tools import report
    a, b = tmp_path / "a", tmp_path / "b"
    assert report.main(["--quick", "-o", str(a)]) == 0
    for name in report.FIGURES:
        img = Image.open(a / name)
        assert img.format == "PNG" and img.size[0] > 300
        assert not {"Software", "Creation Time", "date:create"} & set(img.info), name
    # Same run, same bytes (the cheapest figure suffices for the determinism check).
    from ikcordic.cores.fixed import CoreConfig
    from ikcordic.robot import Robot
    from ikcordic.tools.report import _pyplot, schedule_gantt
    b.mkdir()
    schedule_gantt(_pyplot(), Robot.load("paper"), CoreConfig(), b / "schedule_gantt.png")
    assert (a / "schedule_gantt.png").read_bytes() == (b / "schedule_gantt.png").read_bytes()
