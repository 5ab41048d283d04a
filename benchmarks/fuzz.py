"""Long-running fuzzer of the front end (not a test): grammar-aware mutations of the shipped
programs, schemas and vocabularies, plus random bytes, fed in process to the checker, the
``--expr`` checker and (when a mutant parses) the formatter.

A finding is an exception escaping ``_check_source`` / ``_check_expr`` (the functions behind the
"never raises" API, without its last-resort guard), an ``internal`` diagnostic, or one input
taking longer than ``--hang`` seconds (SIGALRM). Findings are written to ``--out`` as the input
bytes with a note, so each can be replayed.

    python benchmarks/fuzz.py [--count 100000] [--seed 1] [--hang 2] [--out fuzz-findings]
"""

from __future__ import annotations

import argparse
import random
import re
import signal
import sys
import time
import traceback
from pathlib import Path

from cbl.compiler.api import _check_expr, _check_source, decode_source
from cbl.compiler.format import fmt_module
from cbl.compiler.parse import ParseFailed, parse

ROOT = Path(__file__).resolve().parents[1]
_TOKEN = re.compile(r"#[^\n]*|\"[^\"\n]*\"|\d+\.?\d*(?:[eE][+-]?\d+)?|\w+|<\||\+-|->|\s+|.", re.S)
POOL = ["run", "until", "while", "timeout", "for", "converged", "const", "def", "objective", "class", "use",
        "scene", "contact", "set", "kind", "space", "resource", "potential", "sensor", "effector", "each",
        "(", ")", "[", "]", "{", "}", ",", "|", "^", "<|", "&", "+", "-", "*", "/", "+-", "=", ":", "->",
        "phi_p", "phi_f", "tau_p", "tau_f", "sigma_p", "sigma_f", "sigma_n", "pi_gf", "pi_s", "pi_sgx",
        "r1", "r2", "r23", "left", "right", "grav", "cam_l", "cam_r", "pan_tilt", "right_arm", "T", "x",
        "0", "1", "0.5", "1e400", "-1", "1e-9", "kappa_f", "pi", "unit", "norm", "line", "cone",
        "−", "（", "）", "“", "”", "φ_p", "σ_p", "τ_p", "◁", "∧", "\ufeff", "\r\n", "\n", "\t", "#", "\x00"]


class Hang(Exception):
    pass


def _alarm(signum, frame):
    raise Hang


def corpus(classes: bool) -> list[str]:
    """The shipped files; without ``classes``, their class lines dropped (class overlap is
    decided by the patterns module, which has its own cost and its own benchmark)."""
    files = sorted(ROOT.glob("programs/*.cbl")) + sorted(ROOT.glob("schemas/*.cbl")) + \
        sorted(ROOT.glob("cbl/vocab/*.cbl")) + sorted(ROOT.glob("tests/compiler/golden/*.cbl"))
    texts = [f.read_text(encoding="utf-8") for f in files]
    if not classes:
        texts = ["".join(ln for ln in t.splitlines(True) if not ln.lstrip().startswith("class")) for t in texts]
    return [t for t in texts if t.strip()]


def mutate(rng: random.Random, texts: list[str]) -> bytes:
    """One mutant: token-level edits of a shipped file, a splice of two, deep nesting, or bytes."""
    roll = rng.random()
    if roll < 0.05:
        return bytes(rng.randrange(256) for _ in range(rng.randrange(1, 400)))
    text = rng.choice(texts)
    if roll < 0.12:  # splice lines of two files
        a, b = text.splitlines(True), rng.choice(texts).splitlines(True)
        i, j = rng.randrange(len(a) + 1), rng.randrange(len(b) + 1)
        text = "".join(a[:i] + b[j:j + rng.randrange(1, 8)] + a[i:])
    toks = _TOKEN.findall(text)
    for _ in range(rng.randrange(1, 6)):
        if not toks:
            toks = [rng.choice(POOL)]
        i = rng.randrange(len(toks))
        op = rng.random()
        if op < 0.25:
            del toks[i]
        elif op < 0.45:
            toks.insert(i, rng.choice(POOL))
        elif op < 0.6:
            toks[i] = rng.choice(POOL)
        elif op < 0.7:
            toks.insert(i, toks[i])
        elif op < 0.8 and i + 1 < len(toks):
            toks[i], toks[i + 1] = toks[i + 1], toks[i]
        elif op < 0.87:  # nesting, up to ten times the depth limit
            n = rng.choice((3, 50, 99, 101, 300, 1000))
            opener, closer = rng.choice((("(", ")"), ("[", "]"), ("-", ""), ("{", "}")))
            toks[i] = opener * n + toks[i] + closer * n
        elif op < 0.93:  # a long sum or a long line
            toks[i] = " + ".join([toks[i]] * rng.choice((10, 99, 500)))
        else:
            toks[i] = toks[i].upper() if rng.random() < 0.5 else toks[i] + toks[i][-1:]
    out = "".join(toks)
    return out.encode("utf-8", "surrogatepass") if rng.random() < 0.97 else out.encode("latin-1", "replace")


def run_one(data: bytes, rng: random.Random) -> str | None:
    """None when the front end behaved; otherwise what went wrong."""
    text, bad = decode_source(data, "<fuzz>")
    if bad is not None:
        return None
    result = _check_source(text, "<fuzz>")
    internal = [d for d in result.diagnostics if d.code == "internal"]
    if internal:
        return f"internal diagnostic: {internal[0].message}"
    lines = [ln for ln in text.splitlines() if ln.startswith("run ")]
    if lines:
        expr = _check_expr(rng.choice(lines)[4:], ("dexter",), "<expr>")
        if any(d.code == "internal" for d in expr.diagnostics):
            return "internal diagnostic in --expr"
    if result.ok:
        try:
            fmt_module(parse(text, "<fuzz>"))
        except ParseFailed:
            return "a file that checks does not parse again"
    return None


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=100_000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--hang", type=float, default=2.0, help="seconds one input may take")
    ap.add_argument("--out", default="fuzz-findings")
    ap.add_argument("--report-every", type=int, default=5000)
    ap.add_argument("--classes", action="store_true", help="keep class declarations in the mutants")
    args = ap.parse_args(argv)
    rng = random.Random(args.seed)
    texts = corpus(args.classes)
    out = Path(args.out)
    signal.signal(signal.SIGALRM, _alarm)
    findings, slowest, start = 0, 0.0, time.monotonic()
    for n in range(1, args.count + 1):
        data = mutate(rng, texts)
        t0 = time.monotonic()
        signal.setitimer(signal.ITIMER_REAL, args.hang)
        try:
            problem = run_one(data, rng)
        except Hang:
            problem = f"took over {args.hang:g} s"
        except Exception:  # noqa: BLE001 - what the fuzzer looks for
            problem = "exception: " + traceback.format_exc(limit=6)
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
        slowest = max(slowest, time.monotonic() - t0)
        if problem is not None:
            findings += 1
            out.mkdir(exist_ok=True)
            (out / f"{n:07d}.cbl").write_bytes(data)
            (out / f"{n:07d}.txt").write_text(problem, encoding="utf-8")
        if n % args.report_every == 0:
            print(f"{n} inputs, {findings} findings, slowest {slowest:.2f} s, {time.monotonic() - start:.0f} s",
                  flush=True)
    print(f"done: {args.count} inputs (seed {args.seed}), {findings} findings, slowest input {slowest:.2f} s, "
          f"{time.monotonic() - start:.0f} s")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
