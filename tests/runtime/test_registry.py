"""The registry of implementations agrees with the declared vocabulary, and says so when not."""

from __future__ import annotations

import pytest

from cbl.compiler.vocabulary import load_scope
from cbl.errors import VocabularyMismatch
from cbl.runtime.registry import check_vocabulary, default_registry, vocabulary_problems
from cbl.runtime.sensors.base import EachSensor
from tests.runtime.runtime_helpers import check


def test_shipped_registry_matches_vocabulary():
    """Every declared potential, sensor and effector has an implementation and vice versa."""
    assert vocabulary_problems(load_scope(("dexter",)), default_registry()) == []


def test_declared_but_unimplemented_is_named():
    """Removing an implementation makes the start-up check name the transform."""
    reg = default_registry().copy()
    del reg.effectors["tau_gf"]
    with pytest.raises(VocabularyMismatch, match="effector tau_gf is declared but has no implementation"):
        check_vocabulary(load_scope(("dexter",)), reg)


def test_one_missing_overload_is_named_with_its_kinds():
    """A name with two overloads (sigma_p for contacts and the head) reports the missing one."""
    reg = default_registry().copy()
    reg.sensors["sigma_p"] = [s for s in reg.sensors["sigma_p"] if "head" not in s.kinds]
    problems = vocabulary_problems(load_scope(("dexter",)), reg)
    assert problems == ["sensor sigma_p over head is declared but has no implementation"]


def test_implemented_but_undeclared_is_named():
    """An implementation the vocabulary does not declare is an error too."""

    class Extra(EachSensor):
        name, kinds = "sigma_zz", frozenset({"contact"})

        def leaf(self, cycle, name):
            return None

    reg = default_registry().copy()
    reg.add_sensor(Extra())
    with pytest.raises(VocabularyMismatch, match="sensor sigma_zz .* is implemented but not declared"):
        check_vocabulary(load_scope(("dexter",)), reg)


def test_program_declaring_a_new_potential_is_refused_before_simulation():
    """A potential a program declares without an implementation stops the program at start-up."""
    from cbl.runtime.program import Program

    result = check("use dexter\npotential phi_new : Position\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.5, -0.3, 0.9])\n")
    with pytest.raises(VocabularyMismatch, match="potential phi_new is declared but has no implementation"):
        Program(result)


def test_vision_sensor_is_refused_at_plan_time_naming_its_line():
    """A vision transform whose arguments its implementation refuses is stopped when the plan
    is built, naming the transform and the line."""
    from cbl.errors import RuntimeFailure
    from cbl.runtime.program import Program

    result = check("use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)(sigma_cent3(cam_l, cam_l)) timeout 1\n")
    with pytest.raises(RuntimeFailure, match=r"sigma_cent3\(cam_l, cam_l\) needs two different cameras") as info:
        Program(result)
    assert info.value.span.line == 2
