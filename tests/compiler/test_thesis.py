"""The thesis's controllers check clean and fall in the classes the thesis puts them in."""

from __future__ import annotations

from pathlib import Path

import pytest

from cbl.compiler.api import check_expr, check_file, classes_of
from tests.compiler.thesis_controllers import ALL, TABLE_5_6

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("where,text", ALL, ids=[w for w, _ in ALL])
def test_thesis_controller_checks_clean(where, text):
    """Every controller of Appendix A and Tables 5.5-5.7 type-checks with no diagnostic."""
    r = check_expr(text)
    assert r.ok and not r.diagnostics, [d.message for d in r.diagnostics]


@pytest.mark.parametrize("where,text", TABLE_5_6, ids=[w for w, _ in TABLE_5_6])
def test_state_bits_are_objectives(where, text):
    """Table 5.6's state bits are objectives: a potential with a sensor and no effector."""
    r = check_expr(text)
    assert r.ok and r.typed.output is None


@pytest.fixture(scope="module")
def lrg():
    result = check_file(ROOT / "schemas" / "localize_reach_grasp.cbl")
    assert result.ok and not result.diagnostics, [d.message for d in result.diagnostics]
    return result.classes


MEMBERSHIP = [
    ("pi_sgx|(r1, r23)", "grasp"),
    ("pi_sgx|(r1, r2, r3)", "grasp"),
    ("pi_g|(r1, r23)", "grasp"),
    ("pi_rgtheta|(left)^(left, grav)", "grasp"),
    ("pi_gf|(left, right)", "hold"),
    ("pi_gf|(r1, r23)", "hold"),
    ("pi_rmaj3|(r1, r2, r3)(pi / 2) <| pi_pmaj|({r1, r2, r3})(0.5)", "reach"),
    ("pi_rmaj2|(r1, r23)(pi / 2) <| pi_pmaj|({r1, r23})(0.5)", "reach"),
    ("phi_p|tau_p(r1)^sigma_p(r1)([0.5, -0.2, 0.1])", "reach"),
    ("phi_p|tau_p(right)^sigma_p(right)([0.5, -0.2, 0.1]) <| pi_gf|(right)", "transport"),
    ("pi_trans|(left, right)([0.45, 0.05, 0.40], [0.45, -0.15, 0.40])", "transport"),
    ("phi_p|tau_p(pan_tilt)^sigma_p(pan_tilt)(sigma_cent2(cam_l))", "track"),
    ("pi_t|pan_tilt(sigma_cent2(cam_r))", "track"),
]


@pytest.mark.parametrize("text,cls", MEMBERSHIP)
def test_thesis_classes(lrg, text, cls):
    """Each controller belongs to exactly the class of eq. 7.14-7.18 the thesis gives it."""
    assert classes_of(text, lrg) == [cls]


def test_controllers_outside_every_class(lrg):
    """A posture controller or a plain force controller is none of track, reach, grasp, hold, transport."""
    assert classes_of("phi_k|tau_k(right_arm)^sigma_k(right_arm)", lrg) == []
    assert classes_of("phi_f|tau_f(r1)^sigma_f(r1)([0.0, 0.0, 1.0])", lrg) == []
