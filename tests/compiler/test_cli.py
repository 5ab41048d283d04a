"""`cbl check` and `cbl fmt` end to end: exit codes and text, in process (tests/cli.py) and, as a
smoke test, through a real `cbl` subprocess."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = Path(__file__).parent / "golden"


from tests.cli import cbl

__all__ = ["cbl"]


def test_a_real_process_checks_and_formats(tmp_path):
    """Smoke test of the installed entry point in a fresh interpreter: `python -m cbl check` says
    OK with exit 0, and `fmt --check` of a file that would change exits 1."""
    p = tmp_path / "a.cbl"
    p.write_text("use dexter\nrun   pi_gf|(r1,r23)\n", encoding="utf-8")
    r = subprocess.run([sys.executable, "-m", "cbl", "check", str(p)], capture_output=True, text=True, timeout=120)
    assert (r.returncode, r.stdout) == (0, f"{p}: OK\n"), r.stderr
    r = subprocess.run([sys.executable, "-m", "cbl", "fmt", "--check", str(p)], capture_output=True, text=True,
                       timeout=120)
    assert (r.returncode, r.stdout) == (1, f"would reformat {p}\n"), r.stderr


@pytest.mark.slow
def test_a_reader_that_goes_away_is_no_internal_error(tmp_path):
    """`cbl check --dump tokens BIG | head`: when the reader closes the pipe, cbl stops quietly with
    exit 141 (as a process ended by SIGPIPE) instead of reporting an internal error."""
    # 3,000 steps dump about 450 KB of tokens, seven times a 64 KiB pipe buffer, so the writer is
    # still writing when the reader goes away (an output that fits the buffer may finish first).
    big = tmp_path / "big.cbl"
    big.write_text("use dexter\n" + "run pi_gf|(r1, r23) <| pi_gf|(r1, r2)\n" * 3000, encoding="utf-8")
    p = subprocess.Popen([sys.executable, "-m", "cbl", "check", "--dump", "tokens", str(big)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p.stdout.read(100)
    p.stdout.close()
    err = p.stderr.read().decode()
    assert p.wait(timeout=120) == 141, err
    assert "internal error" not in err and "Traceback" not in err, err


def test_check_shipped_programs_ok():
    """Every shipped program (the MDP's actions and the transport programs in their folders too) and schema checks clean: `path: OK` and exit 0."""
    files = sorted(str(p.relative_to(ROOT)) for p in list((ROOT / "programs").rglob("*.cbl")) +
                   list((ROOT / "schemas").glob("*.cbl")))
    r = cbl("check", *files)
    assert r.returncode == 0, r.stdout + r.stderr
    assert r.stdout.splitlines() == [f"{f}: OK" for f in files]


def test_check_errors_render_like_a_compiler():
    """Errors print file:line:col: error[code], the source line, a caret and help; exit 1."""
    r = cbl("check", str(GOLDEN / "types.cbl"))
    assert r.returncode == 1
    lines = r.stdout.splitlines()
    i = next(n for n, line in enumerate(lines) if "error[sensor-mismatch]" in line)
    assert lines[i].startswith(f"{GOLDEN / 'types.cbl'}:4:21: error[sensor-mismatch]: sensor sigma_f(r1) yields")
    assert lines[i + 1].strip().startswith("4 | run phi_p|tau_p(r1)^sigma_f(r1)")
    assert lines[i + 2].endswith("^^^^^^^^^^^")
    assert lines[i + 3].startswith("  help:")
    assert "Traceback" not in r.stdout + r.stderr


def test_check_json():
    """--format json prints mypy's fields for every diagnostic."""
    r = cbl("check", "--format", "json", "--expr", "phi_p|tau_p(r1)^sigma_f(r1)")
    assert r.returncode == 1
    data = json.loads(r.stdout)
    assert data["ok"] is False
    [d] = data["diagnostics"]
    assert set(d) == {"file", "line", "column", "end_line", "end_column", "severity", "code", "message", "hint"}
    assert (d["line"], d["column"], d["end_column"], d["code"]) == (1, 17, 28, "sensor-mismatch")


def test_check_expr_says_what_it_outputs():
    """--expr on a non-executable controller is OK and says it can only be a reference."""
    r = cbl("check", "--expr", "pi_gx|(r1, r23)")
    assert r.returncode == 0
    assert "not executable on its own" in r.stdout


def test_warnings_do_not_fail():
    """A file with only warnings exits 0 and says how many."""
    r = cbl("check", str(GOLDEN / "warnings.cbl"))
    assert r.returncode == 0, r.stdout
    assert r.stdout.rstrip().endswith("OK (2 warnings)")


def test_usage_errors_exit_2(tmp_path):
    """A missing file or no input at all is bad usage: exit 2, no traceback."""
    r = cbl("check", str(tmp_path / "nope.cbl"))
    assert r.returncode == 2 and "no such file" in r.stderr and "Traceback" not in r.stderr
    assert cbl("check").returncode == 2
    assert cbl("frobnicate").returncode == 2


def test_non_utf8_file_is_a_located_error_and_the_others_are_checked(tmp_path):
    """Bytes that are not UTF-8 are an encoding error at the bad byte; the next file is still checked."""
    p = tmp_path / "bad.cbl"
    p.write_bytes(b"use dexter\nconst k = \xff\n")
    ok = tmp_path / "ok.cbl"
    ok.write_text("use dexter\nrun pi_gf|(left, right)\n", encoding="utf-8")
    r = cbl("check", str(p), str(ok))
    assert r.returncode == 1, r.stderr
    assert f"{p}:2:11: error[encoding]: the file is not UTF-8 text (byte 0xff)" in r.stdout
    assert f"{ok}: OK" in r.stdout


def test_fmt_rewrites_and_check_reports(tmp_path):
    """fmt rewrites a file in canonical form; --check reports without writing and exits 1."""
    p = tmp_path / "a.cbl"
    p.write_text("use dexter\nrun   pi_sgx|(r1,r23)^(r1,r23)\n", encoding="utf-8")
    r = cbl("fmt", "--check", str(p))
    assert r.returncode == 1 and "would reformat" in r.stdout
    assert p.read_text() == "use dexter\nrun   pi_sgx|(r1,r23)^(r1,r23)\n"
    assert cbl("fmt", str(p)).returncode == 0
    assert p.read_text() == "use dexter\nrun pi_sgx|(r1, r23)\n"
    assert cbl("fmt", "--check", str(p)).returncode == 0


def test_fmt_leaves_a_broken_file_alone(tmp_path):
    """A file with a syntax error is reported and not rewritten."""
    p = tmp_path / "b.cbl"
    p.write_text("run phi_p|tau_p(r1\n", encoding="utf-8")
    r = cbl("fmt", str(p))
    assert r.returncode == 1 and "error[unbalanced]" in r.stdout
    assert p.read_text() == "run phi_p|tau_p(r1\n"


def test_fmt_expr_styles():
    """--expr prints ASCII, --unicode the Greek spelling, --latex the thesis's notation."""
    expr = "φ_p|τ_p(r1)^σ_p(r1)([0.55, -0.25, 0.12]) ◁ π_gf|(left, right)"
    assert cbl("fmt", "--expr", expr).stdout.strip() == \
        "phi_p|tau_p(r1)^sigma_p(r1)([0.55, -0.25, 0.12]) <| pi_gf|(left, right)"
    assert cbl("fmt", "--unicode", "--expr", "phi_p|tau_p(r1)^sigma_p(r1) <| pi_gf|(left, right)").stdout.strip() \
        == "φ_p|τ_p(r1)^σ_p(r1) ◁ π_gf|(left, right)"
    assert cbl("fmt", "--latex", "--expr", "phi_p|tau_p(gamma_1)^sigma_p(gamma_1)").stdout.strip() == \
        r"\phi_p|_{\tau_p(\gamma_1)}^{\sigma_p(\gamma_1)}"


def test_check_does_not_import_the_simulator():
    """`cbl check` stays light: pybullet and pinocchio are never imported."""
    code = ("import sys; from cbl.cli.main import main; rc = main(['check', '--expr', 'pi_sgx|(r1, r23)']);"
            "assert 'pybullet' not in sys.modules and 'pinocchio' not in sys.modules; sys.exit(rc)")
    r = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr


def test_shipped_files_are_canonical():
    """Programs, schemas and vocabulary files are in `cbl fmt` canonical form."""
    files = [str(p) for d in ("programs", "schemas", "cbl/vocab") for p in sorted((ROOT / d).rglob("*.cbl"))]
    r = cbl("fmt", "--check", *files)
    assert r.returncode == 0, r.stdout


def test_check_refuses_a_device_before_reading_it():
    """`cbl check /dev/zero` (a device that never ends) is an io error, exit 2, at once: only
    regular files are read."""
    r = cbl("check", "/dev/zero")
    assert r.returncode == 2 and "is not a regular file" in r.stdout + r.stderr
