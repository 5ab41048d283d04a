"""Incremental checking for the editor: re-check a file after an edit, reusing the work of
the statements the edit did not touch. The result is the one :func:`cbl.compiler.api.check_source`
gives, diagnostic for diagnostic.

How:

1. **Split.** The text is cut into pieces at every line that begins with a statement keyword,
   the cut that syntax-error recovery uses (``recover.pieces``). Statement keywords are reserved
   words, so a piece boundary is a statement boundary: when every piece parses on its own, the
   file parses as their concatenation (the grammar is ``_statement*`` and LALR(1)).
2. **Parse once per piece text.** A piece's statements are kept with the positions where it was
   first seen and moved to where the piece now is; a piece that has not moved keeps its very
   objects. Many new pieces at once (the first check) are parsed in one run over the whole text.
3. **Check per statement.** The passes that look at one statement at a time
   (``STATEMENT_PASSES``) run on one-statement modules, and each statement's diagnostics are kept
   under a key made of its text and the texts of the file's declarations it uses, transitively
   (a ``def``, ``const`` or ``objective`` it names, and every resource declaration of the file).
   Editing a declaration changes the key of every statement that uses it. Diagnostics reused for a
   statement that moved are moved with it; the typed steps and objectives are reused only for a
   statement and declarations that have not moved, since their trees point into both. Constants
   are evaluated again only where their key changed. The class pass (overlaps, eq. 6.15) is
   reused while the classes, every definition and what those use are unchanged; the schema
   pass, cheap, runs every time.
4. **Fall back.** Some passes change behaviour once the file has an error (definition bodies
   and class overlaps are checked only in an error-free file). So a reused result is trusted
   only when it has no error; otherwise the whole file is checked again with the passes over the
   whole module, exactly as ``check_module`` runs them. A piece that does not parse, an empty
   class pattern or an expression nested too deeply sends the text to ``check_source`` itself.
"""

from __future__ import annotations

import bisect
import dataclasses
import re
from dataclasses import dataclass

from cbl.compiler import ast
from cbl.compiler.api import check_source, module_vocabulary
from cbl.compiler.check import (CheckResult, Ctx, check_constants, check_definitions, check_numbers,
                                check_objectives, check_steps)
from cbl.compiler.definitions import check_definition_bodies
from cbl.compiler.diagnostics import Diagnostic, Label, sort_key
from cbl.compiler.names import declare
from cbl.compiler.parse import parse_recovering
from cbl.compiler.passes import PASSES, check_classes
from cbl.compiler.recover import pieces

STATEMENT_PASSES = (check_numbers, check_definitions, check_definition_bodies, check_objectives, check_steps)
# Passes whose results hold typed trees (steps, objectives): reused only where nothing moved.
_POSITIONAL = (check_objectives, check_steps)
_SPARE = 500  # piece texts kept beyond the document's own, for undo and retyping
_BATCH = 20  # more new pieces than this: parse the whole text in one run
# Statements whose results are reused; the others are cheap and always checked again (a scene
# sets the result's scene, a resource declaration is everyone's dependency).
_REUSED = (ast.ConstDecl, ast.DefDecl, ast.ObjectiveDecl, ast.RunStep)
# Statements whose check depends on the statement alone and the declarations it names.
_LOCAL = (ast.ConstDecl, ast.DefDecl, ast.ObjectiveDecl, ast.RunStep, ast.Use, ast.SceneDecl, ast.ClassDecl,
          ast.SchemaDecl)


@dataclass(frozen=True)
class _Piece:
    """Statements parsed from one piece of text, with their positions for ``origin``."""

    text: str  # the piece's text; one object per distinct text, so keys compare by identity
    statements: tuple
    names: tuple  # every identifier the piece's statements mention
    declares: tuple  # the names its statements declare
    origin: tuple  # (line offset, character offset) the statements' positions are for
    shared: bool  # it declares something every statement depends on (a resource, a set)
    has_class: bool
    has_def_or_class: bool


