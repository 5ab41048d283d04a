"""The scope a program is checked in: the prelude plus the robot vocabularies it names with
``use``, each checked once per process.
"""

from __future__ import annotations

import functools

from cbl.compiler.names import Scope
from cbl.compiler.passes import check_module
from cbl.compiler.vocab_files import PRELUDE, vocab_module


@functools.lru_cache(maxsize=None)
def load_scope(uses: tuple[str, ...] = ()) -> Scope:
    """The scope of the prelude plus the named vocabularies, checked once and cached."""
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
