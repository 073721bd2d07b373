"""`ikcordic generate`: reproducible, atomic, refuses impossible parameters."""

import argparse
import hashlib
import re

import pytest

from ikcordic import generate as gen
from ikcordic.fixed import CoreConfig, Fixed


def _parse(*argv):
    parser = argparse.ArgumentParser()
    gen.add_arguments(parser)
    return parser.parse_args(argv)


def test_generate_writes_reproducible_verilog_and_manifest(tmp_path):
    out = tmp_path / "gen"
    paths = gen.generate(out)
    rels = sorted(str(p.relative_to(out)) for p in paths)
    assert rels == ["MANIFEST", "verilog/arith.v", "verilog/cordic.v"]
    first = {p: p.read_bytes() for p in paths}
    gen.generate(out)
    assert {p: p.read_bytes() for p in paths} == first, "output is not reproducible"

    manifest = (out / "MANIFEST").read_text().splitlines()
    assert len(manifest) == 2
    for line in manifest:
        rel, digest, *rest = line.split()
        assert digest == "sha256=" + hashlib.sha256((out / rel).read_bytes()).hexdigest()
        assert "width=16" in rest and "frac=12" in rest and any(
            r.startswith("ikcordic=") for r in rest)
    for core in ("cordic", "arith"):
        text = (out / "verilog" / f"{core}.v").read_text()
        assert re.search(rf"^module {core}\(", text, re.M)
        assert str(tmp_path) not in text and "/home/" not in text and "src =" not in text
        # no timestamps
        assert not re.search(r"\b20\d\d-\d\d-\d\d\b|\d\d:\d\d:\d\d", text)
    assert [p.name for p in tmp_path.iterdir()] == ["gen"], "temporary directory left behind"


@pytest.mark.parametrize("argv, hint", [
    (["--frac", "16"], "--frac 14 or less"),
    (["--frac", "15"], "--frac 14 or less"),
    (["--iterations", "8"], "--iterations 13 or more"),
    (["--width", "18", "--frac", "14", "--iterations", "12"], "--iterations 15 or more"),
])
def test_impossible_parameters_are_refused_and_nothing_is_written(tmp_path, capsys, argv, hint):
    out = tmp_path / "gen"
    args = _parse("-o", str(out), *argv)
    assert gen.run(args) == 2
    assert hint in capsys.readouterr().err
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_generate_api_refuses_too_few_iterations(tmp_path):
    with pytest.raises(ValueError, match="use --iterations 15 or more"):
        gen.generate(tmp_path / "gen", CoreConfig(fmt=Fixed(18, 14), iterations=14))
    assert list(tmp_path.iterdir()) == []


def test_failure_midway_leaves_previous_output_untouched(tmp_path, monkeypatch):
    out = tmp_path / "gen"
    gen.generate(out)
    before = {p: p.read_bytes() for p in out.rglob("*") if p.is_file()}
    real = gen.verilog_text

    def broken(core, cfg):
        if core == "arith":
            raise RuntimeError("simulated failure")
        return real(core, cfg).replace("module", "module /* changed */")

    monkeypatch.setattr(gen, "verilog_text", broken)
    with pytest.raises(RuntimeError):
        gen.generate(out)
    assert {p: p.read_bytes() for p in out.rglob("*") if p.is_file()} == before
    assert [p.name for p in tmp_path.iterdir()] == ["gen"]


def test_run_with_an_18_bit_configuration(tmp_path, capsys):
    out = tmp_path / "g18"
    args = _parse("-o", str(out), "--width", "18", "--frac", "14", "--iterations", "18")
    assert gen.run(args) == 0
    assert "verilog/cordic.v" in capsys.readouterr().out
    assert "signed [17:0] a_in" in (out / "verilog" / "arith.v").read_text()
    assert "width=18 frac=14 iterations=18" in (out / "MANIFEST").read_text()
