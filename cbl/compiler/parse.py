"""Source text -> AST. Lark LALR with cached tables, a transformer to frozen dataclasses, and
syntax errors turned into located diagnostics (never raw Lark exceptions).
"""

from __future__ import annotations

import dataclasses
import re

from lark import Token, Transformer, Tree
from lark.exceptions import UnexpectedInput, VisitError

from cbl.compiler import ast
from cbl.compiler.depth import split_too_deep
from cbl.compiler.diagnostics import Diagnostic, Label, error
from cbl.compiler.recover import DECLARED, LEXICAL_MIN_CHARS, STATEMENT_KEYWORDS, recover
from cbl.compiler.spelling import normalize_name
from cbl.compiler.syntax_errors import _point, _syntax_diagnostic
from cbl.compiler.tables import parser
from cbl.errors import CompileError

class ParseFailed(CompileError):
    """The text does not parse; ``diagnostics`` holds every syntax error found."""


def parse(text: str, path: str = "<input>") -> ast.Module:
    """Parse a whole .cbl file.

    Raises:
        ParseFailed: with every syntax diagnostic found (one per broken statement).

    >>> m = parse("const k_f = 2.0")
    >>> m.statements[0].name, m.statements[0].value.value
    ('k_f', 2.0)
    """
    module, diags, _ = parse_recovering(text, path)
    if diags:
        raise ParseFailed(diags)
    return module


# Files shorter than this are parsed whole first, and piece by piece only when that fails;
# longer ones piece by piece, each long piece measured on its text first.
WHOLE_PARSE_MAX_CHARS = LEXICAL_MIN_CHARS


def parse_recovering(text: str, path: str = "<input>") -> tuple[ast.Module, list[Diagnostic], set[str]]:
    """Parse what can be parsed: the module of every statement that parses, one diagnostic per
    statement that does not, and the names those broken statements declare (so that their uses
    are not reported again as unknown)."""
    empty = _empty_patterns(text, path)
    source = _blank_lines(text, [d.span.line for d in empty]) if empty else text
    broken: set[str] = {m.group(1) for m in _EMPTY_CLASS.finditer(text)}
    deep: list[Diagnostic] = []

    def build(tree: Tree) -> tuple:
        # One piece's statements, depth-checked and turned into AST at once: no parse tree
        # outlives its piece, so a large file never holds the parse trees of all its statements.
        kept, too_deep = split_too_deep(tree.children, path)
        deep.extend(too_deep)
        return _build(Tree("start", kept), path)

    statements = None
    if len(source) < WHOLE_PARSE_MAX_CHARS:  # one parser call is cheaper than one per statement
        try:
            statements, diags = list(build(parser().parse(source))), []
        except UnexpectedInput:
            pass
    if statements is None:
        # Statement by statement (cbl.compiler.recover): a large file's syntax error costs no
        # second parse, and no parse tree of the whole file is ever held.
        statements, diags, more = recover(source, path, parser(), _syntax_diagnostic, build)
        broken |= more
    for d in deep:
        broken |= _declared_names(source, d.span)
    module = ast.Module(path, tuple(statements), text)
    return module, empty + diags + deep, broken


def _declared_names(text: str, span: ast.Span) -> set[str]:
    line_start = text.rfind("\n", 0, span.start) + 1
    m = DECLARED.match(text, line_start)
    return {m.group(1)} if m else set()


_EMPTY_CLASS = re.compile(r"^([ \t]*class[ \t]+\S+[ \t]*=)[ \t]*(#.*)?$", re.M)


def _empty_patterns(text: str, path: str) -> list[Diagnostic]:
    """``class NAME =`` with nothing after it; the pattern is the rest of the line, so the
    lexer would otherwise take the next line as the pattern."""
    out = []
    for m in _EMPTY_CLASS.finditer(text):
        pos = m.end(1)
        out.append(error("pattern", "empty pattern", _point(path, text, pos),
                         "write a pattern such as Xi* phi_p|tau_p(A*)^sigma_p(A*)(_)"))
    return out


def _blank_lines(text: str, lines: list[int]) -> str:
    rows = text.split("\n")
    for n in lines:
        rows[n - 1] = " " * len(rows[n - 1])
    return "\n".join(rows)


