"""``cbl experiment grasp``: the sliding-grasp trials of section 4.5 (Experiments 1-4).

Trials start from hand orientations drawn around the good one (the contact line tilted up to
``max_tilt`` from horizontal, a random azimuth about the vertical axis), each on a freshly reset
scene. Writes ``grasp.json`` (a :class:`GraspExperiment`), ``orientation.png`` (Fig. 4.4 / 4.8:
histograms before and after) and ``residuals.png`` (Fig. 4.6 / 4.7: mean force and moment residual
over iterations, trials that reached the good grasp against the rest).
"""

from __future__ import annotations

import io
import math
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar, NamedTuple

import numpy as np
from pydantic import BaseModel, ConfigDict

from cbl import CHECKOUT
from cbl.experiments.backend import Backend
from cbl.experiments.grasp_trial import TrialOutcome, run_trial
from cbl.experiments.progress import Progress
from cbl.experiments.runner import run_sweep
from cbl.experiments.start_pose import StartPose, grasp_params
from cbl.experiments.work import Trials, WorkItem
from cbl.runtime.settings import Override, Settings
from cbl.runtime.state import Robot
from cbl.sim.scene_world import SceneWorld
from cbl.world.objects import get_object
from cbl.world.scene import load_scene

SCHEMA_VERSION = 1
# Object name -> (scene file, object id in it). Experiments 1-2: towel roll; 3: squirt bottle; 4:
# detergent bottle (thesis 4.5.3).
SCENES = {"towel_roll": ("scenes/towel_roll.json", "roll"),
          "squirt_bottle": ("scenes/squirt_bottle.json", "bottle"),
          "detergent_bottle": ("scenes/detergent_bottle.json", "bottle")}


def half_width_m(object_name: str) -> float:
    """How far the object's side is from its axis along the fingers' closing line (world x) [m]:
    a cylinder's radius, a box's half x size. The set-up's guarded move aims just inside it."""
    spec = get_object(object_name)
    return spec.dims[0] / 2 if spec.shape == "box" else spec.dims[0]
# Height of the start pose's fingertip centroid [m] (the roll's top is at 0.952). At 0.89 the
# open hand's proximal links can meet the roll's top edge (measured, trial 3 of seed 0: F2's
# proximal link pressed 2.4 N, unsensed, and F1's tip never touched); at 0.91 they cleared it in
# that trial, but the first 9 trials of seed 0 converged no more often (0/9 either way).
START_HEIGHT_M = 0.89
CONTACT_THRESHOLD_N = 0.15
STALL_WINDOW_S = 8.0
# Gain of phi_mr inside the sliding grasp (default 0.5). Measured: at 0.5 the moment
# residual's gradient at its 0.005 threshold is 4.5 mm/s, a third of the Displacement tolerance
# (14 mm/s); the tips' static friction then holds them 6-7 mm from the good grasp, and the step
# stalls at a moment residual of 0.0055-0.0071 (2 of 4 failures on seed 0 and on seed 1). At 1.0:
# seed 0 26 -> 28/30, seed 1 26 -> 27/30; at 1.5 seed 0 failed 3 of the first 28 trials. Three
# fingers keep 0.5: with 1.0 Experiment 2 converged 11/30 (15/30 at 0.5).
MOMENT_RESIDUAL_GAIN = 1.0
# Spread of F1 and F2 for three contacts (spread 0: F1 and F2 side by side, 2.5 cm apart, opposing
# F3). At 0.7 and flexion 0.9 the tips sit 120 deg apart around their centroid, so the unit normals
# of a hand centred on the roll sum to zero, the good three-finger grasp's force residual (eq. 4.11,
# low under 0.2). At 0.5 they sat 126, 126 and 108 deg apart and the normals alone summed to
# 0.18: good starts (|tilt| < 0.3) stalled at force residuals 0.29-0.39 (seed 5150); measured on
# seed 5150 trial 13 (tilt -0.04), the grasp converged at force residual 0.14 with spread 0.5 and
# 0.06 with 0.7.
THREE_FINGER_SPREAD_RAD = 0.7


