"""Classes of controllers: regular expressions over the token sequence of a controller's
canonical, fully expanded form (sections 3.4.1 and 6.5, eq. 6.15-6.25, 7.14-7.18).

Pattern syntax is controller syntax plus:
  ``Xi*`` any token sequence, ``Xi`` any one token (also ``Xi+``, ``Xi?``);
  ``_`` exactly one reference: one non-empty, bracket-balanced argument (depth <= 8);
  ``A*`` a list of resources from the declared set ``A`` (members, or inline virtual contacts
  of members); defined controllers (``pi_gf|A*``) stand for their expansion, and a missing
  reference argument of a definition matches any one reference;
  grouping ``( ... )``, alternation `` | ``, and the quantifiers ``*``, ``+``, ``?``.
Controller syntax uses ``(``, ``|`` and ``*`` too, so the two are told apart by spacing: an
alternation bar and a grouping parenthesis follow whitespace (or open the pattern), while the
bar of ``phi_p|tau_p`` and the bracket of ``tau_p(`` touch the token before them; a quantifier
touches what it repeats, while a multiplication sign has spaces around it, as ``cbl fmt``
writes it (or touches operands on both sides: ``kappa_f*sigma_n(A*)``).
The thesis's shorthand ``phi_p|C*^C*`` (eq. 7.14-7.18) stands for ``phi_p|tau_p(C*)^sigma_p(C*)``
with the potential's own transforms and any (or no) reference. Every name in a pattern must be
declared in scope; an unknown set, resource or name is a ``PatternError`` with a did-you-mean.
Whether two classes overlap is decided in ``cbl.compiler.overlap``.

Patterns compile once to an NFA (Thompson's construction) that is determinised lazily: each
(state set, token) pair is computed once and cached, so membership costs one dictionary
lookup per token after warm-up.
"""

from __future__ import annotations

import dataclasses
import re
from dataclasses import dataclass

from cbl.compiler import ast
from cbl.compiler.expand import expand
from cbl.compiler.format import expanded_text, tokens
from cbl.compiler.names import BUILTIN_CONSTANTS, BUILTIN_FUNCTIONS, did_you_mean
from cbl.compiler.spelling import normalize_name
from cbl.errors import CblError

MAX_DEPTH = 8
OPEN, CLOSE = set("([{"), set(")]}")


class PatternError(CblError):
    """A malformed class pattern: ``message`` at character ``offset`` of the pattern text."""

    def __init__(self, message: str, offset: int, hint: str | None = None):
        self.message, self.offset, self.hint = message, offset, hint
        super().__init__(message)


# ---- NFA ----------------------------------------------------------------------------------------


class _NFA:
    """States are ints; ``edges[s]`` is a list of (predicate, target); predicate None = epsilon."""

    def __init__(self):
        self.edges: list[list[tuple[object, int]]] = []

    def state(self) -> int:
        self.edges.append([])
        return len(self.edges) - 1

    def edge(self, a: int, b: int, pred=None):
        self.edges[a].append((pred, b))


@dataclass(frozen=True)
class _Lit:
    token: str

    def __call__(self, t: str) -> bool:
        return t == self.token

    def describe(self):
        return self.token


@dataclass(frozen=True)
class _Any:
    def __call__(self, t: str) -> bool:
        return True

    def describe(self):
        return "Xi"


@dataclass(frozen=True)
class _In:
    names: frozenset

    def __call__(self, t: str) -> bool:
        return t in self.names

    def describe(self):
        return sorted(self.names)[0]


@dataclass(frozen=True)
class _Bracket:
    """Balanced-wildcard moves: 'open', 'close', or 'flat' (a token that is no bracket)."""

    move: str

    def __call__(self, t: str) -> bool:
        if self.move == "open":
            return t in OPEN
        if self.move == "close":
            return t in CLOSE
        return t not in OPEN and t not in CLOSE

    def describe(self):
        return {"open": "(", "close": ")", "flat": "0.0"}[self.move]


Fragment = tuple[int, int]  # (start, accept)


