"""The checkout cbl runs from: the experiments' scene files are in its ``scenes/`` folder, found
from here whatever the current folder (a run from elsewhere named ``/tmp/scenes/...``)."""

from __future__ import annotations

from pathlib import Path

CHECKOUT = Path(__file__).resolve().parents[2]
