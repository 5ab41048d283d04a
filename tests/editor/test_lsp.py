"""The language server driven over stdio by a real LSP client (pytest-lsp): diagnostics as
``cbl check`` gives them, hover, definition, references, completion, formatting, symbols."""

from __future__ import annotations

import asyncio
import sys
from pathlib import Path

import pytest
import pytest_lsp
from lsprotocol import types
from pytest_lsp import ClientServerConfig, LanguageClient

ROOT = Path(__file__).resolve().parents[2]
PROGRAM = ROOT / "programs" / "sliding_grasp.cbl"
SCHEMA = ROOT / "schemas" / "localize_reach_grasp.cbl"

# One server for the module's tests, as one editor session serves many requests: starting one
# (importing the checker and the protocol's types) cost 1-2 s a test. Each test opens its own
# documents; a test that took the server down fails the tests after it as well.
pytestmark = pytest.mark.asyncio(loop_scope="module")


@pytest_lsp.fixture(scope="module", config=ClientServerConfig(server_command=[sys.executable, "-m", "cbl", "lsp"]))
async def client(lsp_client: LanguageClient):
    await lsp_client.initialize_session(types.InitializeParams(
        capabilities=pytest_lsp.client_capabilities("visual-studio-code"), root_uri=ROOT.as_uri()))
    yield
    await lsp_client.shutdown_session()


def _open(client: LanguageClient, path: Path, text: str | None = None, version: int = 1) -> str:
    uri = path.as_uri()
    client.text_document_did_open(types.DidOpenTextDocumentParams(text_document=types.TextDocumentItem(
        uri=uri, language_id="cbl", version=version, text=path.read_text() if text is None else text)))
    return uri


async def _diagnostics(client: LanguageClient, uri: str, timeout: float = 20.0):
    """Wait for the next diagnostics of ``uri``."""
    client.diagnostics.pop(uri, None)
    end = asyncio.get_event_loop().time() + timeout
    while uri not in client.diagnostics:
        if asyncio.get_event_loop().time() > end:
            raise AssertionError(f"no diagnostics for {uri} within {timeout} s")
        await asyncio.sleep(0.05)
    return client.diagnostics[uri]


def _pos(text: str, needle: str, offset: int = 0) -> types.Position:
    i = text.index(needle) + offset
    line = text.count("\n", 0, i)
    return types.Position(line=line, character=i - (text.rfind("\n", 0, i) + 1))


BROKEN = "use dexter\nrun phi_p|tau_p(r1)^sigma_f(r1)([0.5, 0.2, 0.1])\n"


async def test_error_is_published_at_its_range_and_clears_when_fixed(client: LanguageClient, tmp_path):
    """A sensor mismatch is reported with cbl check's code and range, and a fix clears it."""
    path = tmp_path / "broken.cbl"
    path.write_text(BROKEN)
    uri = path.as_uri()
    client.diagnostics.pop(uri, None)
    _open(client, path)
    diags = await _diagnostics(client, uri)
    assert [d.code for d in diags] == ["sensor-mismatch"]
    d = diags[0]
    assert d.severity == types.DiagnosticSeverity.Error
    sensor = _pos(BROKEN, "sigma_f")
    assert d.range.start.line == 1 and d.range.start.character <= sensor.character < d.range.end.character
    fixed = BROKEN.replace("sigma_f", "sigma_p")
    client.diagnostics.pop(uri, None)
    client.text_document_did_change(types.DidChangeTextDocumentParams(
        text_document=types.VersionedTextDocumentIdentifier(uri=uri, version=2),
        content_changes=[types.TextDocumentContentChangeWholeDocument(text=fixed)]))
    assert list(await _diagnostics(client, uri)) == []


