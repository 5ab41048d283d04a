"""Plots of a step's objectives: error and gradient magnitude over time (like Fig. 4.6)."""

from __future__ import annotations

import io
from pathlib import Path

from cbl.fileio import write_atomic


def plot_step(path: Path, title: str, tracks) -> None:
    """Write a PNG with the error |e| (top) and gradient magnitude (bottom) of each track.

    Drawn on a bare Agg figure with a fixed layout and at most ``MAX_POINTS`` samples a line
    (every k-th cycle): pyplot's figure manager and ``tight_layout`` cost more than the drawing,
    and a 10 s step has 2,000 cycles per track, more than the 800-pixel-wide plot can show."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg  # import cost: only where a plot is drawn
    from matplotlib.figure import Figure

    fig = Figure(figsize=(8, 6))
    FigureCanvasAgg(fig)
    ax_e, ax_g = fig.subplots(2, 1, sharex=True)
    fig.subplots_adjust(left=0.11, right=0.98, top=0.94, bottom=0.09, hspace=0.08)
    for i, t in enumerate(tracks):
        color = f"C{i % 10}"
        t0 = t.times[0] if t.times else 0.0
        k = max(1, -(-len(t.times) // MAX_POINTS))
        times = [x - t0 for x in t.times[::k]]
        label = t.name if len(t.name) <= 60 else t.name[:57] + "..."
        ax_e.plot(times, [max(e, 1e-9) for e in t.errors[::k]], color=color, label=label)
        ax_e.axhline(t.low_error, color=color, linestyle=":", linewidth=0.8)
        ax_g.plot(times, [max(g, 1e-9) for g in t.gradients[::k]], color=color)
        if t.running:
            ax_g.axhline(t.tolerance, color=color, linestyle=":", linewidth=0.8)
    ax_e.set_yscale("log")
    ax_g.set_yscale("log")
    ax_e.set_ylabel("error |e| (domain units)")
    ax_g.set_ylabel("gradient magnitude (per s)")
    ax_g.set_xlabel("time in step [s]")
    ax_e.set_title(title if len(title) <= 90 else title[:87] + "...", fontsize=9)
    ax_e.legend(fontsize=7, loc="upper right")
    for ax in (ax_e, ax_g):
        ax.grid(True, which="both", alpha=0.3)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    write_atomic(path, buf.getvalue())


MAX_POINTS = 400  # samples drawn per line
