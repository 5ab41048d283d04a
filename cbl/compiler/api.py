"""The Python API of the front end: what ``cbl check`` and ``cbl fmt`` call, and what the
runtime compiles from."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from cbl.compiler import ast, refs, used_files
from cbl.compiler.check import CheckResult, Ctx, non_finite_numbers
from cbl.compiler.diagnostics import Diagnostic, error, sort_key
from cbl.compiler.expand import expand
from cbl.compiler.format import ASCII, fmt, tokens
from cbl.compiler.names import did_you_mean
from cbl.compiler.parse import ParseFailed, parse_expr, parse_recovering
from cbl.compiler.passes import check_module
from cbl.compiler.vocab_files import available
from cbl.compiler.vocabulary import load_scope
from cbl.errors import CompileError

DEFAULT_USES = ("dexter",)


def check_source(text: str, path: str = "<input>") -> CheckResult:
    """Parse and check one file's text. Never raises on bad input: see ``diagnostics``.

    A failure inside the front end itself becomes an ``internal`` diagnostic (a bug in cbl,
    which the fuzzer counts) instead of an exception.
    """
    try:
        return _check_source(text, path)
    except Exception as exc:  # noqa: BLE001 - the documented contract is "never raises"
        return CheckResult(None, None, [_internal(exc, path)])


def _internal(exc: Exception, path: str) -> Diagnostic:
    if isinstance(exc, RecursionError):
        return error("too-deep", "the program nests too deeply for the checker", ast.Span(path, 1, 1, 1, 2),
                     "name the inner parts of deep expressions with 'const' and 'def'")
    return error("internal", f"the checker failed: {type(exc).__name__}: {exc} (a bug in cbl)",
                 ast.Span(path, 1, 1, 1, 2), "please report it with the input that caused it")


def _check_source(text: str, path: str, using: tuple[str, ...] = ()) -> CheckResult:
    text = text.removeprefix("\ufeff")
    module, syntax, broken = parse_recovering(text, path)
    result = _check_module(module, path, using)
    if not syntax:
        return result
    # The statements that parsed are checked too; names their broken neighbours declare are
    # not reported again as unknown.
    quoted = tuple(f"'{n}'" for n in broken)
    kept = [d for d in result.diagnostics if not (d.code == "unknown-name" and any(q in d.message for q in quoted))]
    return CheckResult(None, result.scope, sorted(syntax + kept, key=sort_key), sources=result.sources)


def check_parsed(module: ast.Module) -> CheckResult:
    """Check a parsed module (its ``use`` lines name the vocabularies and files in scope)."""
    return _check_module(module, module.path)


def _check_module(module: ast.Module, path: str, using: tuple[str, ...] = ()) -> CheckResult:
    vocab, diags, used = module_vocabulary(module, using + (path,))
    result = check_module(module, vocab, {path}, diags)
    if used:
        # the used files' objectives first, in their order: the program's state bits (eq. 3.39)
        result.objectives = {n: t for u in used for n, t in u.result.objectives.items()} | result.objectives
        result.classes = {n: c for u in used for n, c in u.result.classes.items()} | result.classes
        for u in used:
            result.sources[u.path] = u.text
            result.sources.update(u.result.sources)
    if using:  # this module is a used file
        result.diagnostics = sorted(result.diagnostics + used_files.program_only(module), key=sort_key)
    return result


def module_vocabulary(module: ast.Module, using: tuple[str, ...] = ()):
    """The scope a module's ``use`` lines bring in, a diagnostic for each unknown vocabulary or
    unusable file, and the used files (:mod:`cbl.compiler.used_files`); ``using`` is the chain
    of files that led here (for the cycle check)."""
    diags: list[Diagnostic] = []
    uses = []
    vocabularies = available()
    for st in module.statements:
        if isinstance(st, ast.Use):
            if st.name in vocabularies:
                uses.append(st.name)
            else:
                diags.append(error("unknown-name", f"unknown vocabulary '{st.name}'", st.span,
                                   did_you_mean(st.name, vocabularies) or f"available: {', '.join(vocabularies)}"))
    scope = load_scope(tuple(uses))
    files = [st for st in module.statements if isinstance(st, ast.UseFile)]
    used: list[used_files.Used] = []
    if not files:
        return scope, diags, used
    scope = scope.child()
    chain = {used_files.key(p) for p in using}
    seen: dict[str, ast.UseFile] = {}
    for st in files:
        file = used_files.resolve(st, module.path)
        path = str(file)
        first = seen.setdefault(used_files.key(file), st)
        if first is not st:
            diags.append(used_files.used_again(st, first))
            continue
        text, bad = used_files.read(st, file, module.path, decode_source)
        if bad is not None:
            diags.append(bad)
            continue
        if used_files.key(file) in chain:
            diags.append(used_files.cycle_error(st, list(using), path))
            continue
        result = _check_source(text, path, using)
        errors = [d for d in result.diagnostics if d.is_error]
        if errors:
            diags.append(used_files.failed(st, path, len(errors)))
            diags.extend(errors)
            # nothing of it joins the scope; its text is kept to show its errors
            used.append(used_files.Used(path, CheckResult(None, None, [], sources=result.sources), text))
            continue
        diags.extend(used_files.merge(scope, result.scope, st))
        used.append(used_files.Used(path, result, text))
    return scope, diags, used


def decode_source(data: bytes, path: str) -> tuple[str | None, Diagnostic | None]:
    """A file's bytes as text: UTF-8, a leading byte-order mark dropped, line ends kept as
    written (CRLF stays CRLF: the lexer treats '\\r' as space, so columns are unchanged). A file
    that is not UTF-8 gives an ``encoding`` diagnostic at the first bad byte instead."""
    try:
        return data.decode("utf-8-sig"), None
    except UnicodeDecodeError as exc:
        line = data[:exc.start].count(b"\n") + 1
        col = exc.start - (data.rfind(b"\n", 0, exc.start) + 1) + 1
        span = ast.Span(str(path), line, col, line, col + 1)
        return None, error("encoding", f"the file is not UTF-8 text (byte 0x{data[exc.start]:02x})", span,
                           "save the file as UTF-8")


def check_file(path: str | Path) -> CheckResult:
    """Check a file on disk. Raises OSError if it cannot be read; a non-UTF-8 file is reported."""
    text, bad = decode_source(Path(path).read_bytes(), str(path))
    if bad is not None:
        return CheckResult(None, None, [bad])
    return check_source(text, str(path))


@dataclass
class ExprResult:
    """One checked controller expression (``cbl check --expr``)."""

    text: str
    expr: object | None
    expanded: object | None
    typed: object | None
    diagnostics: list[Diagnostic] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not any(d.is_error for d in self.diagnostics)


def check_expr(text: str, uses: tuple[str, ...] = DEFAULT_USES, path: str = "<expr>",
               scope=None) -> ExprResult:
    """Check one controller or objective with the prelude and ``uses`` in scope (or in
    ``scope``, e.g. a checked file's, with its own definitions). Never raises on bad input."""
    try:
        return _check_expr(text, uses, path, scope)
    except Exception as exc:  # noqa: BLE001
        return ExprResult(text, None, None, None, [_internal(exc, path)])


def _check_expr(text: str, uses: tuple[str, ...], path: str, scope=None) -> ExprResult:
    try:
        expr = parse_expr(text, path)
    except ParseFailed as exc:
        return ExprResult(text, None, None, None, sorted(exc.diagnostics, key=sort_key))
    scope = scope if scope is not None else load_scope(tuple(uses))
    diags: list[Diagnostic] = []
    ctx = Ctx(scope, diags, {path})
    diags.extend(non_finite_numbers(expr))
    ctx.numbers_checked = True
    for name, decl in scope.consts.items():
        t = refs.infer(decl.value, ctx)
        if t is not None and t.value is not None:
            ctx.constants[name] = (t.value, t.type)
    expanded = expand(expr, scope, diags, check_arguments=True)
    typed = ctx.controller(expanded) if expanded is not None else None
    return ExprResult(text, expr, expanded, typed, sorted(diags, key=sort_key))


def canonical(text: str, style: str = ASCII) -> str:
    """The canonical form of one controller expression. Raises ParseFailed on a syntax error."""
    return fmt(parse_expr(text), style)


def expanded_tokens(text: str, uses: tuple[str, ...] = DEFAULT_USES) -> list[str]:
    """The token sequence over Xi of a controller's canonical, fully expanded form."""
    r = check_expr(text, uses)
    if r.expanded is None:
        raise ValueError(f"cannot expand {text!r}: {r.diagnostics[0].message if r.diagnostics else ''}")
    return tokens(r.expanded)


def classes_of(controller: str, classes) -> list[str]:
    """Names of the classes a well-typed controller belongs to.

    ``classes`` is a ``CheckResult`` (the controller is checked in that file's scope, so the
    file's own definitions are visible) or its ``classes`` dict (checked with ``use dexter``).

    Raises:
        CompileError: the controller does not type-check; an ill-typed controller is in no
            class (patterns classify well-typed controllers, eq. 6.15).
    """
    if isinstance(classes, CheckResult):
        r = check_expr(controller, scope=classes.scope)
        classes = classes.classes
    else:
        r = check_expr(controller)
    if not r.ok or r.typed is None:
        raise CompileError([d for d in r.diagnostics if d.is_error] or r.diagnostics)
    toks = tokens(r.expanded)
    return [n for n, p in classes.items() if p.match_tokens(toks)]
