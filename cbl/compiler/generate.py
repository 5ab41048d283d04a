"""Well-typed controllers generated from a vocabulary: witnesses for class overlaps, inputs for
property tests and the benchmark.

Generation is deterministic: the same scope gives the same candidates in the same order.
"""

from __future__ import annotations

import itertools
import random

from cbl.compiler import refs
from cbl.compiler.check import Ctx
from cbl.compiler.expand import expand
from cbl.compiler.names import Scope
from cbl.compiler.parse import ParseFailed, parse_expr


def resource_lists(scope: Scope) -> dict[str, list[str]]:
    """Resource-list texts by the kind of their resources: singles, pairs, a few triples."""
    by_kind: dict[str, list[str]] = {}
    for kind in scope.kinds:
        names = [r.name for r in scope.resources.values() if r.kind == kind]
        lists = [f"({n})" for n in names]
        plain = [r.name for r in scope.resources.values() if r.kind == kind and not r.is_virtual]
        lists += [f"({a}, {b})" for a, b in itertools.combinations(names, 2)][:40]
        lists += [f"({', '.join(plain[i:i + 3])})" for i in range(0, max(0, len(plain) - 2), 3)]
        lists += ["({" + ", ".join(r.members) + "})" for r in scope.resources.values()
                  if r.kind == kind and r.is_virtual]
        by_kind[kind] = lists
    return by_kind


def _constant(count: int, dim: int, rng: random.Random) -> str:
    def vec():
        return "[" + ", ".join(f"{rng.uniform(-0.5, 0.5):.2f}" for _ in range(dim)) + "]"

    return ", ".join(vec() for _ in range(count)) if dim > 1 else ", ".join(f"{rng.uniform(0, 1):.2f}"
                                                                          for _ in range(count))


class TypeOracle:
    """Type-checks controller texts against a scope without keeping diagnostics: the checker
    of ``cbl check`` itself, so what it accepts is what ``cbl check`` accepts."""

    def __init__(self, scope: Scope):
        self.scope = scope
        self.ctx = Ctx(scope, [], {"<generated>"})
        self.last_codes: set[str] = set()
        for name, decl in scope.consts.items():
            t = refs.infer(decl.value, self.ctx)
            if t is not None and t.value is not None:
                self.ctx.constants[name] = (t.value, t.type)

    def checked(self, text: str):
        """(expanded, typed) for a well-typed controller text, else None; ``last_codes`` says why not."""
        self.last_codes = set()
        try:
            e = parse_expr(text, "<generated>")
        except ParseFailed:
            self.last_codes = {"syntax"}
            return None
        self.ctx.diags = []
        x = expand(e, self.scope, self.ctx.diags)
        t = self.ctx.controller(x) if x is not None else None
        if t is None or self.ctx.diags:
            self.last_codes = {d.code for d in self.ctx.diags}
            return None
        return x, t

    def typed(self, text: str):
        """The typed controller of a well-typed text, else None."""
        r = self.checked(text)
        return None if r is None else r[1]

    def typed_node(self, node):
        """The typed controller of a controller tree (unexpanded calls allowed), else None."""
        self.ctx.diags = []
        x = expand(node, self.scope, self.ctx.diags)
        t = self.ctx.controller(x) if x is not None else None
        return None if t is None or self.ctx.diags else t


def _reference_pool(scope: Scope, lists: dict[str, list[str]], rng) -> list[str]:
    pool = ["0.5", "0.1, 0.2", "[0.45, -0.2, 0.1]", "[0.45, -0.2, 0.1], [0.45, -0.1, 0.1]",
            "[0.4, -0.2, 0.1], [0.4, -0.1, 0.1], [0.5, -0.1, 0.1]", "[0.0, 1.0]", "pi / 2"]
    cams = lists.get("camera", [])
    for sname, decls in scope.sensors.items():
        for d in decls:
            kinds = {k for p in d.params for k in p.kinds}
            for kind in kinds:
                for lst in lists.get(kind, [])[:3]:
                    pool.append(f"{sname}{lst}")
    if cams:
        pool.append("sigma_cent3(cam_l, cam_r) +- 0.5 * sigma_maj3(cam_l, cam_r)" if "cam_l" in scope.resources
                    else pool[0])
    return pool


