"""An action schema as the thesis's Fig. 6.2: its abstract states (bit vectors over the classes,
eq. 6.21) as circles, the abstract policy's actions as arrows to the state the default abstract
transition T' expects (eq. 7.24: the action's class bit is set), absorbing states doubled."""

from __future__ import annotations

from cbl.compiler.typed_schema import TypedSchema
from cbl.graph.model import Graph


def expected_next(state: str, klass: str, classes: tuple[str, ...]) -> str:
    """T'(s, a) of eq. 7.24: the bit of ``klass`` set, the others kept. Bit i is class i and the
    string is written with the last class first.

    Example:
        >>> expected_next("001", "reach", ("track", "reach", "grasp"))
        '011'
    """
    bits = list(state)
    bits[len(classes) - 1 - classes.index(klass)] = "1"
    return "".join(bits)


def schema_graph(schema: TypedSchema) -> Graph:
    """States the policy visits (and the absorbing ones), each labelled with the classes whose
    controllers have converged; one edge per policy entry, labelled with its class and how many
    instantiations it has."""
    graph = Graph(f"schema {schema.name}", "states")
    ids: dict[str, str] = {}
    width = len(schema.classes)

    def node(bits: str) -> str:
        if bits not in ids:
            held = [c for i, c in enumerate(schema.classes) if bits[width - 1 - i] == "1"]
            shape = "doublecircle" if bits in schema.absorbing else "circle"
            ids[bits] = graph.add(f"{bits}\n" + (", ".join(held) if held else "none converged"), shape)
        return ids[bits]

    for bits in schema.chain:
        node(bits)
    for state, klass in schema.policy.items():
        n = len(schema.instantiations.get(klass, ()))
        graph.connect(node(state), node(expected_next(state, klass, schema.classes)),
                      f"{klass} ({n} instantiation{'s' if n != 1 else ''})")
    for bits in schema.absorbing:
        node(bits)
    return graph
