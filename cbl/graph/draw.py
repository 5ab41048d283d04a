"""Drawing a :class:`cbl.graph.model.Graph` to PNG or SVG with matplotlib, so a picture opens
without Graphviz; where the ``dot`` program is installed it can do the layout instead."""

from __future__ import annotations

import shutil
import subprocess
from collections import deque
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402 (the backend must be chosen first)

from cbl.errors import UsageError  # noqa: E402
from cbl.graph.dot import to_dot  # noqa: E402
from cbl.graph.model import Graph  # noqa: E402

X_GAP, Y_GAP, GAP = 3.2, 1.6, 0.4  # layout units: state columns, levels, space between labels


def label_width(label: str) -> float:
    """A label's drawn width in layout units (8-point text)."""
    return max(len(line) for line in label.split("\n")) * 0.115 + 0.6


def tree_layout(graph: Graph) -> dict[str, tuple[float, float]]:
    """A tidy tree: each subtree gets the width of its widest level of labels, children side by
    side under their parent, the parent centred over them."""
    labels = {n.id: n.label for n in graph.nodes}
    kids: dict[str, list[str]] = {}
    seen: set[str] = set()

    def collect(node: str) -> None:
        seen.add(node)
        kids[node] = [k for k in graph.children(node) if k not in seen]
        for k in kids[node]:
            seen.add(k)
        for k in kids[node]:
            collect(k)

    widths: dict[str, float] = {}

    def width(node: str) -> float:
        own = label_width(labels[node])
        below = sum(width(k) for k in kids[node]) + GAP * max(len(kids[node]) - 1, 0)
        widths[node] = max(own, below)
        return widths[node]

    pos: dict[str, tuple[float, float]] = {}

    def place(node: str, left: float, depth: int) -> None:
        pos[node] = (left + widths[node] / 2, -depth * Y_GAP)
        below = sum(widths[k] for k in kids[node]) + GAP * max(len(kids[node]) - 1, 0)
        x = left + (widths[node] - below) / 2
        for k in kids[node]:
            place(k, x, depth + 1)
            x += widths[k] + GAP

    left = 0.0
    for n in graph.nodes:  # the root first, then anything unreachable from it
        if n.id not in seen:
            collect(n.id)
            width(n.id)
            place(n.id, left, 0)
            left += widths[n.id] + GAP
    return pos


def layered_layout(graph: Graph) -> dict[str, tuple[float, float]]:
    """States by breadth-first distance from the root, left to right; one column per distance."""
    depth: dict[str, int] = {}
    order = [n.id for n in graph.nodes]
    for start in order:
        if start in depth:
            continue
        depth[start] = 0 if not depth else max(depth.values()) + 1
        queue = deque([start])
        while queue:
            u = queue.popleft()
            for v in graph.children(u):
                if v not in depth:
                    depth[v] = depth[u] + 1
                    queue.append(v)
    columns: dict[int, list[str]] = {}
    for n in order:
        columns.setdefault(depth[n], []).append(n)
    labels = {n.id: n.label for n in graph.nodes}
    edge_width = {d: 0.0 for d in columns}
    for e in graph.edges:
        if e.source in depth and depth[e.target] == depth[e.source] + 1:
            edge_width[depth[e.source]] = max(edge_width[depth[e.source]], label_width(e.label))
    pos = {}
    x = 0.0
    for d in sorted(columns):
        members = columns[d]
        half = max(label_width(labels[n]) for n in members) / 2
        if d > 0:
            x += half
        for i, n in enumerate(members):
            pos[n] = (x, -(i - (len(members) - 1) / 2) * Y_GAP * 1.5)
        x += half + edge_width[d] + GAP
    return pos


DPI = 110