class _Builder:
    """Builds NFA fragments from the pattern AST."""

    def __init__(self, nfa: _NFA):
        self.nfa = nfa

    def atom(self, pred) -> Fragment:
        a, b = self.nfa.state(), self.nfa.state()
        self.nfa.edge(a, b, pred)
        return a, b

    def empty(self) -> Fragment:
        a = self.nfa.state()
        return a, a

    def seq(self, parts: list[Fragment]) -> Fragment:
        if not parts:
            return self.empty()
        for (_, acc), (start, _) in zip(parts, parts[1:]):
            self.nfa.edge(acc, start)
        return parts[0][0], parts[-1][1]

    def alt(self, options: list[Fragment]) -> Fragment:
        a, b = self.nfa.state(), self.nfa.state()
        for s, e in options:
            self.nfa.edge(a, s)
            self.nfa.edge(e, b)
        return a, b

    def star(self, f: Fragment) -> Fragment:
        a, b = self.nfa.state(), self.nfa.state()
        self.nfa.edge(a, f[0])
        self.nfa.edge(a, b)
        self.nfa.edge(f[1], f[0])
        self.nfa.edge(f[1], b)
        return a, b

    def optional(self, f: Fragment) -> Fragment:
        a, b = self.nfa.state(), self.nfa.state()
        self.nfa.edge(a, f[0])
        self.nfa.edge(a, b)
        self.nfa.edge(f[1], b)
        return a, b

    def balanced(self) -> Fragment:
        """One non-empty bracket-balanced token sequence of depth <= MAX_DEPTH."""
        levels = [self.nfa.state() for _ in range(MAX_DEPTH + 1)]
        start, accept = self.nfa.state(), self.nfa.state()
        for d, s in enumerate(levels):
            self.nfa.edge(s, s, _Bracket("flat"))
            if d < MAX_DEPTH:
                self.nfa.edge(s, levels[d + 1], _Bracket("open"))
            if d > 0:
                self.nfa.edge(s, levels[d - 1], _Bracket("close"))
        # at least one token: leave the start by one move into level 0 or 1
        self.nfa.edge(start, levels[0], _Bracket("flat"))
        self.nfa.edge(start, levels[1], _Bracket("open"))
        self.nfa.edge(levels[0], accept)
        return start, accept

    def resource_list(self, members: frozenset) -> Fragment:
        """``A*``: item (, item)* where an item is a member or ``{member, ...}``."""

        def item():
            single = self.atom(_In(members))
            inner = self.seq([self.atom(_In(members)),
                              self.star(self.seq([self.atom(_Lit(",")), self.atom(_In(members))]))])
            virtual = self.seq([self.atom(_Lit("{")), inner, self.atom(_Lit("}"))])
            return self.alt([single, virtual])

        return self.seq([item(), self.star(self.seq([self.atom(_Lit(",")), item()]))])


# ---- pattern tokens and parser ------------------------------------------------------------------

_PTOKEN = re.compile(r"\s+|<\||◁|\+-|±|[A-Za-z_φϕστπθκΞγ][A-Za-z0-9_φϕστπθκΞγ]*|\d+\.?\d*(?:[eE][+-]?\d+)?|\S")


@dataclass(frozen=True)
class _PTok:
    text: str
    offset: int
    spaced: bool  # whitespace (or the start) precedes it


def _lex(text: str) -> list[_PTok]:
    out, spaced = [], True
    for m in _PTOKEN.finditer(text):
        t = m.group(0)
        if t.isspace():
            spaced = True
            continue
        t = {"◁": "<|", "±": "+-"}.get(t, t)
        if t[0].isalpha() or t[0] == "_":
            t = normalize_name(t)
        out.append(_PTok(t, m.start(), spaced))
        spaced = False
    return out


