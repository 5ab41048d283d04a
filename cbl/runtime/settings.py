"""Where gains and numeric settings live: one pydantic table, stored and loaded as JSON.

The vocabulary declares types, not numbers (its only constants, ``kappa_f`` and ``kappa_gm``, are
references the definitions use). The runtime's numbers are here:

* ``potentials``: per potential, the gain K of the quadratic potential phi = 1/2 K |e|^2
  (eq. 3.11, 3.18, 3.25) and the low-error threshold on |e| per domain kind (eq. 3.37);
* ``output_tolerance``: per output space kind, the gradient magnitude under which an objective
  counts as converged (section 3.4.2);
* ``overrides``: keyed by names the program declares, never by controller text:
  ``DEF.POTENTIAL`` sets the primitive of that potential inside a defined controller's
  expansion (``pi_gm.phi_p``: the guarded move's position term; the innermost enclosing
  definition wins), ``OBJECTIVE`` or ``OBJECTIVE.POTENTIAL`` a named objective's terms
  (``held``: its low-error threshold); a gain, a low-error threshold, an inverse, a null-space
  mode. :meth:`Settings.check_names` refuses a key that names nothing;
* loop settings: control period, settling and stall windows, damping, singular-value threshold,
  joint speed limit.

Gains are in 1/s: a controller's output is a rate (eq. 3.5 with K in 1/s), integrated over one
control period by the executor. A nested reference controller's output times
``nested_horizon_s`` is the displacement that defines its superior's reference (eq. 3.29).

``cbl run --settings FILE`` loads a JSON file of this model (``schema_version`` 1); fields left
out keep their defaults, and so do the entries of ``potentials`` and ``output_tolerance`` a file
leaves out (a file's ``potentials`` table merges into the defaults, down to each potential's
``low_error`` table). Values are validated with a message naming the field: thresholds and
tolerances positive, the control period a whole number of physics steps, a known schema
version. :func:`settings_warnings` names table entries the vocabulary does not declare.
"""

from __future__ import annotations

import difflib
import math
from collections.abc import Iterable, Sequence
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from cbl.errors import SettingsError, UsageError
from cbl.fileio import FileReadError, describe_value, field_errors, read_user_json

SCHEMA_VERSION = 1
# The simulator's physics step [s] (cbl.sim.world.World's default timestep_s); a control cycle
# is a whole number of them (a shorter period still steps once, so the command, scaled by the
# period, would fall short of what the cycle simulates).
PHYSICS_STEP_S = 1e-3

Positive = Annotated[float, Field(gt=0)]

Inverse = Literal["auto", "transpose", "pinv"]
NullSpace = Literal["auto", "gradient", "task", "direction"]


