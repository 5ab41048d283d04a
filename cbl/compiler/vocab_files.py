"""The vocabulary files shipped with cbl, as parsed modules: the control basis prelude, always in
scope, and the robot vocabularies a file can ``use`` (``use dexter``). Parsed once per process.
"""

from __future__ import annotations

import functools
from importlib import resources

from cbl.compiler import ast
from cbl.compiler.parse import ParseFailed, parse

PRELUDE = "prelude"


def available() -> list[str]:
    """Robot vocabularies a file can ``use``."""
    folder = resources.files("cbl").joinpath("vocab")
    return sorted(p.name[:-4] for p in folder.iterdir() if p.name.endswith(".cbl") and p.name[:-4] != PRELUDE)


def vocab_path(name: str) -> str:
    return f"<{name}>"


def vocab_source(name: str) -> str:
    return resources.files("cbl").joinpath("vocab", f"{name}.cbl").read_text(encoding="utf-8")


@functools.lru_cache(maxsize=None)
def vocab_module(name: str) -> ast.Module:
    try:
        return parse(vocab_source(name), vocab_path(name))
    except ParseFailed as exc:  # a shipped file that does not parse is a bug in cbl
        raise RuntimeError(f"vocabulary {name} does not parse: {exc.diagnostics[0].message}") from None


@functools.lru_cache(maxsize=1)
def robot_vocabulary_names() -> frozenset[str]:
    """Names declared by robot vocabularies, for the "add 'use dexter'" hint."""
    names: set[str] = set()
    for name in available():
        for st in vocab_module(name).statements:
            if isinstance(st, ast.ResourceDecl):
                names.update(st.names)
            elif hasattr(st, "name"):
                names.add(st.name)
    return frozenset(names)
