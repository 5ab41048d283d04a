"""Chapter 8's runs on a fake runner: S_lrg23's greedy and curiosity learners record the grasp
each trial ran and the best estimate per grasp, which Fig. 8.1/8.4 and the summary read."""

from __future__ import annotations

import json

import pytest

from cbl.experiments.exploration_figures import choice_by_trial, estimate_by_trial, exploration_summary
from cbl.experiments.lrg_learning import draw_figures, run_learning, summary
from cbl.experiments.lrg_process import GRASPS
from cbl.learning.from_cbl import load_schema
from cbl.learning.learner import SchemaLearner
from tests.learning.test_robot_process import FakeRunner

PNG = b"\x89PNG\r\n\x1a\n"
GRASP_KEYS = {"close_slide2", "close_slide"}


class BothRunner(FakeRunner):
    """S_lrg23's templates: the two-contact grasp holds after a reach with theta over 1.0, the
    three-contact one after theta under 0.5."""

    def run(self, name, values):
        if name.startswith("lrg_reach"):
            self.reach = name
        if name.startswith("lrg_grasp"):
            self.grasp, self.opp = name, GRASPS[name]
            self.holds = (lambda t: t > 1.0) if name == "lrg_grasp2" else (lambda t: t < 0.5)
        return super().run(name, values)


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("explore")
    schema = load_schema("schemas/localize_reach_grasp.cbl", "S_lrg23")
    results = run_learning(schema, BothRunner, out, experiments=2, trials=8, seed=1,
                           modes=("greedy", "curiosity"), schema_name="S_lrg23", curiosity_k=2)
    return out, schema, results


def test_each_trial_records_its_grasp_and_the_best_estimate_of_each(run):
    out, schema, results = run
    for mode in ("greedy", "curiosity"):
        rs = results.of(mode)
        assert len(rs) == 16
        assert {r.grasp for r in rs} <= GRASP_KEYS and all(set(r.estimates) == GRASP_KEYS for r in rs)
        assert all(0.0 <= v <= 1.0 for r in rs for v in r.estimates.values())
    # the last record's estimates are the learner's own, as a resumed learner computes them
    for mode, explore in (("greedy", "greedy"), ("curiosity", "curiosity")):
        folder = out / mode / "exp1"
        assert json.loads((folder / "learner.json").read_text())["config"]["explore"] == explore
        learner = SchemaLearner.resume(folder, schema)
        last = [r for r in results.of(mode) if r.experiment == 1][-1]
        assert learner.best_by_key(tuple(last.context), "grasp") == last.estimates
    assert results.schema_name == "S_lrg23" and results.curiosity_k == 2


def test_fig_8_and_the_summary_are_drawn_from_the_records(run, tmp_path):
    _, _, results = run
    files = [f.name for f in draw_figures(results, tmp_path)]
    assert "fig_8.png" in files and (tmp_path / "fig_8.png").read_bytes().startswith(PNG)
    text = summary(results)
    assert "greedy: grasps run in the last ten trials: " in text and "curiosity: grasps run" in text
    assert exploration_summary(results) in text
    greedy = results.of("greedy")
    share = choice_by_trial(greedy, "close_slide2", results.trials) + choice_by_trial(greedy, "close_slide", results.trials)
    assert all(abs(s - 1.0) < 1e-12 for s in share)   # the fake's reaches all converge: every trial grasps
    mean, sd = estimate_by_trial(greedy, "close_slide", results.trials)
    assert mean.shape == (8,) and (sd >= 0).all()


def test_a_resume_with_another_curiosity_look_back_is_refused(run):
    from cbl.errors import UsageError
    out, schema, _ = run
    with pytest.raises(UsageError, match="curiosity look-back 2 there, 3 here"):
        run_learning(schema, BothRunner, out, experiments=2, trials=8, seed=1, modes=("curiosity",),
                     schema_name="S_lrg23", curiosity_k=3, resume=True)


@pytest.mark.slow
def test_redraw_judges_the_run_against_separate_evaluations(run, tmp_path, capsys):
    """``--evaluate GRASP=SWEEP_DIR`` reads each grasp's best sweep cell and prints chapter 8's
    acceptance; a grasp the run does not estimate is a usage error naming those it does."""
    from cbl.cli.main import main
    from cbl.experiments.lrg_learning import RESULTS_FILE, LrgRecord, LrgResults

    out, _, _ = run
    sweeps = {}
    for key, theta in (("close_slide2", 1.5), ("close_slide", 0.2)):
        sweeps[key] = tmp_path / key
        sweeps[key].mkdir()
        records = [LrgRecord(mode="sweep", experiment=c, trial=0, parameters={"theta": t, "kappa": 0.5},
                             outcome=o, grasped=True) for c, (t, o) in enumerate(((theta, 0.7), (0.8, 0.2)))]
        (sweeps[key] / RESULTS_FILE).write_text(LrgResults(seed=0, experiments=2, trials=1, records=records)
                                                .model_dump_json())
    args = ["experiment", "lrg-learning", "--redraw", "--out", str(out)]
    assert main(args + [f"--evaluate={k}={d}" for k, d in sweeps.items()]) == 0
    text = capsys.readouterr().out
    assert "greedy (2 experiments): settles on one grasp" in text
    assert f"separate evaluation of close_slide2: 0.700 (theta 1.500, kappa 0.500; 1 trial, {sweeps['close_slide2']})" in text
    assert main(args + [f"--evaluate=close_slide4={sweeps['close_slide']}"]) == 2
    assert "the run estimates no grasp 'close_slide4'; it has close_slide, close_slide2" in capsys.readouterr().err
