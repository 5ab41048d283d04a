"""Binding from Python through the compiler: sets as resource-list parameters and steps left out
by name, each mistake a located BindError."""

from __future__ import annotations

import pytest

from cbl.compiler.api import check_source
from cbl.compiler.bind import BindError, bind
from cbl.compiler.check import step_name

GRASP = ("use dexter\n"
         "set fingers = {r1, r23}\n"
         "const x = [0.5, -0.2, 0.1]\n"
         "objective grasped = phi_fr^sigma_fr(fingers) & phi_mr^sigma_mr(fingers)\n"
         "def pi_via(y) = phi_p|tau_p(r1)^sigma_p(r1)(y)\n"
         "run pi_via(x) timeout 1\n"
         "run pi_sgx|fingers until grasped timeout 2\n")


def names(typed_transform) -> list[str]:
    return [r.name for r in typed_transform.resources]


def test_a_set_stands_for_its_members_wherever_a_resource_list_is_written():
    """`sigma_fr(fingers)` and `pi_sgx|fingers` check as `sigma_fr(r1, r23)` and `pi_sgx|(r1, r23)`."""
    r = check_source(GRASP, "grasp.cbl")
    assert r.ok, r.diagnostics
    assert names(r.objectives["grasped"].terms[0].sensor) == ["r1", "r23"]
    written = check_source(GRASP.replace("pi_sgx|fingers", "pi_sgx|(r1, r23)"), "grasp.cbl")
    assert r.steps[1].controller == written.steps[1].controller


def test_binding_a_set_changes_the_resources_of_every_use():
    """Bound to (r1, r2, r3), the objective and the sliding grasp run over three contacts."""
    bound = bind(check_source(GRASP, "grasp.cbl"), {"fingers": ("r1", "r2", "r3")})
    assert names(bound.objectives["grasped"].terms[1].sensor) == ["r1", "r2", "r3"]
    written = check_source(GRASP.replace("pi_sgx|fingers", "pi_sgx|(r1, r2, r3)"), "grasp.cbl")
    assert bound.steps[1].controller == written.steps[1].controller


def test_a_step_left_out_by_name_is_gone_and_the_rest_keep_their_order():
    """Without `pi_via` the program has the sliding grasp only; without nothing it has both."""
    template = check_source(GRASP, "grasp.cbl")
    assert [step_name(s) for s in bind(template, {}).steps] == ["pi_via", "grasped"]
    assert [step_name(s) for s in bind(template, {}, without=("pi_via",)).steps] == ["grasped"]


@pytest.mark.parametrize("values,without,words,line", [
    ({"fingers": ("r1", "r9")}, (), "unknown resource 'r9'", 2),
    ({"fingers": (0.1, 0.2)}, (), "is not a non-empty list of resource names", 2),
    ({"fingers": ()}, (), "is not a non-empty list of resource names", 2),
    ({"x": ("r1", "r2", "r3")}, (), "resource names", 3),
    ({"fingers": ("r1", "cam_l")}, (), "takes", 4),
    ({}, ("pi_nope",), "no step named pi_nope", 0),
])
def test_bad_set_bindings_and_unknown_steps_are_located_bind_errors(values, without, words, line):
    """A set bound to unknown resources or to numbers, a constant bound to names, a set whose
    resources no longer fit its uses, or a step name the template lacks: a BindError whose
    diagnostic names the problem at the declaration (or the use) it comes from."""
    with pytest.raises(BindError) as info:
        bind(check_source(GRASP, "grasp.cbl"), values, without)
    d = info.value.diagnostics[0]
    assert words in d.message, d.message
    assert d.span.file == "grasp.cbl" and d.span.line == line
