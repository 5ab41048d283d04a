"""Diagnostics: one record, one registry of codes, one renderer (mypy ``errors.py``, rustc).

Every message the front end emits has a code registered in ``CODES`` with a one-line summary;
``cbl check --explain CODE`` prints the summary with the long explanation of
:mod:`cbl.compiler.explanations` (what it means, an example, how to fix it), which has an entry
for every code.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field

from cbl.compiler.ast import Span

ERROR, WARNING, NOTE = "error", "warning", "note"

# code -> what it means. Codes are stable: tests and users match on them.
CODES: dict[str, str] = {
    "syntax": "the text does not follow the grammar",
    "unbalanced": "an opening bracket is never closed, or a closing one was never opened",
    "stray-char": "a character that is not part of the language",
    "unknown-name": "a name that is not declared in scope",
    "wrong-category": "a name of the wrong category in this position (e.g. a sensor where a potential goes)",
    "duplicate": "a name declared twice",
    "missing-sensor": "a controller without a sensor transform",
    "sensor-mismatch": "the sensor's range does not match the potential's domain (eq. 3.2)",
    "effector-mismatch": "the effector's row space does not match the potential's domain (eq. 3.4)",
    "reference-mismatch": "the reference does not match the potential's domain (eq. 3.5, 3.27, 3.29)",
    "output-mismatch": "terms of a subject-to list have different output spaces (section 3.3)",
    "resource-kind": "a resource of the wrong kind for this transform (section 4.4.2)",
    "virtual-contact": "a virtual contact whose members are not all of one kind",
    "arity": "a definition called with the wrong number of resource lists or references",
    "recursive": "a definition that refers to itself",
    "non-finite": "a constant that is not a finite number",
    "type": "an operation on values whose types do not agree",
    "not-controller": "an expression used as a controller that is not one",
    "not-objective": "an expression used as an objective that is not one",
    "not-executable": "a controller whose output is not an actuator space, run on its own",
    "step": "a run step whose clauses do not fit together (until with for)",
    "pattern": "a malformed class pattern",
    "class-overlap": "two classes of one file share a controller (eq. 6.15 wants them disjoint)",
    "class-empty": "a class that no well-typed controller of the vocabulary matches",
    "vocabulary": "an inconsistent vocabulary declaration",
    "scene": "the scene file a program names is missing or not a valid scene (cbl/runtime/preflight.py)",
    "no-implementation": "a declared resource the robot named by 'use' does not have (cbl/runtime/preflight.py)",
    "repeated-resource": "a transform that lists one resource twice",
    "resource-mismatch": "an effector that moves resources its sensor does not sense",
    "look-alike": "a Unicode character that looks like one of the language's but is not",
    "unused-param": "a definition parameter that the body never uses",
    "bind": "a value bound from Python to a constant the program does not declare, or of another shape",
    "encoding": "a file that is not UTF-8 text",
    "io": "a file that cannot be read (missing, a directory, no permission)",
    "used-file": "a used file (use \"file.cbl\") with errors, that uses itself, that runs steps, or used twice (cbl/compiler/used_files.py)",
    "usage": "a command line that cbl cannot act on",
    "too-deep": "an expression nested deeper than the front end's limit (cbl.compiler.depth.LIMIT)",
    "schema-structure": "a schema entry missing, repeated or naming what is not there (classes, absorbing, start, graded)",
    "schema-overlap": "two classes of one schema share a controller (eq. 6.15: a schema's classes are disjoint)",
    "schema-instance": "an instantiation outside the class it is listed under (eq. 6.17), or two with one key",
    "schema-state": "an abstract state that is not a bit string of the schema's width (eq. 6.21)",
    "schema-policy": "the abstract policy names an unknown class, misses a reachable state, or has an unreachable entry",
    "schema-range": "a parameter range that is not finite and non-empty, or a parameter declared twice or unused",
    "schema-context": "a context entry that is not a sensor transform of declared resources (section 7.2.3)",
    "internal": "a bug in cbl",
}


@dataclass(frozen=True)
class Label:
    """A secondary span with a short message ("defined here")."""

    span: Span
    message: str


@dataclass(frozen=True)
class Diagnostic:
    """One finding: severity, code, message in the user's terms, span, and how to fix it."""

    severity: str
    code: str
    message: str
    span: Span
    hint: str | None = None
    labels: tuple[Label, ...] = ()
    notes: tuple[str, ...] = field(default=())

    def __post_init__(self):
        if self.code not in CODES:
            raise ValueError(f"unregistered diagnostic code {self.code!r}")

    @property
    def is_error(self) -> bool:
        return self.severity == ERROR

    def to_json(self) -> dict:
        """mypy's field names: file, line, column, end_line, end_column, severity, code, message, hint."""
        s = self.span
        return {
            "file": s.file, "line": s.line, "column": s.column, "end_line": s.end_line,
            "end_column": s.end_column, "severity": self.severity, "code": self.code,
            "message": self.message, "hint": self.hint,
        }


