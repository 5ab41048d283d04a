"""A checked ``schema`` declaration of the language lowered into the learner's ``AbstractSchema``.

The compiler checks a schema (``cbl.compiler.schema_check``: eq. 6.15, 6.17, the pi' walk,
ranges, context) and hands over a ``TypedSchema``; this module, one layer up, turns it into the
data model of ``cbl.learning.schema`` (eq. 6.1, 7.25, 7.26). Each instantiation keeps its steps
as canonical cbl text with its parameters unbound: whoever runs it binds them through the
compiler.

Example:
    >>> s = load_schema("schemas/localize_reach_grasp.cbl", "S_lrg")
    >>> s.classes, s.policy["001"], [s.bits(x) for x in s.chain()]
    (('track', 'reach', 'grasp'), 'reach', ['000', '001', '011', '111'])
    >>> [(p.name, p.low) for p in s.template("reach", "rmaj3_pmaj").parameters]
    [('theta', 0.0), ('kappa', 0.0)]
"""

from __future__ import annotations

from pathlib import Path

from cbl.compiler.api import check_file
from cbl.compiler.diagnostics import render
from cbl.compiler.typed_schema import TypedSchema
from cbl.learning.errors import LearningError
from cbl.learning.instantiation import Instantiation, ParameterRange
from cbl.learning.schema import AbstractSchema, ContextFeature


class SchemaSourceError(LearningError):
    """A schema file does not check, or does not declare the schema asked for.

    Attributes:
        path: the file.
        diagnostics: the compiler's diagnostics (empty when the schema is merely absent).
    """

    def __init__(self, message: str, path: str, diagnostics=()):
        self.path = path
        self.diagnostics = list(diagnostics)
        super().__init__(message)


def lower(typed: TypedSchema) -> AbstractSchema:
    """The ``AbstractSchema`` of a checked schema: classes in bit order, pi', absorbing states,
    start, context features (scale 1 where none is written), instantiations and graded classes."""
    return AbstractSchema(
        name=typed.name, classes=typed.classes, policy=dict(typed.policy), absorbing=typed.absorbing,
        start=typed.start,
        context=tuple(ContextFeature(name=f.name, sensor=f.sensor, size=f.size,
                                     scale=1.0 if f.scale is None else f.scale) for f in typed.context),
        instantiations={cls: tuple(Instantiation(key=t.key, steps=t.steps,
                                                 parameters=tuple(ParameterRange(name=p.name, low=p.low, high=p.high)
                                                                  for p in t.parameters))
                                   for t in ts)
                        for cls, ts in typed.instantiations.items()},
        graded=dict(typed.graded))


def load_schemas(path: str | Path) -> dict[str, AbstractSchema]:
    """Every schema of a .cbl file, checked and lowered.

    Raises:
        SchemaSourceError: the file has errors (``diagnostics`` holds them, rendered in the message).
    """
    path = str(path)
    try:
        result = check_file(path)
    except OSError as exc:
        raise SchemaSourceError(f"{path}: cannot read the schema file: {exc.strerror or exc}", path) from exc
    if not result.ok:
        source = Path(path).read_text(encoding="utf-8", errors="replace")
        shown = "\n".join(render(d, {path: source}) for d in result.errors)
        raise SchemaSourceError(f"{path} does not check:\n{shown}", path, result.errors)
    return {name: lower(t) for name, t in result.schemas.items()}


def load_schema(path: str | Path, name: str | None = None) -> AbstractSchema:
    """One schema of a .cbl file: ``name``, or the only one the file declares.

    Raises:
        SchemaSourceError: the file has errors, or ``name`` is not declared there (or the file
            declares several and no name was given).
    """
    schemas = load_schemas(path)
    if name is None:
        if len(schemas) != 1:
            raise SchemaSourceError(f"{path} declares {len(schemas)} schemas ({', '.join(schemas) or 'none'}): "
                                    "name the one to use", str(path))
        return next(iter(schemas.values()))
    if name not in schemas:
        raise SchemaSourceError(f"{path} declares no schema {name} (it declares {', '.join(schemas) or 'none'})",
                                str(path))
    return schemas[name]