def parse_expr(text: str, path: str = "<expr>") -> ast.Expr:
    """Parse one controller or objective expression (as written after ``run``).

    >>> type(parse_expr("phi_p|tau_p(r1)^sigma_p(r1)")).__name__
    'Primitive'
    """
    if not re.sub(r"#[^\n]*", "", text).strip():
        raise ParseFailed([error("syntax", "an empty controller expression" + (" (only a comment)" if text.strip() else ""),
                                 ast.Span(path, 1, 1, 1, 2, 0, 1), "write a controller, e.g. pi_gf|(left, right)")])
    first = re.match(r"\s*([A-Za-z_]\w*)", text)
    if first and first.group(1) in STATEMENT_KEYWORDS and first.group(1) != "contact":
        word = first.group(1)
        raise ParseFailed([error("syntax", f"--expr takes a controller expression, not a '{word}' statement",
                                 ast.Span(path, 1, first.start(1) + 1, 1, first.end(1) + 1, first.start(1),
                                          first.end(1)),
                                 f"drop '{word}': --expr '{text[first.end(1):].strip()}'")])
    try:
        module = parse("run " + text, path) if text.strip() else None
    except ParseFailed as exc:
        raise ParseFailed([_shift_diagnostic(d, -4) for d in exc.diagnostics]) from None
    if module is None or len(module.statements) != 1 or not isinstance(module.statements[0], ast.RunStep) \
            or module.statements[0].until is not None or module.statements[0].timeout_s is not None \
            or module.statements[0].holding is not None or module.statements[0].duration_s is not None:
        raise ParseFailed([error("syntax", "--expr takes one controller expression; until, while, timeout "
                                 "and for belong to a run step in a file",
                                 ast.Span(path, 1, 1, 1, max(2, len(text) + 1)))])
    return _shift(module.statements[0].controller, -4)


def _build(tree, path: str) -> tuple:
    try:
        return tuple(_ToAst(path).transform(tree).children)  # 'start' stays a Tree
    except VisitError as exc:  # a bug in the transformer, never user input
        raise RuntimeError(f"internal error building the syntax tree: {exc.orig_exc!r}") from exc


# ---- tree -> AST --------------------------------------------------------------------------------


def _span_of(path: str, meta) -> ast.Span:
    if getattr(meta, "empty", True):
        return ast.Span.none(path)
    return ast.Span(path, meta.line, meta.column, meta.end_line, meta.end_column,
                    meta.start_pos, meta.end_pos)


def _tok_span(path: str, tok: Token) -> ast.Span:
    return ast.Span(path, tok.line, tok.column, tok.end_line, tok.end_column, tok.start_pos, tok.end_pos)


