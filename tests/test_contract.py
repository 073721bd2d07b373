"""The accuracy contract (ikcordic.contract) as a tested property of every accepted
configuration, judged by float references written apart from the fixed-point code: the
exact functions for the CORDIC, the float golden IK (model/float_ik.py) for the IK."""

from pathlib import Path

import numpy as np
import pytest

from ikcordic.contract import SPACE, ConfigError, accepted, default_config, max_iterations
from ikcordic.emit.docsections import read_section
from ikcordic.ik.solvers import FixedSolver
from ikcordic.model.fk import fk
from ikcordic.robot import Robot
from ikcordic.tools import accuracy as A

ROOT = Path(__file__).resolve().parent.parent
PAPER = Robot.load("paper")

# How far a fresh measurement may lie from the committed table (both ways: worse is a
# regression, better means the table is stale). The measurement is deterministic; the
# margins only absorb the table's rounding to 2 (joints: 1) decimals. Truncating x_out
# instead of rounding moved the default's circ-rot mean by 0.19 LSB.
MARGIN = {"cordic_max": 0.03, "cordic_mean": 0.006, "ik_max": 0.03, "ik_mean": 0.006,
          "joint_max": 0.06, "joint_mean": 0.006}


@pytest.fixture(scope="module")
def measured():
    return A.contract_table()


def _reference():
    text = (ROOT / "docs/cordic.md").read_text(encoding="utf-8")
    return A.parse_contract_markdown(read_section(text, "contract"))


def test_readme_and_docs_carry_the_same_contract_table():
    docs = read_section((ROOT / "docs/cordic.md").read_text(encoding="utf-8"), "contract")
    readme = read_section((ROOT / "README.md").read_text(encoding="utf-8"), "contract")
    assert docs == readme and len(_reference()) == len(A.contract_rows())


def test_measured_accuracy_matches_the_committed_table(measured):
    """The regression reference: every number of every row, CORDIC per mode and IK."""
    ref = {r["label"]: r for r in _reference()}
    problems = []

    def near(what, got, want, margin):
        if abs(got - want) > margin:
            problems.append(f"{what}: measured {got:.3f}, table {want}")

    for row in measured:
        r = ref[row["label"]]
        assert (r["width"], r["frac"], r["iterations"], r["guard_bits"], r["latency"]) == (
            row["width"], row["frac"], row["iterations"], row["guard_bits"], row["latency"])
        for mode, m in row["cordic"].items():
            near(f"{row['label']} {mode} max", m["max"], r["cordic"][mode][0], MARGIN["cordic_max"])
            near(f"{row['label']} {mode} mean", m["mean"], r["cordic"][mode][1],
                 MARGIN["cordic_mean"])
        ik = row["ik"]
        for key in ("position", "rotation"):
            near(f"{row['label']} IK {key} max", ik[key][0], r[key][0], MARGIN["ik_max"])
            near(f"{row['label']} IK {key} mean", ik[key][1], r[key][1], MARGIN["ik_mean"])
        for i, (mx, _) in enumerate(ik["joints"]):
            near(f"{row['label']} theta{i + 1} max", mx, r["joints_max"][i], MARGIN["joint_max"])
        near(f"{row['label']} joint mean", max(a for _, a in ik["joints"]), r["joint_mean"],
             MARGIN["joint_mean"])
    assert not problems, ("accuracy differs from docs/cordic.md (a regression, or a stale "
                          "table: python -m ikcordic.tools.accuracy --write):\n" + "\n".join(problems))


def test_every_table_row_keeps_the_contract(measured):
    broken = {r["label"]: A.violations(r) for r in measured if A.violations(r)}
    assert not broken, broken


@pytest.mark.parametrize("seed", [11, 12])
def test_configurations_drawn_across_the_accepted_space_keep_the_contract(seed):
    """Every accepted width, frac, iterations and guard bits drawn at random (make sweep
    draws many more)."""
    rows = A.sweep(per_width=1, seed=seed, n_cordic=2000, n_ik=200)
    assert {r["width"] for r in rows} == set(range(SPACE.min_width, SPACE.max_width + 1))
    broken = {f"{r['label']} ({r['robot']})": r["violations"] for r in rows if r["violations"]}
    assert not broken, broken


