"""Do two classes of controllers share a member (eq. 6.15)? The one overlap decision of cbl:
``cbl check`` warns with it and schemas require disjoint classes with it.

A class is a regular language over the tokens of canonical, fully expanded controllers
(``cbl.compiler.patterns``). The question is about *well-typed* controllers, which are not a
regular language, so the decision has two layers:

1. **Tokens (exact).** The product of the two class automata is searched breadth first over
   a finite alphabet: every token either pattern names, the brackets, and one fresh token that
   stands for every token neither names (no pattern can tell two such tokens apart). An empty
   intersection proves the classes disjoint; an empty difference proves inclusion. This is
   exact for any controllers at all, so it is exact for well-typed ones.
2. **Well-typed controllers (exact over the universe U below).** Otherwise a witness is
   searched among well-typed controllers, walking the product automaton with the controller's
   structure so that dead prefixes are never extended and only live candidates reach the type
   checker. Every witness reported has been type-checked by ``cbl.compiler.check``: a reported
   overlap is always real.

U is the set of subject-to lists, of any length, of terms that are either

- primitives ``phi|tau(R)^sigma(R')(ref)`` of the vocabulary: every potential, effector and
  sensor whose declared spaces agree (eq. 3.2, 3.4), over every resource list of at most three
  distinct named resources (R' = R, or R plus the sensor-only resources for sensors that take
  them), where resources that no pattern tells apart (same kind, dimension and matching
  pattern tokens) are represented by up to three of them; with no reference, a constant of
  the sensor's shape (numbers: 0.5 and every number a pattern names), a sensor transform
  over R' or over the cameras, or a reference that a definition of the scope gives that
  potential and sensor (``kappa_f * sigma_n(T)``, the controller reference ``pi_gx|T^S``);
- the bracketed expansion of a definition whose body is a subject-to list (what ``(pi_gm|M(x))
  <| ...`` expands to), over the same resource lists and constants;

whose terms have one output space (section 3.3, the checker's rule 4). Outside U (longer
resource lists, inline virtual contacts as arguments, references built otherwise, e.g. sums of
sensors) an overlap that only such a controller shows is not found; when layer 1 shows shared
token strings but U holds no witness, the decision says so (``proven=False``).

Decisions, universes and typed candidates are cached per scope, so repeated checks of one file
cost one search each. A search that walks more than ``BUDGET`` terms stops and says so
(``UNKNOWN``, ``proven=False``); ``cbl check`` then reports only what was settled.
"""

from __future__ import annotations

import dataclasses
import itertools
from collections import deque
from dataclasses import dataclass

from cbl.compiler import ast
from cbl.compiler.check import match_params
from cbl.compiler.diagnostics import Label
from cbl.compiler.expand import Expansion, expand
from cbl.compiler.format import fmt, tokens
from cbl.compiler.generate import TypeOracle
from cbl.compiler.memo import IdentityMemo
from cbl.compiler.names import Scope
from cbl.compiler.parse import parse_expr
from cbl.compiler.patterns import CLOSE, OPEN, Pattern, _In, _Lit, _rename_params
from cbl.compiler.typed import TypedPrimitive

_MISSING = object()
FRESH = "\x00"  # stands for every token neither pattern names
MAX_RESOURCES = 3  # resource lists in U have at most this many resources
NUMBER = "0.5"
BUDGET = 5000  # terms one search may walk before it stops undecided
UNKNOWN = "?"  # a part of a decision the search could not settle within BUDGET


class _Undecided(Exception):
    """A search walked its whole budget without an answer."""


@dataclass(frozen=True)
class Witness:
    """A well-typed controller (canonical expanded text) and, when it was found at the token
    layer only, None in ``controller`` with the token string in ``tokens``."""

    controller: str | None
    tokens: tuple[str, ...]


@dataclass(frozen=True)
class Decision:
    """How classes ``a`` and ``b`` relate.

    Attributes:
        shared: a well-typed controller in both, or None when none exists (or none in U).
        a_only: a well-typed controller in a and not in b; None when a is inside b;
            ``UNKNOWN`` when the search ran out of budget.
        b_only: the same the other way.
        proven: every None above is a proof over all controllers (layer 1) or over U; False
            when a search ran out of budget, or the token layer found a shared string that
            no controller of U realises.
    """

    a: str
    b: str
    shared: str | None
    a_only: str | None
    b_only: str | None
    proven: bool

    @property
    def relation(self) -> str:
        """``disjoint``, ``equal``, ``subset`` (a inside b), ``superset``, ``partial``, or
        ``overlap`` when they share a member but an inclusion was not settled."""
        if self.shared is None:
            return "disjoint"
        if UNKNOWN in (self.a_only, self.b_only):
            return "overlap"
        if self.a_only is None and self.b_only is None:
            return "equal"
        if self.a_only is None:
            return "subset"
        if self.b_only is None:
            return "superset"
        return "partial"


