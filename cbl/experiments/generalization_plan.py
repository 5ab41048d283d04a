"""Section 7.5's object lists, fixed before anything is trained or tested: which library objects
one Barrett hand can grasp with two contacts, the five training objects, the test objects, and
the context scaling, from the stereo features the survey measured (``cbl vision measure``).

The features are (sigma_ecc, sigma_len, sigma_phi) (eq. 7.5-7.7), each object's mean over the
survey's poses that measured it, as the library places it (the butter cracker box lying along
y, everything else standing). Each feature is scaled to unit range over the whole library:
divided by its largest minus its smallest mean (the context distance is Euclidean over the
scaled features, as in the thesis).

Graspable with one hand and two contacts (r1 against r23), from the object's geometry and mass:
- its smallest dimension, which the opposition closes across, is at most :data:`OPEN_SPAN_M`:
  the open hand's (``pi_open``, each finger motor at 0.7 rad) 17.3 cm between the r1 and r23
  tip centres, less the two 1 cm tip radii and 1 cm each side for the tips to pass the object
  on the way down;
- its weight is at most what friction holds under the hold's squeeze: 2 mu F >= m g, mu the
  object's friction (the fingertips' is 1, and PyBullet multiplies the two) and F the grasp force
  controller's pull toward the contacts' centroid (eq. 5.5), kappa_gf times the tip centres'
  distance from it, half the grasp's width plus the tip radius, with the object's kappa_gf
  (:func:`cbl.experiments.lrg_process.hold_kappa_gf`: the box's 120 N/m unless measured).

Training objects (:func:`choose_training`): the lying butter cracker box, then, four times, the
graspable object farthest from those chosen in the scaled (eccentricity, length) plane (ties by
name), so that the set spans the plane of Fig. 7.15. The test objects are every other graspable
object.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from pydantic import BaseModel, ConfigDict

from cbl.errors import UsageError
from cbl.experiments.figures import write_fig
from cbl.experiments.lrg_process import hold_kappa_gf
from cbl.world.objects import get_object

SCHEMA_VERSION = 1
FEATURES = ("eccentricity", "length_m", "elevation_rad")   # sigma_ecc, sigma_len, sigma_phi
TIP_RADIUS_M = 0.010
OPEN_SPAN_M = 0.173 - 2 * TIP_RADIUS_M - 2 * 0.010
GRAVITY_M_S2 = 9.81
FIRST_TRAINING = "butter_cracker_box"
TRAINING_COUNT = 5


class ObjectFeatures(BaseModel):
    """One library object: its measured features and why it is or is not in the experiment."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str
    eccentricity: float
    length_m: float
    elevation_rad: float
    poses: int                 # survey poses behind the means
    smallest_m: float          # its smallest dimension (the grasp's width)
    mass_kg: float
    friction: float
    role: str                  # "training", "test" or "excluded"
    reason: str = ""           # why excluded

    @property
    def presentation(self) -> str:
        """``OBJECT:POSE`` as the experiment shows it: lying where the survey saw its major
        axis within 45 degrees of horizontal (the library places it so), else standing."""
        return f"{self.name}:{'lying' if self.elevation_rad < math.pi / 4 else 'standing'}"


class GeneralizationPlan(BaseModel):
    """``plan.json``: the lists and the scaling, written before any training."""

    model_config = ConfigDict(extra="forbid")

    schema_version: int = SCHEMA_VERSION
    measured_from: str
    scale: dict[str, float]    # per feature: the library's largest minus smallest mean
    open_span_m: float
    training: list[str]
    test: list[str]
    objects: list[ObjectFeatures]

    def present(self, names: Sequence[str]) -> str:
        """The ``--present`` schedule of ``names``, in that order."""
        by = {o.name: o for o in self.objects}
        return ",".join(by[n].presentation for n in names)


def measured_means(survey: dict) -> dict[str, tuple[dict[str, float], int]]:
    """Per object: the mean of each feature over its survey poses without an error, and how
    many poses that is (objects with none are left out)."""
    rows: dict[str, list[dict]] = {}
    for m in survey.get("measurements", []):
        if m.get("error") is None and all(m.get(f) is not None for f in FEATURES):
            rows.setdefault(m["object"], []).append(m)
    return {name: ({f: float(np.mean([r[f] for r in rs])) for f in FEATURES}, len(rs)) for name, rs in rows.items()}


def exclusion(name: str) -> tuple[float, str]:
    """(smallest dimension [m], why one hand cannot grasp it, "" if it can)."""
    spec = get_object(name)
    sizes = {"sphere": lambda d: (2 * d[0],), "cylinder": lambda d: (2 * d[0], d[1])}.get(spec.shape, tuple)
    smallest = float(min(sizes(spec.dims)))
    kappa = hold_kappa_gf(name)
    squeeze = kappa * (smallest / 2 + TIP_RADIUS_M)
    holdable = 2 * spec.friction * squeeze / GRAVITY_M_S2
    if smallest > OPEN_SPAN_M:
        return smallest, (f"{smallest * 100:.1f} cm across, wider than the open hand passes "
                          f"({OPEN_SPAN_M * 100:.1f} cm)")
    if spec.mass_kg > holdable:
        return smallest, (f"{spec.mass_kg:.2f} kg, heavier than its {squeeze:.1f} N squeeze ({kappa:g} N/m) holds "
                          f"with friction {spec.friction:g} ({holdable:.2f} kg)")
    return smallest, ""


