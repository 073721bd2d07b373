"""The execution-unit table (cores.units): every kind agrees with its component, and the
instances are named and refused as documented."""

import pytest
from amaranth.hdl import Shape

from ikcordic.cores.fixed import CoreConfig
from ikcordic.cores.units import ARITH, CORDIC, DEFAULT_UNITS, KINDS, kind_of, units


@pytest.mark.parametrize("kind", KINDS, ids=lambda k: k.name)
def test_kind_ports_and_controls_are_the_components(kind):
    core = kind.component(CoreConfig())
    sig = core.signature.members
    for p in kind.operands:
        assert sig[f"{p}_in"].flow.name == "In"
    for p in kind.results + ("rdy", "err"):
        assert sig[p].flow.name == "Out"
    for c, width in kind.controls:
        assert Shape.cast(sig[c].shape).width == width
    assert set(kind.layout) == {"nd", *(c for c, _ in kind.controls), *kind.operands}
    for op in kind.ops:
        assert set(kind.op_ports(op)) <= set(kind.operands)
        assert set(kind.control_values(op)) == {c for c, _ in kind.controls}
        assert kind.label(kind.control_values(op))          # a name for every op
        assert kind_of(op) is kind


def test_default_is_the_papers_two_cores():
    assert [(u.name, u.kind, u.key) for u in DEFAULT_UNITS] == [
        ("cordic", CORDIC, "c"), ("arith", ARITH, "a")]
    assert DEFAULT_UNITS[1].result_ports == ("r_out",)
    assert DEFAULT_UNITS[1].dist_field == "dist_bm"


def test_second_instance_is_named_apart():
    us = units(arith=2)
    assert [u.name for u in us] == ["cordic", "arith", "arith1"]
    a1 = us[2]
    assert (a1.key, a1.result_ports, a1.dist_field, a1.field("nd")) == \
        ("a1", ("arith1_r_out",), "arith1_dist_bm", "a1_nd")


@pytest.mark.parametrize("count, msg", [({"arith": 0}, "at least one"),
                                        ({"cordic": -1}, "at least one"),
                                        ({"arith": 1.5}, "at least one"),
                                        ({"fpu": 1}, "unknown unit kind")])
def test_impossible_unit_counts_are_refused(count, msg):
    with pytest.raises(ValueError, match=msg):
        units(**count)