def overlap(a: Pattern, b: Pattern, scope: Scope) -> Witness | None:
    """A well-typed controller in both classes, or None when none was found: a proof of
    disjointness over U (see the module docstring), unless ``decide(a, b).proven`` is False."""
    try:
        shared = Universe.of(scope, (a, b)).search(a, b, "both")
    except _Undecided:
        shared = None
    return None if shared is None else Witness(shared, tuple(tokens(parse_expr(shared))))


def decide(a: Pattern, b: Pattern, scope: Scope, universe: "Universe | None" = None) -> Decision:
    """The relation of classes ``a`` and ``b``, with a witness for each part that is not empty."""
    u = universe or Universe.of(scope, (a, b))
    key = (a.name, a.text, b.name, b.text)
    hit = u.decisions.get(key)
    if hit is not None:
        return hit
    proven = True
    parts: list[str | None] = []
    for mode, x, y in (("both", a, b), ("only", a, b), ("only", b, a)):
        try:
            if _token_search(x, y, mode) is None:
                parts.append(None)  # layer 1: no token string at all
            elif mode == "only":
                parts.append(u.quick_difference(x, y) or u.search(x, y, mode))
            else:
                parts.append(u.search(x, y, mode))
                proven = proven and parts[-1] is not None
        except _Undecided:
            parts.append(None if mode == "both" else UNKNOWN)
            proven = False
        if parts[0] is None:
            parts += [None, None]  # disjoint: neither difference is asked for
            break
    d = Decision(a.name, b.name, parts[0], parts[1], parts[2], proven)
    u.decisions[key] = d
    return d


def members(p: Pattern, scope: Scope, universe: "Universe | None" = None) -> str | None:
    """A well-typed controller of class ``p``; None when U holds none; ``UNKNOWN`` when the
    search ran out of budget."""
    u = universe or Universe.of(scope, (p,))
    key = (p.text, None)
    if key not in u.decisions:
        try:
            u.decisions[key] = u.quick_member(p) or (None if _token_search(p, p, "both") is None
                                                     else u.search(p, p, "both"))
        except _Undecided:
            u.decisions[key] = UNKNOWN
    return u.decisions[key]


# ---- layer 1: the product automaton over tokens -------------------------------------------------


def _alphabet(*patterns: Pattern) -> list[str]:
    """One token per class of tokens that no predicate of the patterns tells apart."""
    out = set(OPEN | CLOSE) | {FRESH, ",", "<|"}
    preds = set()
    for p in patterns:
        for edges in p.nfa.edges:
            for pred, _ in edges:
                if isinstance(pred, _Lit):
                    out.add(pred.token)
                elif isinstance(pred, _In):
                    out |= pred.names
                if pred is not None:
                    preds.add(pred)
    preds = sorted(preds, key=repr)
    classes: dict[tuple, str] = {}
    for t in sorted(out):
        classes.setdefault(tuple(pred(t) for pred in preds), t)
    return sorted(classes.values())


def _live(mode: str, a: Pattern, sa: int, b: Pattern, sb: int) -> bool:
    return not a.dead(sa) and (mode == "only" or not b.dead(sb))


def _accepts(mode: str, a: Pattern, sa: int, b: Pattern, sb: int) -> bool:
    return a.accepts(sa) and (b.accepts(sb) if mode == "both" else not b.accepts(sb))


def _token_search(a: Pattern, b: Pattern, mode: str) -> tuple[str, ...] | None:
    """The shortest token string in both (``both``) or in a and not b (``only``), or None.
    An intersection is searched on the product of the two NFAs (no subset construction); a
    difference needs b determinised, so it walks the lazily determinised automata."""
    if mode == "both":
        return _nfa_intersection(a, b)
    alphabet = _alphabet(a, b)
    start = (a.start, b.start)
    parent: dict[tuple[int, int], tuple | None] = {start: None}
    queue = deque([start])
    while queue:
        sa, sb = node = queue.popleft()
        if _accepts(mode, a, sa, b, sb):
            out = []
            while parent[node] is not None:
                node, t = parent[node]
                out.append(t)
            return tuple(reversed(out))
        for t in alphabet:
            nxt = (a.step(sa, t), b.step(sb, t))
            if nxt not in parent and _live(mode, a, nxt[0], b, nxt[1]):
                parent[nxt] = (node, t)
                queue.append(nxt)
    return None