def choose_training(candidates: dict[str, tuple[float, float]], first: str = FIRST_TRAINING,
                    count: int = TRAINING_COUNT) -> list[str]:
    """Farthest-point choice in the scaled (eccentricity, length) plane, from ``first``."""
    if first not in candidates:
        raise UsageError(f"the first training object {first} is not among the graspable ones measured")
    chosen = [first]
    while len(chosen) < min(count, len(candidates)):
        def gap(name):
            p = np.array(candidates[name])
            return min(float(np.linalg.norm(p - np.array(candidates[c]))) for c in chosen)
        rest = sorted(n for n in candidates if n not in chosen)
        chosen.append(max(rest, key=gap))   # max keeps the first of equals: ties go by name
    return chosen


def make_plan(survey: dict, measured_from: str) -> GeneralizationPlan:
    """The plan from a ``vision_measure.json``."""
    means = measured_means(survey)
    if not means:
        raise UsageError(f"{measured_from}: no measurement without an error")
    scale = {f: max(v[f] for v, _ in means.values()) - min(v[f] for v, _ in means.values()) for f in FEATURES}
    if any(s <= 0 for s in scale.values()):
        raise UsageError(f"{measured_from}: a feature does not vary over the objects measured")
    graspable, info = {}, {}
    for name, (v, n) in sorted(means.items()):
        smallest, why = exclusion(name)
        info[name] = (v, n, smallest, why)
        if not why:
            graspable[name] = (v["eccentricity"] / scale["eccentricity"], v["length_m"] / scale["length_m"])
    training = choose_training(graspable)
    test = sorted(n for n in graspable if n not in training)
    objects = []
    for name, (v, n, smallest, why) in info.items():
        spec = get_object(name)
        role = "training" if name in training else "test" if name in test else "excluded"
        objects.append(ObjectFeatures(name=name, poses=n, smallest_m=smallest, mass_kg=spec.mass_kg,
                                      friction=spec.friction, role=role, reason=why, **v))
    return GeneralizationPlan(measured_from=measured_from, scale=scale, open_span_m=OPEN_SPAN_M,
                              training=training, test=test, objects=objects)


def plan_table(plan: GeneralizationPlan) -> str:
    """The plan as a Markdown table (training first, then test, then excluded)."""
    order = {"training": 0, "test": 1, "excluded": 2}
    rows = ["| object | role | eccentricity | length [cm] | elevation [deg] | smallest [cm] | mass [kg] | why excluded |",
            "| --- | --- | --- | --- | --- | --- | --- | --- |"]
    for o in sorted(plan.objects, key=lambda o: (order[o.role], o.name if o.role != "training" else
                                                  f"{plan.training.index(o.name):02d}")):
        rows.append(f"| {o.name} | {o.role} | {o.eccentricity:.2f} | {o.length_m * 100:.1f} | "
                    f"{math.degrees(o.elevation_rad):.0f} | {o.smallest_m * 100:.1f} | {o.mass_kg:.3f} | {o.reason} |")
    return "\n".join(rows)


def draw_fig_7_15(plan: GeneralizationPlan, out: Path) -> Path:
    """Fig. 7.15: the objects in the (length, eccentricity) plane, training objects marked."""
    import matplotlib  # imported where a figure is drawn (its import cost)
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 5))
    styles = {"training": dict(marker="*", s=160, c="tab:red"), "test": dict(marker="o", s=36, c="tab:blue"),
              "excluded": dict(marker="x", s=36, c="tab:gray")}
    for role, style in styles.items():
        objs = [o for o in plan.objects if o.role == role]
        if objs:
            ax.scatter([o.length_m * 100 for o in objs], [o.eccentricity for o in objs], label=f"{role} ({len(objs)})",
                       **style)
            for o in objs:
                ax.annotate(o.name.replace("grocery_", "g"), (o.length_m * 100, o.eccentricity), fontsize=6,
                            xytext=(3, 3), textcoords="offset points")
    ax.set_xlabel("sigma_len: major axis length [cm]")
    ax.set_ylabel("sigma_ecc: eccentricity")
    ax.legend(fontsize=8)
    ax.set_title("Fig. 7.15: the library in length-eccentricity space (measured)")
    return write_fig(fig, Path(out) / "fig_7_15.png")


def describe(plan: GeneralizationPlan) -> Sequence[str]:
    """Printed summary lines."""
    excluded = [o for o in plan.objects if o.role == "excluded"]
    return [f"training ({len(plan.training)}): {', '.join(plan.training)}; learned with --present {plan.present(plan.training)}",
            f"test ({len(plan.test)}): {', '.join(plan.test)}",
            f"excluded ({len(excluded)}): " + "; ".join(f"{o.name} ({o.reason})" for o in excluded),
            "scale (largest minus smallest mean): " + ", ".join(f"{k} {v:.4g}" for k, v in plan.scale.items())]
