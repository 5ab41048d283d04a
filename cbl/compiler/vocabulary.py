"""Loading the vocabulary files shipped with cbl: the control basis prelude, always in scope,
and robot vocabularies named by ``use`` (``use dexter``). Parsed and checked once per process.
"""

from __future__ import annotations

import functools
from importlib import resources

from cbl.compiler import ast
from cbl.compiler.names import Scope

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
    from cbl.compiler.parse import ParseFailed, parse

    try:
        return parse(vocab_source(name), vocab_path(name))
    except ParseFailed as exc:  # a shipped file that does not parse is a bug in cbl
        raise RuntimeError(f"vocabulary {name} does not parse: {exc.diagnostics[0].message}") from None


@functools.lru_cache(maxsize=None)
def load_scope(uses: tuple[str, ...] = ()) -> Scope:
    """The scope of the prelude plus the named vocabularies, checked once and cached."""
    from cbl.compiler.check import check_module

    scope = Scope()
    for name in (PRELUDE,) + tuple(dict.fromkeys(uses)):
        module = vocab_module(name)
        result = check_module(module, scope, user_files={module.path})
        errors = [d for d in result.diagnostics if d.is_error]
        if errors:
            d = errors[0]
            raise RuntimeError(f"vocabulary {name} has errors: {d.span.line}:{d.span.column}: {d.message}")
        scope = result.scope
        scope.used = scope.used + (name,)
    return scope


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
