"""The registry of implementations, by name, and its agreement with the declared vocabulary.

Every potential, sensor and effector the vocabulary declares must have an implementation
(registered with :func:`cbl.runtime.implements.implements`), and every implementation must be
declared: :func:`check_vocabulary` runs at start-up (before a
plan is built or a simulator started) and raises :class:`cbl.errors.VocabularyMismatch` naming
each transform that disagrees. Overloads by resource kind (``sigma_p(contact+)`` and
``sigma_p(head)``) are separate implementations of one name, told apart by the kinds they serve.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from cbl.errors import VocabularyMismatch
from cbl.runtime.effectors import carry, force, grasp, kinematic as effector_kinematic  # noqa: F401 - register
from cbl.runtime.effectors.base import Effector
from cbl.runtime.implements import IMPLEMENTED
from cbl.runtime.potentials import quadratic, threshold  # noqa: F401 - registers the potentials
from cbl.runtime.potentials.base import Potential
from cbl.runtime.sensors import contact, internal, kinematic, residual, vision  # noqa: F401 - register
from cbl.runtime.sensors.base import Sensor


@dataclass
class Registry:
    """Implementations by name: potentials one per name, transforms a list of overloads."""

    potentials: dict[str, object] = field(default_factory=dict)
    sensors: dict[str, list] = field(default_factory=dict)
    effectors: dict[str, list] = field(default_factory=dict)

    def add_potential(self, impl) -> None:
        self.potentials[impl.name] = impl

    def add_sensor(self, impl) -> None:
        self.sensors.setdefault(impl.name, []).append(impl)

    def add_effector(self, impl) -> None:
        self.effectors.setdefault(impl.name, []).append(impl)

    def copy(self) -> "Registry":
        return Registry(dict(self.potentials), {k: list(v) for k, v in self.sensors.items()},
                        {k: list(v) for k, v in self.effectors.items()})

    def sensor(self, name: str, kinds: set[str]):
        return _overload(self.sensors, name, kinds)

    def effector(self, name: str, kinds: set[str]):
        return _overload(self.effectors, name, kinds)


def _overload(table: dict[str, list], name: str, kinds: set[str]):
    for impl in table.get(name, ()):
        if kinds <= impl.kinds:
            return impl
    return None


def default_registry() -> Registry:
    """The implementations shipped with cbl: every class registered with
    :func:`cbl.runtime.implements.implements`."""
    reg = Registry()
    for cls in IMPLEMENTED:
        if issubclass(cls, Potential):
            reg.add_potential(cls())
        elif issubclass(cls, Sensor):
            reg.add_sensor(cls())
        elif issubclass(cls, Effector):
            reg.add_effector(cls())
    return reg


def _decl_kinds(decl) -> set[str]:
    return {k for p in decl.params for k in p.kinds}


def vocabulary_problems(scope, registry: Registry) -> list[str]:
    """Every disagreement between the declarations in ``scope`` and ``registry``, in words."""
    problems: list[str] = []
    for name, domains in scope.potentials.items():
        impl = registry.potentials.get(name)
        if impl is None:
            problems.append(f"potential {name} is declared but has no implementation")
        elif not set(domains) <= set(impl.domains):
            problems.append(f"potential {name} is declared over {', '.join(domains)} but its "
                            f"implementation handles {', '.join(impl.domains)}")
    for name in registry.potentials:
        if name not in scope.potentials:
            problems.append(f"potential {name} is implemented but not declared")
    for role, declared, table in (("sensor", scope.sensors, registry.sensors),
                                  ("effector", scope.effectors, registry.effectors)):
        for name, decls in declared.items():
            for decl in decls:
                kinds = _decl_kinds(decl)
                if _overload(table, name, kinds) is None:
                    what = "" if len(decls) == 1 else f" over {'|'.join(sorted(kinds))}"
                    problems.append(f"{role} {name}{what} is declared but has no implementation")
        for name, impls in table.items():
            for impl in impls:
                decls = declared.get(name, [])
                if not any(_decl_kinds(d) <= impl.kinds for d in decls):
                    problems.append(f"{role} {name} ({type(impl).__name__}, for "
                                    f"{'|'.join(sorted(impl.kinds))}) is implemented but not declared")
    return problems


def check_vocabulary(scope, registry: Registry | None = None) -> Registry:
    """Raise :class:`VocabularyMismatch` unless the vocabulary and the registry agree both ways."""
    registry = registry or default_registry()
    problems = vocabulary_problems(scope, registry)
    if problems:
        raise VocabularyMismatch("the vocabulary and the runtime disagree: " + "; ".join(problems),
                                 code="vocabulary",
                                 hint="implement the transform in cbl/runtime and register it with "
                                 "@implements(name, equation) (cbl/runtime/implements.py), or remove "
                                 "its declaration")
    return registry