def draw(graph: Graph, out: str | Path, layout: str = "auto") -> Path:
    """Write the picture to ``out`` (``.png`` or ``.svg``).

    Args:
        layout: ``matplotlib``, ``dot`` (needs Graphviz) or ``auto`` (``dot`` when installed).
    """
    out = Path(out)
    fmt = out.suffix.lstrip(".").lower()
    if fmt not in ("png", "svg"):
        raise UsageError(f"{out}: the picture must be a .png or .svg file")
    if layout == "dot" or (layout == "auto" and shutil.which("dot")):
        if not shutil.which("dot"):
            raise UsageError("--layout dot needs Graphviz's dot program on PATH")
        subprocess.run(["dot", f"-T{fmt}", "-o", str(out)], input=to_dot(graph), text=True, check=True)
        return out
    pos = tree_layout(graph) if graph.kind == "tree" else layered_layout(graph)
    xs = [p[0] for p in pos.values()] or [0]
    ys = [p[1] for p in pos.values()] or [0]
    width = max(6.0, (max(xs) - min(xs)) * 0.75 + 3)
    height = max(3.0, (max(ys) - min(ys)) / Y_GAP * 1.3 + 2)
    fig, ax = plt.subplots(figsize=(min(width, 60), min(height, 40)), dpi=DPI)
    ax.set_axis_off()
    ax.set_xlim(min(xs) - X_GAP, max(xs) + X_GAP)
    ax.set_ylim(min(ys) - Y_GAP, max(ys) + Y_GAP)
    # Nodes first, so that each arrow can end at its node's outline (patchA/patchB) instead of
    # a fixed distance from its centre, where a wide box would cover the arrowhead.
    boxes = {}
    for n in graph.nodes:
        x, y = pos[n.id]
        style = {"ellipse": "round,pad=0.4", "circle": "circle,pad=0.3",
                 "doublecircle": "circle,pad=0.3"}.get(n.shape, "square,pad=0.4")
        boxes[n.id] = ax.text(x, y, n.label, ha="center", va="center", fontsize=8, zorder=3,
                              bbox=dict(boxstyle=style, fc="#fdf6e3" if n.shape == "box" else "#eef3fb", ec="0.3",
                                        lw=2.5 if n.shape == "doublecircle" else 1.0))
    _equal_circles(fig, graph, boxes)
    for e in graph.edges:
        (x0, y0), (x1, y1) = pos[e.source], pos[e.target]
        if e.source == e.target:
            ax.annotate("", xy=(x0 + 0.3, y0 + 0.35), xytext=(x0 - 0.3, y0 + 0.35),
                        arrowprops=dict(arrowstyle="->", connectionstyle="arc3,rad=-1.2", color="0.35"))
            ax.text(x0, y0 + 0.9, e.label, ha="center", fontsize=7, color="0.25")
            continue
        back = graph.kind != "tree" and x1 <= x0
        # drawn after the nodes (zorder), so each node's outline is in place when an arrow is clipped to it
        ax.annotate("", xy=(x1, y1), xytext=(x0, y0), zorder=3.5,
                    arrowprops=dict(arrowstyle="-|>", color="0.35", shrinkA=1, shrinkB=1, mutation_scale=12,
                                    patchA=boxes[e.source].get_bbox_patch(),
                                    patchB=boxes[e.target].get_bbox_patch(),
                                    connectionstyle=f"arc3,rad={0.35 if back else 0.0}"))
        if e.label:
            mx, my = (x0 + x1) / 2, (y0 + y1) / 2 + (0.45 if back else 0.0)
            ax.text(mx, my, e.label, ha="center", va="center", fontsize=7, color="0.25", zorder=4,
                    bbox=dict(boxstyle="round,pad=0.15", fc="white", ec="none", alpha=0.8))
    ax.set_title(graph.name, fontsize=10)
    fig.savefig(out, format=fmt, bbox_inches="tight", dpi=DPI)
    plt.close(fig)
    return out


def _equal_circles(fig, graph: Graph, boxes) -> None:
    """Give every circle the radius of the widest, as the states of Fig. 6.2 are drawn alike
    (a circle's size would otherwise follow its label)."""
    circles = [n.id for n in graph.nodes if n.shape in ("circle", "doublecircle")]
    if len(circles) < 2:
        return
    renderer = fig.canvas.get_renderer()
    sizes = {n: max(boxes[n].get_window_extent(renderer).width, boxes[n].get_window_extent(renderer).height)
             for n in circles}
    widest = max(sizes.values())
    for n in circles:
        font_px = boxes[n].get_fontsize() * fig.dpi / 72
        boxes[n].get_bbox_patch().set_boxstyle("circle", pad=0.3 + (widest - sizes[n]) / 2 / font_px)