class _ToAst(Transformer):
    """Lark tree -> AST. Every method takes (meta, children)."""

    def __init__(self, path: str):
        super().__init__()
        self.path = path

    def _call_userfunc(self, tree, new_children=None):
        # Call methods as f(meta, children) directly: Lark's v_args(meta=True) wrapper rebuilds
        # a functools wrapper on every call, which cost a third of the transform time.
        children = tree.children if new_children is None else new_children
        f = getattr(self, tree.data, None)
        if f is None:
            return self.__default__(tree.data, children, tree.meta)
        return f(tree.meta, children)

    def _s(self, meta):
        return _span_of(self.path, meta)

    # statements
    def use_decl(self, meta, c):
        return ast.Use(str(c[0]), self._s(meta))

    def use_file(self, meta, c):
        return ast.UseFile(str(c[0])[1:-1], self._s(meta))

    def scene_decl(self, meta, c):
        return ast.SceneDecl(str(c[0])[1:-1], self._s(meta))

    def const_decl(self, meta, c):
        return ast.ConstDecl(normalize_name(c[0]), c[1], self._s(meta))

    def contact_decl(self, meta, c):
        return ast.ContactDecl(normalize_name(c[0]), c[1], self._s(meta))

    def def_decl(self, meta, c):
        name, bar, hat, refs, body = c
        return ast.DefDecl(normalize_name(name), bar, hat, refs, body, self._s(meta))

    def def_bar(self, meta, c):
        return normalize_name(c[0]) if c and c[0] is not None else None

    def_hat = def_bar

    def def_refs(self, meta, c):
        return tuple(normalize_name(x) for x in c if x is not None)

    def class_decl(self, meta, c):
        tok = c[1]
        text = str(tok).rstrip()
        pspan = ast.Span(self.path, tok.line, tok.column, tok.line, tok.column + len(text),
                         tok.start_pos, tok.start_pos + len(text))
        return ast.ClassDecl(normalize_name(c[0]), text, pspan, self._s(meta))

    def objective_decl(self, meta, c):
        return ast.ObjectiveDecl(normalize_name(c[0]), c[1], self._s(meta))

    def run_step(self, meta, c):
        controller, until, holding, (kind, seconds) = c
        return ast.RunStep(controller, until, seconds if kind == "timeout" else None, self._s(meta),
                           holding, seconds if kind == "for" else None)

    def run_while(self, meta, c):
        return c[0] if c and c[0] is not None else None

    def run_limit(self, meta, c):
        return c[0] if c and c[0] is not None else (None, None)

    def timeout_limit(self, meta, c):
        return ("timeout", float(c[0]))

    def for_limit(self, meta, c):
        return ("for", float(c[0]))

    def run_until(self, meta, c):
        if not c or c[0] is None:
            return None
        if isinstance(c[0], Token) and c[0].type == "CONVERGED":
            return ast.Name("converged", _tok_span(self.path, c[0]))
        return c[0]

    def kind_decl(self, meta, c):
        return ast.KindDecl(str(c[0]), tuple(str(x) for x in c[1:]), self._s(meta))

    def space_decl(self, meta, c):
        name, dim, *flags = c
        actuator = any(f == "actuator" for f in flags)
        tangent = next((f[1] for f in flags if isinstance(f, tuple)), None)
        return ast.SpaceDecl(str(name), dim, actuator, tangent, self._s(meta))

    def space_dim(self, meta, c):
        return int(c[0]) if c[0].type == "INT" or str(c[0]).isdigit() else str(c[0])

    def actuator_flag(self, meta, c):
        return "actuator"

    def tangent_flag(self, meta, c):
        return ("tangent", str(c[0]))

    def resource_decl(self, meta, c):
        items = c[1:]
        return ast.ResourceDecl(str(c[0]), tuple(n for n, _ in items), tuple(d for _, d in items),
                                self._s(meta))

    def resource_item(self, meta, c):
        return (str(c[0]), int(c[1]) if len(c) > 1 and c[1] is not None else None)

    def set_decl(self, meta, c):
        return ast.SetDecl(str(c[0]), c[1], self._s(meta))

    def potential_decl(self, meta, c):
        return ast.PotentialDecl(normalize_name(c[0]), tuple(str(x) for x in c[1:]), self._s(meta))

    def sensor_decl(self, meta, c):
        return ast.SensorDecl(normalize_name(c[0]), c[1], c[3], self._s(meta))

    def effector_decl(self, meta, c):
        return ast.EffectorDecl(normalize_name(c[0]), c[1], c[2], c[4], self._s(meta))

    def sig_params(self, meta, c):
        return tuple(c)

    def sig_param(self, meta, c):
        quant = ""
        if c and c[-1] is not None and c[-1].type == "QUANT":
            quant = str(c[-1])
        kinds = tuple(str(x) for x in c if x is not None and x.type == "NAME")
        return ast.SigParam(kinds, quant)

    def space_ref(self, meta, c):
        return ast.SpaceRef(str(c[0]), len(c) > 1 and c[1] is not None)

    # expressions
    def conj(self, meta, c):
        return ast.Conj(tuple(x for x in c if not isinstance(x, Token)), self._s(meta))

    def subject_to(self, meta, c):
        return ast.SubjectTo(tuple(x for x in c if not isinstance(x, Token)), self._s(meta))

    def plus_minus(self, meta, c):
        return ast.PlusMinus(c[0], c[2], self._s(meta))

    def sum(self, meta, c):
        return self._binops(meta, c)

    product = sum

    def _binops(self, meta, c):
        left = c[0]
        for op, right in zip(c[1::2], c[2::2]):
            op = "*" if str(op) == "·" else str(op)
            span = _join(left_span(left), left_span(right))
            left = ast.BinOp(op, left, right, span)
        return left

    def neg(self, meta, c):
        return ast.Neg(c[1], self._s(meta))

    def number(self, meta, c):
        text = str(c[0])
        return ast.Number(float(text), self._s(meta), integer=text.isdigit())

    def vector(self, meta, c):
        return ast.Vector(tuple(x for x in c if x is not None), self._s(meta))

    def ref_set(self, meta, c):
        return ast.RefSet(tuple(c), self._s(meta))

    def name(self, meta, c):
        return ast.Name(normalize_name(c[0]), self._s(meta))

    def func(self, meta, c):
        return ast.Func(normalize_name(c[0]), tuple(x for x in c[1:] if x is not None), self._s(meta))

    def group(self, meta, c):
        # Parentheses leave no node: ``(A <| B) <| C`` is a SubjectTo whose first term is a
        # SubjectTo, ``A <| B <| C`` a flat one, so structure alone keeps them apart.
        return c[0]

    def primitive(self, meta, c):
        return ast.Primitive(normalize_name(c[0]), c[1], c[2], c[3], self._s(meta))

    def prim_effector(self, meta, c):
        return c[0] if c else None

    prim_sensor = prim_effector

    def ref_args(self, meta, c):
        return tuple(x for x in c if x is not None)

    def sensor(self, meta, c):
        return ast.Transform(normalize_name(c[0]), c[1], self._s(meta))

    effector = sensor

    def sensor_of_sensors(self, meta, c):
        return ast.Transform(normalize_name(c[0]), (), self._s(meta), tuple(c[1:]))

    def call(self, meta, c):
        bar, hat = c[1], c[2]
        if hat is not None and bar is not None and hat.items == bar.items:
            hat = None  # pi_sgx|(r1, r23)^(r1, r23) is pi_sgx|(r1, r23)
        return ast.Call(normalize_name(c[0]), bar, hat, c[3], self._s(meta))

    def call_bar(self, meta, c):
        if not c or c[0] is None:
            return None
        group = c[0]
        if isinstance(group, tuple):  # ``( res_list )``
            return ast.ResourceGroup(group, True, self._s(meta))
        return group

    call_hat = call_bar

    def res_group_name(self, meta, c):
        return ast.ResourceGroup((ast.ResourceName(normalize_name(c[0]), self._s(meta)),), False, self._s(meta))

    def res_list(self, meta, c):
        return tuple(c)

    def res_name(self, meta, c):
        return ast.ResourceName(normalize_name(c[0]), self._s(meta))

    def res_virtual(self, meta, c):
        return ast.VirtualContact(c[0], self._s(meta))


    # action schemas (eq. 6.1): see ast.SchemaDecl
    def schema_decl(self, meta, c):
        name = c[0]
        return ast.SchemaDecl(normalize_name(name), tuple(c[1:]), self._s(meta), _tok_span(self.path, name))

    def schema_name(self, meta, c):
        return ast.SchemaName(str(c[0]), self._s(meta))

    def bit_state(self, meta, c):
        return ast.BitState(str(c[0]), self._s(meta))

    def schema_classes(self, meta, c):
        return ast.SchemaClasses(tuple(c), self._s(meta))

    def policy_rule(self, meta, c):
        return ast.PolicyRule(c[0], c[2], self._s(meta))

    def schema_policy(self, meta, c):
        return ast.SchemaPolicy(tuple(c), self._s(meta))

    def schema_absorbing(self, meta, c):
        return ast.SchemaAbsorbing(tuple(c), self._s(meta))

    def schema_start(self, meta, c):
        return ast.SchemaStart(c[0], self._s(meta))

    def schema_context(self, meta, c):
        return ast.SchemaContext(tuple(c), self._s(meta))

    def context_feature(self, meta, c):
        return ast.ContextFeatureDecl(normalize_name(c[0]), c[1], c[2], self._s(meta))

    def context_scale(self, meta, c):
        return float(c[0]) if c and c[0] is not None else None

    def schema_graded(self, meta, c):
        return ast.SchemaGraded(c[0], float(c[1]), self._s(meta))

    def schema_instance(self, meta, c):
        cls, rest = c[0], c[1:]
        label = normalize_name(rest[0]) if isinstance(rest[0], Token) else None
        steps, params = rest[-2], rest[-1]
        return ast.SchemaInstance(cls, label, steps, params, self._s(meta))

    def inst_steps(self, meta, c):
        return tuple(c)

    def inst_step(self, meta, c):
        controller, until, holding, (kind, seconds) = c
        return ast.RunStep(controller, until, seconds if kind == "timeout" else None, self._s(meta),
                           holding, seconds if kind == "for" else None)

    def inst_params(self, meta, c):
        return tuple(x for x in c if x is not None)

    def param_range(self, meta, c):
        return ast.ParamRangeDecl(normalize_name(c[0]), c[1], c[2], self._s(meta))