class GraspExperiment(BaseModel):
    """The stored result of ``cbl experiment grasp``."""

    model_config = ConfigDict(extra="forbid")

    schema_version: int = SCHEMA_VERSION
    object: str
    contacts: int
    approach: str = "above"
    trials: int
    seed: int
    max_tilt_rad: float
    converged: int
    good: int
    # trials whose simulation blew up (status physics-fault): counted apart, never as outcomes
    faults: int = 0
    good_band_rad: float
    # pi/2 for two virtual fingers (Fig. 4.4), 0 for three (Fig. 4.8: the hand above the roll)
    good_orientation_rad: float = math.pi / 2
    mean_wall_s: float
    outcomes: list[TrialOutcome]
    # per trial, the physics watchdog's largest speed [m/s] and penetration [m] (cbl.sim.watchdog)
    watchdog_peaks: list[dict[str, float]] = []


class GraspStart(NamedTuple):
    """The drawn part of a trial's start pose (the rest is the experiment's)."""

    tilt_rad: float
    azimuth_rad: float
    offset_m: tuple[float, float]


def sample_starts(n: int, seed: int, max_tilt_rad: float) -> list[GraspStart]:
    """Tilt uniform in +-max_tilt, azimuth uniform in +-20 deg, centroid offset up to 1 cm from
    the axis, drawn in trial order from one generator: trial k's start does not depend on n."""
    rng = np.random.default_rng(seed)
    return [GraspStart(float(rng.uniform(-max_tilt_rad, max_tilt_rad)),
                       float(rng.uniform(-math.radians(20), math.radians(20))),
                       tuple(float(v) for v in rng.uniform(-0.01, 0.01, 2))) for _ in range(n)]


def sample_poses(n: int, seed: int, max_tilt_rad: float, height_m: float,
                 approach: str = "above", spread_rad: float = 0.0) -> list[StartPose]:
    """The start poses of :func:`sample_starts` with the fingertip centroid at ``height_m``."""
    return [StartPose(s.tilt_rad, s.azimuth_rad, s.offset_m, height_m, approach=approach, spread_rad=spread_rad)
            for s in sample_starts(n, seed, max_tilt_rad)]


def good_orientation(contacts: int) -> float:
    """The good grasp's orientation [rad]: the contact line perpendicular to the axis for two
    virtual fingers, the contact plane's normal along it for three."""
    return math.pi / 2 if contacts == 2 else 0.0


def _fmt(x: float | None, digits: int) -> str:
    return "none" if x is None else f"{x:.{digits}f}"