def _nfa_intersection(a: Pattern, b: Pattern) -> tuple[str, ...] | None:
    alphabet = _alphabet(a, b)
    key = tuple(alphabet)
    starts = [(x, y) for x in _important(a, a.nfa_start) for y in _important(b, b.nfa_start)]
    parent: dict[tuple[int, int], tuple | None] = {s: None for s in starts}
    queue = deque(starts)
    while queue:
        node = queue.popleft()
        x, y = node
        if x == a.accept and y == b.accept:
            out = []
            while parent[node] is not None:
                node, t = parent[node]
                out.append(t)
            return tuple(reversed(out))
        ma, mb = _moves(a, x, key), _moves(b, y, key)
        for tok, xs in ma.items():
            ys = mb.get(tok)
            if not ys:
                continue
            for nx in xs:
                for ny in ys:
                    if (nx, ny) not in parent:
                        parent[(nx, ny)] = (node, tok)
                        queue.append((nx, ny))
    return None


def _important(p: Pattern, x: int) -> frozenset:
    """The states reachable from ``x`` by empty moves that read a token or accept: the only
    ones a product needs (the others just pass on)."""
    cache = p.__dict__.setdefault("_important_cache", {})
    hit = cache.get(x)
    if hit is None:
        hit = cache[x] = frozenset(s for s in p.nfa_closure(x)
                                   if s == p.accept or any(pred is not None for pred, _ in p.nfa.edges[s]))
    return hit


def _moves(p: Pattern, x: int, alphabet: tuple[str, ...]) -> dict[str, frozenset]:
    """NFA state ``x``'s successors (closed under empty moves) by token, memoised per token."""
    done = p.__dict__.setdefault("_moves_by_alphabet", {})
    hit = done.get((x, alphabet))
    if hit is not None:
        return hit
    cache = p.__dict__.setdefault("_moves_cache", {})
    row = cache.setdefault(x, {})
    out = {}
    for tok in alphabet:
        nxt = row.get(tok)
        if nxt is None:
            nxt = row[tok] = frozenset(n for pred, t in p.nfa.edges[x] if pred is not None and pred(tok)
                                       for n in _important(p, t))
        if nxt:
            out[tok] = nxt
    done[(x, alphabet)] = out
    return out


# ---- layer 2: well-typed controllers ------------------------------------------------------------


@dataclass(frozen=True)
class _Term:
    tokens: tuple[str, ...]
    node: object  # the term's syntax tree, as the checker is given it
    sig: tuple  # output space: (kind,) for an actuator space, else (kind, resources, count)