class _Parser:
    """Recursive descent over pattern tokens, emitting NFA fragments as it goes."""

    def __init__(self, text: str, toks: list[_PTok], ctx, builder: _Builder, depth: int = 0):
        self.text, self.toks, self.i = text, toks, 0
        self.ctx, self.b, self.depth = ctx, builder, depth

    def peek(self) -> _PTok | None:
        return self.toks[self.i] if self.i < len(self.toks) else None

    def take(self) -> _PTok:
        t = self.toks[self.i]
        self.i += 1
        return t

    def is_alt(self, t) -> bool:
        return t is not None and t.text == "|" and t.spaced

    def parse(self) -> Fragment:
        f = self.alternation()
        if self.peek() is not None:
            t = self.peek()
            raise PatternError(f"unexpected '{t.text}' in pattern", t.offset,
                               "a grouping ')' closes a '(' that follows whitespace")
        return f

    def alternation(self) -> Fragment:
        options = [self.sequence()]
        while self.is_alt(self.peek()):
            self.take()
            options.append(self.sequence())
        return options[0] if len(options) == 1 else self.b.alt(options)

    def sequence(self) -> Fragment:
        parts = []
        literal_depth = 0
        while True:
            t = self.peek()
            if t is None or self.is_alt(t):
                break
            if t.text == ")" and literal_depth == 0:
                break  # closes a group; the caller consumes it
            if t.text == "(" and (t.spaced or not parts):
                open_i = self.i
                self.take()
                inner = self.alternation()
                close = self.peek()
                if close is None or close.text != ")":
                    raise PatternError("'(' of a group is never closed", t.offset, "add ')' after the group")
                close_i = self.i
                self.take()
                parts.append(self.quantified(inner, lambda a=open_i + 1, z=close_i: self._reparse(a, z)))
                continue
            if t.text in OPEN:
                literal_depth += 1
            elif t.text in CLOSE:
                literal_depth -= 1
            parts.append(self.item())
        if literal_depth > 0:
            raise PatternError("a bracket of the controller syntax is never closed in this pattern",
                               self.toks[self.i - 1].offset if self.i else 0, "balance the brackets")
        return self.b.seq(parts)

    def quantified(self, frag: Fragment, again) -> Fragment:
        """Apply an attached quantifier; ``again()`` builds a fresh copy for ``+``."""
        q = self.peek()
        if q is None or q.spaced or q.text not in ("*", "+", "?"):
            return frag
        self.take()
        if q.text == "*":
            return self.b.star(frag)
        if q.text == "?":
            return self.b.optional(frag)
        return self.b.seq([frag, self.b.star(again())])

    def _reparse(self, a: int, z: int) -> Fragment:
        return _Parser(self.text, self.toks[a:z], self.ctx, self.b, self.depth).parse()

    def item(self) -> Fragment:
        t = self.take()
        nxt = self.peek()
        attached_star = nxt is not None and not nxt.spaced and nxt.text in ("*", "+", "?")
        if t.text == "Xi":
            return self.quantified(self.b.atom(_Any()), lambda: self.b.atom(_Any()))
        if t.text == "_":
            return self.b.balanced()
        if t.text in self.ctx.scope.sets and attached_star:
            self.take()
            return self.b.resource_list(frozenset(self._set_members(t.text)))
        if t.text.startswith("phi_") and self._next_is("|", attached=True) and self._shorthand_follows():
            return self.shorthand(t)
        if t.text.startswith("pi_"):
            return self.call(t)
        if _is_name(t.text):
            self.resolve(t, attached_star)
        lit = _Lit(t.text)
        if attached_star and self._multiplies():
            return self.b.atom(lit)  # `kappa_f*sigma_n(A*)`: the `*` multiplies, as `kappa_f * sigma_n` does
        return self.quantified(self.b.atom(lit), lambda: self.b.atom(lit))

    def _multiplies(self) -> bool:
        """Is the attached ``*`` after the current token a multiplication? It is when it
        touches an operand on its right (a name, a number, a vector), as in
        ``kappa_f*sigma_n(A*)``; a quantifier is followed by a space, a bracket or the end."""
        q = self.peek()
        after = self.toks[self.i + 1] if self.i + 1 < len(self.toks) else None
        return q.text == "*" and after is not None and not after.spaced and \
            (_is_name(after.text) or after.text[0].isdigit() or after.text == "[")

    def resolve(self, t: _PTok, attached_star: bool) -> None:
        """A name in a pattern is one the scope declares; otherwise the pattern would silently
        match nothing (or something else), so it is an error with a did-you-mean."""
        scope = self.ctx.scope
        if t.text in _pattern_names(scope):
            return
        if attached_star:
            if t.text.lower() == "xi":
                raise PatternError(f"unknown set '{t.text}' in pattern", t.offset,
                                   "did you mean 'Xi'? (Xi* is any token sequence)")
            raise PatternError(f"unknown set '{t.text}' in pattern", t.offset,
                               _near(t.text, scope.sets) or
                               f"'{t.text}*' is a list of members of a declared set; sets in scope: "
                               f"{', '.join(sorted(scope.sets))}")
        if self.in_resources:
            alike = sorted(r for r in scope.resources if r[0] == t.text[0]) or sorted(scope.resources)
            raise PatternError(f"unknown resource '{t.text}' in pattern", t.offset,
                               _near(t.text, scope.resources) or f"declared resources: {', '.join(alike)}")
        raise PatternError(f"unknown name '{t.text}' in pattern", t.offset, _near(t.text, _pattern_names(scope)))

    in_resources = False

    def _shorthand_follows(self) -> bool:
        """``phi_p|C*^C*`` (the thesis's eq. 7.14-7.18): a resource list, not an effector
        transform, after the bar."""
        after = self.toks[self.i + 1] if self.i + 1 < len(self.toks) else None
        return after is not None and not after.text.startswith("tau_")

    def shorthand(self, t: _PTok) -> Fragment:
        """The thesis writes a primitive by its potential and resource lists:
        ``phi_p|C*^C*`` is ``phi_p|tau_p(C*)^sigma_p(C*)`` with any (or no) reference, the
        transforms being the potential's own (eq. 7.14)."""
        suffix = t.text[len("phi_"):]
        tau, sigma = f"tau_{suffix}", f"sigma_{suffix}"
        if tau not in self.ctx.scope.effectors or sigma not in self.ctx.scope.sensors:
            raise PatternError(f"{t.text}|... without transforms needs {tau} and {sigma}, and the scope "
                               "does not declare both", t.offset,
                               f"write the transforms: {t.text}|tau_...(A*)^sigma_...(A*)(_)")
        self.take()  # the bar
        sub = self.group_tokens()
        sup = sub
        if self._next_is("^", attached=True):
            self.take()
            sup = self.group_tokens()

        def tok(text):
            return _PTok(text, t.offset, False)

        toks = [tok(t.text), tok("|"), tok(tau), tok("(")] + sub + [tok(")"), tok("^"), tok(sigma), tok("(")] \
            + sup + [tok(")")]
        head = _Parser(self.text, toks, self.ctx, self.b, self.depth + 1).parse()
        reference = self.b.seq([self.b.atom(_Lit("(")), self.b.balanced(), self.b.atom(_Lit(")"))])
        return self.b.seq([head, self.b.optional(reference)])

    def _set_members(self, name: str) -> set[str]:
        return set(self.ctx.scope.sets[name])

    # defined controllers inside patterns -----------------------------------------------------
    def call(self, t: _PTok) -> Fragment:
        d = self.ctx.scope.defs.get(t.text)
        if d is None:
            raise PatternError(f"unknown defined controller '{t.text}' in pattern", t.offset,
                               did_you_mean(t.text, self.ctx.scope.defs))
        if self.depth > 16:
            raise PatternError(f"definition {t.text} expands too deeply in a pattern", t.offset)
        bar = hat = None
        if self._next_is("|", attached=True):
            self.take()
            bar = self.group_tokens()
            if self._next_is("^", attached=True):
                self.take()
                hat = self.group_tokens()
        refs = None
        if self._next_is("(", attached=True):
            refs = self.bracketed_tokens()
        return self.expand_call(d, t, bar, hat, refs)

    def _next_is(self, text, attached) -> bool:
        n = self.peek()
        return n is not None and n.text == text and (not attached or not n.spaced)

    def group_tokens(self) -> list[_PTok]:
        """A resource list after ``|`` or ``^``: ``A*``, ``r1``, ``Xi*`` or ``( ... )``."""
        n = self.peek()
        if n is None:
            raise PatternError("expected a resource list after '|'", len(self.text))
        if n.text == "(":
            toks = self.bracketed_tokens()
            return toks[1:-1]
        self.take()
        out = [n]
        q = self.peek()
        if q is not None and not q.spaced and q.text in ("*", "+", "?"):
            out.append(self.take())
        return out

    def bracketed_tokens(self) -> list[_PTok]:
        start = self.i
        depth = 0
        while self.i < len(self.toks):
            t = self.take()
            depth += t.text in OPEN
            depth -= t.text in CLOSE
            if depth == 0:
                return self.toks[start:self.i]
        raise PatternError("'(' is never closed", self.toks[start].offset, "add ')'")

    def expand_call(self, d: ast.DefDecl, t: _PTok, bar, hat, refs) -> Fragment:
        if d.bar and bar is None:
            raise PatternError(f"{d.name} needs a resource list in a pattern, e.g. {d.name}|A*", t.offset)
        if hat is None:
            hat = bar
        placeholders = {}
        if d.bar:
            placeholders[f"__res_{d.bar}__"] = bar
        if d.hat:
            placeholders[f"__res_{d.hat}__"] = hat
        ref_tokens = [refs[1:-1]] if refs is not None and len(d.params) == 1 else None
        if refs is not None and len(d.params) > 1:
            ref_tokens = _split_args(refs[1:-1])
            if len(ref_tokens) != len(d.params):
                raise PatternError(f"{d.name} takes {len(d.params)} references", t.offset)
        for k, p in enumerate(d.params):
            placeholders[f"__ref_{p}__"] = ref_tokens[k] if ref_tokens else None
        body_tokens = _body_tokens(d, self.ctx)
        parts = []
        for tok in body_tokens:
            if tok in placeholders:
                sub = placeholders[tok]
                if sub is None:
                    parts.append(self.b.balanced())
                else:
                    parser = _Parser(self.text, sub, self.ctx, self.b, self.depth + 1)
                    parser.in_resources = tok.startswith("__res_")
                    parts.append(parser.parse())
            else:
                parts.append(self.b.atom(_Lit(tok)))
        return self.b.seq(parts)


