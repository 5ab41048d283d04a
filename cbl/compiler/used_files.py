"""``use "file.cbl"``: the declarations of another program file.

A family of programs that share declarations (the eleven objectives of Table 5.6's state, which
every bimanual program reads as its bit vector) keeps them in one file that each program uses.

A used file holds declarations only: ``const``, ``contact``, ``set``, ``def``, ``class``,
``objective``, the vocabulary declarations and its own ``use`` lines. It runs no steps, names no
scene and declares no schema (each of those belongs to one program). It is checked on its own,
as ``cbl check`` checks it, in the prelude and the vocabularies it uses itself, so a used file
means the same in every file that uses it. Its names then join the using file's scope as if
declared there: the using file cannot declare one of them again, and two used files cannot
declare the same name. Its objectives come first in the using program's state bits, in the
order the used file declares them.

The path is relative to the folder of the file that names it (an absolute path as written); for
text with no file (``<stdin>``) relative to the current folder. The file is read as every file a
program names is (:func:`cbl.fileio.read_user_bytes`: a regular file of at most 1 MiB, UTF-8).
A file that uses itself, directly or through others, is an error at the ``use`` line that
closes the cycle.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from cbl.compiler import ast
from cbl.compiler.diagnostics import Diagnostic, Label, error, warning
from cbl.compiler.names import Scope
from cbl.fileio import FileReadError, read_user_bytes

# Statements a used file cannot hold: each belongs to the one program that runs.
_PROGRAM_ONLY = {ast.RunStep: "runs a step", ast.SceneDecl: "names a scene", ast.SchemaDecl: "declares a schema"}


@dataclass
class Used:
    """A used file, checked: its result (``cbl.compiler.check.CheckResult``) and its text."""

    path: str
    result: object
    text: str


def resolve(use: ast.UseFile, module_path: str) -> Path:
    """The file a ``use "..."`` line names: relative to the folder of the file it is in."""
    p = Path(use.path)
    if p.is_absolute() or module_path.startswith("<"):
        return p
    return Path(module_path).parent / p


def key(path: str | Path) -> str:
    """One name per file, however a path spells it (``<stdin>`` and other pseudo-files as they are)."""
    return str(path) if str(path).startswith("<") else str(Path(path).resolve())


def program_only(module: ast.Module) -> list[Diagnostic]:
    """An error at each statement a used file cannot hold."""
    return [error("used-file", f"a used file holds declarations only; this statement {what}", st.span,
                  "move it into the program that uses this file")
            for st in module.statements for kind, what in _PROGRAM_ONLY.items() if isinstance(st, kind)]


def merge(scope: Scope, used: Scope, use: ast.UseFile) -> list[Diagnostic]:
    """Add a used file's names to ``scope``; an error at the ``use`` line for each name that
    ``scope`` already has from another declaration (the same declaration reached twice, the
    prelude's through every file, is one name)."""
    diags = []
    for key, span in used.where.items():
        prev = scope.where.get(key)
        if prev is None:
            scope.where[key] = span
        elif prev != span:
            name = key.split(":", 1)[-1]
            diags.append(error("duplicate", f"'{name}' is declared in both {prev.file} and {span.file}", use.span,
                               "rename one of them, or declare it in one file only",
                               labels=(Label(prev, "declared here"), Label(span, "and here"))))
    for field in ("kinds", "spaces", "resources", "sets", "potentials", "defs", "consts", "classes",
                  "objectives"):
        mine, theirs = getattr(scope, field), getattr(used, field)
        for name, value in theirs.items():
            mine.setdefault(name, value)
    for field in ("sensors", "effectors"):
        mine, theirs = getattr(scope, field), getattr(used, field)
        for name, decls in theirs.items():
            have = mine.setdefault(name, [])
            have.extend(d for d in decls if not any(d is h for h in have))
    scope.used = tuple(dict.fromkeys(scope.used + used.used))
    return diags


def read(use: ast.UseFile, path: Path, module_path: str, decode) -> tuple[str | None, Diagnostic | None]:
    """The text of the used file at ``path`` (:func:`resolve`), or a located ``io`` /
    ``encoding`` error at the ``use`` line (``decode`` is the front end's bytes-to-text rule)."""
    try:
        data = read_user_bytes(path)
    except FileReadError as exc:
        return None, error("io", f"cannot use {use.path!r}: {exc.reason}", use.span,
                           f"the path is relative to the folder of {module_path}")
    text, bad = decode(data, str(path))
    if bad is not None:
        return None, error("encoding", f"cannot use {use.path!r}: {bad.message}", use.span,
                           bad.hint or "save the file as UTF-8")
    return text, None


def cycle_error(use: ast.UseFile, chain: list[str], again: str) -> Diagnostic:
    """``chain``: the files from the first use to ``again``, the file reached a second time."""
    chain = chain[[key(p) for p in chain].index(key(again)):] + [again]
    return error("used-file", f"{use.path!r} uses itself: {' -> '.join(chain)}", use.span,
                 "a used file cannot use, directly or through others, the file that uses it")


def failed(use: ast.UseFile, path: str, n: int) -> Diagnostic:
    return error("used-file", f"{use.path!r} has {n} error{'s' if n > 1 else ''}", use.span,
                 f"fix {path} (cbl check {path}); its errors are shown with this file's")


def used_again(use: ast.UseFile, first: ast.UseFile) -> Diagnostic:
    """A warning at a second ``use`` of one file: it adds nothing."""
    return warning("used-file", f"{use.path!r} is used already", use.span, "remove this line",
                   labels=(Label(first.span, "first used here"),))