async def test_hover_definition_and_completion_on_a_shipped_program(client: LanguageClient):
    """On the sliding-grasp program: hover shows a sensor's type and a definition's expansion,
    definition jumps into the vocabulary, completion offers potentials and objectives."""
    text = PROGRAM.read_text()
    uri = _open(client, PROGRAM)
    assert list(await _diagnostics(client, uri)) == []

    h = await client.text_document_hover_async(types.HoverParams(
        text_document=types.TextDocumentIdentifier(uri=uri), position=_pos(text, "sigma_p(r1)", 3)))
    assert "Position[1]" in h.contents.value and "eq. 3.10" in h.contents.value

    h = await client.text_document_hover_async(types.HoverParams(
        text_document=types.TextDocumentIdentifier(uri=uri), position=_pos(text, "run pi_sgx", 6)))
    assert "expands to" in h.contents.value and "phi_fr" in h.contents.value

    loc = await client.text_document_definition_async(types.DefinitionParams(
        text_document=types.TextDocumentIdentifier(uri=uri), position=_pos(text, "run pi_sgx", 6)))
    assert loc.uri.endswith("cbl/vocab/prelude.cbl")
    prelude = (ROOT / "cbl" / "vocab" / "prelude.cbl").read_text().split("\n")
    assert prelude[loc.range.start.line].startswith("def pi_sgx")

    edited = text + "run phi_"
    client.text_document_did_change(types.DidChangeTextDocumentParams(
        text_document=types.VersionedTextDocumentIdentifier(uri=uri, version=2),
        content_changes=[types.TextDocumentContentChangeWholeDocument(text=edited)]))
    end = types.Position(line=edited.count("\n"), character=len("run phi_"))
    items = await client.text_document_completion_async(types.CompletionParams(
        text_document=types.TextDocumentIdentifier(uri=uri), position=end))
    labels = {i.label for i in items.items}
    assert {"phi_p", "phi_f", "phi_fr", "phi_mr"} <= labels and all(lbl.startswith("phi_") for lbl in labels)

    edited = text + "run pi_sgx|(r1, r23) until "
    client.text_document_did_change(types.DidChangeTextDocumentParams(
        text_document=types.VersionedTextDocumentIdentifier(uri=uri, version=3),
        content_changes=[types.TextDocumentContentChangeWholeDocument(text=edited)]))
    end = types.Position(line=edited.count("\n"), character=len("run pi_sgx|(r1, r23) until "))
    items = await client.text_document_completion_async(types.CompletionParams(
        text_document=types.TextDocumentIdentifier(uri=uri), position=end))
    labels = {i.label for i in items.items}
    assert {"grasped", "opposed", "converged"} <= labels and "phi_p" not in labels


async def test_references_symbols_and_formatting(client: LanguageClient):
    """References find every use of an objective; the outline lists the declarations; formatting
    a canonical file changes nothing."""
    text = PROGRAM.read_text()
    uri = _open(client, PROGRAM)
    await _diagnostics(client, uri)
    refs = await client.text_document_references_async(types.ReferenceParams(
        text_document=types.TextDocumentIdentifier(uri=uri), position=_pos(text, "objective grasped", 11),
        context=types.ReferenceContext(include_declaration=True)))
    assert len(refs) == text.count("grasped") - sum(line.count("grasped") for line in text.split("\n")
                                                    if line.lstrip().startswith("#"))
    symbols = await client.text_document_document_symbol_async(types.DocumentSymbolParams(
        text_document=types.TextDocumentIdentifier(uri=uri)))
    names = [s.name for s in symbols]
    assert "grasped" in names and "open_hand" in names and any(n.startswith("run pi_sgx") for n in names)
    edits = await client.text_document_formatting_async(types.DocumentFormattingParams(
        text_document=types.TextDocumentIdentifier(uri=uri),
        options=types.FormattingOptions(tab_size=4, insert_spaces=True)))
    assert not edits


async def test_class_hover_says_whether_a_step_is_in_it(client: LanguageClient):
    """On the schema file a class name hovers with its pattern."""
    text = SCHEMA.read_text()
    uri = _open(client, SCHEMA)
    await _diagnostics(client, uri)
    i = text.index("class ") + len("class ")
    name = text[i:text.index(" ", i)]
    h = await client.text_document_hover_async(types.HoverParams(
        text_document=types.TextDocumentIdentifier(uri=uri), position=_pos(text, "class " + name, 7)))
    assert f"class **{name}**" in h.contents.value


