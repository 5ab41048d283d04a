"""cbl check agrees with cbl run: the scene file and the robot's resources are judged by both, the
same way, before anything is simulated; files a program names are read with care."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
STEP = "run phi_p|tau_p(r1)^sigma_p(r1)([0.50, -0.30, 0.90]) until converged timeout 5\n"


@pytest.fixture
def cbl(capsys, monkeypatch):
    """Run the cbl command line in this process (what is tested is refused before any
    simulation), from a chosen current directory; returns exit code and output."""

    def run(*args, cwd=ROOT) -> subprocess.CompletedProcess:
        from cbl.cli.main import main

        monkeypatch.chdir(cwd)
        capsys.readouterr()
        code = main([str(a) for a in args])
        out = capsys.readouterr()
        return subprocess.CompletedProcess(args, code, out.out, out.err)

    return run


def both(cbl, prog: Path, *run_args, cwd=ROOT):
    """(check, run) of one program, run into a results folder next to it."""
    return cbl("check", prog, cwd=cwd), cbl("run", prog, "--out", prog.parent / "out", *run_args, cwd=cwd)


def test_unimplemented_resource_is_a_located_error_in_check_and_run(cbl, tmp_path):
    """A declared contact Dexter does not have (r7) is an error at its declaration, with a note at
    its use, from check and from run (which never reaches the KeyError of robot/resources.py)."""
    prog = tmp_path / "r7.cbl"
    prog.write_text("use dexter\nresource contact r7\nrun phi_p|tau_p(r7)^sigma_p(r7)([0.5, -0.3, 0.9]) timeout 1\n")
    check, run = both(cbl, prog)
    for r, stream in ((check, check.stdout), (run, run.stdout)):
        assert r.returncode == 1, r.stdout + r.stderr
        assert f"{prog}:2:1: error[no-implementation]: resource r7 (contact) has no implementation on dexter" in stream
        assert f"{prog}:3:17: note: r7 is used here" in stream
        assert "l1, l2, l3, r1, r2, r3" in stream
        assert "internal error" not in r.stderr and "KeyError" not in r.stderr
    assert not (tmp_path / "out").exists()


def test_joint_group_with_the_wrong_number_of_joints_is_refused(tmp_path):
    """A head resource declared with more joints than the robot's is an error at the declaration."""
    from cbl.compiler.api import check_source
    from cbl.runtime.preflight import preflight

    result = check_source("use dexter\nresource head nod(1)\nresource head pan_tilt2(3)\n", "h.cbl")
    messages = [(d.span.line, d.code, d.message) for d in preflight(result, "h.cbl").diagnostics]
    assert messages == [(2, "no-implementation", "resource nod (head) has no implementation on dexter"),
                        (3, "no-implementation", "resource pan_tilt2 (head) has no implementation on dexter")]
    assert preflight(check_source("use dexter\nresource head verge_r(1)\n", "v.cbl"), "v.cbl").ok


def test_missing_scene_is_reported_by_check_at_the_scene_line(cbl, tmp_path):
    """A scene file that does not exist is a check error at the program's scene line, as in run."""
    prog = tmp_path / "p.cbl"
    prog.write_text('use dexter\nscene "nowhere.json"\n' + STEP)
    check, run = both(cbl, prog)
    for r in (check, run):
        assert r.returncode == 1
        assert f"{prog}:2:1: error[scene]: {tmp_path / 'nowhere.json'}: cannot read scene file: no such file" in r.stdout


def test_shipped_programs_and_their_scenes_check_clean(cbl):
    """Every shipped program's scene exists and is valid (bimanual_rotation's beach ball included)."""
    files = sorted(str(p.relative_to(ROOT)) for p in (ROOT / "programs").glob("*.cbl"))
    r = cbl("check", *files)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "programs/bimanual_rotation.cbl: OK" in r.stdout


def test_scene_paths_are_relative_to_the_program_wherever_it_is_run_from(cbl, tmp_path):
    """A relative scene path is found next to the program from any current directory, and a file
    of that name in the current directory is never used instead."""
    (tmp_path / "sub").mkdir()
    prog = tmp_path / "sub" / "p.cbl"
    prog.write_text('use dexter\nscene "scenes/empty.json"\n' + STEP)
    # ROOT has scenes/empty.json, the program's folder does not: check from ROOT must refuse
    r = cbl("check", prog, cwd=ROOT)
    assert r.returncode == 1 and f"{tmp_path / 'sub' / 'scenes' / 'empty.json'}: cannot read" in r.stdout
    (tmp_path / "sub" / "scenes").mkdir()
    (tmp_path / "sub" / "scenes" / "empty.json").write_text((ROOT / "scenes" / "empty.json").read_text())
    for cwd in (ROOT, tmp_path, tmp_path / "sub"):
        r = cbl("check", prog, cwd=cwd)
        assert r.returncode == 0, (cwd, r.stdout)


def test_invalid_scene_is_reported_by_check_with_the_field(cbl, tmp_path):
    """A scene file with a bad field fails check at the scene line, naming the file and field."""
    scene = tmp_path / "bad.json"
    scene.write_text(json.dumps({"schema_version": 1, "objects": [
        {"name": "towel_roll", "position_m": [0.5, 0, 0.9], "mass_kg": -1}]}))
    prog = tmp_path / "p.cbl"
    prog.write_text('use dexter\nscene "bad.json"\n' + STEP)
    r = cbl("check", prog)
    assert r.returncode == 1
    assert f"{prog}:2:1: error[scene]: {scene}: objects[0].mass_kg: mass must be positive" in r.stdout


