"""A checked controller's composition as a tree (eq. 3.29-3.32): subject-to levels, defined
controllers and their bodies, primitives labelled with potential, effector, sensor and types,
and references, with nested controllers as edges."""

from __future__ import annotations

from cbl.compiler.check import CheckResult
from cbl.compiler.format import number_text
from cbl.compiler.typed import TypedCall, TypedConj, TypedPrimitive, TypedRef, TypedSubjectTo, TypedTransform
from cbl.graph.model import Graph


def transform_text(t: TypedTransform) -> str:
    """``sigma_p(r1, r23)``."""
    return t.text


def controller_graph(controller, name: str = "controller", graph: Graph | None = None) -> Graph:
    """The tree of one checked controller (``check_expr(...).typed`` or a step's controller)."""
    graph = graph if graph is not None else Graph(name, "tree")
    _controller(graph, controller)
    return graph


def program_graph(result: CheckResult, name: str) -> Graph:
    """Every ``run`` step of a checked program, in order, each with its controller's tree."""
    graph = Graph(name, "tree")
    program = graph.add(name, "ellipse")
    for i, step in enumerate(result.steps, 1):
        until = "converged" if step.until is None else "objective"
        node = graph.add(f"step {i} (line {step.source.span.line})\nuntil {until}", "ellipse")
        graph.connect(program, node)
        graph.connect(node, _controller(graph, step.controller))
    return graph


def _controller(graph: Graph, node) -> str:
    if isinstance(node, TypedSubjectTo):
        me = graph.add(f"◁ subject-to ({len(node.terms)} levels)\noutputs {node.output.describe()}", "ellipse")
        for level, term in enumerate(node.terms, 1):
            tag = "highest priority" if level == len(node.terms) else f"priority {level}"
            graph.connect(me, _controller(graph, term), tag)
        return me
    if isinstance(node, TypedCall):
        out = node.output.describe() if node.output is not None else "no output"
        me = graph.add(f"{node.name}\noutputs {out}", "box")
        graph.connect(me, _controller(graph, node.body), "expands to")
        return me
    if isinstance(node, TypedConj):
        me = graph.add("∧ conjunction", "ellipse")
        for term in node.terms:
            graph.connect(me, _controller(graph, term))
        return me
    if isinstance(node, TypedPrimitive):
        head = node.potential
        if node.effector is not None:
            head += f" | {transform_text(node.effector)}"
        head += f" ^ {transform_text(node.sensor)}"
        out = node.output.describe() if node.output is not None else "objective (no effector)"
        me = graph.add(f"{head}\n{node.domain.describe()} -> {out}", "box")
        if node.reference is not None:
            graph.connect(me, _reference(graph, node.reference), "reference")
        return me
    return graph.add(type(node).__name__)


def _reference(graph: Graph, ref: TypedRef) -> str:
    if ref.op == "controller" and ref.controller is not None:
        return _controller(graph, ref.controller)
    if ref.op == "sensor" and ref.transform is not None:
        return graph.add(f"{transform_text(ref.transform)}\n{ref.type.describe()}", "ellipse")
    if ref.op in ("const", "name") and ref.value is not None:
        values = ", ".join(number_text(v) for v in ref.value[:6]) + (", ..." if len(ref.value) > 6 else "")
        return graph.add(f"[{values}]\n{ref.type.describe()}", "ellipse")
    me = graph.add(f"{ref.op}\n{ref.type.describe()}", "ellipse")
    for arg in ref.args:
        graph.connect(me, _reference(graph, arg))
    for sub in (ref.transform, ref.controller):
        if sub is not None:
            graph.connect(me, _reference(graph, TypedRef("sensor", ref.type, transform=sub))
                          if isinstance(sub, TypedTransform) else _controller(graph, sub))
    return me
