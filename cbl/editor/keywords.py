"""The reserved words of cbl, read from ``cbl/grammar.lark`` so that editors and the grammar
can never disagree."""

from __future__ import annotations

import functools
import re
from importlib import resources

# A keyword is a quoted lowercase word in the grammar, or a terminal whose pattern is one word
# that ends at a word boundary (``_RUN.2: /run(?![A-Za-z0-9_θκΞγ])/``).
_QUOTED_WORD = re.compile(r'"([a-z][a-z_]*)"')
_WORD_TERMINAL = re.compile(r"^_?[A-Z_]+(?:\.\d+)?:\s*/([a-z][a-z_]*)\(\?!", re.M)


@functools.lru_cache(maxsize=1)
def grammar_keywords() -> tuple[str, ...]:
    """Every reserved word of the grammar, sorted.

    Example:
        >>> "run" in grammar_keywords() and "until" in grammar_keywords()
        True
    """
    text = resources.files("cbl").joinpath("grammar.lark").read_text(encoding="utf-8")
    text = re.sub(r"//[^\n]*", "", text)
    return tuple(sorted(set(_QUOTED_WORD.findall(text)) | set(_WORD_TERMINAL.findall(text))))
