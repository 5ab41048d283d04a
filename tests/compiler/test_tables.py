"""The parser tables: shipped in the package as JSON, current with the grammar, never unpickled."""

from __future__ import annotations

import glob
import os
import pickle
import tempfile
from pathlib import Path

import pytest

from cbl.compiler import tables
from cbl.compiler.parse import parser


class _Planted:
    """A pickle payload that leaves a marker file when it is unpickled."""

    def __init__(self, marker: str):
        self.marker = marker

    def __reduce__(self):
        return (open, (self.marker, "w"))


def test_shipped_tables_match_the_grammar():
    """The JSON tables in the package were generated from the current grammar (else: python -m cbl.compiler.tables)."""
    assert tables.shipped_tables_current()


def test_loaded_parser_parses_like_a_fresh_build():
    """The parser from the shipped tables gives the same trees as one built from the grammar."""
    fresh = tables.build(tables.grammar_text())
    loaded = tables.load_parser()
    files = glob.glob(str(Path(__file__).parents[2] / "programs" / "*.cbl"))
    assert files
    for f in files:
        text = Path(f).read_text(encoding="utf-8")
        assert loaded.parse(text) == fresh.parse(text), f


def test_no_pickle_is_loaded_even_from_a_planted_lark_cache(monkeypatch, tmp_path):
    """A pickle planted under Lark's predictable cache names in the temp dir is never read."""
    marker = tmp_path / "pwned"
    payload = pickle.dumps(_Planted(str(marker)))
    planted = []
    tmpdir = Path(tempfile.gettempdir())
    for name in (".lark_cache_planted_test.tmp",):
        p = tmpdir / name
        p.write_bytes(payload)
        planted.append(p)

    def refuse(*a, **k):
        raise AssertionError("the parser must never unpickle")

    monkeypatch.setattr(pickle, "load", refuse)
    monkeypatch.setattr(pickle, "loads", refuse)
    try:
        p = tables.load_parser()
        assert p.parse("use dexter") is not None
        assert p.options.cache is False
        assert parser().options.cache is False
    finally:
        for p in planted:
            p.unlink()
    assert not marker.exists()


def test_stale_or_damaged_tables_are_rebuilt_not_trusted():
    """Tables for another grammar, or a damaged file, give a parser built in memory."""
    grammar = tables.grammar_text()
    good = tables.dumps(tables.build(grammar), grammar)
    assert tables.loads(good, grammar) is not None
    assert tables.loads(good, grammar + "\n// edited\n") is None
    assert tables.loads(good[: len(good) // 2], grammar) is None
    assert tables.loads('{"fingerprint": 1}', grammar) is None
    assert tables.load_parser("not json").parse("use dexter") is not None


def test_tables_are_written_atomically_with_a_plain_mode(tmp_path):
    """write_tables leaves exactly one file, readable by all, writable by its owner only."""
    path = tables.write_tables(tmp_path / "t.json")
    assert [p.name for p in tmp_path.iterdir()] == ["t.json"]
    assert os.stat(path).st_mode & 0o777 == 0o644
    assert tables.loads(path.read_text(encoding="utf-8"), tables.grammar_text()) is not None


@pytest.mark.parametrize("bad", [{"$t": [1]}, {"$d": [[1, 2]]}])
def test_tagged_values_round_trip(bad):
    """Tuples and int-keyed dicts survive the JSON encoding exactly."""
    import json

    value = {"a": (1, 2), "b": {3: "x"}, "c": [(4,)]}
    assert json.loads(json.dumps(tables._encode(value)), object_hook=tables._decode) == value
    assert tables._decode(dict(bad)) in ((1,), {1: 2})
