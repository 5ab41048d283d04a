"""Writing the experiments' figures: a matplotlib figure to a PNG file, atomically."""

from __future__ import annotations

import io
from pathlib import Path

from cbl.fileio import write_atomic


def write_fig(fig, path: Path, dpi: int = 110) -> Path:
    """Lay out ``fig``, write it to ``path`` as PNG (atomically) and close it."""
    import matplotlib.pyplot as plt  # matplotlib is imported where a figure is drawn: its import cost

    buf = io.BytesIO()
    fig.tight_layout()
    fig.savefig(buf, format="png", dpi=dpi)
    plt.close(fig)
    write_atomic(path, buf.getvalue())
    return path
