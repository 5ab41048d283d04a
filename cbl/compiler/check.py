"""Feature-checked type agreement (sections 3.1-3.4): the checking context and the passes over
declarations, objectives and steps (``cbl.compiler.passes`` runs them in order).

Rules (issue 2):
 1. a sensor transform's range matches its potential's domain (eq. 3.2);
 2. an effector transform's row space matches the potential's domain (eq. 3.4);
 3. a reference matches the potential's domain (eq. 3.5, 3.27, 3.29);
 4. the terms of a subject-to list share one output space (section 3.3, eq. 4.18);
 5. resources fit the transform, gravity only in sensors, virtual contacts of one kind (4.4.2);
 6. names are declared, definitions are called with the right arity and are not recursive,
    constants are finite.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from cbl.compiler import ast, refs
from cbl.compiler.diagnostics import Diagnostic, Label, error, warning
from cbl.compiler.expand import Expansion, call_graph_cycles, expand, names_in, walk
from cbl.compiler.format import fmt
from cbl.compiler.names import BUILTIN_CONSTANTS, Resource, Scope, did_you_mean, takes_sensors
from cbl.compiler.typed import (TypedCall, TypedConj, TypedController, TypedPrimitive, TypedSubjectTo,
                                TypedTransform)
from cbl.compiler.types import GENERIC, ValueType, kinds_agree, shapes_agree
from cbl.compiler.vocab_files import robot_vocabulary_names


@dataclass(frozen=True)
class TypedStep:
    """A checked ``run`` step. ``until`` is None for ``until converged``."""

    controller: TypedController
    until: TypedController | None
    timeout_s: float | None
    executable: bool
    source: ast.RunStep
    expanded: object = field(compare=False, default=None)
    holding: TypedController | None = None  # ``while``
    duration_s: float | None = None  # ``for``


def step_name(step) -> str | None:
    """A checked step's name: its ``until`` objective's, else its defined controller's.

    >>> from cbl.compiler.api import check_source
    >>> r = check_source("use dexter\\nobjective g = phi_fr^sigma_fr(r1, r23)\\n"
    ...                  "run pi_sgx|(r1, r23) until g timeout 2\\nrun pi_gf|(r1, r23) timeout 1\\n")
    >>> [step_name(s) for s in r.steps]
    ['g', 'pi_gf']
    """
    if isinstance(step.source.until, ast.Name):
        return step.source.until.name
    if isinstance(step.source.controller, ast.Call):
        return step.source.controller.name
    return None


@dataclass
class CheckResult:
    """What ``check`` returns: the typed program and every diagnostic, sorted by position."""

    module: ast.Module | None
    scope: Scope | None
    diagnostics: list[Diagnostic]
    steps: list[TypedStep] = field(default_factory=list)
    constants: dict[str, tuple[tuple[float, ...], ValueType]] = field(default_factory=dict)
    objectives: dict[str, TypedController] = field(default_factory=dict)
    classes: dict = field(default_factory=dict)
    scene: str | None = None
    schemas: dict = field(default_factory=dict)  # name -> TypedSchema (cbl.compiler.schema_check)
    sources: dict[str, str] = field(default_factory=dict)  # texts of the files it uses (used_files.py)

    @property
    def ok(self) -> bool:
        return not any(d.is_error for d in self.diagnostics)

    @property
    def errors(self) -> list[Diagnostic]:
        return [d for d in self.diagnostics if d.is_error]


class Ctx:
    """State shared by the passes of one check: scope, diagnostics, the expansion stack."""

    def __init__(self, scope: Scope, diags: list[Diagnostic], user_files: set[str]):
        self.scope = scope
        self.diags = diags
        self.constants: dict[str, tuple[tuple[float, ...], ValueType]] = {}
        self.stack: list[Expansion] = []
        self.user_files = user_files
        self._relocated: set = set()
        self.wildcards: set[str] = set()
        self.numbers_checked = False
        self.failed_objectives: set[str] = set()  # declared objectives that did not check  # non-finite literals already reported where written  # reference names that stand for any value (definitions.py)

    fmt = staticmethod(fmt)

    def diags_ok(self) -> bool:
        return not any(d.is_error for d in self.diags)

    def report(self, code: str, message: str, span: ast.Span, hint: str | None = None, severity="error"):
        """Report at ``span``; inside a definition, at the call the user wrote instead, with a
        note at the definition (a definition is a macro: its errors belong to the call that
        bound its parameters, and two calls are two errors)."""
        labels: tuple[Label, ...] = ()
        if self.stack:
            outer = next((x for x in self.stack if x.call.span.file in self.user_files), self.stack[0])
            chain = " -> ".join(x.call.name for x in self.stack[self.stack.index(outer):])
            message = f"{message} (in the expansion of {chain})"
            labels = (Label(span, f"in the definition of {self.stack[-1].call.name}"),)
            span = outer.call.span
            if (span, code) in self._relocated:
                return  # one error of a kind per call: the rest of the body repeats it
            self._relocated.add((span, code))
        make = error if severity == "error" else warning
        self.diags.append(make(code, message, span, hint, labels=labels))

    def use_hint(self, name: str) -> str | None:
        if name in robot_vocabulary_names() and "dexter" not in self.scope.used:
            return "add 'use dexter' at the top of the file for Dexter's resources and reach controllers"
        return None

    # resources -------------------------------------------------------------------------------
    def resource(self, arg) -> Resource | None:
        if isinstance(arg, ast.ResourceName):
            r = self.scope.resources.get(arg.name)
            if r is None:
                hint = did_you_mean(arg.name, self.scope.resources) or self.use_hint(arg.name)
                self.report("unknown-name", f"unknown resource '{arg.name}'", arg.span, hint)
            return r
        members = [self.resource(m) for m in arg.members]
        if any(m is None for m in members):
            return None
        kinds = sorted({m.kind for m in members})
        if len(kinds) > 1:
            self.report("virtual-contact", f"virtual contact {fmt_resources(arg)} mixes resource kinds "
                        f"{' and '.join(kinds)}", arg.span,
                        "a virtual contact averages resources of one kind (eq. 4.32); list them separately")
            return None
        return Resource(fmt_resources(arg), kinds[0], None, tuple(m.name for m in members))

    # transforms ------------------------------------------------------------------------------
    def transform(self, t: ast.Transform, role: str) -> TypedTransform | None:
        table = self.scope.sensors if role == "sensor" else self.scope.effectors
        decls = table.get(t.name)
        if decls is None:
            other = self.scope.effectors if role == "sensor" else self.scope.sensors
            if t.name in other:
                self.report("wrong-category", f"{t.name} is an {'effector' if role == 'sensor' else 'sensor'} "
                            f"transform, not a {role} transform", t.span)
            else:
                self.report("unknown-name", f"unknown {role} transform '{t.name}'", t.span,
                            did_you_mean(t.name, table))
            return None
        if role == "sensor" and (t.inputs or all(takes_sensors(d, self.scope) for d in decls)):
            return self._sensor_of_sensors(t, decls)
        resources = [self.resource(r) for r in t.resources]
        if any(r is None for r in resources):
            return None
        names = [r.name for r in resources]
        repeated = sorted({n for n in names if names.count(n) > 1})
        if repeated:
            self.report("repeated-resource", f"{t.name} lists {repeated[0]} twice", t.span,
                        f"list each resource once: {t.name}({', '.join(dict.fromkeys(names))})", severity="warning")
        for decl in decls:
            if match_params(decl.params, [r.kind for r in resources]):
                if role == "sensor":
                    return TypedTransform(t.name, tuple(resources), space_type(decl.range, resources, self.scope),
                                          None, t.span)
                return TypedTransform(t.name, tuple(resources), space_type(decl.rows, resources, self.scope),
                                      space_type(decl.output, resources, self.scope), t.span)
        self._no_overload(t, role, decls, resources)
        return None

    def _sensor_of_sensors(self, t: ast.Transform, decls) -> TypedTransform | None:
        """A sensor applied to sensors' values (eq. 7.2): each argument is checked as a sensor, and
        the spaces they yield select the overload, as resource kinds do for the others."""
        wanted = [d for d in decls if takes_sensors(d, self.scope)]
        example = ", ".join(d.params[0].kinds[0] for d in wanted[:1])
        if not t.inputs:
            self.report("sensor-mismatch", f"{t.name} takes sensor transforms as arguments, not resources",
                        t.span, f"{t.name} combines sensors' values: write e.g. "
                        "sigma_tri(sigma_cent2(cam_l), sigma_cent2(cam_r)) (eq. 7.2)")
            return None
        if not wanted:
            self.report("sensor-mismatch", f"{t.name} takes resources, not sensor transforms", t.span,
                        _resource_hint(decls, self.scope))
            return None
        inputs = [self.transform(x, "sensor") for x in t.inputs]
        if any(x is None for x in inputs):
            return None
        spaces = [x.type.kind for x in inputs]
        resources = tuple(r for x in inputs for r in x.resources)
        for decl in wanted:
            if match_params(decl.params, spaces):
                return TypedTransform(t.name, resources, space_type(decl.range, list(resources), self.scope),
                                      None, t.span, tuple(inputs))
        accepted = " or ".join("(" + ", ".join("|".join(p.kinds) for p in d.params) + ")" for d in wanted)
        got = ", ".join(f"{fmt(x)} ({k})" for x, k in zip(t.inputs, spaces))
        self.report("sensor-mismatch", f"sensor {t.name} takes sensors that yield {accepted}, not {got}", t.span,
                    f"each argument of {t.name} is a sensor transform that yields {example}")
        return None

    def _no_overload(self, t, role, decls, resources):
        sensor_only = self.scope.sensor_only_kinds()
        bad = next((r for r in resources if r.kind in sensor_only), None)
        if role == "effector" and bad is not None:
            self.report("resource-kind", f"effector {t.name} cannot actuate {bad.kind} resource {bad.name}",
                        t.span, f"{bad.name} is a sensor-only virtual contact (section 4.4.2): "
                        "use it in the sensor transform only")
            return
        accepted = " or ".join("(" + ", ".join("|".join(p.kinds) + p.quantifier for p in d.params) + ")"
                               for d in decls)
        got = ", ".join(f"{r.name} ({r.kind})" for r in resources)
        self.report("resource-kind", f"{role} {t.name} takes {accepted}, not {got}", t.span,
                    _resource_hint(decls, self.scope))

    # controllers -----------------------------------------------------------------------------
    def controller(self, e) -> TypedController | None:
        if isinstance(e, ast.Primitive):
            return self.primitive(e)
        if isinstance(e, Expansion):
            self.stack.append(e)
            try:
                body = self.controller(e.body)
            finally:
                self.stack.pop()
            return None if body is None else TypedCall(e.call.name, body, e.call.span)
        if isinstance(e, ast.SubjectTo):
            return self.subject_to(e)
        if isinstance(e, ast.Conj):
            terms = [self.objective(t) for t in e.terms]
            return None if any(t is None for t in terms) else TypedConj(tuple(terms), e.span)
        what = _describe_expr(e)
        self.report("not-controller", f"expected a controller, found {what}", e.span,
                    "a controller is potential|effector^sensor(reference) or a defined controller pi_*")
        return None

    def objective(self, e) -> TypedController | None:
        if isinstance(e, ast.Name):
            decl = self.scope.objectives.get(e.name)
            if decl is None:
                self.report("unknown-name", f"unknown objective '{e.name}'", e.span,
                            did_you_mean(e.name, self.scope.objectives) or "declare it with 'objective NAME = ...'")
                return None
            if e.name in self.failed_objectives:
                return None  # its declaration's error is reported once, at the declaration
            # expanded as its declaration was (check_objectives): sets spread everywhere in it,
            # the sensors of its references included, and its calls expanded
            e = expand(decl.objective, self.scope, self.diags, check_arguments=True)
            return self.objective(e) if e is not None else None
        if isinstance(e, ast.Conj):
            terms = [self.objective(t) for t in e.terms]
            return None if any(t is None for t in terms) else TypedConj(tuple(terms), e.span)
        if isinstance(e, (ast.Primitive, Expansion, ast.SubjectTo)):
            return self.controller(e)
        self.report("not-objective", f"expected an objective, found {_describe_expr(e)}", e.span,
                    "an objective is a potential with a sensor: phi_f^sigma_f(left, right)(sigma_c(left, right))")
        return None

    def _resources_known(self, p: ast.Primitive) -> bool:
        """Report every unknown resource of a primitive once, at its first occurrence (the
        effector comes first in the text: ``tau_p(r9)^sigma_p(r9)`` points at the first r9)."""
        seen: set[str] = set()
        for t in (p.effector, p.sensor):
            for node in walk(t.resources if t is not None else ()):
                if isinstance(node, ast.ResourceName) and node.name not in self.scope.resources \
                        and node.name not in seen:
                    seen.add(node.name)
                    hint = did_you_mean(node.name, self.scope.resources) or self.use_hint(node.name)
                    self.report("unknown-name", f"unknown resource '{node.name}'", node.span, hint)
        return not seen

    def _same_resources(self, p, sensor, effector) -> None:
        """Lint: a controller senses what it actuates. The sensor may sense more than the effector
        moves: sensed-only resources (gravity, section 4.4.2, as pi_g|T^S does), or contacts held
        still while another moves against them (the sliding grasp of one hand against the other,
        ``pi_sgx|(left)^(left, right)``, Table 5.5 controllers 3 and 4)."""
        sensor_only = self.scope.sensor_only_kinds()
        sensed = {r.name for r in sensor.resources if r.kind not in sensor_only}
        acted = {r.name for r in effector.resources}
        if not acted <= sensed:
            self.report("resource-mismatch", f"effector {fmt(p.effector)} and sensor {fmt(p.sensor)} are over "
                        "different resources", p.span,
                        "a controller usually senses the resources it moves; check the resource lists",
                        severity="warning")

    def primitive(self, p: ast.Primitive) -> TypedPrimitive | None:
        domains = self.scope.potentials.get(p.potential)
        if domains is None:
            self.report("unknown-name", f"unknown potential '{p.potential}'", p.span,
                        did_you_mean(p.potential, self.scope.potentials))
            return None
        if p.sensor is None:
            self.report("missing-sensor", f"controller {fmt(p)} has no sensor transform", p.span,
                        f"write the sensor after '^', e.g. {p.potential}|...^sigma_p(r1)")
            return None
        if not self._resources_known(p):
            return None
        sensor = self.transform(p.sensor, "sensor")
        if sensor is None:
            return None  # one error per primitive: the effector usually repeats the sensor's mistake
        effector = self.transform(p.effector, "effector") if p.effector is not None else None
        if p.effector is not None and effector is None:
            return None
        ok = True
        # Rule 1 (eq. 3.2): the sensor's range is the potential's domain.
        if sensor.type.kind not in domains:
            self.report("sensor-mismatch", f"sensor {fmt(p.sensor)} yields {sensor.type.describe()} but "
                        f"potential {p.potential} expects {' or '.join(domains)}", p.sensor.span,
                        _sensor_hint(p.potential, domains, self.scope))
            ok = False
        # Rule 2 (eq. 3.4): the effector's row space is the potential's domain.
        if effector is not None and ok:
            if effector.type.kind != sensor.type.kind or not shapes_agree(effector.type, sensor.type):
                self.report("effector-mismatch", f"effector {fmt(p.effector)} has rows {effector.type.describe()} "
                            f"but sensor {fmt(p.sensor)} yields {sensor.type.describe()} for potential "
                            f"{p.potential}", p.effector.span,
                            "sensor and effector must describe the same space, usually over the same resources")
                ok = False
        if not ok:
            return None
        if effector is not None:
            self._same_resources(p, sensor, effector)
        reference = None
        if p.references:
            reference = self.reference(p, sensor)
            if reference is None:
                return None
        return TypedPrimitive(p.potential, sensor, effector, reference, sensor.type, p.span)

    def reference(self, p: ast.Primitive, sensor: TypedTransform):
        items = [refs.infer(r, self) for r in p.references]
        if any(t is None for t in items):
            return None
        ref = items[0] if len(items) == 1 else refs.stack(items, p, self)
        if ref is None:
            return None
        # Rule 3 (eq. 3.5, 3.27, 3.29): the reference lives in the potential's domain.
        want = sensor.type
        got = ref.type
        span = p.references[0].span if len(p.references) == 1 else _join(p.references)
        if ref.op == "controller":
            space = self.scope.spaces.get(got.kind)
            kind_ok = got.kind == want.kind or (space is not None and space.tangent_of == want.kind)
            res_ok = got.resources is None or want.resources is None or got.resources == want.resources
            if not kind_ok or not shapes_agree(got, want) or not res_ok:
                over = f" over ({', '.join(got.resources)})" if got.resources and not res_ok else ""
                self.report("reference-mismatch", f"reference controller {fmt(p.references[0])} outputs "
                            f"{got.describe()}{over} but potential {p.potential} with sensor {fmt(p.sensor)} "
                            f"expects {want.describe()}", span,
                            f"a controller reference must output a displacement of {want.kind} over the "
                            "sensor's resources (eq. 3.29)")
                return None
            return ref
        element = got.element()
        if not kinds_agree(element.kind, (want.kind,)) or not shapes_agree(element, want):
            hint = None
            if element.kind == GENERIC and element.count == 1 and want.count and want.count > 1 \
                    and element.dim == (want.dim or 0) * want.count:
                hint = f"give one value per resource: ({', '.join(['[x, y, z]'] * want.count)})"
            elif element.kind == GENERIC and want.dim:
                per = f"{want.dim} number{'s' if want.dim > 1 else ''}"
                hint = f"{want.kind} over {want.count} resource{'s' if want.count != 1 else ''} needs " \
                       f"{per} per resource"
            self.report("reference-mismatch", f"reference {fmt_refs(p.references)} is {got.describe()} but "
                        f"potential {p.potential} with sensor {fmt(p.sensor)} expects {want.describe()}",
                        span, hint)
            return None
        return ref

    def subject_to(self, s: ast.SubjectTo) -> TypedSubjectTo | None:
        terms = [self.controller(t) for t in s.terms]
        if any(t is None for t in terms):
            return None
        for t, node in zip(terms, s.terms):
            if t.output is None:
                self.report("not-controller", f"objective {fmt(node)} has no effector, so it cannot run in a "
                            "subject-to list", node.span, "add an effector transform after '|'")
                return None
        # Rule 4 (section 3.3): one output space; for contact-space outputs, the same contacts.
        first, first_node = terms[-1].output, s.terms[-1]
        for t, node in zip(terms[:-1], s.terms[:-1]):
            if not self._same_output(t.output, first):
                self.report("output-mismatch", f"{fmt(node)} outputs {_output_desc(t.output)} but "
                            f"{fmt(first_node)} outputs {_output_desc(first)}", node.span,
                            "every controller of a subject-to list must act in one output space (section 3.3)")
                return None
        return TypedSubjectTo(tuple(terms), first, s.span)

    def _same_output(self, a: ValueType, b: ValueType) -> bool:
        if a.kind != b.kind:
            return False
        if self.scope.spaces[a.kind].actuator:
            return True
        return a.resources == b.resources and a.count == b.count


def match_params(params, kinds: list[str]) -> bool:
    """Does a list of resource kinds fit a signature such as ``(contact|gravity+)``?"""

    def go(i: int, j: int) -> bool:
        if i == len(params):
            return j == len(kinds)
        p = params[i]
        lo, hi = {"": (1, 1), "?": (0, 1), "+": (1, None), "*": (0, None)}[p.quantifier]
        n = 0
        while True:
            if n >= lo and go(i + 1, j + n):
                return True
            if hi is not None and n >= hi:
                return False
            if j + n >= len(kinds) or kinds[j + n] not in p.kinds:
                return False
            n += 1

    return go(0, 0)


def space_type(ref: ast.SpaceRef, resources: list[Resource], scope: Scope) -> ValueType:
    space = scope.spaces[ref.name]
    names = tuple(r.name for r in resources)
    if space.actuator:
        return ValueType(space.name, None, None, None)
    if space.dim is not None:
        dim = space.dim
    else:
        dims = [r.dim for r in resources]
        dim = sum(dims) if all(d is not None for d in dims) else None
        if ref.each and len(resources) > 0:
            dim = dims[0]
    count = len(resources) if ref.each else 1
    return ValueType(space.name, count, dim, names)


def fmt_resources(arg) -> str:
    if isinstance(arg, ast.ResourceName):
        return arg.name
    return "{" + ", ".join(fmt_resources(m) for m in arg.members) + "}"


def fmt_refs(items) -> str:
    return fmt(items[0]) if len(items) == 1 else "(" + ", ".join(fmt(x) for x in items) + ")"


def _join(items) -> ast.Span:
    a, b = items[0].span, items[-1].span
    return ast.Span(a.file, a.line, a.column, b.end_line, b.end_column, a.start, b.end)


def _output_desc(t: ValueType) -> str:
    if t.resources:
        return f"{t.describe()} over ({', '.join(t.resources)})"
    return t.kind + " (joint commands)" if t.count is None else t.describe()


def _describe_expr(e) -> str:
    return {ast.Number: "a number", ast.Vector: "a vector", ast.Name: f"the name '{getattr(e, 'name', '')}'",
            ast.Transform: f"the transform {fmt(e) if isinstance(e, ast.Transform) else ''}",
            ast.BinOp: "an arithmetic expression", ast.RefSet: "a set of references",
            ast.Func: "a function call", ast.PlusMinus: "a reference set", ast.Neg: "a negated value"
            }.get(type(e), type(e).__name__)


def _sensor_hint(potential, domains, scope) -> str | None:
    names = [n for n, ds in scope.sensors.items() if any(d.range.name in domains for d in ds)]
    if names:
        return f"{potential} needs a sensor over {' or '.join(domains)}, such as {', '.join(sorted(names)[:4])}"
    return None


def _resource_hint(decls, scope) -> str | None:
    kinds = {k for d in decls for p in d.params for k in p.kinds}
    examples = [r.name for r in scope.resources.values() if r.kind in kinds][:4]
    return f"for example {', '.join(examples)}" if examples else None


# ---- passes -------------------------------------------------------------------------------------


def check_numbers(module, ctx: Ctx, result: CheckResult):
    """Rule 6: every number literal of the file is finite, wherever it appears (an unused
    definition included): ``1e400`` overflows to infinity, which ``cbl fmt`` could not write back."""
    for st in module.statements:
        ctx.diags.extend(non_finite_numbers(st))
    ctx.numbers_checked = True


def non_finite_numbers(node) -> list[Diagnostic]:
    return [error("non-finite", "this number is not a finite number: it overflows double precision", n.span,
                  "write a number below about 1.8e308")
            for n in walk(node) if isinstance(n, ast.Number) and not math.isfinite(n.value)]


def check_constants(module, ctx: Ctx, result: CheckResult):
    """Rule 6: constants are finite numbers (vectors of them). The vocabulary's constants
    (``kappa_f``) are evaluated too, so definitions that use them check in every file."""
    for st in ctx.scope.consts.values():
        if isinstance(st, ast.ConstDecl):
            t = refs.infer(st.value, ctx)
            if t is None:
                continue
            if t.value is None:
                ctx.report("type", f"constant {st.name} is not a number: {fmt(st.value)}", st.value.span,
                           "constants are numbers or vectors; write sensor references in the controller")
                continue
            ctx.constants[st.name] = (t.value, t.type)
    result.constants = dict(ctx.constants)


def check_definitions(module, ctx: Ctx, result: CheckResult):
    """Rule 6 at the definition: names resolve, no recursion, every parameter is used."""
    defs = [st for st in module.statements if isinstance(st, ast.DefDecl) and ctx.scope.defs.get(st.name) is st]
    for cycle in call_graph_cycles(ctx.scope, [d.name for d in defs]):
        d = ctx.scope.defs[cycle[0]]
        ctx.report("recursive", f"definition {cycle[0]} is recursive: {' -> '.join(cycle)}", d.span,
                   "a definition cannot use itself, directly or through others")
    for d in defs:
        params = {d.bar, d.hat} - {None}
        if d.bar and d.hat and d.bar == d.hat:
            ctx.report("duplicate", f"{d.name} names its bar and hat lists the same ('{d.bar}')", d.span,
                       "drop the hat: a missing hat equals the bar")
        used = names_in(d.body)
        for p in list(params) + list(d.params):
            if p not in used:
                ctx.report("unused-param", f"parameter {p} of {d.name} is never used", d.span,
                           "remove it or use it in the body", severity="warning")
        _check_body_names(d, d.body, ctx, params, set(d.params))


def _check_body_names(d, body, ctx: Ctx, res_params, ref_params):
    scope = ctx.scope
    for node in walk(body):
        if isinstance(node, ast.ResourceName):
            if node.name not in res_params and node.name not in scope.resources:
                ctx.report("unknown-name", f"unknown resource '{node.name}' in {d.name}", node.span,
                           did_you_mean(node.name, list(res_params) + list(scope.resources)) or ctx.use_hint(node.name))
        elif isinstance(node, ast.Name):
            if node.name not in ref_params and node.name not in scope.consts and node.name not in BUILTIN_CONSTANTS:
                ctx.report("unknown-name", f"unknown name '{node.name}' in {d.name}", node.span,
                           did_you_mean(node.name, list(ref_params) + scope.value_names()))
        elif isinstance(node, ast.Call) and node.name not in scope.defs:
            ctx.report("unknown-name", f"unknown defined controller '{node.name}'", node.span,
                       did_you_mean(node.name, scope.defs))
        elif isinstance(node, ast.Transform) and node.name not in scope.sensors and node.name not in scope.effectors:
            ctx.report("unknown-name", f"unknown transform '{node.name}'", node.span,
                       did_you_mean(node.name, list(scope.sensors) + list(scope.effectors)))
        elif isinstance(node, ast.Primitive) and node.potential not in scope.potentials:
            ctx.report("unknown-name", f"unknown potential '{node.potential}'", node.span,
                       did_you_mean(node.potential, scope.potentials))


def check_objectives(module, ctx: Ctx, result: CheckResult):
    for st in module.statements:
        if isinstance(st, ast.ObjectiveDecl) and ctx.scope.objectives.get(st.name) is st:
            e = expand(st.objective, ctx.scope, ctx.diags, check_arguments=True)
            typed = ctx.objective(e) if e is not None else None
            if typed is not None:
                result.objectives[st.name] = typed
            else:
                ctx.failed_objectives.add(st.name)


def check_steps(module, ctx: Ctx, result: CheckResult):
    """``run`` steps: the controller type-checks and can run on its own (an actuator output)."""
    for st in module.statements:
        if isinstance(st, ast.SceneDecl):
            result.scene = st.path
        if not isinstance(st, ast.RunStep):
            continue
        e = expand(st.controller, ctx.scope, ctx.diags, check_arguments=True)
        if e is None:
            continue
        errors_before = sum(d.is_error for d in ctx.diags)
        typed = ctx.controller(e)
        if typed is None and sum(d.is_error for d in ctx.diags) == errors_before and ctx.diags_ok():
            # never drop a step silently: a controller that fails to type must say why (unless an
            # error elsewhere, e.g. in a constant it uses, already explains it)
            ctx.report("internal", f"{fmt(st.controller)} could not be checked and no reason was found "
                       "(a bug in cbl)", st.span)
            continue
        until = holding = None
        if st.until is not None and not (isinstance(st.until, ast.Name) and st.until.name == "converged"):
            u = expand(st.until, ctx.scope, ctx.diags, check_arguments=True)
            until = ctx.objective(u) if u is not None else None
            if until is None:
                continue
        if st.holding is not None:
            h = expand(st.holding, ctx.scope, ctx.diags, check_arguments=True)
            holding = ctx.objective(h) if h is not None else None
            if holding is None:
                continue
        if not _step_clauses_fit(st, ctx):
            continue
        if typed is None:
            continue
        executable = check_executable(typed, st.controller, ctx)
        if executable:
            result.steps.append(TypedStep(typed, until, st.timeout_s, True, st, e, holding, st.duration_s))


def _step_clauses_fit(st: ast.RunStep, ctx: Ctx) -> bool:
    """Durations are positive; ``for`` runs its whole time, so it takes no ``until``."""
    for word, seconds, example in (("timeout", st.timeout_s, "timeout 10"), ("for", st.duration_s, "for 2")):
        if seconds is not None and not (0 < seconds < 1e6):
            ctx.report("type", f"{word} {seconds:g} s is not a positive duration", st.span,
                       f"write the time in seconds, e.g. {example}")
            return False
    if st.duration_s is not None and st.until is not None:
        ctx.report("step", f"a step with `for {st.duration_s:g}` runs its whole time, so it cannot also end "
                   "`until` an objective", st.span,
                   "use `until OBJECTIVE timeout SECONDS` to end on the objective, or `for SECONDS` "
                   "(with `while OBJECTIVE` to require it) to run a fixed time")
        return False
    return True


def check_executable(typed, node, ctx: Ctx) -> bool:
    out = typed.output
    if out is None and isinstance(node, ast.Conj):
        ctx.report("not-executable", f"{fmt(node)} joins objectives with '&': a conjunction is a condition, "
                   "not something to run", node.span,
                   "run one controller and put the objective after 'until' or 'while' "
                   "(run A until grasped); to run two controllers at once, use '<|' (subordinate <| superior)")
        return False
    if out is None:
        ctx.report("not-executable", f"{fmt(node)} is an objective (no effector): there is nothing to run",
                   node.span, "add an effector transform after '|', or use it after 'until'")
        return False
    if not ctx.scope.spaces[out.kind].actuator:
        ctx.report("not-executable", f"{fmt(node)} outputs {_output_desc(out)}, not joint commands; "
                   "it cannot run on its own", node.span,
                   "use it as the reference of a controller that outputs joint commands, "
                   f"e.g. pi_s|T({fmt(node)}) (eq. 3.29)")
        return False
    return True
