"""The reserved words of cbl, read from ``cbl/grammar.lark`` so that editors and the grammar
can never disagree."""

from __future__ import annotations

import functools
import re
from importlib import resources

# A keyword is a quoted lowercase word in the grammar, as a literal or a named terminal.
_QUOTED_WORD = re.compile(r'"([a-z][a-z_]*)"')


@functools.lru_cache(maxsize=1)
def grammar_keywords() -> tuple[str, ...]:
    """Every reserved word of the grammar, sorted.

    Example:
        >>> "run" in grammar_keywords() and "until" in grammar_keywords()
        True
    """
    text = resources.files("cbl").joinpath("grammar.lark").read_text(encoding="utf-8")
    text = re.sub(r"//[^\n]*", "", text)
    return tuple(sorted(set(_QUOTED_WORD.findall(text))))