def candidate_controllers(scope: Scope, budget: int = 1500, seed: int = 0):
    """Yield (canonical text, expanded tree) for up to ``budget`` well-typed controllers.

    Candidates: every defined controller over every fitting resource list with references
    from a pool of constants, sensor references and controller references; primitives over
    matching sensor and effector transforms; and subject-to pairs of executable ones.
    Resource lists that fail for another reason than the reference are not retried with
    other references, which keeps the search to a few thousand type checks.
    """
    rng = random.Random(seed)
    lists = resource_lists(scope)
    found = _Candidates(TypeOracle(scope), budget)
    pool = _reference_pool(scope, lists, rng)
    for phase in (_defined_controllers, _primitives):
        phase(found, scope, lists, pool)
    _subject_to_pairs(found, rng)
    for text, x, _ in found.made:
        yield text, x


class _Candidates:
    """The controllers found so far, in the order found; each text is type-checked once."""

    def __init__(self, checker: TypeOracle, budget: int):
        self.checker, self.budget = checker, budget
        self.made: list[tuple[str, object, object]] = []
        self.seen: set[str] = set()

    def offer(self, text: str):
        """(expanded, typed) if ``text`` is new, within the budget and well typed, else None."""
        if text in self.seen or len(self.made) >= self.budget:
            return None
        self.seen.add(text)
        r = self.checker.checked(text)
        if r is not None:
            self.made.append((text, r[0], r[1]))
        return r


def _defined_controllers(found: _Candidates, scope: Scope, lists, pool) -> None:
    """Every defined controller over fitting resource lists, with a few references each."""
    grav = [r.name for r in scope.resources.values() if r.kind in scope.sensor_only_kinds()]
    for name, d in scope.defs.items():
        bars = [lst for kind_lists in lists.values() for lst in kind_lists] if d.bar else [""]
        attempts = wins = 0
        for bar in bars:
            if attempts > PER_DEF_ATTEMPTS or wins > PER_DEF_WINS:
                break
            hats = [None]
            if d.hat and grav and bar:
                hats.append(bar[:-1] + f", {grav[0]})")
            for hat in hats:
                head = name + (f"|{bar}" if bar else "") + (f"^{hat}" if hat else "")
                if not d.params:
                    attempts += 1
                    wins += found.offer(head) is not None
                    continue
                refs = ([f"pi_gx|{bar}"] if "pi_gx" in scope.defs and bar else []) + pool
                tried, won = _with_references(found, head, refs)
                attempts, wins = attempts + tried, wins + won


def _with_references(found: _Candidates, head: str, refs) -> tuple[int, int]:
    """Offer ``head(ref)`` for the references in turn until two check or the resource list itself
    does not fit; (attempts, successes)."""
    attempts = wins = 0
    for ref in refs:
        attempts += 1
        if found.offer(f"{head}({ref})") is not None:
            wins += 1
            if wins >= 2:
                break
        elif found.checker.last_codes - {"reference-mismatch", "type", ""}:
            break  # the resource list itself does not fit this definition
    return attempts, wins


def _primitives(found: _Candidates, scope: Scope, lists, pool) -> None:
    """Primitives: a potential with a matching sensor and effector over one resource list."""
    contact_lists = lists.get("contact", [])
    for pot, domains in scope.potentials.items():
        wins = 0
        for sname, sdecls in scope.sensors.items():
            if not any(sd.range.name in domains for sd in sdecls):
                continue
            for ename in scope.effectors:
                for lst in (contact_lists[:12] + lists.get("head", []) + lists.get("joints", [])[:2]):
                    if wins > PER_DEF_WINS:
                        break
                    base = f"{pot}|{ename}{lst}^{sname}{lst}"
                    if found.offer(base) is None:
                        continue
                    wins += 1
                    for ref in pool[:8]:
                        wins += found.offer(f"{base}({ref})") is not None


def _subject_to_pairs(found: _Candidates, rng: random.Random) -> None:
    """Subject-to pairs of a sample of the executable controllers found."""
    scope = found.checker.scope
    executable = [(t, x, typed) for t, x, typed in found.made
                  if typed.output is not None and scope.spaces[typed.output.kind].actuator]
    rng.shuffle(executable)
    sample = executable[:24]
    for (a, _, _), (b, _, _) in itertools.product(sample, sample):
        if a != b:
            found.offer(f"{_group(a)} <| {_group(b)}")


PER_DEF_ATTEMPTS, PER_DEF_WINS = 120, 24


def _group(text: str) -> str:
    return f"({text})" if "<|" in text else text