class Universe:
    """The controllers U over one scope, resources represented as the given patterns see them."""

    _cache: dict[tuple, "Universe"] = {}
    _typed_cache: dict[str, dict[object, object]] = {}
    _calls_cache: dict[tuple, list] = {}

    def __init__(self, scope: Scope, patterns: tuple[Pattern, ...], fingerprint: str):
        self.scope = scope
        self.fingerprint = fingerprint
        self.oracle = TypeOracle(scope)
        self.typed = Universe._typed_cache.setdefault(fingerprint, {})
        self.decisions: dict[tuple, object] = {}
        preds = sorted({pred for p in patterns for edges in p.nfa.edges for pred, _ in edges
                        if isinstance(pred, (_Lit, _In))}, key=repr)
        self.numbers = [NUMBER] + sorted({p.token for p in preds if isinstance(p, _Lit) and _is_number(p.token)}
                                         - {NUMBER})
        groups = _representatives(scope, preds)
        self.reps = {kind: [n for g in gs for n in g] for kind, gs in groups.items()}
        self.lists = {kind: _lists(gs) for kind, gs in groups.items()}
        self.templates = _templates(scope)
        bodies = _bodies(scope)
        self.bodies = {n: (d, toks) for n, (d, toks, _) in bodies.items()}
        self.chains = {n: (d, toks) for n, (d, toks, chain) in bodies.items() if chain}
        self._terms: dict[tuple, list] = {}
        self._printed: dict[tuple, tuple[str, ...]] = {}
        self._sigs: dict[tuple, tuple | None] = {}
        self.budget = BUDGET

    @classmethod
    def of(cls, scope: Scope, patterns: tuple[Pattern, ...]) -> "Universe":
        fp = _fingerprint(scope)
        key = (fp, tuple(sorted(p.text for p in patterns)))
        u = cls._cache.get(key)
        if u is None:
            if len(cls._cache) > 64:
                cls._cache.clear()
                cls._calls_cache.clear()
            u = cls._cache[key] = cls(scope, patterns, fp)
        return u

    # typing ----------------------------------------------------------------------------------
    def sig_of(self, node, toks: tuple[str, ...]) -> tuple | None:
        """The output signature of a well-typed controller tree whose tokens are ``toks``, None
        when it does not check.

        Typing does not change when resources are renamed one to one within their kind,
        dimension and virtualness, so the checker sees each tree once up to such a renaming
        (memoised per scope, keyed by the renamed tokens) and the signature's resources are
        renamed back."""
        raw = self._sigs.get(toks, _MISSING)
        if raw is not _MISSING:
            return raw
        self._sigs[toks] = sig = self._sig_of(node, toks)
        return sig

    def _sig_of(self, node, toks: tuple[str, ...]) -> tuple | None:
        key, fwd = self._canonical(toks)
        hit = self.typed.get(key, _MISSING)
        if hit is _MISSING:
            typed = self.oracle.typed_node(node)
            if typed is None or typed.output is None:
                hit = None
            else:
                out = typed.output
                res = None if out.resources is None else tuple(fwd.get(r, r) for r in out.resources)
                dom = typed.domain if isinstance(typed, TypedPrimitive) else None
                hit = (out.kind, res, out.count, dom)
            self.typed[key] = hit
        if hit is None:
            return None
        kind, res, count, _ = hit
        if self.scope.spaces[kind].actuator:
            return (kind,)
        back = {v: k for k, v in fwd.items()}
        return (kind, None if res is None else tuple(back.get(r, r) for r in res), count)

    def domain_of(self, toks: tuple[str, ...]):
        """The sensor's type of a primitive already typed by ``sig_of`` (counts and dims)."""
        hit = self.typed.get(self._canonical(toks)[0])
        return None if hit is None else hit[3]

    def _canonical(self, toks: tuple[str, ...]):
        names: dict[str, str] = {}
        used: dict[tuple, int] = {}
        out = []
        for t in toks:
            r = self.scope.resources.get(t)
            if r is not None:
                if t not in names:
                    key = (r.kind, r.dim, r.is_virtual)
                    names[t] = f"{key}#{used.get(key, 0)}"
                    used[key] = used.get(key, 0) + 1
                t = names[t]
            out.append(t)
        return tuple(out), names

    # search ----------------------------------------------------------------------------------
    def search(self, a: Pattern, b: Pattern, mode: str) -> str | None:
        """The first (fewest terms, then shortest) controller of U in both classes (``both``) or
        in a and not in b (``only``), type-checked as a whole; None when U has none."""
        start = (a.start, b.start, None)
        parent: dict[tuple, tuple | None] = {start: None}
        queue = deque([start])
        walked = 0
        while queue:
            node = queue.popleft()
            sa, sb, sig = node
            if walked > self.budget:
                raise _Undecided
            if sig is not None:
                sa, sb = _step(a, sa, ("<|",)), _step(b, sb, ("<|",))
                if not _live(mode, a, sa, b, sb):
                    continue
            for term, ea, eb in self._live_terms(a, b, mode, sa, sb):
                walked += 1
                if sig is not None and term.sig != sig:
                    continue
                nxt = (ea, eb, term.sig)
                if nxt in parent:
                    continue
                parent[nxt] = (node, term)
                if _accepts(mode, a, ea, b, eb):
                    found = self._verified(self._chain(parent, nxt), a, b, mode)
                    if found is not None:
                        return found
                queue.append(nxt)
        return None

    def _verified(self, node, a: Pattern, b: Pattern, mode: str) -> str | None:
        """The canonical text of ``node`` if it type-checks and its real expanded tokens are
        where the search says (a bracketed definition only prints bracketed inside a list)."""
        if self.oracle.typed_node(node) is None:
            return None
        toks = tokens(expand(node, self.scope, []))
        in_b = b.match_tokens(toks)
        if a.match_tokens(toks) and (in_b if mode == "both" else not in_b):
            return fmt(node)
        return None

    def quick_member(self, p: Pattern) -> str | None:
        """A member of ``p`` among the definitions of the scope called over U's resource lists
        (most classes are written with them), tried before the full search. Calls are matched
        on their bodies' tokens with the arguments substituted; a match is verified whole."""
        return self.quick_difference(p, None)

    def quick_difference(self, a: Pattern, b: Pattern | None) -> str | None:
        """A controller in ``a`` and not in ``b`` (any, when b is None) among the definition
        calls of U, if any."""
        for name, d, bar, hat, refs, toks in self._call_table():
            if a.match_tokens(toks) and (b is None or not b.match_tokens(toks)):
                found = self._verified(_call(name, bar, hat, refs), a, b or a, "both" if b is None else "only")
                if found is not None:
                    return found
        return None

    @staticmethod
    def _chain(parent, node):
        terms = []
        while parent[node] is not None:
            node, term = parent[node]
            terms.append(term.node)
        terms.reverse()
        return terms[0] if len(terms) == 1 else ast.SubjectTo(tuple(terms))

    def _live_terms(self, a: Pattern, b: Pattern, mode: str, sa: int, sb: int):
        """The live terms from (sa, sb), generated lazily (a search often stops at the first)
        and kept once complete."""
        key = (id(a), id(b), mode, sa, sb)
        hit = self._terms.get(key)
        if hit is not None:
            yield from hit
            return
        done = []
        for item in self._walk_terms(a, b, mode, sa, sb):
            done.append(item)
            yield item
        self._terms[key] = done

    def _walk_terms(self, a, b, mode, sa, sb):
        """Every term of U that keeps the product live from (sa, sb), with its end states."""

        def go(state, toks):
            na, nb = _step(a, state[0], toks), _step(b, state[1], toks)
            return (na, nb) if _live(mode, a, na, b, nb) else None

        scope = self.scope
        for pot, domains in scope.potentials.items():
            s0 = go((sa, sb), (pot, "|"))
            if s0 is None:
                continue
            for ename, edecls in scope.effectors.items():
                if not any(d.rows.name in domains for d in edecls):
                    continue
                s1 = go(s0, (ename, "("))
                if s1 is None:
                    continue
                for rl in self._fitting_lists(edecls):
                    s2 = go(s1, _list_tokens(rl) + (")", "^"))
                    if s2 is None:
                        continue
                    for sname, sdecls in scope.sensors.items():
                        if not any(d.range.name in domains for d in sdecls):
                            continue
                        s3 = go(s2, (sname, "("))
                        if s3 is None:
                            continue
                        for rls in self._sensor_lists(rl, sdecls):
                            s4 = go(s3, _list_tokens(rls) + (")",))
                            if s4 is not None:
                                yield from self._with_references(go, s4, pot, ename, rl, sname, rls)
        yield from self._groups(go, (sa, sb))

    def _with_references(self, go, state, pot, ename, rl, sname, rls):
        head = ast.Primitive(pot, ast.Transform(ename, _res(rl)), ast.Transform(sname, _res(rls)), ())
        head_toks = (pot, "|", ename, "(") + _list_tokens(rl) + (")", "^", sname, "(") + _list_tokens(rls) + (")",)
        sig = self.sig_of(head, head_toks)
        if sig is None:
            return
        yield _Term(head_toks, head, sig), state[0], state[1]
        domain = self.domain_of(head_toks)
        for refs in self._references(pot, ename, rl, sname, rls, domain):
            ref_toks = self._ref_tokens(refs)
            end = go(state, ("(",) + ref_toks + (")",))
            if end is None:
                continue
            node = dataclasses.replace(head, references=refs)
            toks = head_toks + ("(",) + ref_toks + (")",)
            if self.sig_of(node, toks) is not None:
                yield _Term(toks, node, sig), end[0], end[1]

    def _ref_tokens(self, refs) -> tuple[str, ...]:
        hit = self._printed.get(refs)
        if hit is None:
            hit = self._printed[refs] = tuple(tokens(ast.Vector(refs)))[1:-1]
        return hit

    def _fitting_lists(self, decls):
        out = []
        kinds = sorted({k for d in decls for p in d.params for k in p.kinds})
        for kind in kinds:
            for lst in self.lists.get(kind, []):
                if any(match_params(d.params, [kind] * len(lst)) for d in decls):
                    out.append(lst)
        return out

    def _sensor_lists(self, rl: tuple[str, ...], sdecls):
        kinds = [self.scope.resources[n].kind for n in rl]
        out = []
        if any(match_params(d.params, kinds) for d in sdecls):
            out.append(rl)
        for g in self.reps.get(_sensor_only_kind(self.scope), []):
            if any(match_params(d.params, kinds + [self.scope.resources[g].kind]) for d in sdecls):
                out.append(rl + (g,))
        return out

    def _references(self, pot, ename, rl, sname, rls, domain):
        """Reference trees (one tuple per candidate) for a primitive whose sensor yields ``domain``."""
        seen: set = set()
        count = domain.count or 1
        for num in self.numbers:
            if domain.dim is not None:
                n = ast.Number(float(num))
                item = n if domain.dim == 1 else ast.Vector((n,) * domain.dim)
                yield from _once(seen, (item,) * count)
        for s2, decls in self.scope.sensors.items():
            if any(d.range.name == domain.kind for d in decls):
                yield from _once(seen, (ast.Transform(s2, _res(rls)),))
                for cams in self._camera_pairs():
                    yield from _once(seen, (ast.Transform(s2, _res(cams)),))
        for tmpl in self.templates.get((pot, ename, sname), []):
            refs = _instantiate(tmpl, rl, rls, float(self.numbers[0]))
            if refs is not None:
                yield from _once(seen, refs)

    def _camera_pairs(self):
        cams = [c for c in self.reps.get("camera", [])]
        return list(itertools.permutations(cams, 2))

    def _groups(self, go, state):
        """Bracketed expansions of definitions whose body is a subject-to list, from ``state``."""
        for name, d, bar, hat, refs, toks in self._call_table():
            if name not in self.chains:
                continue
            toks = ("(",) + toks + (")",)
            end = go(state, toks)
            if end is None:
                continue
            call = _call(name, bar, hat, refs)
            sig = self.sig_of(call, toks)
            if sig is not None:
                yield _Term(toks, call, sig), end[0], end[1]

    def _call_table(self):
        """Every definition called over U's resource lists and constants, with its expanded
        tokens (by substitution, without the checker)."""
        if "calls" not in self._terms:
            key = (self.fingerprint, repr(self.lists), tuple(self.numbers))
            shared = Universe._calls_cache.get(key)
            if shared is not None:
                self._terms["calls"] = shared
                return shared
            out = []
            g = self.reps.get(_sensor_only_kind(self.scope), [])
            for name, (d, body) in self.bodies.items():
                for bar in ([lst for lists in self.lists.values() for lst in lists] if d.bar else [()]):
                    hats = [None] + ([bar + (x,) for x in g] if d.hat and bar else [])
                    for hat in hats:
                        for refs in (_param_values(len(bar), self.numbers) if d.params else [()]):
                            toks = self._call_tokens(d, body, bar, hat, refs)
                            if toks is not None:
                                out.append((name, d, bar, hat, refs, toks))
            self._terms["calls"] = Universe._calls_cache[key] = out
        return self._terms["calls"]

    def _call_tokens(self, d, body, bar, hat, refs):
        """The expanded tokens of ``d`` called with these arguments, by substitution."""
        binding = {}
        if d.bar:
            binding[f"__res_{d.bar}__"] = _list_tokens(bar)
        if d.hat:
            binding[f"__res_{d.hat}__"] = _list_tokens(hat if hat is not None else bar)
        for k, prm in enumerate(d.params):
            binding[f"__ref_{prm}__"] = self._ref_tokens(refs[k:k + 1]) if k < len(refs) else None
        return _substitute(body, binding)


