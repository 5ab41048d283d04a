"""The experiments' programs: checked templates whose constants are bound through the compiler,
steps found by name, settings keyed by definition and objective names (no simulator)."""

from __future__ import annotations

import math

import pytest

from cbl.compiler.api import check_source
from cbl.compiler.bind import BindError, bind
from cbl.errors import SettingsError
from cbl.experiments.templates import PROGRAMS, template
from cbl.runtime.endings import Status
from cbl.runtime.program import Program
from cbl.runtime.settings import Override, Settings
from cbl.world.scene import load_scene

REACH = ("use dexter\nconst x = [0.5, -0.2, 0.1]\nconst t = 1.0\n"
         "objective there = phi_p^sigma_p(r1)(x)\n"
         "run phi_p|tau_p(r1)^sigma_p(r1)(x) until there timeout 2\n"
         "run pi_gm|(r1, r2, r3)(x, x, x) timeout 1\n")


@pytest.mark.parametrize("name", sorted(p.stem for p in PROGRAMS.glob("*.cbl")))
def test_every_template_checks_as_written(name):
    """Each shipped template checks clean on its own, so `cbl check` sees what trials run."""
    assert template(name).ok


def test_bound_values_reach_the_typed_program():
    """A bound vector and number replace the declared values in the checked constants."""
    bound = bind(check_source(REACH, "reach.cbl"), {"x": (0.55, -0.25, 0.12), "t": 2.5})
    assert bound.ok
    assert bound.constants["x"][0] == (0.55, -0.25, 0.12)
    assert bound.constants["t"][0] == (2.5,)


@pytest.mark.parametrize("values,words", [
    ({"y": 1.0}, "declares no constant y"),
    ({"x": 1.0}, "a number where a vector of 3 is declared"),
    ({"x": (1.0, 2.0)}, "a vector of 2 where a vector of 3 is declared"),
    ({"t": (1.0, 2.0, 3.0)}, "a vector of 3 where a number is declared"),
    ({"t": math.inf}, "not a finite number"),
])
def test_bad_bindings_are_located_diagnostics(values, words):
    """An unknown constant, a value of another shape or a non-finite one is a bind diagnostic
    at the constant's declaration, never a silently wrong program."""
    with pytest.raises(BindError) as info:
        bind(check_source(REACH, "reach.cbl"), values)
    d = info.value.diagnostics[0]
    assert d.code == "bind" and words in d.message
    if "declares no" not in words:
        assert d.span.file == "reach.cbl" and d.span.line in (2, 3)


def test_steps_are_named_by_their_until_objective_or_their_definition():
    """The reach runs until `there`, the guarded move is `pi_gm`; Program.step finds each and
    refuses a name no step has."""
    program = Program(check_source(REACH, "reach.cbl"))
    assert [s.name for s in program.steps] == ["there", "pi_gm"]
    assert program.step("pi_gm").index == 2
    with pytest.raises(KeyError):
        program.step("grasped")


def test_overrides_are_keyed_by_definition_and_objective_names():
    """`pi_gm.phi_p` sets the guarded move's position term only, `there` the objective's
    threshold; the reach's own phi_p keeps the default gain."""
    settings = Settings(overrides={"pi_gm.phi_p": Override(gain=1.5), "there": Override(low_error=0.02)})
    program = Program(check_source(REACH, "reach.cbl"), settings)
    reach, gm = (program.steps[0].plan, program.steps[1].plan)
    gm_terms = {t.potential.name: t.gain for t in gm.terms}
    assert gm_terms == {"phi_p": 1.5, "phi_f": settings.potentials["phi_f"].gain}
    assert reach.gain == settings.potentials["phi_p"].gain
    assert dict(program.objectives)["there"].low_error == 0.02


@pytest.mark.parametrize("overrides,words", [
    ({"pi_nope.phi_p": Override(gain=1.0)}, "names no definition or objective pi_nope"),
    ({"pi_gm.phi_zz": Override(gain=1.0)}, "names no potential phi_zz"),
    ({"phi_p|tau_p(r1)^sigma_p(r1)": Override(gain=1.0)}, "names no definition or objective"),
])
def test_override_keys_that_name_nothing_are_refused_at_start_up(overrides, words):
    """An override key that names no definition, objective or potential of the program is a
    SettingsError before anything runs, not a setting that silently never applies."""
    with pytest.raises(SettingsError, match=words):
        Program(check_source(REACH, "reach.cbl"), Settings(overrides=overrides))


def test_a_potential_without_a_gain_is_refused_at_start_up():
    """A potential of the vocabulary with no gain in the settings (a file's table merges into the
    defaults, so this is a potential the defaults lack) fails with a SettingsError naming it,
    not a bare KeyError mid-run."""
    settings = Settings()
    del settings.potentials["phi_mr"]
    with pytest.raises(SettingsError, match="no gain for potential phi_mr"):
        Program(check_source(REACH, "reach.cbl"), settings)


def test_hold_templates_bind_the_set_up_targets():
    """The hold experiment's programs lower with bound targets and name the steps its trace
    reads: pi_gm, grasped, held; clear, lifted, pi_trans."""
    from cbl.experiments.hold import default_settings, lift_targets
    from cbl.experiments.templates import program

    scene = load_scene("scenes/towel_roll.json")
    grasp = program("hold_grasp", {"gm_r1": (0.55, -0.15, 0.89)}, default_settings("towel_roll"), scene)
    lift = program("hold_lift", lift_targets([(0.56, -0.15, 0.99), (0.45, -0.15, 0.99)]),
                   default_settings("towel_roll"), scene)
    assert [s.name for s in grasp.steps] == ["pi_gm", "grasped", "held"]
    assert [s.name for s in lift.steps] == ["clear", "lifted", "pi_trans"]
    assert lift.check.constants["clear_r1"][0] == (0.56, -0.15, 0.905)


def test_statuses_are_the_stored_strings():
    """Status values are the strings result.json stores, physics-fault among them."""
    assert Status.PHYSICS_FAULT == "physics-fault" and str(Status.OBJECTIVE_HOLDS) == "objective-holds"
