"""Settings files that used to be accepted but wrong are refused with the field named, or merged,
or warned about."""

from __future__ import annotations

import ast
import inspect
import json
from pathlib import Path

import pytest

from cbl.errors import SettingsError

from cbl.compiler.api import check_source
from cbl.errors import UsageError
from cbl.runtime.program import Program
from cbl.runtime.settings import PHYSICS_STEP_S, Settings, load_settings, settings_warnings
from tests.cli import cbl

ROOT = Path(__file__).resolve().parents[2]
REACH = "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.50, -0.30, 0.90]) until converged timeout 5\n"


def write(tmp_path: Path, data) -> Path:
    f = tmp_path / "settings.json"
    f.write_text(json.dumps(data))
    return f


def test_a_potentials_table_merges_into_the_defaults(tmp_path):
    """A file's potentials table naming only phi_f keeps phi_p's gain, so a reach lowers (it
    failed with KeyError 'phi_p'); a partial low_error table keeps the other domains."""
    s = load_settings(write(tmp_path, {"potentials": {"phi_f": {"gain": 20.0},
                                                      "phi_p": {"low_error": {"Position": 0.01}}}}))
    assert s.potentials["phi_f"].gain == 20.0 and s.potentials["phi_f"].low_error == {"Force": 0.15}
    assert s.potentials["phi_p"].gain == Settings().potentials["phi_p"].gain
    assert s.potentials["phi_p"].low_error == {"Position": 0.01, "ImagePosition": 4.0}
    program = Program(check_source(REACH, "r.cbl"), s)
    assert program.steps[0].plan.gain == Settings().potentials["phi_p"].gain
    t = load_settings(write(tmp_path, {"output_tolerance": {"Joint": 0.01}}))
    assert t.output_tolerance["Joint"] == 0.01 and t.output_tolerance["Position"] == Settings().output_tolerance["Position"]


@pytest.mark.parametrize("data, field, text", [
    ({"control_period_s": 0.0005}, "control_period_s", "whole number of 1 ms physics steps"),
    ({"control_period_s": 0.0025}, "control_period_s", "whole number of 1 ms physics steps"),
    ({"output_tolerance": {"Position": -0.001}}, "output_tolerance.Position", "greater than 0"),
    ({"potentials": {"phi_p": {"low_error": {"Position": -0.005}}}}, "potentials.phi_p.low_error.Position",
     "greater than 0"),
    ({"overrides": {"phi_p|tau_p(r1)^sigma_p(r1)": {"low_error": -1.0}}},
     "overrides.phi_p|tau_p(r1)^sigma_p(r1).low_error", "greater than 0"),
    ({"schema_version": 7}, "schema_version", "settings version 7 is not one this cbl reads"),
    ({"stall_progress": 1.0}, "stall_progress", "less than 1"),
    ({"potentials": {"phi_q": {"gain": 1.0}}}, "potentials.phi_q.low_error", "Field required"),
])
def test_wrong_settings_are_refused_naming_the_field(tmp_path, data, field, text):
    """Each value that was accepted and then silently broke a run is refused, naming its field."""
    with pytest.raises(UsageError) as info:
        load_settings(write(tmp_path, data))
    assert f"  {field}: " in str(info.value) and text in str(info.value)


def test_whole_periods_are_accepted_and_the_physics_step_is_the_simulators():
    """Control periods of whole physics steps pass; the step is the simulator's own."""
    from cbl.sim.world import World

    assert Settings.model_validate({"control_period_s": 0.001}).control_period_s == 0.001
    assert Settings.model_validate({"control_period_s": 0.003}).control_period_s == 0.003
    # World's default step, read from its source: the fast lane's conftest replaces World.__init__
    init = next(n for n in ast.walk(ast.parse(inspect.getsource(World))) if isinstance(n, ast.FunctionDef)
                and n.name == "__init__")
    defaults = {a.arg: d for a, d in zip(init.args.kwonlyargs, init.args.kw_defaults)}
    assert ast.literal_eval(defaults["timestep_s"]) == PHYSICS_STEP_S


def test_settings_errors_do_not_echo_the_file(tmp_path):
    """A file that is not settings (a token, a password line) is refused without its content."""
    f = tmp_path / "s.json"
    for content in ('{"inverse": "ghp_SECRETTOKEN"}', "root:x:0:0:root:/root:/bin/bash", '["SECRET"]'):
        f.write_text(content)
        with pytest.raises(UsageError) as info:
            load_settings(f)
        assert "SECRET" not in str(info.value) and "root:x" not in str(info.value) and str(f) in str(info.value)


def test_unknown_potentials_and_spaces_are_warned_about_and_unknown_overrides_refused():
    """Table entries naming no declared potential or space are warnings; an override key that
    names nothing the program declares (controller text is no key) is a SettingsError."""
    check = check_source(REACH, "r.cbl")
    s = Settings.model_validate({
        "potentials": {"phi_zz": {"gain": 1.0, "low_error": {"Force": 1.0}}},
        "output_tolerance": {"Positoin": 0.01}})
    assert settings_warnings(s, Program(check, s)) == [
        "potentials: 'phi_zz' is not a declared potential",
        "output_tolerance: 'Positoin' is not a declared space",
    ]
    assert settings_warnings(Settings(), Program(check)) == []
    keyed_by_text = Settings.model_validate({"overrides": {"phi_p|tau_p(r1)^sigma_p(r1)": {"gain": 2.0}}})
    with pytest.raises(SettingsError, match="names no definition or objective"):
        Program(check, keyed_by_text)


def test_cli_refuses_bad_settings_with_exit_2(tmp_path):
    """cbl run --settings with a period under the physics step exits 2 naming the field, before
    any simulation and without an internal error."""
    prog = tmp_path / "r.cbl"
    prog.write_text(REACH)
    r = cbl("run", prog, "--out", tmp_path / "o", "--settings", write(tmp_path, {"control_period_s": 0.0002}))
    assert r.returncode == 2 and "control_period_s: the control period must be" in r.stderr, r.stderr
    assert "internal error" not in r.stderr and not (tmp_path / "o").exists()


@pytest.mark.parametrize("data, expect", [
    (b'{"schema_version": 1, "damping": "\xff"}', ":1:35: not UTF-8 text"),
    (b'{"overrides": ' + b"[" * 100_000 + b"]" * 100_000 + b"}", ":1:78: nested more than 64 brackets deep"),
    (b'{"damping": NaN}', ": invalid JSON: NaN is not a JSON number"),
])
def test_unreadable_settings_are_located_usage_errors(tmp_path, data, expect):
    """A non-UTF-8 settings file, one nested 100,000 brackets deep and one with NaN are usage
    errors located in the file, not internal errors."""
    f = tmp_path / "s.json"
    f.write_bytes(data)
    with pytest.raises(UsageError) as info:
        load_settings(f)
    assert f"cannot read settings: {f}{expect}" in str(info.value)


def test_device_settings_are_refused():
    """--settings /dev/zero is refused as not a regular file instead of read until memory runs out."""
    with pytest.raises(UsageError, match="not a regular file"):
        load_settings("/dev/zero")