def _call(name: str, bar, hat, refs) -> ast.Call:
    return ast.Call(name, ast.ResourceGroup(_res(bar)) if bar else None,
                    ast.ResourceGroup(_res(hat)) if hat is not None else None, refs)


def _step(p: Pattern, state: int, toks: tuple[str, ...]) -> int:
    cache = p.__dict__.setdefault("_seq_cache", {})
    key = (state, toks)
    hit = cache.get(key)
    if hit is None:
        s = state
        for t in toks:
            s = p.step(s, t)
            if p.dead(s):
                break
        hit = cache[key] = s
    return hit


def _once(seen: set, item):
    if item not in seen:
        seen.add(item)
        yield item


def _is_number(t: str) -> bool:
    try:
        float(t)
        return t[0].isdigit()
    except ValueError:
        return False


def _res(names) -> tuple:
    return tuple(ast.ResourceName(n) for n in names)


def _list_tokens(names: tuple[str, ...]) -> tuple[str, ...]:
    out: list[str] = []
    for n in names:
        if out:
            out.append(",")
        out.append(n)
    return tuple(out)


def _sensor_only_kind(scope: Scope) -> str | None:
    kinds = sorted(scope.sensor_only_kinds())
    return kinds[0] if kinds else None


def _representatives(scope: Scope, preds) -> dict[str, list[tuple[str, ...]]]:
    """For each kind, the groups of resources that no pattern tells apart (same dimension,
    virtualness and pattern tokens), each cut to MAX_RESOURCES members."""
    groups: dict[tuple, list[str]] = {}
    for name, r in scope.resources.items():
        key = (r.kind, r.dim, r.is_virtual, tuple(p(name) for p in preds))
        groups.setdefault(key, []).append(name)
    out: dict[str, list[tuple[str, ...]]] = {}
    for (kind, *_), names in groups.items():
        out.setdefault(kind, []).append(tuple(names[:MAX_RESOURCES]))
    return out


