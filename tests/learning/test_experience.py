"""The experience file: appended per trial, survives a kill, resumes to the same results, reports a
damaged last line, and keeps physics-fault trials out of the estimator's data."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from cbl.errors import PhysicsFault
from cbl.learning.errors import ExperienceError
from cbl.learning.experience import (DAMAGED_FILE, EXPERIENCE_FILE, DamagedExperience, experiences,
                                     read_experience)
from cbl.learning.learner import LearnerConfig, SchemaLearner
from cbl.learning.synthetic import SyntheticProcess, synthetic_schema

HERE = Path(__file__).parent


def results(records):
    """What a run decided and saw: every record without its wall-clock time."""
    return [r.model_dump(exclude={"wall_s"}) for r in records]


def uninterrupted(tmp: Path, trials: int, seed: int = 3, fault_rate: float = 0.1):
    learner = SchemaLearner(synthetic_schema(), LearnerConfig(seed=seed), tmp)
    return learner.run(SyntheticProcess(seed=seed, fault_rate=fault_rate), trials)


def test_each_trial_is_one_line_and_reads_back_equal(tmp_path):
    """After n trials the file holds n records that parse back to what the learner kept."""
    records = uninterrupted(tmp_path / "run", 6)
    loaded = read_experience(tmp_path / "run" / EXPERIENCE_FILE)
    assert loaded.damaged is None
    assert [r.model_dump() for r in loaded.records] == [r.model_dump() for r in records]
    first = json.loads((tmp_path / "run" / EXPERIENCE_FILE).read_text().splitlines()[0])
    assert first["schema_version"] == 1 and first["trial"] == 0 and first["actions"][0]["key"] == "pi_track"


def test_a_run_killed_between_trials_resumes_to_the_same_results(tmp_path):
    """A subprocess SIGKILLed as trial 9 starts keeps trials 0-8; resuming to 20 equals a run never killed."""
    killed = tmp_path / "killed"
    proc = subprocess.run([sys.executable, str(HERE / "killed_run.py"), str(killed), "20", "9"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == -9, proc.stderr
    assert len(read_experience(killed / EXPERIENCE_FILE).records) == 9
    resumed = SchemaLearner.resume(killed).run(SyntheticProcess(seed=3, fault_rate=0.1), 20)
    assert results(resumed) == results(uninterrupted(tmp_path / "whole", 20))
    assert results(read_experience(killed / EXPERIENCE_FILE).records) == results(resumed)


def test_a_damaged_last_line_is_reported_kept_aside_and_the_trial_runs_again(tmp_path):
    """A half-written last line warns, is moved to the damaged file, and the resumed run equals one never damaged."""
    run = tmp_path / "run"
    uninterrupted(run, 8)
    path = run / EXPERIENCE_FILE
    lines = path.read_text().splitlines(keepends=True)
    half = lines[-1][: len(lines[-1]) // 2]
    path.write_text("".join(lines[:-1]) + half)
    with pytest.warns(DamagedExperience, match=r"experience.jsonl:8: the last line is damaged"):
        loaded = read_experience(path)
    assert len(loaded.records) == 7 and loaded.damaged.line == 8 and loaded.damaged.text == half
    with pytest.warns(DamagedExperience):
        learner = SchemaLearner.resume(run)
    assert half in (run / DAMAGED_FILE).read_text()
    resumed = learner.run(SyntheticProcess(seed=3, fault_rate=0.1), 12)
    assert results(resumed) == results(uninterrupted(tmp_path / "whole", 12))


def test_a_complete_last_line_without_its_newline_counts_as_unfinished(tmp_path):
    """A record whose newline never reached the disk is reported as damaged, not trusted."""
    run = tmp_path / "run"
    uninterrupted(run, 3)
    path = run / EXPERIENCE_FILE
    path.write_text(path.read_text()[:-1])
    with pytest.warns(DamagedExperience, match="no newline"):
        assert len(read_experience(path).records) == 2


def test_damage_before_the_last_line_is_an_error_naming_the_line(tmp_path):
    """Only the last line can be a kill's half-write; a bad line 2 of 4 is refused with its location."""
    run = tmp_path / "run"
    uninterrupted(run, 4)
    path = run / EXPERIENCE_FILE
    lines = path.read_text().splitlines(keepends=True)
    lines[1] = '{"schema_version": 1, "trial": \n'
    path.write_text("".join(lines))
    with pytest.raises(ExperienceError, match=r"experience.jsonl:2: record does not parse"):
        read_experience(path)


def test_physics_fault_trials_stay_in_the_file_and_out_of_the_estimator(tmp_path):
    """Faulted trials are flagged in the file; the estimator holds exactly the actions of the other trials."""
    schema = synthetic_schema()
    learner = SchemaLearner(schema, LearnerConfig(seed=3), tmp_path / "run")
    records = learner.run(SyntheticProcess(seed=3, fault_rate=0.3), 20)
    faulted = [r for r in records if r.physics_fault is not None]
    assert faulted and all(r.physics_fault.quantity == "speed" for r in faulted)
    assert all(not r.reached_absorbing for r in faulted)
    clean_actions = sum(len(r.actions) for r in records if r.physics_fault is None)
    assert learner.estimator.count == clean_actions == len(experiences(schema, records))
    assert len(read_experience(tmp_path / "run" / EXPERIENCE_FILE).records) == 20


def test_resume_refuses_a_different_configuration_and_a_fresh_run_refuses_old_experience(tmp_path):
    """Resuming with another seed, or starting over a folder of experience without its header, is an error."""
    run = tmp_path / "run"
    uninterrupted(run, 2)
    with pytest.raises(ExperienceError, match="configuration differs"):
        SchemaLearner.resume(run, config=LearnerConfig(seed=4))
    (run / "learner.json").unlink()
    with pytest.raises(ExperienceError, match="holds experience but no learner.json"):
        SchemaLearner(synthetic_schema(), LearnerConfig(seed=3), run)


class RaisingFaults(SyntheticProcess):
    """The synthetic process, raising PhysicsFault from every third trial's grasp instead of reporting it."""

    def start(self, experiment, trial):
        self.trial = trial
        return super().start(experiment, trial)

    def execute(self, action):
        if action.cls == "grasp" and self.trial % 3 == 2:
            raise PhysicsFault("towel_roll", "penetration", 0.03, 0.01, 2.5)
        return super().execute(action)


def test_a_raised_physics_fault_ends_the_trial_flagged(tmp_path):
    """A process that raises PhysicsFault gets the same treatment as one that reports it."""
    learner = SchemaLearner(synthetic_schema(), LearnerConfig(seed=1), tmp_path / "run")
    records = learner.run(RaisingFaults(seed=1, p_reach=1.0), 6)
    assert [r.physics_fault is not None for r in records] == [False, False, True, False, False, True]
    assert records[2].physics_fault.body == "towel_roll" and records[2].physics_fault.sim_time_s == 2.5
    assert learner.estimator.count == 4 * 3
