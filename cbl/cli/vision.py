"""``cbl vision measure [--objects ...] [--out DIR]``: the vision layer against truth;
``cbl vision trials [-n N] [--seed S] [--program FILE] [--out DIR] [--workers N] [--ray ADDRESS]
[--resume]``: localize-reach-grasp runs, through the trial runner.

``trials`` runs ``programs/localize_reach_grasp.cbl`` (or FILE) with the towel roll at N seeded
table positions, prints one line per run (steps, reached, grasped, how far the roll moved, the
r1-r23 line's angle to the roll's axis, the last step's named objective errors, why not) and the
count that ended grasped, and writes ``vision_trials.json``. "Grasped" is judged against the
true pose: the program ended ok, r1 and r23 touch the roll (load cells over the runtime's
contact threshold), and it stands upright within 3 cm of where it stood.

Places each library object alone at a few table poses, looks at it with the stereo head and
prints, per object (mean over poses): centroid error [mm] of the sensors' method and of eq.
7.2 as written, elevation, eccentricity and length measured / true / Appendix B. Writes
``vision_measure.json`` (every measurement) and ``vision_measure.png`` (the objects in the
length-eccentricity plane, like the thesis's Fig. 7.15) to DIR. Progress goes to stderr.
"""

from __future__ import annotations

import argparse
import hashlib
import io
import json
import math
import sys
from dataclasses import asdict
from pathlib import Path

from cbl import CHECKOUT
from cbl.cli.common import write_atomic
from cbl.fileio import finite_json
from cbl.cli.sweep_args import add_sweep_arguments, sweep_backend
from cbl.errors import CblError, UsageError
from cbl.experiments.progress import progress_for
from cbl.experiments.runner import run_sweep
from cbl.experiments.vision_trials import LrgTrials, lrg_trial, trial_positions
from cbl.experiments.work import WorkItem
from cbl.vision.survey import POSES, degrees, survey
from cbl.world.objects import library


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="vision_command", metavar="ACTION")
    m = sub.add_parser("measure", help="measure library objects with the stereo head")
    m.add_argument("--objects", nargs="+", metavar="NAME",
                   help="library objects (default: all)")
    m.add_argument("--out", default="runs/vision", metavar="DIR",
                   help="directory for vision_measure.json and .png (default runs/vision)")
    m.add_argument("--poses", type=int, default=4, metavar="N",
                   help="table poses per object, 1-4 (default 4)")
    t = sub.add_parser("trials", help="run localize-reach-grasp at seeded towel-roll positions")
    t.add_argument("-n", type=int, default=10, metavar="N", help="runs (default 10)")
    t.add_argument("--seed", type=int, default=0, help="seed of the positions (default 0)")
    t.add_argument("--program", default=None, metavar="FILE",
                   help="program (default programs/localize_reach_grasp.cbl)")
    t.add_argument("--out", default="runs/vision", metavar="DIR",
                   help="directory for vision_trials.json and the trial records (default runs/vision)")
    add_sweep_arguments(t)


def _mean(values):
    vals = [v for v in values if v is not None and not math.isnan(v)]
    return sum(vals) / len(vals) if vals else math.nan


def summarise(rows) -> list[dict]:
    """Per-object means of a survey's measurements."""
    out = []
    for kind in dict.fromkeys(r.object for r in rows):
        rs = [r for r in rows if r.object == kind]
        first = rs[0]
        out.append(dict(
            object=kind, failed=sum(r.error is not None for r in rs), n=len(rs),
            cent_mm=1e3 * _mean(r.centroid_error_m for r in rs),
            cent_max_mm=1e3 * max((r.centroid_error_m for r in rs if r.centroid_error_m
                                   is not None), default=math.nan),
            axes_cent_mm=1e3 * _mean(r.axes_centroid_error_m for r in rs),
            phi=_mean(degrees(r.elevation_rad) for r in rs), phi_true=degrees(
                first.true_elevation_rad), phi_book=degrees(first.appendix_elevation_rad),
            ecc=_mean(r.eccentricity for r in rs), ecc_true=first.true_eccentricity,
            ecc_book=first.appendix_eccentricity if first.appendix_eccentricity else math.nan,
            len_cm=100 * _mean(r.length_m for r in rs), len_true_cm=100 * first.true_length_m,
            len_book_cm=100 * first.appendix_length_m if first.appendix_length_m else math.nan))
    return out


def format_table(summary: list[dict]) -> str:
    """The per-object table as text."""
    head = (f"{'object':20s} {'ok':>5s} {'cent':>6s} {'max':>6s} {'eq7.2':>6s} "
            f"{'phi':>5s} {'true':>5s} {'B':>5s} {'ecc':>5s} {'true':>5s} {'B':>5s} "
            f"{'len':>5s} {'true':>5s} {'B':>5s}")
    units = (f"{'':20s} {'':>5s} {'[mm]':>6s} {'[mm]':>6s} {'[mm]':>6s} "
             f"{'[deg]':>5s} {'':>5s} {'':>5s} {'':>5s} {'':>5s} {'':>5s} "
             f"{'[cm]':>5s} {'':>5s} {'':>5s}")
    lines = [head, units]
    for s in summary:
        ok = f"{s['n'] - s['failed']}/{s['n']}"
        lines.append(
            f"{s['object']:20s} {ok:>5s} {s['cent_mm']:6.1f} {s['cent_max_mm']:6.1f} "
            f"{s['axes_cent_mm']:6.1f} {s['phi']:5.0f} {s['phi_true']:5.0f} {s['phi_book']:5.0f} "
            f"{s['ecc']:5.2f} {s['ecc_true']:5.2f} {s['ecc_book']:5.2f} "
            f"{s['len_cm']:5.1f} {s['len_true_cm']:5.1f} {s['len_book_cm']:5.1f}")
    return "\n".join(lines).replace("nan", "  -")


