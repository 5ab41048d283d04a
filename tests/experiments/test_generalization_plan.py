"""Section 7.5's object lists from the survey's features (no simulation)."""

from __future__ import annotations

import json
import math

import pytest

from cbl.cli.main import main
from cbl.errors import UsageError
from cbl.experiments.generalization_plan import (OPEN_SPAN_M, GeneralizationPlan, choose_training, exclusion,
                                                 make_plan, measured_means)
from cbl.fileio import finite_json

SURVEY = "experiments/vision_measure/library/vision_measure.json"


def _survey(rows):
    return {"measurements": [dict(object=o, eccentricity=e, length_m=n, elevation_rad=p, error=err)
                             for o, e, n, p, err in rows]}


def test_means_leave_out_failed_poses_and_objects_with_none():
    means = measured_means(_survey([("towel_roll", 2.0, 0.20, 1.5, None), ("towel_roll", 1.8, 0.22, 1.6, None),
                                    ("towel_roll", 9.0, 9.0, 9.0, "physics fault"), ("beach_ball", 1, 1, 1, "fault")]))
    assert list(means) == ["towel_roll"]
    values, poses = means["towel_roll"]
    assert poses == 2 and values == pytest.approx({"eccentricity": 1.9, "length_m": 0.21, "elevation_rad": 1.55})


def test_one_hand_cannot_pass_a_ball_wider_than_its_open_span_nor_hold_the_heavy_bottle():
    assert exclusion("towel_roll") == (pytest.approx(0.10), "")
    smallest, why = exclusion("plastic_ball")
    assert smallest == pytest.approx(0.16) and smallest > OPEN_SPAN_M and "wider than the open hand passes (13.3 cm)" in why
    # the box's 120 N/m pulls each tip centre, 3.5 + 1 cm from the centroid, with 5.4 N
    assert "1.10 kg, heavier than its 5.4 N squeeze (120 N/m) holds with friction 0.5 (0.55 kg)" in \
        exclusion("detergent_bottle")[1]


def test_training_objects_are_chosen_farthest_first_from_the_box():
    points = {"butter_cracker_box": (0.0, 0.0), "a": (1.0, 0.0), "b": (0.5, 0.1), "c": (0.0, 1.0), "d": (1.0, 1.0)}
    assert choose_training(points, count=3) == ["butter_cracker_box", "d", "a"]   # a and c tie: by name
    with pytest.raises(UsageError, match="not among the graspable"):
        choose_training({"a": (0, 0)})


def test_the_library_plan_fixes_five_training_objects_and_every_other_graspable_one_for_test():
    plan = make_plan(json.load(open(SURVEY)), SURVEY)
    roles = {o.name: o.role for o in plan.objects}
    assert plan.training[0] == "butter_cracker_box" and len(plan.training) == 5
    assert {n for n, r in roles.items() if r == "excluded"} == {"beach_ball", "plastic_ball", "detergent_bottle",
                                                                  "grocery_11"}
    assert sorted(plan.test) == sorted(n for n, r in roles.items() if r == "test") and len(plan.test) == 22
    assert not set(plan.training) & set(plan.test)
    assert all(s > 0 for s in plan.scale.values()) and plan.scale["elevation_rad"] == pytest.approx(math.pi / 2, abs=0.05)


def test_generalize_plan_writes_the_plan_and_fig_7_15(tmp_path, capsys):
    assert main(["experiment", "generalize", "--plan", "--out", str(tmp_path)]) == 0
    plan = GeneralizationPlan.model_validate_json((tmp_path / "plan.json").read_text())
    assert plan.training[0] == "butter_cracker_box" and (tmp_path / "fig_7_15.png").read_bytes()[:4] == b"\x89PNG"
    out = capsys.readouterr().out
    assert out.startswith("training (5): butter_cracker_box") and "--present butter_cracker_box:lying,grocery_19:standing" in out and "| butter_cracker_box | training |" in out


def test_generalize_asks_what_to_do_and_locates_a_bad_survey(tmp_path, capsys):
    with pytest.raises(SystemExit) as stop:   # argparse's usage error
        main(["experiment", "generalize", "--out", str(tmp_path)])
    assert stop.value.code == 2
    assert "one of the arguments --plan --test --redraw is required" in capsys.readouterr().err
    bad = tmp_path / "s.json"
    bad.write_text('{"measurements": [1, 2,]}')
    assert main(["experiment", "generalize", "--plan", "--measured", str(bad), "--out", str(tmp_path)]) == 2
    assert "s.json" in capsys.readouterr().err and not (tmp_path / "plan.json").exists()


def test_non_finite_numbers_dump_as_null():
    assert json.dumps(finite_json({"a": [1.0, math.nan, {"b": math.inf}], "c": "x"}), allow_nan=False) == \
        '{"a": [1.0, null, {"b": null}], "c": "x"}'


def test_an_object_without_a_measured_grasp_force_gain_is_squeezed_as_the_box_is():
    from cbl.experiments.lrg_process import hold_kappa_gf

    assert (hold_kappa_gf("towel_roll"), hold_kappa_gf("butter_cracker_box"), hold_kappa_gf("grocery_14")) == \
        (60.0, 120.0, 120.0)