@dataclass(frozen=True)
class GraspTrials(Trials):
    """The trials of one experiment, each on a world built for it, so that a trial's outcome
    depends only on its start and the seed, not on which trials its process ran before. A
    reset world is not enough: PyBullet's restoreState does not bring back all of the solver's
    state (measured, seed 0: trial 8 run after trial 7 on the reset world of trial 7 and trial 8
    on a new world differ from the 15th digit of the start orientation on, and end with force
    residuals 0.0033 and 0.028). A world costs 0.4-0.8 s to build, a trial 10-60 s."""

    kind: ClassVar[str] = "grasp"
    result_type: ClassVar[type] = TrialOutcome
    object_name: str
    contacts: int
    approach: str
    root: Path

    def setup(self):
        # The guarded move's position term (the reach steps have their own key) approaches slowly:
        # a 0.25 kg roll tips over under about 0.9 N at grasp height. The sliding grasp's progress
        # is not monotonic (a contact's force dips while the hand turns): it is judged over
        # STALL_WINDOW_S (the thesis's trials took about 20 s to converge). With 8 s instead of
        # 4 s, 3 of the first 8 trials that had stalled at 4 s converged (a trial that converges
        # within 4 s runs identically either way).
        # The load-cell contact threshold is 0.15 N here (the default 0.25 N guards against a tip
        # moving fast through air, up to 0.15 N): sliding members of r23 press about 0.5 N each and
        # dipped under 0.25 N for a few cycles, dropping out of the virtual contact (measured,
        # 4 of the first 7 side-start trials of seed 0 converged at 0.15 N, 2 at 0.25 N).
        # Two virtual fingers: the moment residual's gain is doubled (MOMENT_RESIDUAL_GAIN says why).
        overrides = {"pi_gm.phi_p": Override(gain=1.5)}
        if self.contacts == 2:
            overrides["pi_gx.phi_mr"] = Override(gain=MOMENT_RESIDUAL_GAIN)
        settings = Settings(overrides=overrides, stall_window_s=STALL_WINDOW_S, contact_threshold_n=CONTACT_THRESHOLD_N)
        return load_scene(self.root / SCENES[self.object_name][0]), settings

    def run(self, item: WorkItem[GraspStart], state) -> TrialOutcome:
        scene, settings = state
        object_id = SCENES[self.object_name][1]
        sw = SceneWorld(scene, grasp_params(), seed=item.seed)
        try:
            robot = Robot(sw, settings)
            height = START_HEIGHT_M if self.approach == "above" else float(sw.world.object_pose(object_id)[0][2])
            start = item.params
            spread = THREE_FINGER_SPREAD_RAD if self.contacts == 3 else 0.0
            pose = StartPose(start.tilt_rad, start.azimuth_rad, start.offset_m, height, approach=self.approach,
                             spread_rad=spread)
            o = run_trial(sw, robot, scene, int(item.id), pose, self.contacts, object_id,
                          radius_m=half_width_m(self.object_name))
            return o.model_copy(update={"watchdog_peaks": sw.world.watchdog.peak_values()})
        finally:
            sw.close()

    def describe(self, item, o: TrialOutcome) -> str:
        return (f"trial {o.index}: tilt {o.tilt_rad:+.2f} rad, {o.status}, "
                f"orientation {o.orientation_before_rad:.2f} -> {o.orientation_after_rad:.2f} rad, "
                f"force residual {_fmt(o.force_residual, 3)}, moment residual {_fmt(o.moment_residual_nm, 4)} N m, "
                f"{o.contacts_touching} touching, object moved {o.object_moved_m * 100:.1f} cm, "
                f"peak speed {o.watchdog_peaks.get('speed_m_s', 0.0):.2f} m/s, penetration "
                f"{o.watchdog_peaks.get('penetration_m', 0.0) * 1000:.2f} mm, {o.wall_s:.1f} s wall")


def run_experiment(object_name: str, contacts: int, trials: int, seed: int, max_tilt_rad: float,
                   progress: Progress | None = None, root: Path = CHECKOUT, approach: str | None = None, *,
                   backend: Backend | None = None, out: Path | None = None,
                   resume: bool = False) -> GraspExperiment:
    """Run the trials through the trial runner (:func:`cbl.experiments.runner.run_sweep`) on
    ``backend`` (default: in this process), each trial recorded in ``out/trials/`` as it
    finishes when ``out`` is given; ``resume`` keeps the trials already recorded there.
    ``approach`` "side" starts the fingertip centroid at the object's mid-height with the palm
    facing its axis; "above" is the palm-down start at ``START_HEIGHT_M``. None: "side" for two virtual fingers, "above" with F1 and F2 spread for
    three (Experiment 2: the thesis's good three-finger grasp has the hand directly above the
    roll). Trial k's start and world (noise seed ``seed``) depend only on ``seed`` and k."""
    approach = approach or ("side" if contacts == 2 else "above")
    work = GraspTrials(object_name, contacts, approach, Path(root).resolve())
    items = [WorkItem(f"{i:04d}", seed, start) for i, start in enumerate(sample_starts(trials, seed, max_tilt_rad))]
    parameters = {"object": object_name, "contacts": contacts, "trials": trials, "seed": seed,
                  "max_tilt_rad": max_tilt_rad, "approach": approach}
    outcomes = run_sweep(work, items, backend=backend, out=out, parameters=parameters, resume=resume,
                         progress=progress)
    band = 0.35
    aim = good_orientation(contacts)
    good = sum(1 for o in outcomes if o.converged and abs(o.orientation_after_rad - aim) < band)
    return GraspExperiment(object=object_name, contacts=contacts, approach=approach, trials=trials, seed=seed,
                           max_tilt_rad=max_tilt_rad, converged=sum(o.converged for o in outcomes), good=good,
                           faults=sum(o.status == "physics-fault" for o in outcomes), watchdog_peaks=[o.watchdog_peaks for o in outcomes],
                           good_band_rad=band, good_orientation_rad=aim, mean_wall_s=float(np.mean([o.wall_s for o in outcomes])),
                           outcomes=outcomes)


