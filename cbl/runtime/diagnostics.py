"""Runtime failures rendered like compiler diagnostics: ``file:line:col: error[code]: message``,
the ``.cbl`` line of the controller that failed, a caret, then ``help:``."""

from __future__ import annotations

from cbl.compiler.diagnostics import _excerpt


def failure_diagnostic_text(exc, sources: dict[str, str]) -> str:
    """Render a :class:`cbl.errors.RuntimeFailure` against the program's source text."""
    span = getattr(exc, "span", None)
    code = getattr(exc, "code", "runtime")
    lines = []
    if span is not None and getattr(span, "line", 0) > 0:
        lines.append(f"{span.file}:{span.line}:{span.column}: error[{code}]: {exc}")
        lines += _excerpt(span, sources)
    else:
        lines.append(f"error[{code}]: {exc}")
    hint = getattr(exc, "hint", None)
    if hint:
        lines.append(f"  help: {hint}")
    return "\n".join(lines)