@dataclass
class _Saved:
    """One statement's results, as last computed."""

    span: ast.Span  # where the statement was
    diags: dict  # pass -> tuple of diagnostics
    relocatable: bool  # every span of its diagnostics lies inside the statement
    objective: tuple | None = None  # (name, typed or None when it failed)
    step: object | None = None
    noisy: tuple = ()  # the passes that gave it diagnostics
    constant: tuple | None = None  # (name, (value, type) or None when it failed)


class IncrementalChecker:
    r"""Checks successive versions of one document, reusing unchanged statements' work.

    ``check(text)`` returns what ``check_source(text, path)`` returns (``stats`` says how much
    was reused, for the benchmark and the tests).

    Example:
        >>> checker = IncrementalChecker()
        >>> checker.check("use dexter\nconst a = 1\nconst b = [a, 2, 3]\n").ok
        True
        >>> r = checker.check("use dexter\nconst a = 1\nconst b = [a, 2, 4]\n")
        >>> r.ok, checker.stats["reused"], r.constants["b"][0]
        (True, 1, (1.0, 2.0, 4.0))
    """

    def __init__(self, path: str = "<input>"):
        self.path = path
        self._pieces: dict[str, _Piece | None] = {}  # piece text -> parsed (None: does not parse)
        self._placed: dict[tuple[str, int, int], tuple] = {}  # (text, line, offset) -> statements
        self._by_text: dict[tuple, _Saved] = {}  # text key -> results (moved with the statement)
        self._by_place: dict[tuple, _Saved] = {}  # text key and places -> results
        self._closures: dict[str, tuple] = {}  # piece text -> (names met, dependency texts)
        self._class_key: tuple = ()
        self._classes: tuple | None = None  # (key, diagnostics, classes, class spans by name)
        self.stats: dict[str, int] = {}

    # ---- public ------------------------------------------------------------------------------
    def check(self, text: str) -> CheckResult:
        try:
            return self._check(text.removeprefix("\ufeff"))
        except Exception:  # noqa: BLE001 - the contract of check_source: never raises
            self.__init__(self.path)
            return check_source(text, self.path)

    # ---- parsing -----------------------------------------------------------------------------
    def _parse_piece(self, chunk: str, lines: int = 0, offset: int = 0, statements=None) -> _Piece | None:
        """The piece of text ``chunk`` (found at ``lines``/``offset``), parsed, or None if it does
        not parse on its own; ``statements`` are its statements when the caller parsed them."""
        piece = self._pieces.get(chunk, self)
        if piece is not self:
            return piece
        if statements is None:
            module, syntax, broken = parse_recovering(chunk, self.path)
            statements, lines, offset = (None if syntax or broken else module.statements), 0, 0
        piece = None
        if statements is not None:
            names: set[str] = set()
            for st in statements:
                _collect_names(st, names)
            declares = tuple(st.name for st in statements if isinstance(getattr(st, "name", None), str))
            piece = _Piece(chunk, statements, tuple(sorted(names)), declares, (lines, offset),
                           any(not isinstance(st, _LOCAL) for st in statements),
                           any(isinstance(st, ast.ClassDecl) for st in statements),
                           any(isinstance(st, (ast.ClassDecl, ast.DefDecl)) for st in statements))
        self._pieces[chunk] = piece
        return piece

    def _parse_all(self, text: str, parts) -> bool:
        """Parse the whole text at once (one parser run is faster than many) and keep each
        piece's statements; False if it does not parse."""
        module, syntax, broken = parse_recovering(text, self.path)
        if syntax or broken:
            return False
        sts = module.statements
        starts = [st.span.start for st in sts]
        for offset, lines, chunk in parts:
            lo = bisect.bisect_left(starts, offset)
            hi = bisect.bisect_left(starts, offset + len(chunk))
            self._parse_piece(chunk, lines, offset, sts[lo:hi])
        return True

    def _place(self, chunk: str, piece: _Piece, lines: int, offset: int) -> tuple:
        placed = self._placed.get((chunk, lines, offset))
        if placed is None:
            dl, do = lines - piece.origin[0], offset - piece.origin[1]
            placed = piece.statements if not dl and not do else tuple(_shift(st, dl, do) for st in piece.statements)
        return placed

    # ---- checking ----------------------------------------------------------------------------
    def _check(self, text: str) -> CheckResult:
        parts = pieces(text)
        placed_now: dict[tuple[str, int, int], tuple] = {}
        statements: list = []
        owner: list[tuple[str, int, int]] = []  # the piece of each statement
        missing = sum(chunk not in self._pieces for _, _, chunk in parts)
        if missing > _BATCH and not self._parse_all(text, parts):
            return check_source(text, self.path)
        for offset, lines, chunk in parts:
            piece = self._parse_piece(chunk)
            if piece is None:
                return check_source(text, self.path)
            chunk = piece.text
            placed = self._place(chunk, piece, lines, offset)
            placed_now[(chunk, lines, offset)] = placed
            statements.extend(placed)
            owner.extend([(chunk, lines, offset)] * len(placed))
        self._placed = placed_now
        if len(self._pieces) > 2 * len(parts) + _SPARE:  # forget the versions typed on the way
            now = {chunk for _, _, chunk in parts}
            self._pieces = {t: p for t, p in self._pieces.items() if t in now}
            self._closures = {t: c for t, c in self._closures.items() if t in now}
        if any(isinstance(st, ast.UseFile) for st in statements):
            return check_source(text, self.path)  # a used file can change under an unchanged text
        module = ast.Module(self.path, tuple(statements), text)
        keys = self._keys(module, owner)
        result = self._run(module, keys, reuse=bool(self._by_place))
        if self.stats["full"] == 0 and not result.ok:
            result = self._run(module, keys, reuse=False)
        return result

    def _keys(self, module: ast.Module, owner: list) -> list[tuple[tuple, tuple]]:
        """(text key, place key) of each statement: its own text and the texts of the pieces it
        depends on; the place key adds where each of them is."""
        places = list(dict.fromkeys(owner))
        declared: dict[str, tuple[str, ...]] = {}  # name -> texts of the pieces declaring it
        where: dict[str, list[tuple[int, int]]] = {}  # piece text -> its places
        everywhere: list[str] = []  # resource declarations etc.: every statement depends on them
        for place in places:
            text = place[0]
            piece = self._pieces[text]
            where.setdefault(text, []).append(place[1:])
            for name in piece.declares:
                declared[name] = declared.get(name, ()) + (text,)
            if piece.shared:
                everywhere.append(text)
        uses = tuple(st.name for st in module.statements if isinstance(st, ast.Use))
        common = tuple(sorted(set(everywhere)))
        out = []
        index_in_piece = 0
        for i, place in enumerate(owner):
            index_in_piece = index_in_piece + 1 if i and owner[i - 1] == place else 0
            deps = self._closure(place[0], declared)
            texts = tuple(sorted(deps.union(common))) if common else deps_sorted(deps)
            text_key = (place[0], index_in_piece, uses, texts)
            out.append((text_key, (text_key, place[1:], tuple(tuple(where[t]) for t in texts))))
        # Classes are checked against every definition (the overlap decision enumerates the
        # controllers they make, eq. 6.15) and the names their patterns and those bodies use.
        roots = [pl[0] for pl in places if self._pieces[pl[0]].has_def_or_class]
        deps = set(roots).union(common)
        for text in roots:
            deps |= self._closure(text, declared)
        ordered = tuple(t for t in roots if self._pieces[t].has_class)
        self._class_key = (uses, ordered, tuple(sorted(deps)))
        return out

    def _closure(self, text: str, declared: dict) -> frozenset:
        """The texts of the pieces ``text`` depends on through the names it mentions,
        transitively. Kept per text while the declarations of every name it met are the same."""
        hit = self._closures.get(text)
        if hit is not None and tuple(map(declared.get, hit[0])) == hit[1]:
            return hit[2]
        seen = {text}
        met: dict[str, tuple] = {}
        todo = [text]
        while todo:
            for name in self._pieces[todo.pop()].names:
                if name in met:
                    continue
                found = met[name] = declared.get(name)
                for q in found or ():
                    if q not in seen:
                        seen.add(q)
                        todo.append(q)
        seen.discard(text)
        deps = frozenset(seen)
        self._closures[text] = (tuple(met), tuple(met.values()), deps)
        return deps

    def _run(self, module: ast.Module, keys, reuse: bool) -> CheckResult:
        """check_module, with each statement pass run per statement where results are not kept."""
        path = self.path
        vocab, diags, _ = module_vocabulary(module)  # no used files here (_check)
        scope = vocab.child()
        declare(module, scope, diags)
        ctx = Ctx(scope, diags, {path})
        result = CheckResult(module, scope, diags)
        statements = module.statements
        n = len(statements)
        fresh: list[_Saved] = [None] * n  # type: ignore[list-item]
        todo: dict = {p: [] for p in STATEMENT_PASSES}  # statements each pass must check
        noisy: dict = {p: [] for p in STATEMENT_PASSES}  # reused statements with diagnostics
        reused = 0
        for i, st in enumerate(statements):
            saved = None
            if reuse and isinstance(st, _REUSED):
                text_key, place_key = keys[i]
                saved = self._by_place.get(place_key)
                if saved is not None and saved.span == st.span:
                    fresh[i] = saved
                    reused += 1
                    for p in saved.noisy:
                        noisy[p].append(i)
                    continue
                saved = self._by_text.get(text_key)
                saved = saved if saved is not None and saved.relocatable else None
            f = fresh[i] = _Saved(st.span, {}, True)
            if saved is not None:
                f.diags[check_constants] = tuple(_move(d, saved.span, st.span) for d in saved.diags[check_constants])
                f.constant = saved.constant
            for p in STATEMENT_PASSES:
                if saved is not None and p not in _POSITIONAL:
                    f.diags[p] = tuple(_move(d, saved.span, st.span) for d in saved.diags[p])
                    if f.diags[p]:
                        noisy[p].append(i)
                else:
                    todo[p].append(i)
        empty = ast.Module(path, (), module.source)
        classes_saved = None
        for p in PASSES:
            if p is check_classes:
                classes_saved = self._check_classes(module, ctx, result, reuse)
                continue
            if p is check_constants:
                if not self._check_constants(module, ctx, result, fresh, reuse):
                    fresh = None
                continue
            if p not in STATEMENT_PASSES:
                p(module, ctx, result)
                continue
            if not reuse:
                before = len(diags)
                p(module, ctx, result)
                if not self._attribute(diags[before:], statements, fresh, p):
                    fresh = None
                continue
            p(empty, ctx, result)  # whatever the pass does once per file (flags on ctx)
            check = set(todo[p])
            for i in sorted(check.union(noisy[p])) if noisy[p] else todo[p]:
                if i not in check:
                    diags.extend(fresh[i].diags[p])
                    continue
                st = statements[i]
                before = len(diags)
                steps = len(result.steps)
                p(ast.Module(path, (st,), module.source), ctx, result)
                f = fresh[i]
                f.diags[p] = got = tuple(diags[before:])
                if got:
                    f.relocatable &= all(_inside(d, st.span) for d in got)
                if p is check_objectives and isinstance(st, ast.ObjectiveDecl):
                    f.objective = (st.name, result.objectives.get(st.name))
                elif p is check_steps and len(result.steps) > steps:
                    f.step = result.steps[-1]
            if p is check_objectives:
                result.objectives = {f.objective[0]: f.objective[1] for f in fresh
                                     if f.objective is not None and f.objective[1] is not None}
                ctx.failed_objectives |= {f.objective[0] for f in fresh
                                          if f.objective is not None and f.objective[1] is None}
            elif p is check_steps:
                result.steps = [f.step for f in fresh if f.step is not None]
        if not reuse and fresh is not None:
            self._side_effects(result, statements, fresh)
        result.diagnostics = sorted(diags, key=sort_key)
        self.stats = {"statements": n, "reused": reused, "full": int(not reuse)}
        # Only an error-free check is kept: with an error, some passes skip work (see above),
        # so what they left would not hold once the error is fixed.
        if fresh is not None and result.ok:
            for f, st in zip(fresh, statements):
                if f.span is st.span:  # new or moved: the reused ones know theirs
                    f.noisy = tuple(p for p, ds in f.diags.items() if ds)
            self._save(keys, fresh)
            self._classes = classes_saved
        return result

    def _attribute(self, new: list[Diagnostic], statements, fresh, p, only=None) -> bool:
        """Give each diagnostic of a whole-module pass to the statement its span lies in (one
        of ``only``, the statements the pass looked at)."""
        starts = [st.span.start for st in statements]
        for i in range(len(statements)) if only is None else only:
            fresh[i].diags[p] = ()
        grouped: dict[int, list] = {}
        for d in new:
            i = bisect.bisect_right(starts, d.span.start) - 1
            if i < 0 or d.span.file != self.path or not _inside_span(d.span, statements[i].span) \
                    or p not in fresh[i].diags:
                return False
            grouped.setdefault(i, []).append(d)
        for i, ds in grouped.items():
            fresh[i].diags[p] = tuple(ds)
            fresh[i].relocatable &= all(_inside(d, statements[i].span) for d in ds)
        return True

    def _side_effects(self, result: CheckResult, statements, fresh) -> None:
        """Record each statement's typed objective or step (the passes put them in ``result``)."""
        steps = {id(s.source): s for s in result.steps}
        for st, f in zip(statements, fresh):
            if isinstance(st, ast.ObjectiveDecl) and result.scope.objectives.get(st.name) is st:
                f.objective = (st.name, result.objectives.get(st.name))
            elif isinstance(st, ast.RunStep):
                f.step = steps.get(id(st))

    def _save(self, keys, fresh) -> None:
        by_text, by_place = {}, {}
        for (text_key, place_key), f in zip(keys, fresh):
            by_place[place_key] = f
            if f.relocatable:
                by_text[text_key] = f
        self._by_text, self._by_place = by_text, by_place

    def _check_constants(self, module, ctx: Ctx, result: CheckResult, fresh, reuse: bool) -> bool:
        """The constants pass over the constants whose values are not kept (it evaluates the
        scope's constants, not the module's statements, so it is given a scope of those)."""
        scope = ctx.scope
        mine = {st.name: i for i, st in enumerate(module.statements)
                if isinstance(st, ast.ConstDecl) and scope.consts.get(st.name) is st}
        kept = {}
        if reuse:
            kept = {name: i for name, i in mine.items() if check_constants in fresh[i].diags}
            for name, i in kept.items():
                value = fresh[i].constant[1] if fresh[i].constant is not None else None
                if value is not None:
                    ctx.constants[name] = value
                ctx.diags.extend(fresh[i].diags[check_constants])
        before = len(ctx.diags)
        ctx.scope = dataclasses.replace(scope, consts={n: d for n, d in scope.consts.items() if n not in kept})
        try:
            check_constants(module, ctx, result)
        finally:
            ctx.scope = scope
        ctx.constants = {n: ctx.constants[n] for n in scope.consts if n in ctx.constants}
        result.constants = dict(ctx.constants)
        if fresh is None:
            return False
        new = [i for name, i in mine.items() if name not in kept]
        for i in new:
            fresh[i].constant = (module.statements[i].name, ctx.constants.get(module.statements[i].name))
        kept_at = set(kept.values())
        return self._attribute(ctx.diags[before:], module.statements, fresh, check_constants,
                               only=[i for i in range(len(module.statements)) if i not in kept_at])

    def _check_classes(self, module, ctx: Ctx, result: CheckResult, reuse: bool) -> tuple:
        """The class pass, or its last results when nothing it depends on has changed."""
        spans = {st.name: st.span for st in module.statements
                 if isinstance(st, ast.ClassDecl) and ctx.scope.classes.get(st.name) is st}
        saved = self._classes
        if reuse and saved is not None and saved[0] == self._class_key:
            moved = [_move_among(d, saved[3], spans) for d in saved[1]]
            if all(d is not None for d in moved):
                ctx.diags.extend(moved)
                result.classes = dict(saved[2])
                return (saved[0], tuple(moved), saved[2], spans)
        before = len(ctx.diags)
        check_classes(module, ctx, result)
        return (self._class_key, tuple(ctx.diags[before:]), dict(result.classes), spans)


