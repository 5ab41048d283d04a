"""``cbl lsp``: the language server (LSP over stdio, on pygls).

Diagnostics are ``cbl check``'s own (same codes, same ranges, warnings included), published
after a short debounce while the user types. Each document keeps an incremental checker
(:mod:`cbl.compiler.incremental`), so a re-check after an edit redoes only the statements the
edit touched and those that use what it changed. Hover, go to definition, references, completion,
formatting and the outline are answered by :mod:`cbl.editor.analysis` from the last version of
the document that parsed, so a half-typed line does not blank the editor's knowledge. An
exception inside a handler becomes a log message; the server keeps running.
"""

from __future__ import annotations

import asyncio
import functools
import gc
import logging
import traceback
from urllib.parse import unquote, urlparse

from lsprotocol import types
from pygls.lsp.server import LanguageServer

from cbl import __version__
from cbl.compiler.diagnostics import ERROR, NOTE, WARNING
from cbl.compiler.format import fmt_module
from cbl.compiler.incremental import IncrementalChecker
from cbl.compiler.parse import ParseFailed, parse
from cbl.editor.analysis import Analysis, Location

DEBOUNCE_S = 0.15

_SEVERITY = {ERROR: types.DiagnosticSeverity.Error, WARNING: types.DiagnosticSeverity.Warning,
             NOTE: types.DiagnosticSeverity.Information}
_COMPLETION_KIND = {"potential": types.CompletionItemKind.Function, "sensor": types.CompletionItemKind.Function,
                    "effector": types.CompletionItemKind.Function, "controller": types.CompletionItemKind.Class,
                    "objective": types.CompletionItemKind.Event, "resource": types.CompletionItemKind.Variable,
                    "constant": types.CompletionItemKind.Constant, "class": types.CompletionItemKind.Interface,
                    "keyword": types.CompletionItemKind.Keyword}
_SYMBOL_KIND = {"def": types.SymbolKind.Function, "const": types.SymbolKind.Constant,
                "contact": types.SymbolKind.Variable, "class": types.SymbolKind.Interface,
                "objective": types.SymbolKind.Event, "run": types.SymbolKind.Method,
                "scene": types.SymbolKind.File}


def uri_to_path(uri: str) -> str:
    """The file path of a ``file:`` URI (other schemes keep the URI as the name)."""
    parsed = urlparse(uri)
    return unquote(parsed.path) if parsed.scheme == "file" else uri


def path_to_uri(path: str) -> str:
    return "file://" + path if path.startswith("/") else path


def lsp_range(line: int, column: int, end_line: int, end_column: int) -> types.Range:
    """A checker span (1-based, end exclusive) as an LSP range (0-based)."""
    start = types.Position(line=max(line - 1, 0), character=max(column - 1, 0))
    end = types.Position(line=max(end_line - 1, 0), character=max(end_column - 1, 0))
    if (end.line, end.character) < (start.line, start.character):
        end = start
    return types.Range(start=start, end=end)


def to_lsp_diagnostic(d, uri: str, elsewhere=()) -> types.Diagnostic:
    """One of the checker's diagnostics, with its code, range, help and labels, and the
    diagnostics in other files that belong to it (``Analysis.document_diagnostics``) as
    related information."""
    s = d.span
    message = d.message + (f"\nhelp: {d.hint}" if getattr(d, "hint", None) else "")
    related = [types.DiagnosticRelatedInformation(
        location=types.Location(uri=path_to_uri(e.span.file),
                                range=lsp_range(e.span.line, e.span.column, e.span.end_line, e.span.end_column)),
        message=f"{e.severity}[{e.code}]: {e.message}") for e in elsewhere]
    for label in getattr(d, "labels", ()) or ():
        ls = label.span
        related.append(types.DiagnosticRelatedInformation(
            location=types.Location(uri=uri if ls.file == s.file else path_to_uri(ls.file),
                                    range=lsp_range(ls.line, ls.column, ls.end_line, ls.end_column)),
            message=label.message))
    return types.Diagnostic(range=lsp_range(s.line, s.column, s.end_line, s.end_column), message=message,
                            severity=_SEVERITY.get(d.severity, types.DiagnosticSeverity.Error),
                            code=d.code, source="cbl", related_information=related or None)