def test_the_edges_of_the_space_are_in_the_sweep_draws():
    rng = np.random.default_rng(0)
    cfgs = [c for c, _ in A.draw_configs(rng, per_width=40)]
    assert min(c.width for c in cfgs) == SPACE.min_width
    assert max(c.width for c in cfgs) == SPACE.max_width
    assert {c.guard_bits for c in cfgs} == set(range(SPACE.min_guard_bits,
                                                     SPACE.max_guard_bits + 1))
    assert any(c.iterations == c.width + SPACE.extra_iterations for c in cfgs)
    assert any(c.iterations == max_iterations(c.width, c.frac, c.guard_bits) for c in cfgs)
    assert any(c.frac == SPACE.min_frac for c in cfgs)


def _abs_ik_error(cfg, n=400):
    """Mean tool-point error (m) and mean joint error (rad) on regular poses."""
    rng = np.random.default_rng(5)
    q = A.regular_joints(PAPER, cfg.fmt, rng, n)
    p, R = fk(PAPER, q)
    res = FixedSolver(PAPER, cfg).solve(p, R, q)
    assert (res.status == 0).all()
    e_p = np.abs(fk(PAPER, res.q)[0] - p).max(1).mean()
    e_q = np.abs(A.wrap_angle(res.q - q)).mean()
    return e_p, e_q


def test_more_fraction_bits_are_never_less_accurate():
    """In absolute terms, at a fixed width, and at a fixed frac across widths."""
    prev = None
    for f in range(SPACE.min_frac, 24 - 3):
        e = _abs_ik_error(accepted(24, f))
        if prev is not None:
            assert e[0] < 0.8 * prev[0] and e[1] < 0.8 * prev[1], (f, e, prev)
        prev = e
    # the same frac in a wider word: no worse (it was 100x worse before the wide-word fix)
    base = _abs_ik_error(accepted(16, 12))
    for w in (20, 24, 28):
        e = _abs_ik_error(accepted(w, 12))
        assert e[0] <= 1.1 * base[0] and e[1] <= 1.1 * base[1], (w, e, base)


@pytest.mark.parametrize("args, needle", [
    ((SPACE.min_width - 1, 6), "--width"), ((SPACE.max_width + 1, 12), "--width"),
    ((40, 12), "--width"), ((0, 0), "--width"), ((-16, 12), "--width"),
    ((16, SPACE.min_frac - 1), "--frac"), ((16, 14), "--frac"), ((16, -1), "--frac"),
    ((16, 12, 16), "--iterations"), ((16, 12, max_iterations(16, 12, 5) + 1), "--iterations"),
    ((28, 24, 200), "--iterations"), ((16, 12, 0), "--iterations"),
    ((16, 12, 18, SPACE.min_guard_bits - 1), "--guard-bits"),
    ((16, 12, 18, SPACE.max_guard_bits + 1), "--guard-bits"), ((16, 12, 18, -1), "--guard-bits"),
    ((16.0, 12), "whole number"),
])
def test_configurations_outside_the_space_are_refused_naming_the_limit(args, needle):
    with pytest.raises(ConfigError, match=needle) as e:
        accepted(*args)
    assert "use" in str(e.value)       # says what to use instead


def test_the_edges_themselves_are_accepted():
    s = SPACE
    for w in (s.min_width, s.max_width):
        for f in (s.min_frac, w - 1 - s.min_int_bits):
            for g in (s.min_guard_bits, s.max_guard_bits):
                for n in (w + s.extra_iterations, max_iterations(w, f, g)):
                    cfg = accepted(w, f, n, g)
                    assert (cfg.width, cfg.frac, cfg.iterations, cfg.guard_bits) == (w, f, n, g)
    assert default_config(18) == accepted(18, 14) and default_config(18).iterations == 20


def test_one_default_rule_for_every_accepted_width():
    """default_config is the one rule: every accepted width's default is accepted as it is (the
    CLI's defaults are the same), and CoreConfig()'s field defaults are the paper's width's."""
    from ikcordic.cores.fixed import CoreConfig
    for w in range(SPACE.min_width, SPACE.max_width + 1):
        d = default_config(w)
        assert accepted(w) == d == accepted(w, d.frac, d.iterations, d.guard_bits)
    assert CoreConfig() == default_config() == accepted()
    assert (default_config().width, default_config().frac) == (16, 12)
