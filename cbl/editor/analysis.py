"""What an editor asks of a ``.cbl`` file, answered from the checker's own results.

Every answer is computed from :func:`cbl.compiler.check_source` (diagnostics, the scope with each
declaration's span, the checked tree with each term's type), so the editor sees exactly what
``cbl check`` sees. Positions are 0-based ``(line, character)`` pairs as LSP counts them;
spans are the checker's 1-based ones.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

from cbl.compiler import ast, used_files
from cbl.compiler.api import check_source
from cbl.compiler.check import CheckResult
from cbl.compiler.expand import expand
from cbl.compiler.format import expanded_text, tokens
from cbl.compiler.incremental import IncrementalChecker
from cbl.compiler.typed import TypedCall, TypedConj, TypedPrimitive, TypedRef, TypedSubjectTo, TypedTransform
from cbl.editor.keywords import grammar_keywords
from cbl.runtime import registry  # noqa: F401 - registers every implementation in IMPLEMENTED
from cbl.runtime.implements import IMPLEMENTED

# An identifier as the lexer reads it (grammar.lark NAME and the four category prefixes).
WORD = re.compile(r"[A-Za-z_θκΞπγφϕστ][A-Za-z0-9_θκΞγ]*")
GREEK_PREFIX = {"φ_": "phi_", "ϕ_": "phi_", "σ_": "sigma_", "τ_": "tau_", "π_": "pi_"}
COMMENT = re.compile(r"#[^\n]*")
STRING = re.compile(r'"[^"\n]*"')
TRANSFORM_OPEN = re.compile(r"((?:sigma|σ|tau|τ)_[A-Za-z0-9_θκ]+)\(([^()]*)$")

CATEGORY_PREFIXES = {"phi_": "potential", "sigma_": "sensor", "tau_": "effector", "pi_": "controller"}


@dataclass(frozen=True)
class Location:
    """A place in a file: path and a 1-based span (the checker's convention)."""

    path: str
    line: int
    column: int
    end_line: int
    end_column: int


@dataclass(frozen=True)
class Completion:
    """One completion item: the text, its category and a one-line detail."""

    label: str
    kind: str
    detail: str = ""


@dataclass(frozen=True)
class Symbol:
    """One entry of a file's outline."""

    name: str
    kind: str
    location: Location


def normalise(word: str) -> str:
    """The ASCII spelling of a name (``φ_p`` -> ``phi_p``), as the parser reads it."""
    for greek, ascii_ in GREEK_PREFIX.items():
        if word.startswith(greek):
            return ascii_ + word[len(greek):]
    return word


def vocab_file(name: str) -> str:
    """The file on disk behind a vocabulary path such as ``<prelude>``."""
    return str(Path(str(resources.files("cbl").joinpath("vocab", f"{name.strip('<>')}.cbl"))))


def _code_mask(text: str) -> list[tuple[int, int]]:
    """Character ranges that are comments or strings (no names live there)."""
    return [m.span() for m in COMMENT.finditer(text)] + [m.span() for m in STRING.finditer(text)]


def _offset(text: str, line: int, character: int) -> int:
    lines = text.split("\n")
    line = min(max(line, 0), len(lines) - 1)
    return sum(len(s) + 1 for s in lines[:line]) + min(character, len(lines[line]))


def _position(text: str, offset: int) -> tuple[int, int]:
    line = text.count("\n", 0, offset)
    return line, offset - (text.rfind("\n", 0, offset) + 1)


def word_at(text: str, line: int, character: int) -> tuple[str, int, int] | None:
    """The identifier under (or just before) the cursor with its offsets, outside comments."""
    off = _offset(text, line, character)
    for m in WORD.finditer(text, max(0, off - 200), off + 200):
        if m.start() <= off <= m.end():
            if any(a <= m.start() < b for a, b in _code_mask(text)):
                return None
            return m.group(), m.start(), m.end()
    return None


def occurrences(text: str, name: str) -> list[tuple[int, int]]:
    """Offsets of every use of ``name`` as a whole token, outside comments and strings."""
    mask = _code_mask(text)
    return [m.span() for m in WORD.finditer(text)
            if normalise(m.group()) == name and not any(a <= m.start() < b for a, b in mask)]


def _to_location(span: ast.Span, doc_path: str) -> Location:
    path = span.file
    if path.startswith("<") and path.endswith(">") and path != "<input>":
        path = vocab_file(path)
    elif path == "<input>":
        path = doc_path
    return Location(path, span.line, span.column, span.end_line, span.end_column)


class Analysis:
    """One checked version of a document and the questions asked of it.

    Args:
        text: the document's text.
        path: its path, used in diagnostics and returned locations.
        checker: the document's incremental checker (its results are check_source's).
    """

    def __init__(self, text: str, path: str, checker: IncrementalChecker | None = None):
        self.text = text
        self.path = path
        # the checker of the document's earlier versions re-checks only what an edit touched
        self.result: CheckResult = checker.check(text) if checker is not None else check_source(text, path)

    def with_text(self, text: str) -> "Analysis":
        """This analysis's checked results with the cursor text ``text``: completion while the
        file does not parse uses the scope of the last version that did."""
        copy = Analysis.__new__(Analysis)
        copy.text, copy.path, copy.result = text, self.path, self.result
        return copy

    @property
    def diagnostics(self):
        return self.result.diagnostics

    def document_diagnostics(self) -> list[tuple[object, list]]:
        """This document's diagnostics, each with the diagnostics in other files that belong to
        it: a used file's own errors (``use "file.cbl"``, cbl/compiler/used_files.py) go with
        the error at the ``use`` line that names the file (any left over with the first such
        error), not into this document at their own lines."""
        mine = (self.path, "<input>")
        own = [d for d in self.diagnostics if d.span.file in mine]
        elsewhere = [d for d in self.diagnostics if d.span.file not in mine]
        uses = {}
        module = self.result.module
        for st in module.statements if module is not None else ():
            if isinstance(st, ast.UseFile):
                uses[(st.span.line, st.span.column)] = str(used_files.resolve(st, self.path))
        out, first = [], None
        for d in own:
            path = uses.get((d.span.line, d.span.column)) if d.code == "used-file" else None
            related = [e for e in elsewhere if path is not None and e.span.file == path]
            out.append((d, related))
            if path is not None and first is None:
                first = len(out) - 1
        claimed = {id(e) for _, rel in out for e in rel}
        rest = [e for e in elsewhere if id(e) not in claimed]
        if rest and first is not None:
            out[first] = (out[first][0], out[first][1] + rest)
        return out

    @property
    def scope(self):
        return self.result.scope

    # ---- hover ---------------------------------------------------------------------------
    def hover(self, line: int, character: int) -> str | None:
        """Markdown for the cursor: a term's type, a vocabulary entry, a definition's
        expansion, or a class's pattern (and whether the controller under the cursor is in it)."""
        found = word_at(self.text, line, character)
        term = self._term_at(_offset(self.text, line, character))
        parts: list[str] = []
        if found is not None and self.scope is not None:
            name = normalise(found[0])
            parts += self._describe_name(name, found[1])
        if term is not None:
            parts.append(term)
        klass = self._class_membership(line)
        if klass:
            parts.append(klass)
        return "\n\n".join(parts) if parts else None

    def _describe_name(self, name: str, offset: int) -> list[str]:
        scope = self.scope
        span = scope.where.get(name)
        out: list[str] = []
        schema = self._schemas().get(name)
        if schema is not None:
            out.append(self._describe_schema(schema))
        elif name in scope.defs:
            out.append(f"```cbl\n{self._decl_text(span)}\n```")
            expansion = self._expansion(name, offset)
            if expansion:
                out.append(f"expands to `{expansion}`")
        elif name in scope.classes:
            out.append(f"class **{name}** = `{scope.classes[name].pattern.strip()}`")
        elif span is not None:
            out.append(f"```cbl\n{self._decl_text(span)}\n```")
            if span.file.startswith("<") and span.file != "<input>":
                out.append(f"declared in `cbl/vocab/{span.file.strip('<>')}.cbl`, line {span.line}")
            implementations = [c for c in IMPLEMENTED if c.name == name]
            if implementations:
                out.append("; ".join(f"thesis eq. {c.equation}" if c.equation else "no thesis equation"
                                     for c in implementations)
                           + " (implemented by " + ", ".join(f"`{c.__module__}.{c.__qualname__}`"
                                                              for c in implementations) + ")")
        return out

    def _schemas(self) -> dict[str, ast.SchemaDecl]:
        module = self.result.module
        return {} if module is None else {st.name: st for st in module.statements if isinstance(st, ast.SchemaDecl)}

    def _describe_schema(self, decl: ast.SchemaDecl) -> str:
        """A schema's classes in bit order and, once checked, its policy and the states it visits."""
        typed = self.result.schemas.get(decl.name)
        if typed is None:
            return f"schema **{decl.name}** (does not check: see its diagnostics)"
        policy = ", ".join(f"{state} -> {klass}" for state, klass in typed.policy.items())
        return (f"schema **{typed.name}** (eq. 6.1): classes {', '.join(typed.classes)} "
                f"(bit 0 first, eq. 6.21); {2 ** len(typed.classes)} abstract states; policy {policy}; "
                f"from the start it visits {' -> '.join(typed.chain)}")

    def _decl_text(self, span: ast.Span | None) -> str:
        """The declaration's source lines, with their trailing comments (where the vocabulary
        states each entry's thesis equation)."""
        if span is None:
            return ""
        if span.file.startswith("<") and span.file not in ("<input>", "<expr>"):
            source = Path(vocab_file(span.file)).read_text(encoding="utf-8")
        elif span.file in (self.path, "<input>"):
            source = self.text
        elif self.result is not None and span.file in self.result.sources:  # a used file's
            source = self.result.sources[span.file]
        else:
            return ""
        lines = source.split("\n")
        return "\n".join(lines[span.line - 1:span.end_line]).strip()

    def _expansion(self, name: str, offset: int) -> str | None:
        """The canonical expansion of the call of ``name`` that starts at ``offset``."""
        for call in _calls(self.result.module):
            if call.name == name and call.span.start == offset:
                expanded = expand(call, self.scope, [])
                return expanded_text(expanded) if expanded is not None else None
        return None

    def _typed_nodes(self):
        """Every node of the checked tree (steps and objectives), depth first."""
        stack = [s.controller for s in self.result.steps]
        stack += [getattr(s, "until", None) for s in self.result.steps]
        stack += [getattr(s, "holding", None) for s in self.result.steps]
        stack += list(self.result.objectives.values())
        seen = set()
        while stack:
            n = stack.pop()
            if n is None or id(n) in seen:
                continue
            seen.add(id(n))
            yield n
            if isinstance(n, (TypedSubjectTo, TypedConj)):
                stack.extend(n.terms)
            elif isinstance(n, TypedCall):
                stack.append(n.body)
            elif isinstance(n, TypedPrimitive):
                stack += [n.sensor, n.effector, n.reference]
            elif isinstance(n, TypedRef):
                stack += list(n.args) + [n.transform, n.controller]

    def _term_at(self, offset: int) -> str | None:
        """The type of the smallest checked term whose span holds the offset."""
        line, col = _position(self.text, offset)
        line += 1
        col += 1
        best = None
        for n in self._typed_nodes():
            span = getattr(n, "span", None)
            if span is None or span.file not in (self.path, "<input>") or span.line == 0:
                continue
            if (span.line, span.column) <= (line, col) <= (span.end_line, span.end_column):
                size = (span.end_line - span.line) * 10_000 + span.end_column - span.column
                if best is None or size < best[0]:
                    best = (size, n)
        if best is None:
            return None
        return describe_typed(best[1])

    def _class_membership(self, line: int) -> str | None:
        """For the controller of a run step on this line: the classes it belongs to."""
        if not self.result.classes:
            return None
        for step in self.result.steps:
            span = step.source.span
            if span.file in (self.path, "<input>") and span.line - 1 <= line <= span.end_line - 1:
                expanded = getattr(step, "expanded", None)
                if expanded is None:
                    return None
                toks = tokens(expanded)
                names = [n for n, p in self.result.classes.items() if p.match_tokens(toks)]
                return "in class " + ", ".join(f"**{n}**" for n in names) if names else "in no class of this file"
        return None

    # ---- definition and references ------------------------------------------------------
    def definition(self, line: int, character: int) -> Location | None:
        """Where the name under the cursor is declared (the vocabulary files included)."""
        found = word_at(self.text, line, character)
        if found is None or self.scope is None:
            return None
        name = normalise(found[0])
        schema = self._schemas().get(name)
        span = schema.name_span if schema is not None else self.scope.where.get(name)
        return _to_location(span, self.path) if span is not None else None

    def references(self, line: int, character: int, include_declaration: bool = True) -> list[Location]:
        """Every use of the name under the cursor in this document."""
        found = word_at(self.text, line, character)
        if found is None:
            return []
        name = normalise(found[0])
        out = []
        decl = self.definition(line, character)
        for a, b in occurrences(self.text, name):
            (l0, c0), (l1, c1) = _position(self.text, a), _position(self.text, b)
            loc = Location(self.path, l0 + 1, c0 + 1, l1 + 1, c1 + 1)
            if not include_declaration and decl is not None and decl.path == self.path and decl.line == loc.line:
                continue
            out.append(loc)
        return out

    # ---- completion ---------------------------------------------------------------------
    def completions(self, line: int, character: int) -> list[Completion]:
        """Names in scope that fit the cursor: by category prefix, resources of the kinds a
        transform accepts inside its brackets, objectives after ``until``/``while``."""
        scope = self.scope
        if scope is None:
            return []
        off = _offset(self.text, line, character)
        before = self.text[max(0, off - 400):off]
        line_before = before.rsplit("\n", 1)[-1]
        m = TRANSFORM_OPEN.search(line_before)
        if m:
            return self._resource_completions(normalise(m.group(1)), m.group(2).count(","))
        if re.search(r"\b(until|while)\s+\w*$", line_before):
            items = [Completion(n, "objective", _one_line(self._decl_text(scope.where.get(n))))
                     for n in scope.objectives]
            if re.search(r"\buntil\s+\w*$", line_before):
                items.append(Completion("converged", "keyword", "the controller's own convergence (eq. 3.37)"))
            return items
        word = re.search(r"[A-Za-z_θκΞπγφϕστ][A-Za-z0-9_θκΞγ]*$", line_before)
        prefix = normalise(word.group()) if word else ""
        for p, kind in CATEGORY_PREFIXES.items():
            if prefix.startswith(p):
                table = {"potential": scope.potentials, "sensor": scope.sensors,
                         "effector": scope.effectors, "controller": scope.defs}[kind]
                return [Completion(n, kind, _one_line(self._decl_text(scope.where.get(n))))
                        for n in sorted(table) if n.startswith(prefix)]
        items = [Completion(k, "keyword") for k in keywords() if k.startswith(prefix)]
        for table, kind in ((scope.consts, "constant"), (scope.objectives, "objective"),
                            (scope.classes, "class"), (scope.resources, "resource")):
            items += [Completion(n, kind) for n in sorted(table) if n.startswith(prefix)]
        return items

    def _resource_completions(self, transform: str, index: int) -> list[Completion]:
        scope = self.scope
        decls = scope.sensors.get(transform) or scope.effectors.get(transform) or []
        kinds: set[str] = set()
        for d in decls:
            params = d.params
            if not params:
                continue
            p = params[min(index, len(params) - 1)]
            if index >= len(params) and p.quantifier not in ("+", "*"):
                continue
            kinds.update(p.kinds)
        return [Completion(n, "resource", f"{r.kind}") for n, r in sorted(scope.resources.items())
                if not kinds or r.kind in kinds]

    # ---- outline ------------------------------------------------------------------------
    def symbols(self) -> list[Symbol]:
        """The file's outline: its declarations and run steps, in order."""
        module = self.result.module
        if module is None:
            return []
        out = []
        kinds = {ast.DefDecl: "def", ast.ConstDecl: "const", ast.ContactDecl: "contact",
                 ast.ClassDecl: "class", ast.ObjectiveDecl: "objective"}
        for st in module.statements:
            loc = _to_location(st.span, self.path)
            kind = kinds.get(type(st))
            if kind:
                out.append(Symbol(st.name, kind, loc))
            elif isinstance(st, ast.RunStep):
                out.append(Symbol(f"run {_one_line(self._decl_text(st.span))[4:60]}", "run", loc))
            elif isinstance(st, ast.SceneDecl):
                out.append(Symbol(f"scene {st.path}", "scene", loc))
        return out


def _calls(module):
    """Every defined-controller call in a module's statements."""
    if module is None:
        return
    stack = list(module.statements)
    while stack:
        n = stack.pop()
        if isinstance(n, ast.Call):
            yield n
        if hasattr(n, "__dataclass_fields__"):
            for f in n.__dataclass_fields__:
                v = getattr(n, f)
                if isinstance(v, tuple):
                    stack.extend(x for x in v if hasattr(x, "__dataclass_fields__"))
                elif hasattr(v, "__dataclass_fields__") and not isinstance(v, ast.Span):
                    stack.append(v)


def _one_line(text: str) -> str:
    return " ".join(text.split())


def describe_typed(node) -> str:
    """A checked term's type with its features, in the checker's words."""
    if isinstance(node, TypedTransform):
        head = f"`{node.text}`"
        if node.output is not None:
            return f"{head}: effector, rows {node.type.describe()} -> outputs {node.output.describe()}"
        return f"{head}: {node.type.describe()}"
    if isinstance(node, TypedPrimitive):
        out = node.output.describe() if node.output is not None else "no effector (an objective)"
        return f"`{node.potential}` over {node.domain.describe()}; outputs {out}"
    if isinstance(node, TypedSubjectTo):
        return f"subject-to of {len(node.terms)} terms; outputs {node.output.describe()}"
    if isinstance(node, TypedCall):
        out = node.output.describe() if node.output is not None else "no output"
        return f"`{node.name}`; outputs {out}"
    if isinstance(node, TypedRef):
        return f"reference ({node.op}): {node.type.describe()}"
    if isinstance(node, TypedConj):
        return f"conjunction of {len(node.terms)} objectives"
    return ""


def keywords() -> tuple[str, ...]:
    """The reserved words, read from the grammar itself (one source of truth)."""
    return grammar_keywords()
