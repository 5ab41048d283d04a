"""The LALR tables of ``grammar.lark``, shipped inside the package as JSON.

Building the tables takes about 0.16 s, loading them 0.04 s. Lark's own ``cache=True`` keeps
them as a pickle under a predictable name in the shared temporary directory, and unpickling a
file another local user planted there runs their code. So cbl never unpickles anything: the
tables are serialised with Lark's ``memo_serialize`` to plain JSON (which cannot carry code),
stored next to this module as ``parser_tables.json`` and read from the installed package, a
place only whoever installed cbl can write. The file records a fingerprint of the grammar, the
parser options and the Lark version; when it does not match (the grammar was edited and the
tables not regenerated) the tables are built in memory and nothing is written anywhere.

Regenerate after editing the grammar: ``python -m cbl.compiler.tables``
(``tests/compiler/test_tables.py`` fails while the shipped tables are stale).
"""

from __future__ import annotations

import functools
import hashlib
import json
from importlib import resources
from pathlib import Path

import lark
from lark import Lark
from lark.grammar import Rule
from lark.lexer import TerminalDef

from cbl.fileio import write_atomic

OPTIONS = {"parser": "lalr", "lexer": "contextual", "propagate_positions": True, "maybe_placeholders": True}
TABLES_FILE = "parser_tables.json"


def grammar_text() -> str:
    return resources.files("cbl").joinpath("grammar.lark").read_text(encoding="utf-8")


def fingerprint(grammar: str) -> str:
    """What the tables depend on: the grammar text, the parser options and the Lark version."""
    key = json.dumps([grammar, sorted(OPTIONS.items()), lark.__version__])
    return hashlib.sha256(key.encode("utf-8")).hexdigest()


def build(grammar: str) -> Lark:
    return Lark(grammar, **OPTIONS)


def dumps(parser: Lark, grammar: str) -> str:
    """The parser's tables as JSON, with the grammar's fingerprint."""
    data, memo = parser.memo_serialize([TerminalDef, Rule])
    return json.dumps({"fingerprint": fingerprint(grammar), "tables": _encode({"data": data, "memo": memo})},
                      separators=(",", ":"), sort_keys=True)


def loads(text: str, grammar: str) -> Lark | None:
    """A parser from ``dumps`` output, or None when it was made for another grammar or is damaged."""
    try:
        doc = json.loads(text, object_hook=_decode)
        if not isinstance(doc, dict) or doc.get("fingerprint") != fingerprint(grammar):
            return None
        return Lark.__new__(Lark)._load(doc["tables"])
    except Exception:  # noqa: BLE001 - a damaged table file is rebuilt, never fatal
        return None


def load_parser(tables_text: str | None = None) -> Lark:
    """The parser from the shipped tables when they match the grammar, else built in memory."""
    grammar = grammar_text()
    if tables_text is None:
        tables_text = _shipped_tables()
    parser = loads(tables_text, grammar) if tables_text is not None else None
    return parser if parser is not None else build(grammar)


@functools.lru_cache(maxsize=1)
def parser() -> Lark:
    """The Lark LALR parser every stage shares, loaded once (``load_parser``)."""
    return load_parser()


def shipped_tables_current() -> bool:
    text = _shipped_tables()
    return text is not None and loads(text, grammar_text()) is not None


def _shipped_tables() -> str | None:
    try:
        return resources.files("cbl.compiler").joinpath(TABLES_FILE).read_text(encoding="utf-8")
    except OSError:
        return None


# JSON has string keys and no tuples; Lark's tables have int keys (the memo, the LALR states)
# and tuples (actions). Tag both so the round trip is exact.


def _encode(x):
    if isinstance(x, dict):
        if all(type(k) is str for k in x) and "$d" not in x and "$t" not in x:
            return {k: _encode(v) for k, v in x.items()}
        return {"$d": [[_encode(k), _encode(v)] for k, v in x.items()]}
    if isinstance(x, tuple):
        return {"$t": [_encode(v) for v in x]}
    if isinstance(x, list):
        return [_encode(v) for v in x]
    if x is None or type(x) in (str, int, float, bool):
        return x
    raise TypeError(f"cannot store {type(x).__name__} in the parser tables")


def _decode(obj: dict):
    if len(obj) == 1 and "$t" in obj:
        return tuple(obj["$t"])
    if len(obj) == 1 and "$d" in obj:
        return {k: v for k, v in obj["$d"]}
    return obj


def write_tables(path: Path | None = None) -> Path:
    """Regenerate the shipped tables (atomically: temporary file, fsync, rename)."""
    path = path or Path(__file__).with_name(TABLES_FILE)
    grammar = grammar_text()
    write_atomic(path, dumps(build(grammar), grammar))
    return path


if __name__ == "__main__":
    print(f"wrote {write_tables()}")
