"""Run the trials of the README (towel roll; box at its centre, 4, 6 and 8 cm from it) and
write ``experiments/hold/hold.png`` (side by side) and ``experiments/hold/summary.json`` (the
results without their traces).

    .venv/bin/python experiments/hold/figure.py
"""

from __future__ import annotations

import json
from pathlib import Path

from cbl.fileio import write_atomic
from cbl.experiments.hold import describe, plot_hold, run_hold

HERE = Path(__file__).parent

if __name__ == "__main__":
    results = [run_hold("towel_roll")] + [run_hold("cracker_box", off) for off in (0.0, 0.04, 0.06, 0.08)]
    for r in results:
        print(describe(r), flush=True)
    write_atomic(HERE / "hold.png", plot_hold(results))
    summary = [r.model_dump(exclude={"trace"}) for r in results]
    write_atomic(HERE / "summary.json", json.dumps(summary, indent=1) + "\n")
