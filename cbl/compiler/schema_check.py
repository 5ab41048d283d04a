"""The rules of a ``schema`` declaration (eq. 6.1, 6.15-6.23, 7.19-7.26), one pass of ``cbl check``.

A schema names classes of the file in bit order, an abstract policy pi', absorbing states, a
context and the instantiations of each class. T' is the default of eq. 7.24 for every schema:
T'(s', R) = s' | bit(R), each action sets its class's bit and keeps every earlier bit. The rules,
each a located diagnostic naming both sides:

- the classes of a schema are disjoint (eq. 6.15), decided by the one exact overlap decision
  (``cbl.compiler.overlap.decide``: exact over tokens, then over its stated universe of
  well-typed controllers), with a type-checked witness controller;
- every instantiation falls in exactly the class it is listed under (eq. 6.17). Its parameters
  are bound to the middle of their ranges for the test (the classes' patterns match token
  sequences in which a reference is one ``_``, so any value in range gives the same answer). A
  macro action's last step must be in the listed class, its other steps in that class or in
  none of the schema's classes (the last step is what sets the class's bit);
- the policy names classes of the schema and states of its width; every state reached from the
  start by pi' and T' has a policy entry or is absorbing, and no entry takes a class whose bit
  is already set; entries never reached are warnings, as is an absorbing state never reached;
- parameter ranges are finite and non-empty; context entries are sensor transforms of declared
  resources; every class the policy uses has at least one instantiation.

A schema that passes becomes a ``TypedSchema`` in ``CheckResult.schemas``.
"""

from __future__ import annotations

import dataclasses
import itertools
import math

from cbl.compiler import ast, refs
from cbl.compiler.check import CheckResult, Ctx, _step_clauses_fit, check_executable
from cbl.compiler.diagnostics import Label, error, warning
from cbl.compiler.expand import expand
from cbl.compiler.format import fmt, number_text
from cbl.compiler.names import did_you_mean
from cbl.compiler.overlap import decide
from cbl.compiler.patterns import Pattern
from cbl.compiler.typed_schema import TypedContextFeature, TypedInstantiation, TypedRange, TypedSchema


def check_schemas(module: ast.Module, ctx: Ctx, result: CheckResult) -> None:
    """Check every schema of the module; the ones without errors go to ``result.schemas``."""
    first: dict[str, ast.SchemaDecl] = {}
    for st in module.statements:
        if not isinstance(st, ast.SchemaDecl):
            continue
        if st.name in first:
            ctx.diags.append(error("duplicate", f"schema '{st.name}' is already declared", st.name_span,
                                   "choose another name", labels=(Label(first[st.name].name_span,
                                                                        "first declared here"),)))
            continue
        first[st.name] = st
        typed = _SchemaChecker(st, ctx, result.classes).run()
        if typed is not None:
            result.schemas[st.name] = typed


