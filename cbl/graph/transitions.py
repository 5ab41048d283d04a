"""The controller-state transitions observed in recorded runs, as the thesis's Fig. 5.4:
states (bit vectors over the program's objectives, eq. 3.39) as nodes, the controllers that
moved between them as edges, with how often each transition was seen."""

from __future__ import annotations

from collections import Counter

from cbl.graph.model import Graph
from cbl.runtime.result import RunResult

START = "start"


def transition_counts(runs: list[RunResult]) -> Counter:
    """``(state_before, controller, state_after) -> count`` over every step of every run; a run's
    first step starts from ``start``."""
    counts: Counter = Counter()
    for run in runs:
        before = START
        for step in run.steps:
            counts[(before, step.controller, step.state_bits)] += 1
            before = step.state_bits
    return counts


def transition_graph(runs: list[RunResult], name: str = "transitions") -> Graph:
    """States as nodes (first seen first), observed transitions as edges labelled with the
    controller and the count."""
    graph = Graph(name, "states")
    ids: dict[str, str] = {}
    objectives = runs[0].objectives if runs else []

    def state(bits: str) -> str:
        if bits not in ids:
            ids[bits] = graph.add(state_label(bits, objectives), "ellipse")
        return ids[bits]

    for (before, controller, after), n in transition_counts(runs).items():
        graph.connect(state(before), state(after), f"{_short(controller)} (x{n})")
    return graph


def state_label(bits: str, objectives: list[str]) -> str:
    """The bits, and the named objectives that are set (unnamed ones are counted)."""
    if bits == START or not objectives:
        return bits
    held = [o for o, b in zip(reversed(objectives), bits) if b == "1"]
    named = [o for o in held if "(" not in o]
    unnamed = len(held) - len(named)
    return bits + "\n" + ", ".join(named + ([f"+{unnamed} unnamed"] if unnamed else []))


def _short(controller: str, width: int = 40) -> str:
    return controller if len(controller) <= width else controller[:width - 3] + "..."