def to_lsp_location(loc: Location, uri: str, path: str) -> types.Location:
    target = uri if loc.path == path else path_to_uri(loc.path)
    return types.Location(uri=target, range=lsp_range(loc.line, loc.column, loc.end_line, loc.end_column))


class CblLanguageServer(LanguageServer):
    """The server: per document, the last analysis and the last one that parsed."""

    def __init__(self):
        super().__init__("cbl", __version__)
        self.latest: dict[str, Analysis] = {}
        self.parsed: dict[str, Analysis] = {}
        self.pending: dict[str, asyncio.Task] = {}
        self.checkers: dict[str, IncrementalChecker] = {}

    def analyse(self, uri: str) -> Analysis:
        doc = self.workspace.get_text_document(uri)
        previous = self.latest.get(uri)
        if previous is not None and previous.text == doc.source:
            return previous
        path = uri_to_path(uri)
        checker = self.checkers.setdefault(uri, IncrementalChecker(path))
        analysis = Analysis(doc.source, path, checker)
        # The checkers keep every statement's trees; moving what is alive now out of the
        # collector's view keeps a full collection (half a second on a 2,000-line file) from
        # landing in the middle of a re-check.
        gc.freeze()
        self.latest[uri] = analysis
        if analysis.result.module is not None:
            self.parsed[uri] = analysis
        return analysis

    def knowledge(self, uri: str) -> Analysis | None:
        """The analysis to answer questions from: the latest that parsed."""
        self.analyse(uri)
        return self.parsed.get(uri) or self.latest.get(uri)

    def publish(self, uri: str) -> None:
        analysis = self.analyse(uri)
        self.text_document_publish_diagnostics(types.PublishDiagnosticsParams(
            uri=uri, diagnostics=[to_lsp_diagnostic(d, uri, rel) for d, rel in analysis.document_diagnostics()]))

    def schedule(self, uri: str) -> None:
        """Re-check ``uri`` once the user has paused for ``DEBOUNCE_S``."""
        task = self.pending.pop(uri, None)
        if task is not None:
            task.cancel()

        async def later():
            await asyncio.sleep(DEBOUNCE_S)
            guarded(self, lambda: self.publish(uri))()

        self.pending[uri] = asyncio.get_event_loop().create_task(later())