def test_scene_option_is_located_in_the_file_at_fault(cbl, tmp_path):
    """With --scene BAD.json a JSON error points at BAD.json's line and column, a bad field names
    BAD.json and the field, and neither points at the program's own scene line."""
    prog = tmp_path / "p.cbl"
    prog.write_text('use dexter\nscene "../does/not/matter.json"\n' + STEP)
    bad = tmp_path / "BAD.json"
    bad.write_text('{\n  "schema_version": 1,\n  "objects": [,]\n}\n')
    r = cbl("run", prog, "--scene", bad, "--out", tmp_path / "o")
    assert r.returncode == 1
    assert r.stdout.startswith(f"{bad}:3:15: error[scene]: {bad}: line 3 column 15: invalid JSON"), r.stdout
    assert f"{prog}:2" not in r.stdout and '"objects"' not in r.stdout
    bad.write_text(json.dumps({"schema_version": 1, "objects": [{"name": "towel_roll", "position_m": [0.5, 0]}]}))
    r = cbl("run", prog, "--scene", bad, "--out", tmp_path / "o")
    assert r.returncode == 1
    assert r.stdout.startswith(f"{bad}: error[scene]: {bad}: objects[0].position_m"), r.stdout


@pytest.mark.parametrize("device", ["/dev/zero", "/dev/urandom"])
def test_device_scenes_are_refused_at_once(cbl, tmp_path, device):
    """scene "/dev/zero" (endless) and "/dev/stdin" (blocks) are refused as not regular files,
    by check and by run, without reading them."""
    if not os.path.exists(device):
        pytest.skip(f"no {device} here")
    prog = tmp_path / "p.cbl"
    prog.write_text(f'use dexter\nscene "{device}"\n' + STEP)
    for args in (["check", prog], ["run", prog, "--out", tmp_path / "o"]):
        r = cbl(*args)
        assert r.returncode == 1, r.stdout + r.stderr
        assert "is not a regular file" in r.stdout and f"{prog}:2:1: error[scene]" in r.stdout


def test_stdin_as_a_scene_does_not_block(tmp_path):
    """scene "/dev/stdin" with a pipe nobody writes to is refused at once instead of blocking."""
    prog = tmp_path / "p.cbl"
    prog.write_text('use dexter\nscene "/dev/stdin"\n' + STEP)
    r = subprocess.run([sys.executable, "-m", "cbl", "check", str(prog)], cwd=ROOT, capture_output=True, text=True,
                       timeout=60, stdin=subprocess.PIPE)
    assert r.returncode == 1 and "is not a regular file (a pipe)" in r.stdout, r.stdout + r.stderr


@pytest.mark.parametrize("content", [
    b"root:x:0:0:root:/root:/bin/bash\n",
    b'{"schema_version": 1, "description": "x", "objects": "ghp_SECRETTOKEN1234567890"}',
    b'{"schema_version": 1, "objects": [{"name": "towel_roll", "position_m": ["ghp_SECRETTOKEN", 0, 0.9]}]}',
])
def test_scene_errors_name_fields_and_types_not_contents(cbl, tmp_path, content):
    """A file named as a scene is never echoed: neither a password line nor a token appears."""
    (tmp_path / "s.json").write_bytes(content)
    prog = tmp_path / "p.cbl"
    prog.write_text('use dexter\nscene "s.json"\n' + STEP)
    r = cbl("check", prog)
    assert r.returncode == 1 and "error[scene]" in r.stdout
    assert "root:x" not in r.stdout and "SECRET" not in r.stdout


def test_non_utf8_and_deeply_nested_scenes_are_located_errors(cbl, tmp_path):
    """A non-UTF-8 scene and one nested 100,000 brackets deep are located errors, not internal ones."""
    prog = tmp_path / "p.cbl"
    prog.write_text('use dexter\nscene "s.json"\n' + STEP)
    scene = tmp_path / "s.json"
    for data, expect in ((b'{"description": "caf\xe9"}', "line 1 column 21: not UTF-8 text"),
                         (b"[" * 100_000 + b"]" * 100_000, "line 1 column 65: nested more than 64 brackets deep")):
        scene.write_bytes(data)
        r = cbl("check", prog)
        assert r.returncode == 1 and "internal error" not in r.stderr, r.stderr
        assert f"{scene}: {expect}" in r.stdout


def test_check_imports_neither_the_simulator_nor_for_no_scene_the_robot_parameters(tmp_path):
    """In one fresh interpreter: programs that name no scene are checked, their resources judged
    against Dexter's, without importing the robot parameters, the scene model or numpy (an
    unimplemented resource is still an error); a program with a scene is then validated without
    importing pybullet or pinocchio."""
    ok, bad = tmp_path / "ok.cbl", tmp_path / "bad.cbl"
    ok.write_text("use dexter\nrun pi_gf|(r1, r23)\n", encoding="utf-8")
    bad.write_text("use dexter\nresource contact r7\nrun pi_gf|(r1, r7)\n", encoding="utf-8")
    code = (f"import sys; from cbl.cli.main import main; rcs = main(['check', {str(ok)!r}]), "
            f"main(['check', {str(bad)!r}]); heavy = [m for m in ('cbl.robot.params', 'cbl.world.scene', 'numpy') "
            "if m in sys.modules]; print(rcs, heavy); rc = main(['check', 'programs/sliding_grasp.cbl']); "
            "print(rc, [m for m in ('pybullet', 'pinocchio') if m in sys.modules])")
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert r.stdout.splitlines()[-3:] == ["(0, 1) []", "programs/sliding_grasp.cbl: OK", "0 []"], r.stdout + r.stderr
    assert "error[no-implementation]: resource r7 (contact) has no implementation on dexter" in r.stdout