def _is_name(text: str) -> bool:
    return text[0].isalpha() or text[0] == "_"


def _pattern_names(scope) -> set[str]:
    """Every name a canonical expanded controller can hold, plus the pattern's own ``Xi``."""
    return set(scope.resources) | set(scope.sets) | set(scope.potentials) | set(scope.sensors) \
        | set(scope.effectors) | set(scope.defs) | set(scope.consts) | set(BUILTIN_CONSTANTS) \
        | set(BUILTIN_FUNCTIONS) | {"Xi", "_"}


def _near(name: str, candidates) -> str | None:
    """Did-you-mean, case-insensitive matches first (``xi`` -> ``Xi``)."""
    same = [c for c in candidates if c.lower() == name.lower() and c != name]
    if same:
        return f"did you mean '{same[0]}'?"
    return did_you_mean(name, candidates)


def _split_args(toks: list[_PTok]) -> list[list[_PTok]]:
    out, cur, depth = [], [], 0
    for t in toks:
        if t.text == "," and depth == 0:
            out.append(cur)
            cur = []
            continue
        depth += t.text in OPEN
        depth -= t.text in CLOSE
        cur.append(t)
    out.append(cur)
    return out


def _body_tokens(d: ast.DefDecl, ctx) -> list[str]:
    """The expanded body of a definition with its parameters as placeholder tokens."""
    key = ("body", d.name)
    cache = ctx.__dict__.setdefault("_pattern_bodies", {})
    if key in cache:
        return cache[key]
    renamed = _rename_params(d)
    diags: list = []
    body = expand(renamed, ctx.scope, diags)
    if body is None:
        raise PatternError(f"definition {d.name} cannot be expanded", 0)
    toks = tokens(body)
    cache[key] = toks
    return toks