def error(code: str, message: str, span: Span, hint: str | None = None, **kw) -> Diagnostic:
    return Diagnostic(ERROR, code, message, span, hint, **kw)


def warning(code: str, message: str, span: Span, hint: str | None = None, **kw) -> Diagnostic:
    return Diagnostic(WARNING, code, message, span, hint, **kw)


def sort_key(d: Diagnostic):
    return (d.span.file, d.span.line, d.span.column, d.code)


def render(diag: Diagnostic, sources: dict[str, str]) -> str:
    """Render like a compiler: location, message, the source line, a caret, help and notes."""
    s = diag.span
    where = f"{s.file}:{s.line}:{s.column}" if s.line > 0 else s.file
    out = [f"{where}: {diag.severity}[{diag.code}]: {diag.message}"]
    out += _excerpt(s, sources)
    for label in diag.labels:
        ls = label.span
        out.append(f"  {ls.file}:{ls.line}:{ls.column}: note: {label.message}")
        out += _excerpt(ls, sources)
    for note in diag.notes:
        out.append(f"  note: {note}")
    if diag.hint:
        out.append(f"  help: {diag.hint}")
    return "\n".join(out)


# An echoed line longer than this is cut to a window around the span, marked with "...".
ECHO_WIDTH = 120
_CONTEXT = 40


def _excerpt(s: Span, sources: dict[str, str]) -> list[str]:
    text = sources.get(s.file)
    if text is None or s.line <= 0:
        return []
    line = source_line(text, s.line)
    if line is None:
        return []
    start = s.column - 1
    width = (s.end_column - s.column) if s.end_line == s.line else len(line) - start
    width = max(1, width)
    if len(line) > ECHO_WIDTH:  # a long line: echo a window around the span, never the whole line
        shown = min(width, ECHO_WIDTH - 2 * _CONTEXT)
        lo = max(0, start - _CONTEXT)
        hi = min(len(line), start + shown + _CONTEXT)
        prefix, suffix = ("..." if lo > 0 else ""), ("..." if hi < len(line) else "")
        line, start, width = prefix + line[lo:hi] + suffix, start - lo + len(prefix), shown
    gutter = f"{s.line:>4} | "
    caret = " " * (len(gutter) - 2) + "| " + _pad(line, start) + "^" * width
    return [gutter + line, caret]


def source_line(text: str, n: int) -> str | None:
    """Line ``n`` (1-based) as the lexer counts lines (at '\\n'), without its '\\r'."""
    starts = _line_starts(text)
    if n > len(starts):
        return None
    a = starts[n - 1]
    b = text.find("\n", a)
    return text[a:b if b >= 0 else len(text)].rstrip("\r")


_STARTS: dict[int, tuple[str, list[int]]] = {}


def _line_starts(text: str) -> list[int]:
    # Rendering many diagnostics of one big file must not split it once per diagnostic.
    hit = _STARTS.get(id(text))
    if hit is not None and hit[0] is text:
        return hit[1]
    starts = [0]
    i = text.find("\n")
    while i >= 0:
        starts.append(i + 1)
        i = text.find("\n", i + 1)
    if len(_STARTS) > 8:
        _STARTS.clear()
    _STARTS[id(text)] = (text, starts)
    return starts


def _pad(line: str, n: int) -> str:
    # Keep tabs so the caret lines up under tab-indented source.
    return "".join("\t" if ch == "\t" else " " for ch in line[:n])


def to_json(diagnostics: list[Diagnostic]) -> str:
    ok = not any(d.is_error for d in diagnostics)
    return json.dumps({"ok": ok, "diagnostics": [d.to_json() for d in diagnostics]}, indent=2)
