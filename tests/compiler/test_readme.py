"""The README's example program checks clean, so the documentation cannot drift from the language."""

from __future__ import annotations

import re
from pathlib import Path

from cbl.compiler.api import check_source

ROOT = Path(__file__).resolve().parents[2]


def test_readme_cbl_blocks_check_clean():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```cbl\n(.*?)```", text, re.S)
    assert blocks
    for block in blocks:
        result = check_source(block, "README.md")
        assert result.ok, [d.message for d in result.diagnostics]
        assert len(result.steps) == block.count("\nrun ")
