"""Entry point of the ``cbl`` command.

Each subcommand lives in its own module under ``cbl.cli`` and exposes ``add_arguments(parser)``
and ``run(args) -> int``. Modules are imported only when their subcommand is chosen, so that
``cbl check`` never pays for importing pybullet. Exit codes: 0 success, 1 the input has errors,
2 bad usage or an internal error, 130 and 143 when interrupted (SIGINT, SIGTERM), 141 when the
reader of the output went away (a closed pipe).
"""

from __future__ import annotations

import argparse
import importlib
import os
import signal
import sys
import threading
import traceback

from cbl.errors import CblError
from cbl import __version__

# (subcommand, module, one-line help). Order is the order `cbl --help` lists them.
SUBCOMMANDS: tuple[tuple[str, str, str], ...] = (
    ("check", "cbl.cli.check", "type-check .cbl files or one controller expression"),
    ("fmt", "cbl.cli.fmt", "rewrite .cbl files in canonical form"),
    ("run", "cbl.cli.run", "run a .cbl program on the simulated Dexter"),
    ("experiment", "cbl.cli.experiment", "run the thesis's experiments (grasp trials)"),
    ("learn", "cbl.cli.learn", "learn a schema's instantiations on the robot (Table 6.2), and view them"),
    ("robot", "cbl.cli.robot", "describe the simulated Dexter"),
    ("scene", "cbl.cli.scene", "validate and render scene files"),
    ("vision", "cbl.cli.vision", "measure objects with the stereo head"),
    ("vocab", "cbl.cli.vocab", "list the vocabulary: types, equations, implementing classes"),
    ("graph", "cbl.cli.graph", "draw a controller, a program's steps or a run's state transitions (DOT, PNG, SVG)"),
    ("lsp", "cbl.cli.lsp", "the language server for editors (LSP over stdio)"),
    ("bimanual", "cbl.cli.bimanual", "the bimanual case study: explore its MDP, shortest controller sequences"),
)

EXIT_OK, EXIT_ERRORS, EXIT_USAGE = 0, 1, 2


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised where the program is so that it ends as an interrupt does: ``finally``
    blocks run (a sweep ends its worker processes, folders are unlocked) instead of the process
    vanishing mid-write."""


def _raise_terminated(signum, frame) -> None:
    raise Terminated


def _on_sigterm(handler):
    """Install ``handler`` for SIGTERM and return the one it replaces (signals can only be
    handled in the main thread: called from another, this changes nothing)."""
    if handler is None or threading.current_thread() is not threading.main_thread():
        return None
    return signal.signal(signal.SIGTERM, handler)


class _Parser(argparse.ArgumentParser):
    """argparse exits 2 on bad usage already; keep its message but never a traceback."""


def build_parser(selected: str | None = None) -> argparse.ArgumentParser:
    parser = _Parser(prog="cbl", description="The control basis language.")
    parser.add_argument("--version", action="version", version=_version())
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, module_name, help_text in SUBCOMMANDS:
        sp = sub.add_parser(name, help=help_text, description=help_text)
        if selected == name:  # import only the chosen subcommand (keeps `cbl check` light)
            module = importlib.import_module(module_name)
            module.add_arguments(sp)
            sp.set_defaults(_module=module)
    return parser


def _version() -> str:
    return f"cbl {__version__}"


EXIT_BROKEN_PIPE = 141


def _silence_stdout() -> None:
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):  # stdout is not a file (captured in a test)
        pass


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    selected = next((a for a in argv if not a.startswith("-")), None)
    known = {name for name, _, _ in SUBCOMMANDS}
    parser = build_parser(selected if selected in known else None)
    args = parser.parse_args(argv)
    if getattr(args, "_module", None) is None:
        parser.print_help(sys.stderr)
        return EXIT_USAGE
    previous = _on_sigterm(_raise_terminated)
    try:
        return int(args._module.run(args))
    except CblError as exc:
        print(f"cbl {args.command}: error: {exc}", file=sys.stderr)
        return getattr(exc, "exit_code", EXIT_USAGE)
    except KeyboardInterrupt as exc:
        terminated = isinstance(exc, Terminated)
        print(f"cbl {args.command}: {'terminated' if terminated else 'interrupted'}", file=sys.stderr)
        return 128 + (signal.SIGTERM if terminated else signal.SIGINT)
    except BrokenPipeError:
        # The reader went away (`cbl check --dump tokens BIG | head`): not an error of cbl's. Point
        # stdout at /dev/null so that the interpreter's final flush does not fail again, and exit
        # as a process ended by SIGPIPE would (128 + 13).
        _silence_stdout()
        return EXIT_BROKEN_PIPE
    except Exception:  # noqa: BLE001 - the one place internal errors are caught
        print(f"cbl {args.command}: internal error (a bug in cbl, please report it); "
              "set CBL_DEBUG=1 for the traceback", file=sys.stderr)
        if os.environ.get("CBL_DEBUG"):
            traceback.print_exc(file=sys.stderr)
        return EXIT_USAGE
    finally:
        _on_sigterm(previous)


if __name__ == "__main__":
    raise SystemExit(main())