def deps_sorted(deps: frozenset) -> tuple:
    return tuple(sorted(deps)) if len(deps) > 1 else tuple(deps)


# ---- positions ------------------------------------------------------------------------------


def _inside_span(s: ast.Span, outer: ast.Span) -> bool:
    return s.file == outer.file and outer.start <= s.start and s.end <= outer.end


def _inside(d: Diagnostic, outer: ast.Span) -> bool:
    return _inside_span(d.span, outer) and all(_inside_span(x.span, outer) for x in d.labels)


def _move(d: Diagnostic, old: ast.Span, new: ast.Span) -> Diagnostic:
    """A diagnostic of a statement that moved from ``old`` to ``new`` (whole lines: a piece
    begins a line, so columns stay)."""
    lines, offset = new.line - old.line, new.start - old.start
    if not lines and not offset:
        return d
    labels = tuple(Label(_shift_span(x.span, lines, offset), x.message) for x in d.labels)
    return dataclasses.replace(d, span=_shift_span(d.span, lines, offset), labels=labels)


def _move_among(d: Diagnostic, old: dict, new: dict) -> Diagnostic | None:
    """A diagnostic whose spans lie in the declarations ``old`` (name -> span), moved to where
    those declarations are now (``new``); None if a span lies elsewhere."""

    def move(s: ast.Span):
        for name, o in old.items():
            if _inside_span(s, o) and name in new:
                n = new[name]
                return _shift_span(s, n.line - o.line, n.start - o.start)
        return None

    span = move(d.span)
    labels = tuple(Label(move(x.span), x.message) for x in d.labels)
    if span is None or any(x.span is None for x in labels):
        return None
    return dataclasses.replace(d, span=span, labels=labels)


