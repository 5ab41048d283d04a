"""The import contract: every cbl module imports only from its own layer or the layers below it,
and no modules import each other in a circle. Imports inside functions count: an import moved
into a function to dodge a cycle is still a cycle. Imports sit at module level, except those of
the heavy or optional libraries in DEFERRED, imported where they are used."""

from __future__ import annotations

import ast
from pathlib import Path

CBL = Path(__file__).resolve().parents[1] / "cbl"

# The layers, lowest first. A module belongs to the longest prefix that names it; it may import
# from its own layer and every layer before it. Vision is a sensor package the runtime loads
# through its registry, so it sits below the runtime.
LAYERS: tuple[tuple[str, ...], ...] = (
    ("cbl", "cbl.errors", "cbl.fileio"),
    ("cbl.compiler",),
    ("cbl.robot", "cbl.world", "cbl.sim"),
    ("cbl.vision",),
    ("cbl.runtime",),
    ("cbl.experiments", "cbl.learning", "cbl.graph", "cbl.editor", "cbl.bimanual"),
    ("cbl.cli", "cbl.__main__"),
)

# Imported inside the function that needs them, for their import cost (pybullet, pinocchio,
# matplotlib, scipy; cbl.world.scene, which loads and validates the robot parameters, and cbl.runtime.plan,
# which loads the runtime and numpy: `cbl check` of a program with no scene pays for neither) or because they are optional extras (ray, and pygls
# behind the language server).
DEFERRED = ("pybullet", "pinocchio", "matplotlib", "scipy", "cbl.world.scene", "cbl.runtime.plan", "cbl.experiments.ray_backend",
            "cbl.editor.server")


def modules() -> dict[str, Path]:
    """Every module of the package, by dotted name."""
    out = {}
    for p in sorted(CBL.rglob("*.py")):
        parts = p.relative_to(CBL.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = p
    return out


def imports(name: str, path: Path, known: dict[str, Path]) -> set[str]:
    """The cbl modules ``name`` imports, anywhere in its file."""
    out: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            targets = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
                base = ".".join(package[:len(package) - node.level + 1] + ([node.module] if node.module else []))
            else:
                base = node.module or ""
            targets = [f"{base}.{a.name}" if f"{base}.{a.name}" in known else base for a in node.names]
        else:
            continue
        for t in targets:
            while t not in known and "." in t:
                t = t.rsplit(".", 1)[0]
            if t in known and t != name:
                out.add(t)
    return out


def layer(name: str) -> int:
    """The index in LAYERS of the layer ``name`` belongs to."""
    best = max(((len(p), i) for i, group in enumerate(LAYERS) for p in group
                if name == p or name.startswith(p + ".")), default=None)
    assert best is not None, f"{name} is in no layer; add its package to LAYERS"
    return best[1]


def graph() -> dict[str, set[str]]:
    known = modules()
    return {name: imports(name, path, known) for name, path in known.items()}


def cycles(edges: dict[str, set[str]]) -> set[frozenset[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    found: set[frozenset[str]] = set()

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in edges.get(v, ()):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = set()
            while True:
                w = stack.pop()
                on.discard(w)
                comp.add(w)
                if w == v:
                    break
            if len(comp) > 1:
                found.add(frozenset(comp))

    for v in edges:
        if v not in index:
            visit(v)
    return found


def test_every_import_goes_down_the_layer_stack():
    """No module imports from a layer above its own (compiler, robot/world/sim, vision,
    runtime, experiments/learning, cli)."""
    upward = sorted(f"{m} -> {t}" for m, ts in graph().items() for t in ts if layer(t) > layer(m))
    assert not upward, "upward imports:\n" + "\n".join(upward)


def test_no_circular_imports():
    """The module import graph has no cycle."""
    found = cycles(graph())
    assert not found, f"import cycles: {[sorted(c) for c in found]}"


def function_imports(path: Path) -> list[tuple[int, str]]:
    """(line, module) of every import inside a function of ``path``."""
    out = set()
    for fn in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(fn, (ast.FunctionDef, ast.AsyncFunctionDef)):
            for node in ast.walk(fn):
                if isinstance(node, ast.Import):
                    out.update((node.lineno, a.name) for a in node.names)
                elif isinstance(node, ast.ImportFrom):
                    out.add((node.lineno, "." * node.level + (node.module or "")))
    return sorted(out)


def deferred(module: str) -> bool:
    return any(module == d or module.startswith(d + ".") for d in DEFERRED)


def test_only_heavy_or_optional_libraries_are_imported_inside_functions():
    """Every import inside a function is of a DEFERRED library; everything else is imported at
    module level, where the layer and cycle checks see it at a glance."""
    found = [f"{p.relative_to(CBL.parent)}:{line}: {m}" for p in sorted(CBL.rglob("*.py"))
             for line, m in function_imports(p) if not deferred(m)]
    assert not found, "imports inside functions:\n" + "\n".join(found)


def test_the_contract_sees_an_upward_and_a_circular_import():
    """The checks find a planted upward import and a planted two-module cycle."""
    edges = {"cbl.runtime.x": {"cbl.cli.y"}, "cbl.cli.y": {"cbl.runtime.x"}}
    assert layer("cbl.cli.y") > layer("cbl.runtime.x")
    assert cycles(edges) == {frozenset(edges)}
    assert deferred("matplotlib.pyplot") and not deferred("cbl.runtime.program")