def guarded(server: LanguageServer, fn, default=None):
    """``fn`` with any exception turned into a log message and ``default``."""

    @functools.wraps(fn)
    def call(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except Exception:  # an internal error must never take the server down
            server.window_log_message(types.LogMessageParams(
                type=types.MessageType.Error, message="cbl internal error:\n" + traceback.format_exc()))
            return default

    return call


server = CblLanguageServer()


@server.feature(types.TEXT_DOCUMENT_DID_OPEN)
def did_open(ls: CblLanguageServer, params: types.DidOpenTextDocumentParams):
    guarded(ls, ls.publish)(params.text_document.uri)


@server.feature(types.TEXT_DOCUMENT_DID_CHANGE)
def did_change(ls: CblLanguageServer, params: types.DidChangeTextDocumentParams):
    ls.schedule(params.text_document.uri)


@server.feature(types.TEXT_DOCUMENT_DID_SAVE)
def did_save(ls: CblLanguageServer, params: types.DidSaveTextDocumentParams):
    guarded(ls, ls.publish)(params.text_document.uri)


@server.feature(types.TEXT_DOCUMENT_DID_CLOSE)
def did_close(ls: CblLanguageServer, params: types.DidCloseTextDocumentParams):
    uri = params.text_document.uri
    for table in (ls.latest, ls.parsed, ls.checkers):
        table.pop(uri, None)
    ls.text_document_publish_diagnostics(types.PublishDiagnosticsParams(uri=uri, diagnostics=[]))


@server.feature(types.TEXT_DOCUMENT_HOVER)
def hover(ls: CblLanguageServer, params: types.HoverParams):
    def answer():
        a = ls.knowledge(params.text_document.uri)
        text = a.hover(params.position.line, params.position.character) if a else None
        if not text:
            return None
        return types.Hover(contents=types.MarkupContent(kind=types.MarkupKind.Markdown, value=text))

    return guarded(ls, answer)()


@server.feature(types.TEXT_DOCUMENT_DEFINITION)
def definition(ls: CblLanguageServer, params: types.DefinitionParams):
    def answer():
        uri = params.text_document.uri
        a = ls.knowledge(uri)
        loc = a.definition(params.position.line, params.position.character) if a else None
        return to_lsp_location(loc, uri, a.path) if loc else None

    return guarded(ls, answer)()


@server.feature(types.TEXT_DOCUMENT_REFERENCES)
def references(ls: CblLanguageServer, params: types.ReferenceParams):
    def answer():
        uri = params.text_document.uri
        a = ls.knowledge(uri)
        if a is None:
            return []
        locs = a.references(params.position.line, params.position.character,
                            params.context.include_declaration)
        return [to_lsp_location(loc, uri, a.path) for loc in locs]

    return guarded(ls, answer, [])()


@server.feature(types.TEXT_DOCUMENT_COMPLETION,
                types.CompletionOptions(trigger_characters=["_", "(", ",", " "]))
def completion(ls: CblLanguageServer, params: types.CompletionParams):
    def answer():
        uri = params.text_document.uri
        a = ls.knowledge(uri)
        if a is None:
            return types.CompletionList(is_incomplete=False, items=[])
        # complete against the text as typed now, with the scope of the last version that parsed
        doc = ls.workspace.get_text_document(uri)
        current = a if a.text == doc.source else a.with_text(doc.source)
        items = current.completions(params.position.line, params.position.character)
        return types.CompletionList(is_incomplete=False, items=[
            types.CompletionItem(label=c.label, kind=_COMPLETION_KIND.get(c.kind), detail=c.detail or c.kind)
            for c in items])

    return guarded(ls, answer, types.CompletionList(is_incomplete=False, items=[]))()


@server.feature(types.TEXT_DOCUMENT_FORMATTING)
def formatting(ls: CblLanguageServer, params: types.DocumentFormattingParams):
    def answer():
        doc = ls.workspace.get_text_document(params.text_document.uri)
        try:
            new = fmt_module(parse(doc.source, uri_to_path(params.text_document.uri)))
        except ParseFailed:
            return []  # a file that does not parse is left as it is; its diagnostics say why
        if new == doc.source:
            return []
        lines = doc.source.split("\n")
        end = types.Position(line=len(lines), character=0)
        return [types.TextEdit(range=types.Range(start=types.Position(line=0, character=0), end=end),
                               new_text=new)]

    return guarded(ls, answer, [])()


@server.feature(types.TEXT_DOCUMENT_DOCUMENT_SYMBOL)
def document_symbols(ls: CblLanguageServer, params: types.DocumentSymbolParams):
    def answer():
        a = ls.knowledge(params.text_document.uri)
        if a is None:
            return []
        out = []
        for s in a.symbols():
            rng = lsp_range(s.location.line, s.location.column, s.location.end_line, s.location.end_column)
            out.append(types.DocumentSymbol(name=s.name, kind=_SYMBOL_KIND.get(s.kind, types.SymbolKind.Object),
                                            range=rng, selection_range=rng, detail=s.kind))
        return out

    return guarded(ls, answer, [])()


def main() -> int:
    """Serve LSP over stdio until the client disconnects."""
    logging.basicConfig(level=logging.WARNING)
    server.start_io()
    return 0