def plot(summary: list[dict], path: Path) -> None:
    """Objects in the length-eccentricity plane (Fig. 7.15): measured, true, Appendix B."""
    import matplotlib  # matplotlib is imported where a figure is drawn: its import cost

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 6), dpi=110)
    for s in summary:
        grocery = s["object"].startswith("grocery_")
        label = s["object"].replace("grocery_", "g")
        ax.plot([s["len_true_cm"], s["len_cm"]], [s["ecc_true"], s["ecc"]], color="0.75", lw=0.8)
        ax.scatter(s["len_true_cm"], s["ecc_true"], facecolors="none", edgecolors="0.4", s=30)
        ax.scatter(s["len_cm"], s["ecc"], color="tab:blue" if grocery else "tab:red",
                   s=18 if grocery else 60, zorder=3)
        ax.annotate(label, (s["len_cm"], s["ecc"]), fontsize=6, xytext=(3, 2),
                    textcoords="offset points")
        if grocery and not math.isnan(s["len_book_cm"]):
            ax.scatter(s["len_book_cm"], s["ecc_book"], marker="x", color="tab:green", s=18)
    ax.scatter([], [], color="tab:red", s=60, label="thesis objects, measured")
    ax.scatter([], [], color="tab:blue", s=18, label="grocery items, measured")
    ax.scatter([], [], facecolors="none", edgecolors="0.4", s=30, label="true (gray line to measured)")
    ax.scatter([], [], marker="x", color="tab:green", s=18,
               label="Appendix B (listed length x 2)")
    ax.set_xlabel("major axis length sigma_len [cm]")
    ax.set_ylabel("eccentricity sigma_ecc")
    ax.set_title("Objects in the length-eccentricity plane (cf. thesis Fig. 7.15)")
    ax.legend(fontsize=7, loc="upper left")
    ax.grid(alpha=0.3)
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    write_atomic(path, buf.getvalue())


def run(args) -> int:
    """``cbl vision measure`` or ``cbl vision trials``."""
    if getattr(args, "vision_command", None) == "trials":
        return run_trials(args)
    if getattr(args, "vision_command", None) != "measure":
        raise UsageError("usage: cbl vision measure [--objects NAME ...] [--out DIR] | "
                         "cbl vision trials [-n N] [--seed S] [--program FILE] [--out DIR]")
    lib = library()
    kinds = args.objects or list(lib)
    unknown = [k for k in kinds if k not in lib]
    if unknown:
        raise UsageError(f"unknown objects {unknown}; the library has {sorted(lib)}")
    if not 1 <= args.poses <= len(POSES):
        raise UsageError(f"--poses must be between 1 and {len(POSES)}")
    rows = survey(kinds, POSES[:args.poses],
                  progress=lambda msg: print(msg, file=sys.stderr, flush=True))
    summary = summarise(rows)
    print(format_table(summary))
    out = Path(args.out)
    doc = {"schema_version": 1, "poses": [list(p) for p in POSES[:args.poses]],
           "measurements": [r.to_dict() for r in rows], "summary": summary}

    out.mkdir(parents=True, exist_ok=True)
    # a feature the survey could not measure, or Appendix B does not give, is null
    write_atomic(out / "vision_measure.json", json.dumps(finite_json(doc), indent=1, allow_nan=False))
    plot(summary, out / "vision_measure.png")
    print(f"wrote {out / 'vision_measure.json'} and {out / 'vision_measure.png'}",
          file=sys.stderr)
    return 0


def run_trials(args) -> int:
    """``cbl vision trials``: localize-reach-grasp at seeded towel-roll positions."""
    if args.n < 1:
        raise UsageError("-n must be at least 1")
    default = CHECKOUT / "programs" / "localize_reach_grasp.cbl"
    path = Path(args.program) if args.program else default
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise UsageError(f"{path}: cannot read program: {exc.strerror}") from None
    backend = sweep_backend(args)
    items = [WorkItem(f"{i:04d}", args.seed + i, xy) for i, xy in enumerate(trial_positions(args.n, args.seed))]
    outcomes = run_sweep(LrgTrials(text, str(path)), items, backend=backend, out=Path(args.out),
                         parameters={"program": str(path), "program_sha256": hashlib.sha256(text.encode()).hexdigest(),
                                     "n": args.n, "seed": args.seed},
                         resume=args.resume, progress=progress_for(sys.stdout))
    reached = sum(o.reached for o in outcomes)
    grasped = sum(o.grasped for o in outcomes)
    print(f"reached {reached}/{len(outcomes)}, grasped {grasped}/{len(outcomes)}")
    doc = {"schema_version": 1, "program": str(path), "seed": args.seed,
           "reached": reached, "grasped": grasped, "n": len(outcomes),
           "trials": [asdict(o) for o in outcomes]}

    Path(args.out).mkdir(parents=True, exist_ok=True)
    write_atomic(Path(args.out) / "vision_trials.json", json.dumps(doc, indent=1))
    return 0


def main(argv=None) -> int:
    """Run without the ``cbl`` dispatcher: ``python -m cbl.cli.vision measure ...``."""
    parser = argparse.ArgumentParser(prog="cbl vision")
    add_arguments(parser)
    try:
        return run(parser.parse_args(argv))
    except CblError as exc:
        print(f"cbl vision: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
