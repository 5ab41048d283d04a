"""unit() of reference vectors: zero, not a random direction, under the contact threshold."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from cbl.runtime import references as R
from cbl.runtime.settings import Settings


def test_unit_of_a_force_under_the_contact_threshold_is_zero():
    """unit(sigma_f) of a tip reading 0.1 N (noise, no contact) is zero; at 1 N it is the direction."""
    settings = Settings()
    force = R.RefSensor(SimpleNamespace(kind="Force"))
    floor = R.unit_floor(force, settings)
    assert floor == settings.contact_threshold_n
    v = np.array([0.1, 0.0, 0.0, 0.0, 1.0, 0.0])  # two contacts: one in the air, one pressing
    assert np.allclose(R.apply_op("unit", [v], floor), [0, 0, 0, 0, 1, 0])


def test_unit_of_no_value_is_zero_and_small_non_force_vectors_keep_their_direction():
    """A NaN item (a contact with no value) gives zero; a 1 mm position difference keeps its direction."""
    v = np.array([np.nan, np.nan, np.nan, 0.001, 0.0, 0.0])
    floor = R.unit_floor(R.RefSensor(SimpleNamespace(kind="Position")), Settings())
    assert floor == 1e-12
    assert np.allclose(R.apply_op("unit", [v], floor), [0, 0, 0, 1, 0, 0])


def test_guarded_move_force_reference_kind_is_force():
    """sigma_f lowers to a sensor of kind Force, so the guarded move's unit(sigma_f(M)) uses the floor."""
    from cbl.compiler.api import check_source
    from cbl.runtime.program import Program
    from tests.runtime.runtime_helpers import empty_scene

    result = check_source("use dexter\nrun pi_gm|(r1)([0.5, -0.3, 0.9]) timeout 1\n", "t.cbl")
    assert result.ok
    program = Program(result, Settings(), empty_scene())
    kinds = set()

    def walk(n):
        if isinstance(n, R.RefOp) and n.op == "unit":
            kinds.add(n.args[0].sensor.kind)
        for a in getattr(n, "args", ()) or ():
            walk(a)

    from cbl.runtime.execute import plan_primitives

    for p in plan_primitives(program.steps[0].plan):
        if p.reference is not None:
            walk(p.reference)
    assert kinds == {"Force"}


def test_reference_text_keeps_the_parentheses_it_needs():
    """Progress lines and result.json name a computed reference as the grammar reads it."""
    from cbl.compiler.api import check_source
    from cbl.runtime.execute import plan_primitives
    from cbl.runtime.program import Program

    refs = ["sigma_p(r1) + 0.3 * (sigma_cent3(cam_l, cam_r) + 0.4 * sigma_maj3(cam_l, cam_r) - sigma_p(r1))",
            "sigma_p(r1) - (sigma_p(r2) - sigma_p(r3))", "-(sigma_p(r2) - sigma_p(r3)) + sigma_p(r1)",
            "sigma_p(r2) - sigma_p(r3) + sigma_p(r1)", "2.0 * sigma_p(r1) / 2.0"]
    text = "use dexter\n" + "".join(f"run phi_p|tau_p(r1)^sigma_p(r1)({r})\n" for r in refs)
    program = Program(check_source(text, "refs.cbl"))
    got = [plan_primitives(ls.plan)[0].ident for ls in program.steps]
    assert got == [f"phi_p^sigma_p(r1)({r})" for r in refs]
