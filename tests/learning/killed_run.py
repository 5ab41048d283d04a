"""Run the learner on the synthetic process into DIR, killing itself (SIGKILL) as trial KILL_AT starts.

Usage: python killed_run.py DIR TRIALS KILL_AT
"""

from __future__ import annotations

import os
import signal
import sys
from pathlib import Path

from cbl.learning.learner import LearnerConfig, SchemaLearner
from cbl.learning.synthetic import SyntheticProcess, synthetic_schema


class KilledAt(SyntheticProcess):
    """The synthetic process, which kills the whole interpreter when trial ``kill_at`` starts."""

    def __init__(self, kill_at: int, **kw):
        super().__init__(**kw)
        self.kill_at = kill_at

    def start(self, experiment, trial):
        if trial == self.kill_at:
            os.kill(os.getpid(), signal.SIGKILL)
        return super().start(experiment, trial)


if __name__ == "__main__":
    out, trials, kill_at = Path(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
    learner = SchemaLearner(synthetic_schema(), LearnerConfig(seed=3), out)
    learner.run(KilledAt(kill_at, seed=3, fault_rate=0.1), trials)
