"""use "file.cbl": another file's declarations (cbl/compiler/used_files.py). The diagnostics at
the use lines are golden cases (golden/uses.cbl); these are the rest: what the names do in the
using program, the command line, the editor's checker, files that cannot be used."""

from __future__ import annotations

from pathlib import Path

from cbl.compiler.api import check_file, check_source
from cbl.compiler.format import fmt_module
from cbl.compiler.incremental import IncrementalChecker
from cbl.compiler.parse import parse
from cbl.runtime.program import Program
from tests.cli import cbl

ROOT = Path(__file__).resolve().parents[2]
STATE = ("use dexter\nconst x_l = [0.5, 0.15, 1.53]\n"
         "objective contact_left = phi_fmin^sigma_f(left)([0, 0, 0.5])\n"
         "objective at_left = phi_p^sigma_p(left)(x_l)\n")
PROGRAM = ('use dexter\nuse "lib/state.cbl"\nobjective mine = phi_p^sigma_p(right)([0.5, -0.15, 1.53])\n'
           "run pi_gm|(left)(x_l) until contact_left timeout 5\n")


def _files(tmp_path: Path, state: str = STATE, program: str = PROGRAM) -> Path:
    (tmp_path / "lib").mkdir(exist_ok=True)
    (tmp_path / "lib" / "state.cbl").write_text(state)
    path = tmp_path / "program.cbl"
    path.write_text(program)
    return path


def test_used_objectives_come_first_and_the_program_lowers(tmp_path):
    """The used file's objectives are the program's first state bits, in its order, and its
    constant reaches the runtime's plan."""
    check = check_file(_files(tmp_path))
    assert check.ok, check.diagnostics
    assert list(check.objectives) == ["contact_left", "at_left", "mine"]
    program = Program(check)
    assert [name for name, _ in program.objectives][:3] == ["contact_left", "at_left", "mine"]
    assert check.constants["x_l"][0] == (0.5, 0.15, 1.53)


def test_the_path_is_relative_to_the_using_file_wherever_cbl_runs(tmp_path):
    """Checked from another folder, the program still finds lib/state.cbl next to it."""
    path = _files(tmp_path)
    (tmp_path / "elsewhere").mkdir()
    r = cbl("check", str(path), cwd=tmp_path / "elsewhere")
    assert r.returncode == 0 and "program.cbl: OK" in r.stdout, r.stdout + r.stderr


def test_a_used_files_error_is_shown_in_that_file_with_its_line(tmp_path):
    """cbl check prints the used file's own error with its excerpt, under the error at the
    use line, and exits 1."""
    path = _files(tmp_path, state=STATE.replace("[0.5, 0.15, 1.53]", "[0.5, 0.15]"))
    r = cbl("check", str(path))
    assert r.returncode == 1
    assert "program.cbl:2:1: error[used-file]: 'lib/state.cbl' has 1 error" in r.stdout
    assert "state.cbl:4:" in r.stdout and "objective at_left = phi_p^sigma_p(left)(x_l)" in r.stdout


def test_files_that_cannot_be_used_are_located_errors(tmp_path):
    """A device, a folder and a file that is not UTF-8 are errors at the use line."""
    (tmp_path / "latin1.cbl").write_bytes(b"use dexter\n# caf\xe9\n")
    (tmp_path / "folder.cbl").mkdir()
    text = 'use dexter\nuse "/dev/zero"\nuse "folder.cbl"\nuse "latin1.cbl"\n'
    r = check_source(text, str(tmp_path / "p.cbl"))
    got = [(d.span.line, d.code) for d in r.diagnostics]
    assert got == [(2, "io"), (3, "io"), (4, "encoding")], r.diagnostics
    assert "not a regular file" in r.diagnostics[0].message


def test_the_editors_checker_sees_a_change_in_the_used_file(tmp_path):
    """The incremental checker re-reads used files: the program's text is unchanged, the used
    file now lacks x_l, and the program's step is reported."""
    path = _files(tmp_path)
    checker = IncrementalChecker(str(path))
    assert checker.check(PROGRAM).ok
    (tmp_path / "lib" / "state.cbl").write_text(STATE.replace("const x_l", "const x_left").replace("(x_l)", "(x_left)"))
    again = checker.check(PROGRAM)
    assert any(d.code == "unknown-name" and "x_l" in d.message and d.span.line == 4 for d in again.diagnostics)


def test_fmt_keeps_a_use_line_and_round_trips():
    """cbl fmt writes use "..." as written, and its output parses to the same statements."""
    text = 'use dexter\nuse   "../lib/bimanual state.cbl"\nconst k = 2\n'
    once = fmt_module(parse(text))
    assert once == 'use dexter\nuse "../lib/bimanual state.cbl"\nconst k = 2\n'
    assert parse(once).statements == parse(text).statements and fmt_module(parse(once)) == once


def test_the_shipped_bimanual_programs_share_one_state_file():
    """Every bimanual program, MDP action and transport program uses programs/bimanual_state.cbl and declares none
    of its objectives itself (one copy of Table 5.6)."""
    state = check_file(ROOT / "programs" / "bimanual_state.cbl")
    files = [p for p in [*(ROOT / "programs").glob("bimanual_*.cbl"), *(ROOT / "programs" / "bimanual_actions").glob("*.cbl"),
                         *(ROOT / "programs" / "bimanual_transport").glob("*_*.cbl")]
             if p.name != "bimanual_state.cbl"]
    assert len(files) >= 21
    for p in files:
        module = parse(p.read_text(), str(p))
        assert any(type(st).__name__ == "UseFile" and st.path.endswith("bimanual_state.cbl") for st in module.statements), p
        own = {st.name for st in module.statements if type(st).__name__ == "ObjectiveDecl"}
        assert not own & set(state.objectives), p