def _lists(groups: list[tuple[str, ...]]) -> list[tuple[str, ...]]:
    """Resource lists of up to MAX_RESOURCES distinct resources, one per order of groups:
    within a group the members are interchangeable, so they are taken in declaration order
    (``(r2, r3)`` stands for ``(r3, r2)`` when no pattern tells r2 from r3)."""
    out = []
    for n in range(1, MAX_RESOURCES + 1):
        for seq in itertools.product(range(len(groups)), repeat=n):
            used = [0] * len(groups)
            lst = []
            for g in seq:
                if used[g] >= len(groups[g]):
                    break
                lst.append(groups[g][used[g]])
                used[g] += 1
            else:
                out.append(tuple(lst))
    return out


def _param_values(n_res: int, numbers) -> list[tuple]:
    out = []
    for num in numbers:
        n = ast.Number(float(num))
        vec = ast.Vector((n, n, n))
        for v in ((n,), (vec,), (vec,) * max(1, n_res)):
            if v not in out:
                out.append(v)
    return out


def _bodies(scope: Scope) -> dict[str, tuple]:
    """Each definition with its expanded body's tokens (placeholders for the parameters, as in
    ``patterns._body_tokens``) and whether the body is a subject-to list."""
    out = {}
    for name, d in scope.defs.items():
        body = expand(_rename_params(d), scope, [])
        if body is None:
            continue
        inner = body
        while isinstance(inner, Expansion):
            inner = inner.body
        out[name] = (d, tuple(tokens(body)), isinstance(inner, ast.SubjectTo))
    return out