def _rename_params(d: ast.DefDecl):
    res = {p: f"__res_{p}__" for p in (d.bar, d.hat) if p}
    refs = {p: f"__ref_{p}__" for p in d.params}

    def walk(node):
        if isinstance(node, ast.ResourceName) and node.name in res:
            return ast.ResourceName(res[node.name], node.span)
        if isinstance(node, ast.Name) and node.name in refs:
            return ast.Name(refs[node.name], node.span)
        if isinstance(node, tuple):
            return tuple(walk(x) for x in node)
        if dataclasses.is_dataclass(node) and not isinstance(node, ast.Span):
            return dataclasses.replace(node, **{f.name: walk(getattr(node, f.name)) for f in dataclasses.fields(node)
                                                if not isinstance(getattr(node, f.name), (str, float, int, type(None), ast.Span, bool))})
        return node

    return walk(d.body)


# ---- compiled patterns --------------------------------------------------------------------------


class Pattern:
    """A compiled class pattern with a lazily determinised automaton."""

    def __init__(self, name: str, text: str, nfa: _NFA, start: int, accept: int):
        self.name, self.text = name, text
        self.nfa, self.accept = nfa, accept
        self._closure_cache: dict[frozenset, frozenset] = {}
        self._ids: dict[frozenset, int] = {}
        self._sets: list[frozenset] = []
        self._delta: dict[tuple[int, str], int] = {}
        self.nfa_start = start
        self.start = self._id(self._closure(frozenset([start])))

    def nfa_closure(self, state: int) -> frozenset:
        """The NFA states reachable from ``state`` by empty moves (for automata products)."""
        return self._closure(frozenset([state]))

    def _closure(self, states: frozenset) -> frozenset:
        hit = self._closure_cache.get(states)
        if hit is not None:
            return hit
        stack, seen = list(states), set(states)
        while stack:
            s = stack.pop()
            for pred, t in self.nfa.edges[s]:
                if pred is None and t not in seen:
                    seen.add(t)
                    stack.append(t)
        out = frozenset(seen)
        self._closure_cache[states] = out
        return out

    def _id(self, states: frozenset) -> int:
        i = self._ids.get(states)
        if i is None:
            i = self._ids[states] = len(self._sets)
            self._sets.append(states)
        return i

    def step(self, state: int, token: str) -> int:
        key = (state, token)
        nxt = self._delta.get(key)
        if nxt is None:
            targets = frozenset(t for s in self._sets[state] for pred, t in self.nfa.edges[s]
                                if pred is not None and pred(token))
            nxt = self._delta[key] = self._id(self._closure(targets))
        return nxt

    def accepts(self, state: int) -> bool:
        return self.accept in self._sets[state]

    def dead(self, state: int) -> bool:
        return not self._sets[state]

    def match_tokens(self, toks: list[str]) -> bool:
        s = self.start
        for t in toks:
            s = self.step(s, t)
            if self.dead(s):
                return False
        return self.accepts(s)

    def matches(self, expanded) -> bool:
        """Does an expanded controller (``cbl.compiler.expand`` output) belong to this class?"""
        return self.match_tokens(tokens(expanded))


