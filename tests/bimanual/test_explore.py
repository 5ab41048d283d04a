"""cbl bimanual explore on the trial runner, over a transition model (no simulator): the same
trials for any number of workers, and a killed run resumed to the same experience."""

from __future__ import annotations

import json

from cbl.bimanual.explore import ExploreTrial, explore, merged_experience, trial_seed
from cbl.bimanual.mdp import ACTION_INDEX, Experience
from cbl.bimanual.search import known_model
from cbl.bimanual.state import START
from cbl.experiments.backend import ProcessPool
from tests.cli import cbl


def _model(tmp_path):
    path = tmp_path / "model.json"
    known_model().save(path)
    return path


def _untimed(t: ExploreTrial) -> dict:
    return t.model_dump(exclude={"wall_s"})


def test_trials_are_the_same_for_one_and_two_workers(tmp_path):
    """Each trial carries its own seed: one worker and two give the same trials and the same
    experience file, and each trial's transitions are those its actions and states record."""
    model = _model(tmp_path)
    one = explore(6, tmp_path / "one", seed=3, max_steps=15, model=model).trials
    two = explore(6, tmp_path / "two", seed=3, max_steps=15, model=model, backend=ProcessPool(2)).trials
    assert [_untimed(t) for t in one] == [_untimed(t) for t in two]
    assert (tmp_path / "one" / "experience.json").read_text() == (tmp_path / "two" / "experience.json").read_text()
    for t in one:
        assert t.states[0] == START and len(t.states) == len(t.actions) + 1 and t.result is None
        exp = Experience.from_json(t.experience)
        assert sum(sum(c.values()) for c in exp.counts.values()) == len(t.actions)
        for a, before, after in zip(t.actions, t.states, t.states[1:]):
            assert exp.successors(before, ACTION_INDEX[a])[after] >= 1
    assert any(t.rewarded for t in one) and len({tuple(t.actions) for t in one}) == 6
    assert trial_seed(3, 1) != trial_seed(3, 2) != trial_seed(4, 1)


def test_a_resumed_run_ends_with_the_uninterrupted_experience(tmp_path):
    """A run whose last trial's record is lost (killed before it was written) resumes: only that
    trial runs again, and the merged experience equals the uninterrupted run's."""
    model = _model(tmp_path)
    out = tmp_path / "run"
    full = explore(4, out, seed=0, max_steps=10, model=model).trials
    expected = (out / "experience.json").read_text()
    (out / "trials" / "004.json").unlink()
    (out / "experience.json").unlink()
    again = explore(4, out, seed=0, max_steps=10, model=model, resume=True)
    assert [_untimed(t) for t in again.trials] == [_untimed(t) for t in full]
    assert (out / "experience.json").read_text() == expected
    assert merged_experience(again.trials).to_json() == json.loads(expected)


def test_cli_refuses_a_bad_model_and_a_clashing_run(tmp_path):
    """A file that is not an experience is named; a new run over an unfinished one's folder is
    refused unless resumed; neither prints a traceback."""
    bad = tmp_path / "bad.json"
    bad.write_text('{"schema_version": 7}')
    p = cbl("bimanual", "explore", "--experience", str(bad), "--out", str(tmp_path / "x"))
    assert p.returncode == 2 and "not a bimanual experience file" in p.stderr and "Traceback" not in p.stderr
    model = _model(tmp_path)
    out = tmp_path / "run"
    p = cbl("bimanual", "explore", "--experience", str(model), "--trials", "3", "--workers", "1", "--out", str(out))
    assert p.returncode == 0, p.stderr
    assert "transitions" in p.stdout and "rewarded" in p.stdout
    (out / "trials" / "003.json").unlink()
    p = cbl("bimanual", "explore", "--experience", str(model), "--trials", "3", "--workers", "1", "--out", str(out))
    assert p.returncode == 2 and "--resume" in p.stderr and "Traceback" not in p.stderr
