"""``cbl lsp``: the language server over stdio (needs the ``lsp`` extra: ``pip install 'cbl[lsp]'``)."""

from __future__ import annotations

import argparse
import importlib.util

from cbl.errors import UsageError


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--stdio", action="store_true", help="speak LSP over stdin/stdout (the default and only transport)")


def run(args) -> int:
    if importlib.util.find_spec("pygls") is None:
        raise UsageError("the language server needs pygls: pip install 'cbl[lsp]'")
    from cbl.editor.server import main  # pygls is an optional extra, imported only here

    return main()