def _shift_span(s: ast.Span, lines: int, offset: int) -> ast.Span:
    if s.line == 0:
        return s
    return ast.Span(s.file, s.line + lines, s.column, s.end_line + lines, s.end_column, s.start + offset,
                    s.end + offset)


_FIELDS: dict[type, tuple[str, ...]] = {}
_WORD = re.compile(r"\w+")


def _fields(t: type) -> tuple[str, ...]:
    names = _FIELDS.get(t)
    if names is None:
        names = _FIELDS[t] = tuple(f.name for f in dataclasses.fields(t))
    return names


def _shift(node, lines: int, offset: int):
    """A copy of an AST node with every span moved down ``lines`` lines and on ``offset``
    characters. The nodes are frozen dataclasses with slots, so the copy is a new instance whose
    fields are set directly (this runs for every node of every statement below an edit, so it
    skips the constructor's checks)."""
    t = type(node)
    if t is tuple:
        return tuple([x if type(x) in _ATOMS else _shift(x, lines, offset) for x in node])
    copy = _new(t)
    if t is _Span:
        moved = node.line != 0
        for k in _fields(t):
            v = getattr(node, k)
            if moved and k in _SPAN_LINES:
                v += lines
            elif moved and k in _SPAN_OFFSETS:
                v += offset
            _set(copy, k, v)
        return copy
    for k in _fields(t):
        v = getattr(node, k)
        _set(copy, k, v if type(v) in _ATOMS else _shift(v, lines, offset))
    return copy


_SPAN_LINES = frozenset({"line", "end_line"})
_SPAN_OFFSETS = frozenset({"start", "end"})
_Span = ast.Span
_ATOMS = frozenset({str, float, int, bool, type(None)})
_new = object.__new__
_set = object.__setattr__


def _collect_names(node, out: set[str]) -> None:
    """Every string in an AST (names, and harmlessly a few other words): what it may refer to."""
    stack = [node]
    while stack:
        x = stack.pop()
        t = type(x)
        if t is str:
            out.add(x)
            if not x.isidentifier():  # a class pattern's text: the names in it
                out.update(_WORD.findall(x))
        elif t is tuple:
            stack.extend(x)
        elif t is not ast.Span and dataclasses.is_dataclass(t):
            stack.extend(getattr(x, n) for n in _fields(t))