def _png(fig) -> bytes:
    import matplotlib.pyplot as plt  # matplotlib is imported where a figure is drawn: its import cost

    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    plt.close(fig)
    return buf.getvalue()


def plot_orientations(result: GraspExperiment) -> bytes:
    """Fig. 4.4 / 4.8: histograms of hand orientation before and after the grasp controller."""
    import matplotlib  # matplotlib is imported where a figure is drawn: its import cost

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(9, 3.5), sharey=True)
    bins = np.linspace(0, math.pi / 2, 13)
    for ax, key, title in ((axes[0], "orientation_before_rad", "(a) before"),
                           (axes[1], "orientation_after_rad", "(b) after")):
        vals = [getattr(o, key) for o in result.outcomes if np.isfinite(getattr(o, key))]
        ax.hist(vals, bins=bins, color="C0")
        ax.set_title(f"{title}: {result.object}, {result.contacts} contacts", fontsize=9)
        ax.set_xlabel("orientation [rad]")
    axes[0].set_ylabel("trials")
    fig.tight_layout()
    return _png(fig)


def plot_residuals(result: GraspExperiment) -> bytes:
    """Fig. 4.6 / 4.7: mean force and moment residual over control cycles, good vs the rest."""
    import matplotlib  # matplotlib is imported where a figure is drawn: its import cost

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(9, 6), sharex=True)
    near = "pi/2" if result.good_orientation_rad > 0.1 else "0"
    groups = {f"good grasp (near {near})": [], "the rest": []}
    for o in result.outcomes:
        good = o.converged and abs(o.orientation_after_rad - result.good_orientation_rad) < result.good_band_rad
        groups[f"good grasp (near {near})" if good else "the rest"].append(o)
    for col, (name, trials) in enumerate(groups.items()):
        for row, key, label in ((0, "force_residual_trace", "force residual"),
                                (1, "moment_residual_trace", "moment residual [N m]")):
            ax = axes[row, col]
            traces = [np.asarray(getattr(o, key), float) for o in trials if getattr(o, key)]
            if traces:
                # Cycles where a virtual finger touched nothing have no value (NaN): the mean is
                # over the trials that have one; a trial that ended early holds its last value.
                n = max(len(t) for t in traces)
                padded = np.full((len(traces), n), np.nan)
                for k, t in enumerate(traces):
                    padded[k, :len(t)] = t
                    finite = np.flatnonzero(np.isfinite(t))
                    if finite.size:
                        padded[k, len(t):] = t[finite[-1]]
                with np.errstate(all="ignore"), warnings.catch_warnings():
                    warnings.simplefilter("ignore", RuntimeWarning)
                    mean = np.nanmean(padded, axis=0)
                ok = np.isfinite(mean)
                ax.plot(np.flatnonzero(ok), mean[ok], color="C1")
            ax.set_title(f"{name}: {len(trials)} trials", fontsize=9)
            ax.set_ylabel(label)
            ax.grid(alpha=0.3)
            if row == 1:
                ax.set_xlabel("grasp controller iteration (5 ms)")
    fig.tight_layout()
    return _png(fig)
