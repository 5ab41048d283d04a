"""A directed graph with labelled nodes and edges: what every picture is built from."""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Node:
    """One node: a unique id, a (possibly multi-line) label and a shape (``box``, ``ellipse``)."""

    id: str
    label: str
    shape: str = "box"


@dataclass(frozen=True)
class Edge:
    """A directed edge ``source -> target`` with an optional label."""

    source: str
    target: str
    label: str = ""


@dataclass
class Graph:
    """Nodes in insertion order and edges; ``kind`` says how to lay it out (``tree``, ``states``)."""

    name: str
    kind: str = "tree"
    nodes: list[Node] = field(default_factory=list)
    edges: list[Edge] = field(default_factory=list)
    root: str | None = None

    def add(self, label: str, shape: str = "box") -> str:
        """Add a node; returns its id."""
        node = Node(f"n{len(self.nodes)}", label, shape)
        self.nodes.append(node)
        if self.root is None:
            self.root = node.id
        return node.id

    def connect(self, source: str, target: str, label: str = "") -> None:
        self.edges.append(Edge(source, target, label))

    def children(self, node_id: str) -> list[str]:
        return [e.target for e in self.edges if e.source == node_id]