def _substitute(body: tuple[str, ...], binding) -> tuple[str, ...] | None:
    out: list[str] = []
    for t in body:
        if t in binding:
            if binding[t] is None:
                return None
            out += binding[t]
        else:
            out.append(t)
    return tuple(out)


def _templates(scope: Scope) -> dict[tuple, list]:
    """References the scope's definitions give each (potential, effector, sensor): trees with the
    definitions' resource parameters as placeholder resources."""
    out: dict[tuple, list] = {}
    for d in scope.defs.values():
        body = expand(_rename_params(d), scope, [])
        if body is None:
            continue
        for prim in _primitives(body):
            if not prim.references or prim.effector is None or prim.sensor is None:
                continue
            key = (prim.potential, prim.effector.name, prim.sensor.name)
            item = (prim.effector.resources, prim.sensor.resources, prim.references)
            if item not in out.setdefault(key, []):
                out[key].append(item)
    return out


def _primitives(node):
    if isinstance(node, Expansion):
        yield from _primitives(node.body)
    elif isinstance(node, ast.Primitive):
        yield node
        for r in node.references:
            yield from _primitives(r)
    elif isinstance(node, tuple):
        for x in node:
            yield from _primitives(x)
    elif dataclasses.is_dataclass(node) and not isinstance(node, ast.Span):
        for f in dataclasses.fields(node):
            yield from _primitives(getattr(node, f.name))


