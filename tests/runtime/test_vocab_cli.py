"""`cbl vocab`: every vocabulary entry with its type, equation, implementing class and file."""

from __future__ import annotations

import json
import subprocess

from cbl.cli.vocab import vocabulary_rows
from cbl.compiler.vocabulary import load_scope
from tests.cli import cbl


def _cbl(*args: str) -> subprocess.CompletedProcess:
    return cbl("vocab", *args)


def test_vocab_lists_every_declared_transform_once_per_overload():
    """Each declared potential and each sensor and effector overload has exactly one row."""
    scope = load_scope(("dexter",))
    rows = vocabulary_rows()
    declared = len(scope.potentials) + sum(map(len, scope.sensors.values())) + sum(map(len, scope.effectors.values()))
    assert len(rows) == declared
    assert all(r["class"] and r["file"].split(":")[0].endswith(".py") for r in rows)


def test_vocab_json_gives_thesis_equations_and_implementing_files():
    """The residual potentials are eq. 4.1 and 4.2, their sensors 4.11 and 4.15, the stereo blob 7.2-7.4."""
    out = _cbl("phi_fr", "phi_mr", "sigma_fr", "sigma_mr", "sigma_cent3", "sigma_maj3", "sigma_min3",
               "--format", "json")
    assert out.returncode == 0, out.stderr
    eq = {r["name"]: r["equation"] for r in json.loads(out.stdout)}
    assert eq == {"phi_fr": "4.1", "phi_mr": "4.2", "sigma_fr": "4.11", "sigma_mr": "4.15",
                  "sigma_cent3": "7.2", "sigma_maj3": "7.3", "sigma_min3": "7.4"}
    row = next(r for r in json.loads(out.stdout) if r["name"] == "sigma_fr")
    assert row["class"] == "cbl.runtime.sensors.residual.ForceResidual"
    assert row["file"].startswith("cbl/runtime/sensors/residual.py:")


def test_vocab_refuses_an_unknown_name():
    """A name the vocabulary lacks is a usage error (exit 2) naming it, not a traceback."""
    out = _cbl("sigma_nope")
    assert out.returncode == 2
    assert "sigma_nope" in out.stderr and "Traceback" not in out.stderr