def compile_pattern(name: str, text: str, ctx) -> Pattern:
    """Compile pattern text against the scope in ``ctx``. Raises PatternError."""
    nfa = _NFA()
    builder = _Builder(nfa)
    toks = _lex(text)
    if not toks:
        raise PatternError("empty pattern", 0, "write a pattern such as Xi* phi_p|tau_p(A*)^sigma_p(A*)(_)")
    start, accept = _Parser(text, toks, ctx, builder).parse()
    return Pattern(name, text, nfa, start, accept)


def compile_class(st: ast.ClassDecl, ctx) -> Pattern | None:
    try:
        return compile_pattern(st.name, st.pattern, ctx)
    except PatternError as exc:
        s = st.pattern_span
        col = s.column + exc.offset
        span = ast.Span(s.file, s.line, col, s.line, col + 1, s.start + exc.offset, s.start + exc.offset + 1)
        ctx.report("pattern", f"class {st.name}: {exc.message}", span, exc.hint)
        return None


def class_of(expanded, classes: dict[str, Pattern]) -> list[str]:
    """The names of the classes an expanded controller belongs to."""
    toks = tokens(expanded)
    return [n for n, p in classes.items() if p.match_tokens(toks)]


__all__ = ["Pattern", "PatternError", "compile_pattern", "compile_class", "class_of", "expanded_text"]