def left_span(node) -> ast.Span:
    return getattr(node, "span", ast.Span.none())


def _join(a: ast.Span, b: ast.Span) -> ast.Span:
    return ast.Span(a.file, a.line, a.column, b.end_line, b.end_column, a.start, b.end)


def _shift(node, delta: int):
    """Shift spans of a node parsed on a prefixed line (``run ``) back by ``delta`` columns."""
    if isinstance(node, tuple):
        return tuple(_shift(x, delta) for x in node)
    if not dataclasses.is_dataclass(node) or isinstance(node, ast.Span):
        return node
    changes = {}
    for f in dataclasses.fields(node):
        v = getattr(node, f.name)
        if isinstance(v, ast.Span):
            changes[f.name] = _shift_span(v, delta)
        elif isinstance(v, tuple) or dataclasses.is_dataclass(v):
            changes[f.name] = _shift(v, delta)
    return dataclasses.replace(node, **changes)


def _shift_diagnostic(d: Diagnostic, delta: int) -> Diagnostic:
    labels = tuple(Label(_shift_span(x.span, delta), x.message) for x in d.labels)
    return dataclasses.replace(d, span=_shift_span(d.span, delta), labels=labels)


def _shift_span(s: ast.Span, delta: int) -> ast.Span:
    if s.line == 0:
        return s
    return ast.Span(s.file, s.line, s.column + (delta if s.line == 1 else 0), s.end_line,
                    s.end_column + (delta if s.end_line == 1 else 0), max(0, s.start + delta),
                    max(0, s.end + delta))