class _Model(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid", allow_inf_nan=False)


class PotentialGains(_Model):
    """Gain [1/s] and low-error thresholds on |e| by domain kind (units of the domain)."""

    gain: float = Field(gt=0)
    low_error: dict[str, Positive]


class Override(_Model):
    """Settings of the primitives a key names (see the module docstring); None keeps the
    default; ``low_error`` replaces the potential's threshold there."""

    gain: float | None = Field(default=None, gt=0)
    low_error: float | None = Field(default=None, gt=0)
    inverse: Inverse | None = None
    null_space: NullSpace | None = None


def _potentials() -> dict[str, PotentialGains]:
    return {
        "phi_p": PotentialGains(gain=4.0, low_error={"Position": 0.005, "ImagePosition": 4.0}),
        "phi_r": PotentialGains(gain=3.0, low_error={"Orientation": 0.05}),
        "phi_f": PotentialGains(gain=30.0, low_error={"Force": 0.15}),
        "phi_fmin": PotentialGains(gain=30.0, low_error={"Force": 0.05}),
        "phi_m": PotentialGains(gain=30.0, low_error={"Moment": 0.005}),
        "phi_k": PotentialGains(gain=1.5, low_error={"Posture": 0.05}),
        # A good grasp's force residual (sum of unit normals) is under 0.3 in the thesis (4.5.2);
        # on the simulated roll the sliding grasp settles at 0.10-0.17 (about 10 deg from
        # opposition) with load-cell noise, so 0.2 counts as low.
        "phi_fr": PotentialGains(gain=0.05, low_error={"Force": 0.2}),
        "phi_mr": PotentialGains(gain=0.5, low_error={"Moment": 0.005}),
    }


def _tolerances() -> dict[str, float]:
    # Displacement (tau_frx, tau_mrx): the force residual's gradient at its low-error threshold.
    # Measured under pi_sgx|(r1, r23) on the towel roll: gradient = 0.07/s x error,
    # so 14 mm/s at phi_fr's 0.2. With 5 mm/s (right for the old 0.1 threshold) "converged"
    # meant a force residual under about 0.07: residuals at 0.05-0.09, under the 0.2 threshold
    # and still, never held, and 1 of the first 8 side-start trials of seed 0 converged (3 of 8
    # at 14 mm/s). At 1 mm/s, residuals ten times under their thresholds never converged.
    return {"Joint": 0.004, "Displacement": 0.014, "Surface": 0.001, "Rotation": 0.005,
            "Position": 0.001, "Force": 0.02, "Moment": 0.002, "Orientation": 0.005,
            "Posture": 0.004, "ImagePosition": 0.5}


class Settings(_Model):
    """Every number the runtime uses. Defaults were chosen by running the simulated Dexter.

    Attributes:
        control_period_s: one control cycle [s] (a whole number of 1 ms physics steps).
        settling_window_s: the gradient must stay small this long to count as converged [s].
        stall_window_s: a running controller whose errors and gradients both fall by less
            than ``stall_progress`` (relative) over this window, unconverged and not all at
            low error, has stalled [s].
        default_timeout_s: time limit of a step without ``timeout`` [s].
        inverse: ``auto`` (each effector's own default: damped pseudo-inverse for kinematic
            transforms, transpose for force and grasp transforms), ``transpose`` or ``pinv``.
        damping: lambda of the damped pseudo-inverse J^T (J J^T + lambda^2 I)^-1.
        singular_value_threshold: singular values below this (relative to the largest, when
            that is over 1) span no null-space row; an undamped pseudo-inverse drops them too.
        idle_objective_period_s: an objective that the running step neither runs nor watches
            (``until``, ``while``) is tracked this often and on the step's last cycle, not
            every cycle: its error and state bit are read at the step's end, and evaluating
            it (a nested grasp reference, a stereo view) cost as much as the running
            controller. 0 tracks it every cycle [s].
        idle_view_period_s: the same for an idle objective whose evaluation takes camera
            frames (a stereo frame costs about 30 ms of CPU; the vision holds one for 0.1 s):
            it is tracked this often and on the step's last cycle [s].
        null_space: ``auto`` (see :mod:`cbl.runtime.compose`), ``gradient`` (eq. 3.30-3.31)
            or ``task`` (null space of the superiors' effector Jacobians).
        max_joint_speed_rad_s: a joint command faster than this is scaled down as a whole.
        ramp_s: commands are scaled up linearly over this time at the start of a step, so a
            new controller does not jerk the arm [s].
        nested_horizon_s: displacement of a reference controller = its rate times this [s].
        kappa_gf: grasp-force gain of sigma_c [N/m] (eq. 5.5).
        contact_memory_s: how long sigma_n keeps a lost contact's last normal [s].
        contact_threshold_n: a load cell reading under this force is "no contact" [N]. A
            fingertip moving through air reads up to 0.15 N (its inertia, measured during a
            guarded move), which at 0.1 N counted as touching 3 cm from the towel roll.
        guarded_approach_m_s: under a guarded force term (eq. 5.13) the position term moves no
            fingertip faster than this; 0 leaves it unbounded [m/s] (:mod:`cbl.runtime.guarded`).
        guarded_reapproach_m_s: a guarded tip that touched and left the surface comes back at
            this speed; 0 leaves it to the force term's own rate [m/s].
    """

    schema_version: int = SCHEMA_VERSION
    control_period_s: float = Field(default=0.005, gt=0)
    settling_window_s: float = Field(default=0.25, ge=0)
    stall_window_s: float = Field(default=2.0, gt=0)
    stall_progress: float = Field(default=0.02, ge=0, lt=1)
    default_timeout_s: float = Field(default=30.0, gt=0)
    inverse: Inverse = "auto"
    damping: float = Field(default=0.02, ge=0)
    singular_value_threshold: float = Field(default=1e-5, ge=0)
    null_space: NullSpace = "auto"
    max_joint_speed_rad_s: float = Field(default=1.0, gt=0)
    ramp_s: float = Field(default=0.2, ge=0)
    nested_horizon_s: float = Field(default=1.0, gt=0)
    kappa_gf: float = Field(default=20.0, gt=0)
    contact_memory_s: float = Field(default=0.5, ge=0)
    contact_threshold_n: float = Field(default=0.25, ge=0)
    guarded_approach_m_s: float = Field(default=0.1, ge=0)
    guarded_reapproach_m_s: float = Field(default=0.005, ge=0)
    idle_objective_period_s: float = Field(default=0.05, ge=0)
    idle_view_period_s: float = Field(default=0.5, ge=0)
    potentials: dict[str, PotentialGains] = Field(default_factory=_potentials)
    output_tolerance: dict[str, Positive] = Field(default_factory=_tolerances)
    overrides: dict[str, Override] = Field(default_factory=dict)

    # ---- validation (kept apart from the look-ups below) -----------------------------------

    @model_validator(mode="before")
    @classmethod
    def _tables_merge_into_the_defaults(cls, data):
        """A file's ``potentials`` and ``output_tolerance`` add to and change the default
        tables; they do not replace them (a ``potentials`` table naming only phi_f would
        leave phi_p without a gain)."""
        if not isinstance(data, dict):
            return data
        data = dict(data)
        given = data.get("potentials")
        if isinstance(given, dict):
            merged: dict = {name: pg.model_dump() for name, pg in _potentials().items()}
            for name, entry in given.items():
                base = merged.get(name)
                if isinstance(entry, PotentialGains):
                    entry = entry.model_dump()
                if base is not None and isinstance(entry, dict):
                    low = entry.get("low_error", {})
                    entry = {**base, **entry,
                             "low_error": {**base["low_error"], **low} if isinstance(low, dict) else low}
                merged[name] = entry
            data["potentials"] = merged
        tolerances = data.get("output_tolerance")
        if isinstance(tolerances, dict):
            data["output_tolerance"] = {**_tolerances(), **tolerances}
        return data

    @field_validator("schema_version")
    @classmethod
    def _known_version(cls, v: int) -> int:
        if v != SCHEMA_VERSION:
            raise ValueError(f"settings version {v} is not one this cbl reads (it reads {SCHEMA_VERSION})")
        return v

    @field_validator("control_period_s")
    @classmethod
    def _whole_physics_steps(cls, v: float) -> float:
        steps = v / PHYSICS_STEP_S
        if steps < 1 - 1e-9 or not math.isclose(steps, round(steps), abs_tol=1e-6):
            raise ValueError(f"the control period must be a whole number of {PHYSICS_STEP_S * 1e3:g} ms "
                             f"physics steps (at least {PHYSICS_STEP_S:g} s)")
        return v

    # ---- look-ups ---------------------------------------------------------------------------

    def gain(self, potential: str, override: Override | None = None) -> float:
        """The gain of a primitive (its override first, then the potential's)."""
        if override is not None and override.gain is not None:
            return override.gain
        return self.potentials[potential].gain

    def low_error(self, potential: str, domain: str) -> float:
        """Low-error threshold on |e| for a potential over a domain kind."""
        table = self.potentials[potential].low_error
        return table.get(domain, next(iter(table.values())))

    def tolerance(self, kind: str) -> float:
        """Gradient magnitude under which an objective is still [units of ``kind`` per s]."""
        return self.output_tolerance.get(kind, 1e-3)

    def override(self, potential: str, names: Sequence[str]) -> Override:
        """The override of a primitive of ``potential`` reached through ``names`` (the defined
        controllers it was expanded from, outermost first, or the objective it is a term of):
        ``NAME.POTENTIAL`` then ``NAME``, innermost name first.

        >>> s = Settings(overrides={"pi_gm.phi_p": Override(gain=1.5), "held": Override(low_error=0.4)})
        >>> s.override("phi_p", ("pi_gm",)).gain, s.override("phi_f", ("pi_gm",)).gain
        (1.5, None)
        >>> s.override("phi_f", ("held",)).low_error
        0.4
        """
        for name in reversed(names):
            for key in (f"{name}.{potential}", name):
                o = self.overrides.get(key)
                if o is not None:
                    return o
        return Override()

    def check_names(self, names: Iterable[str], potentials: Iterable[str], program: str = "the program") -> None:
        """Refuse settings a program cannot use: a potential with no gain, or an override key
        that names no definition or objective in ``names`` (or no potential after its dot).

        Raises:
            SettingsError: naming the potential or key, with the names that exist.
        """
        potentials, names = list(potentials), set(names)
        missing = [p for p in potentials if p not in self.potentials]
        if missing:
            raise SettingsError(f"no gain for potential{'s' if len(missing) > 1 else ''} {', '.join(missing)}; "
                                f"settings.potentials has {', '.join(self.potentials)}",
                                hint=f'add "potentials": {{"{missing[0]}": {{"gain": ..., "low_error": {{...}}}}}}')
        for key in self.overrides:
            name, _, potential = key.partition(".")
            if name not in names or (potential and potential not in potentials):
                what, wrong, known = ((f"potential {potential}", potential, potentials) if name in names
                                      else (f"definition or objective {name}", name, names))
                near = difflib.get_close_matches(wrong, sorted(known), n=1)
                raise SettingsError(f"override {key!r} names no {what} of {program}",
                                    hint=(f"did you mean {near[0]}? " if near else "")
                                    + "keys are DEF.POTENTIAL (pi_gm.phi_p) or OBJECTIVE (held)")


def load_settings(path) -> Settings:
    """Read a settings JSON file (fields left out keep their defaults).

    Raises:
        UsageError: the file is unreadable (see :func:`cbl.fileio.read_user_json`) or invalid;
            the message names the file and each field at fault, and the type of a bad value,
            not the value (the file may be anything the user named).
    """
    try:
        data = read_user_json(path)
    except FileReadError as exc:
        raise UsageError(f"cannot read settings: {exc}") from None
    if not isinstance(data, dict):
        raise UsageError(f"{path}: invalid settings: a settings file is a JSON object, not {describe_value(data)}")
    try:
        return Settings.model_validate(data)
    except ValidationError as exc:
        raise UsageError(f"{path}: invalid settings:\n" + "\n".join(f"  {m}" for m in validation_messages(exc))) from None


def validation_messages(exc: ValidationError) -> list[str]:
    """``field.path: what is wrong`` per error, without the values (see :func:`cbl.fileio.field_errors`)."""
    return [f"{loc}: {msg}" for loc, msg in field_errors(exc.errors())]


def settings_warnings(settings: Settings, program) -> list[str]:
    """What a settings file says that the program never reads: potentials and output spaces the
    vocabulary does not declare. ``program`` is a lowered :class:`cbl.runtime.program.Program`."""
    out = []  # an override key that names nothing is an error (Settings.check_names)
    scope = program.check.scope
    for name in settings.potentials:
        if name not in scope.potentials:
            out.append(f"potentials: {name!r} is not a declared potential")
    for kind in settings.output_tolerance:
        if kind not in scope.spaces:
            out.append(f"output_tolerance: {kind!r} is not a declared space")
    return out