class _SchemaChecker:
    """The rules applied to one schema, in the order the module docstring lists them."""

    def __init__(self, st: ast.SchemaDecl, ctx: Ctx, compiled: dict[str, Pattern]):
        self.st, self.ctx, self.compiled = st, ctx, compiled
        self.errors = 0

    # reporting -----------------------------------------------------------------------------
    def error(self, code: str, message: str, span: ast.Span, hint: str | None = None, labels=(), notes=()):
        self.errors += 1
        self.ctx.diags.append(error(code, message, span, hint, labels=tuple(labels), notes=tuple(notes)))

    def warning(self, code: str, message: str, span: ast.Span, hint: str | None = None, labels=()):
        self.ctx.diags.append(warning(code, message, span, hint, labels=tuple(labels)))

    def class_label(self, name: str) -> tuple[Label, ...]:
        decl = self.ctx.scope.classes.get(name)
        return (Label(decl.span, f"class {name} is defined here"),) if decl is not None else ()

    # the pass ------------------------------------------------------------------------------
    def run(self) -> TypedSchema | None:
        st = self.st
        errors_before = sum(d.is_error for d in self.ctx.diags)
        self.names = self.check_classes()
        self.width = len(self.names)
        self.check_disjoint()
        policy, rules = self.check_policy()
        absorbing = self.check_absorbing(rules)
        start = self.check_start()
        instantiations = self.check_instances()
        self.check_policy_instances(rules, instantiations)
        graded = self.check_graded()
        context = self.check_context()
        chain = self.walk(policy, rules, absorbing, start) if self.names and policy else ()
        if self.errors or sum(d.is_error for d in self.ctx.diags) > errors_before:
            return None
        return TypedSchema(
            name=st.name, classes=tuple(n.name for n in self.names),
            patterns={n.name: self.compiled[n.name].text for n in self.names},
            policy={self.bits(s): c for s, c in policy.items()},
            absorbing=tuple(self.bits(s) for s in absorbing), start=None if start is None else self.bits(start),
            context=context, instantiations=instantiations, graded=graded,
            chain=tuple(self.bits(s) for s in chain), source=st)

    def bits(self, state: int) -> str:
        """A state as eq. 6.21 prints it: the last class first."""
        return format(state, f"0{self.width}b")

    def order_text(self) -> str:
        return " ".join(n.name for n in reversed(self.names))

    # classes in bit order (eq. 6.21) and their disjointness (eq. 6.15) ------------------------
    def check_classes(self) -> list[ast.SchemaName]:
        entries = self.st.of(ast.SchemaClasses)
        if not entries:
            self.error("schema-structure", f"schema {self.st.name} lists no classes", self.st.name_span,
                       "write the classes in bit order, the first is bit 0: classes track, reach, grasp (eq. 7.21)")
            return []
        for extra in entries[1:]:
            self.error("schema-structure", f"schema {self.st.name} lists its classes twice", extra.span,
                       "list every class once, in one `classes` entry (their order is the bit order)",
                       labels=(Label(entries[0].span, "the classes are first listed here"),))
        out, seen = [], {}
        for n in entries[0].names:
            if n.name in seen:
                self.error("schema-structure", f"class {n.name} is listed twice in the bit order of schema "
                           f"{self.st.name}", n.span, "each class is one bit: list it once",
                           labels=(Label(seen[n.name].span, "first listed here"),))
                continue
            seen[n.name] = n
            out.append(n)  # a broken class still holds its bit, so later entries are not reported again
            if n.name not in self.ctx.scope.classes:
                self.error("unknown-name", f"unknown class '{n.name}'", n.span,
                           did_you_mean(n.name, self.ctx.scope.classes) or f"declare it: class {n.name} = PATTERN")
            elif n.name not in self.compiled:
                self.errors += 1  # its pattern is broken: already reported at the class
        return out

    def live(self) -> list[ast.SchemaName]:
        """The listed classes whose patterns compiled."""
        return [n for n in self.names if n.name in self.compiled]

    def check_disjoint(self) -> None:
        """eq. 6.15: no controller is in two classes of the schema (the one exact decision)."""
        for a, b in itertools.combinations(self.live(), 2):
            d = decide(self.compiled[a.name], self.compiled[b.name], self.ctx.scope)
            labels = self.class_label(a.name) + self.class_label(b.name)
            if d.shared is not None:
                self.error("schema-overlap", f"classes {a.name} and {b.name} of schema {self.st.name} overlap: "
                           f"both contain {d.shared}", b.span,
                           f"narrow {a.name} or {b.name} so that {d.shared} falls in one class: the classes of a "
                           "schema must be disjoint (eq. 6.15), or each controller would be two abstract actions",
                           labels=labels)

    # states, pi' and the absorbing states ------------------------------------------------------
    def state(self, b: ast.BitState, what: str) -> int | None:
        text = b.bits
        if not self.names:
            return None
        if set(text) - {"0", "1"} or len(text) != self.width:
            why = "is not a bit string" if set(text) - {"0", "1"} else f"has {len(text)} bits"
            self.error("schema-state", f"{what} {text} {why}, but schema {self.st.name} has {self.width} classes",
                       b.span, f"write {self.width} bits, one per class, the last class first ({self.order_text()}), "
                       f"e.g. {'0' * self.width}")
            return None
        return int(text, 2)

    def check_policy(self) -> tuple[dict[int, str], dict[int, ast.PolicyRule]]:
        policy: dict[int, str] = {}
        rules: dict[int, ast.PolicyRule] = {}
        names = [n.name for n in self.names]
        for entry in self.st.of(ast.SchemaPolicy):
            for r in entry.rules:
                s = self.state(r.state, "policy state")
                if r.cls.name not in names:
                    where = ("is a class of the file but not of this schema" if r.cls.name in self.ctx.scope.classes
                             else "is not a class")
                    self.error("schema-policy", f"the policy takes {r.cls.name} in state {r.state.bits}, but "
                               f"{r.cls.name} {where} (schema {self.st.name} has {', '.join(names) or 'no classes'})",
                               r.cls.span, did_you_mean(r.cls.name, names) or f"add {r.cls.name} to `classes`",
                               labels=self.class_label(r.cls.name))
                    continue
                if s is None:
                    continue
                if s in rules:
                    self.error("schema-policy", f"state {r.state.bits} has two policy entries: {rules[s].cls.name} "
                               f"and {r.cls.name}", r.span, "pi' is a function: give each state one class",
                               labels=(Label(rules[s].span, "first entry"),))
                    continue
                policy[s], rules[s] = r.cls.name, r
        if not policy and self.names:
            self.error("schema-policy", f"schema {self.st.name} has no policy", self.st.name_span,
                       "write pi' as `policy 000 -> track, 001 -> reach, ...` (eq. 7.22)")
        return policy, rules

    def check_absorbing(self, rules: dict[int, ast.PolicyRule]) -> set[int]:
        out: set[int] = set()
        entries = self.st.of(ast.SchemaAbsorbing)
        if not entries and self.names:
            self.error("schema-structure", f"schema {self.st.name} has no absorbing state", self.st.name_span,
                       f"write the state that ends a trial, e.g. absorbing {'1' * self.width}")
        for entry in entries:
            for b in entry.states:
                s = self.state(b, "absorbing state")
                if s is None:
                    continue
                if s in rules:
                    self.error("schema-policy", f"absorbing state {b.bits} has a policy entry "
                               f"({b.bits} -> {rules[s].cls.name})", rules[s].span,
                               "a trial ends in an absorbing state: drop the entry or the absorbing state",
                               labels=(Label(b.span, "declared absorbing here"),))
                out.add(s)
        return out

    def check_start(self) -> int | None:
        entries = self.st.of(ast.SchemaStart)
        for extra in entries[1:]:
            self.error("schema-structure", f"schema {self.st.name} has two start states", extra.span,
                       "a trial starts in one state", labels=(Label(entries[0].span, "first start state"),))
        return self.state(entries[0].state, "start state") if entries else None

    def walk(self, policy, rules, absorbing, start) -> tuple[int, ...]:
        """Follow pi' and T' (eq. 7.24) from the start; report where the walk breaks and the
        entries and absorbing states it never reaches."""
        state = 0 if start is None else start
        chain, came_from, errors_before = [], None, self.errors
        while True:
            chain.append(state)
            if state in absorbing:
                break
            cls = policy.get(state)
            if cls is None:
                if came_from is None:
                    span, how = (self.st.of(ast.SchemaStart)[0].span if start is not None else self.st.name_span,
                                 "is the start state")
                else:
                    span, how = came_from.span, (f"is reached from {came_from.state.bits} by {came_from.cls.name} "
                                                 f"(T' sets {came_from.cls.name}'s bit)")
                self.error("schema-policy", f"state {self.bits(state)} {how}, but has no policy entry and is not "
                           "absorbing", span, f"add `{self.bits(state)} -> CLASS` to the policy or "
                           f"`absorbing {self.bits(state)}`")
                break
            nxt = state | (1 << [n.name for n in self.names].index(cls))
            if nxt == state:
                self.error("schema-policy", f"the policy takes {cls} in state {self.bits(state)}, whose {cls} bit is "
                           "already set: T' leaves the state unchanged and the trial never ends", rules[state].span,
                           f"take a class whose bit is clear in {self.bits(state)}")
                break
            came_from, state = rules[state], nxt
        if self.errors > errors_before:
            return tuple(chain)  # what the walk never reached follows from the break just reported
        seen = set(chain)
        for s, r in sorted(rules.items()):
            if s not in seen:
                self.warning("schema-policy", f"policy entry {r.state.bits} -> {r.cls.name} is never reached from "
                             f"the start ({self.bits(chain[0])}) by pi' and T'", r.span,
                             "drop it, or change the entries before it so that the walk reaches it")
        for entry in self.st.of(ast.SchemaAbsorbing):
            for b in entry.states:
                if b.bits.isdigit() and len(b.bits) == self.width and int(b.bits, 2) not in seen:
                    self.warning("schema-policy", f"absorbing state {b.bits} is never reached from the start by "
                                 "pi' and T'", b.span, f"the walk visits {', '.join(self.bits(s) for s in chain)}")
        return tuple(chain)

    # instantiations (eq. 6.6, 6.17) -----------------------------------------------------------
    def check_instances(self) -> dict[str, tuple[TypedInstantiation, ...]]:
        names = [n.name for n in self.names]
        out: dict[str, list[TypedInstantiation]] = {}
        keys: dict[str, ast.SchemaInstance] = {}
        for en in self.st.of(ast.SchemaInstance):
            if en.cls.name not in names:
                where = ("is a class of the file but not of this schema" if en.cls.name in self.ctx.scope.classes
                         else "is not a class")
                self.error("schema-instance", f"an instantiation is listed under {en.cls.name}, which {where}",
                           en.cls.span, did_you_mean(en.cls.name, names) or f"add {en.cls.name} to `classes`")
                continue
            ranges = self.check_ranges(en)
            if ranges is None:
                continue
            typed = self.check_instance(en, ranges)
            if typed is None:
                continue
            if typed.key in keys:
                self.error("schema-instance", f"two instantiations of schema {self.st.name} are both {typed.key}",
                           en.span, "give each a distinct label: `CLASS <- LABEL: ...`",
                           labels=(Label(keys[typed.key].span, "first here"),))
                continue
            keys[typed.key] = en
            out.setdefault(en.cls.name, []).append(typed)
        return {c: tuple(v) for c, v in out.items()}

    def check_ranges(self, en: ast.SchemaInstance) -> tuple[TypedRange, ...] | None:
        out, seen, ok = [], set(), True
        used = set().union(*(_names_in(s) for s in en.steps)) if en.steps else set()
        for r in en.params:
            if r.name in seen:
                self.error("schema-range", f"parameter {r.name} is declared twice", r.span)
                ok = False
                continue
            seen.add(r.name)
            low, high = self.bound(r.low, r, "lower"), self.bound(r.high, r, "upper")
            if low is None or high is None:
                ok = False
                continue
            if low > high:
                self.error("schema-range", f"parameter {r.name}: the range [{low:.6g}, {high:.6g}] is empty (its lower "
                           "bound is above its upper bound)", r.span, f"swap the bounds: {r.name} in "
                           f"[{fmt(r.high)}, {fmt(r.low)}]")
                ok = False
                continue
            if r.name not in used:
                self.warning("schema-range", f"parameter {r.name} is not used by any step of this instantiation",
                             r.span, "use it in a step's reference, or drop it")
            out.append(TypedRange(r.name, low, high))
        return tuple(out) if ok else None

    def bound(self, expr, r: ast.ParamRangeDecl, which: str) -> float | None:
        t = refs.infer(expr, self.ctx)
        if t is None:
            self.errors += 1
            return None
        if t.value is None or len(t.value) != 1:
            self.error("schema-range", f"the {which} bound of {r.name}, {fmt(expr)}, is not a number", expr.span,
                       "bounds are numbers or constants: theta in [0, pi / 2]")
            return None
        v = float(t.value[0])
        if not math.isfinite(v):
            self.error("schema-range", f"the {which} bound of {r.name} is {v}: ranges must be finite", expr.span,
                       "the learner draws parameters uniformly over the range: give finite bounds")
            return None
        return v

    def check_instance(self, en: ast.SchemaInstance, ranges: tuple[TypedRange, ...]) -> TypedInstantiation | None:
        """Type-check each step with the parameters bound to the middle of their ranges, then the
        class membership of eq. 6.17."""
        if en.cls.name not in self.compiled:
            return None  # the class is broken: reported where it is declared
        values = {r.name: r.representative for r in ranges}
        expanded = []
        for step in en.steps:
            e = self.check_step(_bind(step, values))
            if e is None:
                return None
            expanded.append(e)
        names = [n.name for n in self.live()]
        bound = (f"with {', '.join(f'{k} = {v:.4g}' for k, v in values.items())}, the middle of each range"
                 if values else None)
        for i, (step, e) in enumerate(zip(en.steps, expanded)):
            inside = [n for n in names if self.compiled[n].matches(e)]
            last = i == len(en.steps) - 1
            if inside == [en.cls.name] or (not last and not inside):
                continue
            if len(inside) > 1 and en.cls.name in inside:
                continue  # the classes overlap: reported once, at the classes (eq. 6.15)
            what = fmt(step.controller)
            if len(en.steps) > 1:
                what = f"step {i + 1} of this macro action, {what},"
            if inside:
                where = f"class {inside[0]}" if len(inside) == 1 else "classes " + " and ".join(inside)
            else:
                others = [n for n, p in self.compiled.items() if n not in names and p.matches(e)]
                where = f"no class of schema {self.st.name}" + (f" (it is in class {others[0]}, which the schema "
                                                               "does not list)" if others else "")
            listed = "" if last else " (a macro action's earlier steps may be in no class of the schema, not another)"
            self.error("schema-instance", f"{what} is in {where}, but is listed as an instantiation of "
                       f"{en.cls.name}{listed}", step.controller.span,
                       f"list it under {inside[0]}" if len(inside) == 1 else
                       f"check {what} against the pattern of class {en.cls.name}",
                       labels=self.class_label(en.cls.name) + tuple(l for n in inside for l in self.class_label(n)),
                       notes=(f"parameters bound for the test: {bound}",) if bound else ())
            return None
        steps = tuple(fmt(s)[len("run "):] for s in en.steps)
        return TypedInstantiation(en.label or " then ".join(steps), steps, ranges, en)

    def check_step(self, step: ast.RunStep):
        """A step checks as a ``run`` step does (check.check_steps); its expansion, or None."""
        ctx = self.ctx
        before = sum(d.is_error for d in ctx.diags)
        e = expand(step.controller, ctx.scope, ctx.diags)
        typed = ctx.controller(e) if e is not None else None
        for clause in (step.until, step.holding):
            if clause is None or (isinstance(clause, ast.Name) and clause.name == "converged"):
                continue
            c = expand(clause, ctx.scope, ctx.diags)
            if c is None or ctx.objective(c) is None:
                typed = None
        if typed is None or not _step_clauses_fit(step, ctx) or not check_executable(typed, step.controller, ctx):
            if sum(d.is_error for d in ctx.diags) == before:
                self.error("internal", f"{fmt(step.controller)} could not be checked and no reason was found "
                           "(a bug in cbl)", step.span)
            self.errors += 1
            return None
        return e

    def check_policy_instances(self, rules: dict[int, ast.PolicyRule], inst: dict) -> None:
        listed = {en.cls.name for en in self.st.of(ast.SchemaInstance)}
        for r in rules.values():
            if r.cls.name not in listed:
                self.error("schema-policy", f"the policy takes {r.cls.name} in state {r.state.bits}, but class "
                           f"{r.cls.name} has no instantiation", r.cls.span,
                           f"add one: {r.cls.name} <- CONTROLLER (g^-1({r.cls.name}), eq. 6.6)")
                listed.add(r.cls.name)  # once per class

    # graded classes and the context (section 7.2.3) ------------------------------------------
    def check_graded(self) -> dict[str, float]:
        out: dict[str, float] = {}
        names = [n.name for n in self.names]
        for g in self.st.of(ast.SchemaGraded):
            if g.cls.name not in names:
                self.error("schema-structure", f"graded class {g.cls.name} is not a class of schema {self.st.name}",
                           g.cls.span, did_you_mean(g.cls.name, names))
            elif not (math.isfinite(g.e0) and g.e0 > 0):
                self.error("schema-structure", f"graded class {g.cls.name}: e0 must be positive, not "
                           f"{number_text(g.e0)}", g.span, "e0 is the error at which the outcome is 1/2")
            elif g.cls.name in out:
                self.error("schema-structure", f"class {g.cls.name} is graded twice", g.span)
            else:
                out[g.cls.name] = g.e0
        return out

    def check_context(self) -> tuple[TypedContextFeature, ...]:
        out, seen = [], set()
        for entry in self.st.of(ast.SchemaContext):
            for f in entry.features:
                if f.name in seen:
                    self.error("schema-context", f"context feature {f.name} is declared twice", f.span)
                    continue
                seen.add(f.name)
                s = f.sensor
                if not (isinstance(s, ast.Transform) and s.is_sensor):
                    self.error("schema-context", f"context feature {f.name} is {fmt(s)}, not a sensor transform",
                               s.span, "the context is read from sensor transforms once the first action has "
                               "converged (section 7.2.3), e.g. sigma_cent3(cam_l, cam_r)")
                    continue
                t = refs.infer(s, self.ctx)
                if t is None:
                    self.errors += 1
                    continue
                size = t.type.size
                if size is None:
                    self.error("schema-context", f"context feature {f.name}, {fmt(s)}, yields {t.type.describe()}: "
                               "not a fixed number of values", s.span, "use a sensor with a fixed size")
                    continue
                if f.scale is not None and not (math.isfinite(f.scale) and f.scale > 0):
                    self.error("schema-context", f"context feature {f.name}: scale must be positive, not "
                               f"{number_text(f.scale)}", f.span, "scale is the difference that counts as distance 1")
                    continue
                out.append(TypedContextFeature(f.name, fmt(s), size, t.type.kind, f.scale))
        return tuple(out)


def _bind(node, values: dict[str, float]):
    """``node`` with each parameter name replaced by its value, spans kept (the membership test
    of eq. 6.17 binds each parameter to one representative value)."""
    if not values:
        return node
    if isinstance(node, ast.Name) and node.name in values:
        return ast.Number(values[node.name], node.span)
    if isinstance(node, tuple):
        return tuple(_bind(x, values) for x in node)
    if not dataclasses.is_dataclass(node) or isinstance(node, ast.Span):
        return node
    changes = {}
    for f in dataclasses.fields(node):
        v = getattr(node, f.name)
        if isinstance(v, tuple) or (dataclasses.is_dataclass(v) and not isinstance(v, ast.Span)):
            changes[f.name] = _bind(v, values)
    return dataclasses.replace(node, **changes)


def _names_in(node) -> set[str]:
    """The names (constants, parameters) an expression or step mentions."""
    if isinstance(node, ast.Name):
        return {node.name}
    if isinstance(node, tuple):
        return set().union(*(_names_in(x) for x in node)) if node else set()
    if not dataclasses.is_dataclass(node) or isinstance(node, ast.Span):
        return set()
    return set().union(*(_names_in(getattr(node, f.name)) for f in dataclasses.fields(node)))