def _instantiate(tmpl, rl, rls, number: float):
    """A template's references with its placeholders bound to the primitive's resource lists,
    reference parameters to ``number``; None when the lists do not fit the template."""
    eff, sen, refs = tmpl
    binding: dict[str, tuple[str, ...]] = {}
    for pattern, actual in ((eff, rl), (sen, rls)):
        names = tuple(getattr(r, "name", None) for r in pattern)
        if len(names) == 1 and names[0] and names[0].startswith("__res_"):
            if binding.setdefault(names[0], actual) != actual:
                return None
        elif names != actual:
            return None

    def walk(node):
        if isinstance(node, tuple):
            out = []
            for x in node:
                if isinstance(x, ast.ResourceName) and x.name.startswith("__res_"):
                    out += _res(binding.get(x.name, rl))  # a parameter of a nested call: the same list
                else:
                    out.append(walk(x))
            return tuple(out)
        if isinstance(node, ast.Name) and node.name.startswith("__ref_"):
            return ast.Number(number)
        if isinstance(node, Expansion):
            return walk(node.body)  # a nested call stands for its body, as it prints
        if dataclasses.is_dataclass(node) and not isinstance(node, ast.Span):
            children = {}
            for f in dataclasses.fields(node):
                value = getattr(node, f.name)
                if isinstance(value, tuple) or dataclasses.is_dataclass(value) and not isinstance(value, ast.Span):
                    children[f.name] = walk(value)
            return dataclasses.replace(node, **children)
        return node

    return walk(refs)


def _fingerprint(scope: Scope) -> str:
    """What typing in ``scope`` depends on, as text (declarations print without spans)."""
    return repr((sorted(scope.resources.items()), sorted(scope.sets.items()), sorted(scope.potentials.items()),
                 sorted((k, repr(v)) for k, v in scope.sensors.items()),
                 sorted((k, repr(v)) for k, v in scope.effectors.items()),
                 sorted((k, _printed(v)) for k, v in scope.defs.items()),
                 sorted((k, _printed(v)) for k, v in scope.consts.items()), sorted(scope.spaces.items())))


# ``fmt(node)`` by identity: the vocabulary's definitions, and the editor's unchanged statements,
# are the same objects from one check to the next, and printing them all was most of a re-check's
# fingerprint.
_printed = IdentityMemo(fmt, limit=16384)


# ---- the check ``cbl check`` runs ------------------------------------------------------------------


def check_class_overlaps(classes: dict[str, Pattern], ctx) -> None:
    """Warn about a class that no well-typed controller matches, and about two classes of one
    file that share a controller (eq. 6.15), with a witness and help that fits the pair."""
    live = []
    for name, p in classes.items():
        if members(p, ctx.scope) is None:
            ctx.report("class-empty", f"class {name} matches no well-typed controller", ctx.scope.classes[name].span,
                       "check the pattern's names and resource lists against the vocabulary "
                       "(`cbl check --expr` shows how a controller expands)", severity="warning")
        else:
            live.append(name)
    for a, b in itertools.combinations(live, 2):
        d = decide(classes[a], classes[b], ctx.scope)
        if d.shared is None:
            continue
        message, hint = _overlap_text(d)
        da, db = ctx.scope.classes[a], ctx.scope.classes[b]
        ctx.report("class-overlap", message, db.span, hint, severity="warning")
        ctx.diags[-1] = dataclasses.replace(ctx.diags[-1], labels=(Label(da.span, f"class {a} is defined here"),))


def _overlap_text(d: Decision) -> tuple[str, str]:
    a, b, w = d.a, d.b, d.shared
    if d.relation == "equal":
        return (f"classes {a} and {b} have the same members, e.g. {w}", "remove one of the two classes")
    if d.relation == "subset":
        return (f"class {a} lies inside class {b}: every member of {a}, e.g. {w}, is also in {b}",
                f"make {b} exclude {a}'s members ({d.b_only} is in {b} only), or drop {a}")
    if d.relation == "superset":
        return (f"class {b} lies inside class {a}: every member of {b}, e.g. {w}, is also in {a}",
                f"make {a} exclude {b}'s members ({d.a_only} is in {a} only), or drop {b}")
    if d.relation == "overlap":
        return (f"classes {a} and {b} overlap: both contain {w}",
                "narrow one pattern so that it falls in one class, e.g. use '_' (exactly one reference) "
                "instead of 'Xi*' inside a reference's parentheses")
    return (f"classes {a} and {b} overlap: both contain {w}",
            f"{d.a_only} is in {a} only and {d.b_only} in {b} only; narrow one pattern so that {w} falls in one "
            "class, e.g. use '_' (exactly one reference) instead of 'Xi*' inside a reference's parentheses")


__all__ = ["BUDGET", "UNKNOWN", "Decision", "Universe", "Witness", "check_class_overlaps", "decide", "members",
           "overlap"]
