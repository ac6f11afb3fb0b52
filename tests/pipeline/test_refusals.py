"""The refusal suite (``refusal_cases``): every malformed protocol of the table is refused
at check time by a ``ProtocolError`` naming the file, the field and the rule, with nothing
written; every value exactly at a sanity bound loads."""

from fractions import Fraction

import pytest

from pipeline.protocol import design, strict_yaml

from . import refusal_cases
from .refusal_cases import CASES, EDGES


def test_the_table_is_large_and_its_ids_unique():
    assert len(CASES) >= 40
    ids = [c.id for c in CASES] + [e.id for e in EDGES]
    assert len(ids) == len(set(ids))


@pytest.mark.case("malformed protocols")
@pytest.mark.parametrize("case", CASES, ids=lambda c: c.id)
def test_refused_naming_file_field_and_rule(case, protocol_dir, tmp_path):
    assert refusal_cases.refusal_problem(case, protocol_dir, tmp_path) is None


@pytest.mark.case("values at a sanity bound")
@pytest.mark.parametrize("edge", EDGES, ids=lambda e: e.id)
def test_a_value_at_a_sanity_bound_loads(edge, protocol_dir):
    assert refusal_cases.edge_problem(edge, protocol_dir) is None


def test_an_alias_bomb_is_refused_before_it_expands():
    """9 levels of 9 aliases: 9^9 strings if expanded; refused at the first anchor from
    the parser's events (nothing composed or constructed)."""
    text = f"params: {refusal_cases.alias_bomb()}\n"
    assert len(text) < 500
    with pytest.raises(strict_yaml.AnchorError) as info:
        strict_yaml.load(text)
    assert (info.value.kind, info.value.name, info.value.line) == ("anchor", "a", 1)
    assert info.value.path == ["params", "a"]


def test_quoted_sigils_are_text_not_anchors():
    assert strict_yaml.load('a: "*x"\nb: "&y"\nc: [x*y, a&b]\n') == {
        "a": "*x", "b": "&y", "c": ["x*y", "a&b"]}


@pytest.mark.parametrize("sessions", [1023, 1024, 1100])
def test_design_arithmetic_is_exact_at_any_size(sessions):
    """2.0**1024 overflows; the exact p_min of S sessions is 2/2^S whatever S."""
    assert design.min_attainable_p(sessions, "two-sided") == Fraction(2, 2**sessions)
    assert design.min_attainable_p(sessions, "less") * 2**sessions == 1


def test_the_command_prints_the_count(monkeypatch, capsys):
    monkeypatch.setattr(refusal_cases, "CASES", CASES[:2])
    monkeypatch.setattr(refusal_cases, "EDGES", EDGES[:1])
    assert refusal_cases.main() == 0
    assert capsys.readouterr().out.splitlines() == [
        "2 cases: 2 refused with file and field, 0 otherwise",
        "1 values at a sanity bound: 1 accepted, 0 refused"]
