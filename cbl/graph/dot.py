"""DOT text of a :class:`cbl.graph.model.Graph`, readable by Graphviz and by DOT parsers."""

from __future__ import annotations

from cbl.graph.model import Graph


def quote(text: str) -> str:
    """A DOT double-quoted string (backslashes, quotes and newlines escaped).

    Example:
        >>> quote('phi_p|tau_p(r1)\\n"x"')
        '"phi_p|tau_p(r1)\\\\n\\\\"x\\\\""'
    """
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def to_dot(graph: Graph) -> str:
    """The graph as a DOT digraph: top-down for trees, left-to-right for state graphs."""
    rankdir = "TB" if graph.kind == "tree" else "LR"
    lines = [f"digraph {quote(graph.name)} {{", f"  rankdir={rankdir};",
             '  node [fontname="Helvetica", fontsize=10];', '  edge [fontname="Helvetica", fontsize=9];']
    for n in graph.nodes:
        lines.append(f"  {n.id} [label={quote(n.label)}, shape={n.shape}];")
    for e in graph.edges:
        attrs = f" [label={quote(e.label)}]" if e.label else ""
        lines.append(f"  {e.source} -> {e.target}{attrs};")
    lines.append("}")
    return "\n".join(lines) + "\n"