async def test_step_hover_names_the_classes_it_belongs_to(client: LanguageClient, tmp_path):
    """Hovering a run step says which of the file's classes its controller is in."""
    path = tmp_path / "classes.cbl"
    text = ("use dexter\nclass reach = phi_p|tau_p(A*)^sigma_p(A*)(_)\nclass hold = Xi* pi_gf|A* Xi*\n"
            "run phi_p|tau_p(r1)^sigma_p(r1)([0.4, 0.1, 0.2]) timeout 2\n")
    path.write_text(text)
    uri = _open(client, path)
    await _diagnostics(client, uri)
    h = await client.text_document_hover_async(types.HoverParams(
        text_document=types.TextDocumentIdentifier(uri=uri), position=_pos(text, "run ", 1)))
    assert "in class **reach**" in h.contents.value and "hold" not in h.contents.value


async def test_schema_hover_and_definition(client: LanguageClient):
    """A schema's name hovers with its classes in bit order and policy, and is its own definition."""
    text = SCHEMA.read_text()
    uri = _open(client, SCHEMA)
    await _diagnostics(client, uri)
    where = _pos(text, "schema S_lrg", len("schema "))
    h = await client.text_document_hover_async(types.HoverParams(
        text_document=types.TextDocumentIdentifier(uri=uri), position=where))
    assert "schema **S_lrg**" in h.contents.value
    assert "classes track, reach, grasp" in h.contents.value and "000 -> track" in h.contents.value
    d = await client.text_document_definition_async(types.DefinitionParams(
        text_document=types.TextDocumentIdentifier(uri=uri), position=where))
    d = d[0] if isinstance(d, list) else d
    assert d.uri == uri and d.range.start == where


async def test_garbage_never_takes_the_server_down(client: LanguageClient, tmp_path):
    """Bytes that are not cbl give diagnostics, hover at odd places answers, and the server still
    checks a good file afterwards."""
    path = tmp_path / "garbage.cbl"
    garbage = "run ((((( <| <| ^^^ \x00 ◁◁ phi_|tau_( \n" * 20
    uri = _open(client, path, garbage)
    diags = await _diagnostics(client, uri)
    assert diags and all(d.severity == types.DiagnosticSeverity.Error for d in diags)
    for line, ch in ((0, 0), (3, 5), (19, 30), (200, 200)):
        await client.text_document_hover_async(types.HoverParams(
            text_document=types.TextDocumentIdentifier(uri=uri), position=types.Position(line=line, character=ch)))
        await client.text_document_completion_async(types.CompletionParams(
            text_document=types.TextDocumentIdentifier(uri=uri), position=types.Position(line=line, character=ch)))
    good = _open(client, PROGRAM)
    assert list(await _diagnostics(client, good)) == []


async def test_definition_and_hover_reach_into_a_used_file(client: LanguageClient):
    """On a bimanual program, a constant and an objective declared in the file it uses
    (use "bimanual_state.cbl") jump to that file and hover with their declaration."""
    path = ROOT / "programs" / "bimanual_hold.cbl"
    text = path.read_text()
    uri = _open(client, path)
    assert list(await _diagnostics(client, uri)) == []
    state = (ROOT / "programs" / "bimanual_state.cbl").read_text().split("\n")
    loc = await client.text_document_definition_async(types.DefinitionParams(
        text_document=types.TextDocumentIdentifier(uri=uri), position=_pos(text, "(x_down)", 1)))
    assert loc.uri.endswith("programs/bimanual_state.cbl")
    assert state[loc.range.start.line].startswith("const x_down")
    h = await client.text_document_hover_async(types.HoverParams(
        text_document=types.TextDocumentIdentifier(uri=uri), position=_pos(text, "until held", 7)))
    assert "phi_f^sigma_fi(left, right)" in h.contents.value


async def test_a_used_files_errors_are_shown_at_the_use_line_not_in_this_document(client: LanguageClient, tmp_path):
    """The used file's own error is related information of the error at the use line (with
    its file and line), not a diagnostic of this document at the used file's line."""
    (tmp_path / "state.cbl").write_text("use dexter\nconst x_bad = [0.5, 0.15]\n"
                                        "objective at_bad = phi_p^sigma_p(left)(x_bad)\n")
    path = tmp_path / "program.cbl"
    text = 'use dexter\nuse "state.cbl"\n'
    path.write_text(text)
    uri = _open(client, path)
    diags = list(await _diagnostics(client, uri))
    assert [(d.range.start.line, d.code) for d in diags] == [(1, "used-file")]
    (related,) = diags[0].related_information
    assert related.location.uri.endswith("state.cbl") and related.location.range.start.line == 2
    assert "reference-mismatch" in related.message
