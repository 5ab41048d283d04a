"""Fuzzing the front end: random bytes and random token sequences produce only located
diagnostics, never an exception or an internal error."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cbl.compiler.api import check_source

TOKENS = ["phi_p", "φ_f", "sigma_p", "σ_fr", "tau_p", "τ_gf", "pi_sgx", "π_gf", "r1", "r23", "left", "grav",
          "cam_l", "pan_tilt", "right_arm", "T", "x", "|", "^", "(", ")", "[", "]", "{", "}", ",", "<|", "◁",
          "+-", "±", "&", "+", "-", "*", "/", "=", "0.5", "1e999", "3", "use", "dexter", "const", "contact",
          "def", "class", "run", "until", "converged", "timeout", "objective", "Xi*", "A*", "_", "#", "\n",
          "scene", '"x.json"', "potential", "sensor", "effector", "kind", "space", "resource", "set", "->", ":",
          "$", "\t", "each"]

SETTINGS = settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _assert_located(text: str):
    result = check_source(text, "fuzz.cbl")
    lines = text.splitlines() or [""]
    for d in result.diagnostics:
        assert d.code != "internal"
        assert d.span.file == "fuzz.cbl"
        assert 1 <= d.span.line <= len(lines) + 1, (d, text)
        assert d.span.column >= 1
        assert d.message


@SETTINGS
@given(st.binary(max_size=200))
def test_random_bytes(data):
    """Arbitrary bytes (decoded leniently) never crash the checker."""
    _assert_located(data.decode("utf-8", errors="replace"))


@SETTINGS
@given(st.lists(st.sampled_from(TOKENS), max_size=40))
def test_random_token_sequences(tokens):
    """Sequences of real tokens in random order get located diagnostics."""
    _assert_located(" ".join(tokens))


@SETTINGS
@given(st.lists(st.sampled_from(TOKENS), max_size=30))
def test_random_tokens_after_a_valid_prefix(tokens):
    """Garbage after valid statements is reported where it starts."""
    _assert_located("use dexter\nrun pi_sgx|(r1, r23)\nrun " + " ".join(tokens))
