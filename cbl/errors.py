"""One exception root for cbl, one subclass per stage (sqlglot ``errors.py`` style)."""

from __future__ import annotations


class CblError(Exception):
    """Root of every error cbl raises on purpose; the CLI turns these into exit codes."""


class UsageError(CblError):
    """Bad command-line usage or a missing file (exit 2)."""


class CompileError(CblError):
    """The front end found errors; ``diagnostics`` holds them."""

    def __init__(self, diagnostics):
        self.diagnostics = list(diagnostics)
        super().__init__("; ".join(d.message for d in self.diagnostics[:3]))


class RobotModelError(CblError):
    """The robot parameter table or generated model is inconsistent."""


class SceneError(CblError):
    """A scene file is malformed or describes an impossible scene.

    Attributes:
        path: the scene file.
        field: dotted path of the offending field, when known.
    """

    def __init__(self, message: str, path: str | None = None, field: str | None = None):
        self.path = path
        self.field = field
        super().__init__(message)


class SimulationError(CblError):
    """The simulator failed or was driven outside its contract."""


class PhysicsFault(SimulationError):
    """The physics watchdog saw the simulation leave its valid regime (a blow-up, not an outcome).

    A step that raises this ends with status ``physics-fault``; experiments count it apart from
    control outcomes and learners keep it out of experience.

    Attributes:
        body: name of the body or link at fault (e.g. ``towel_roll``, ``right_f1_tip``).
        quantity: what was over its bound: ``speed``, ``penetration`` or ``non-finite``.
        value: the measured figure (m/s for speed, m for penetration; nan for non-finite).
        bound: the bound it exceeded, in the same unit.
        sim_time_s: simulated time of the step at which it was seen.
    """

    def __init__(self, body: str, quantity: str, value: float, bound: float, sim_time_s: float = 0.0):
        self.body = body
        self.quantity = quantity
        self.value = value
        self.bound = bound
        self.sim_time_s = sim_time_s
        super().__init__(f"physics fault: {body} {quantity} {value:.4g} over the bound {bound:.4g}")


class RuntimeFailure(CblError):
    """The runtime refused a program or a controller failed while running.

    Attributes:
        span: the ``.cbl`` source span of the controller that failed, when known
            (a :class:`cbl.compiler.ast.Span`).
        code: a short code for the diagnostic, e.g. ``not-implemented``, ``non-finite``.
    """

    def __init__(self, message: str, span=None, code: str = "runtime", hint: str | None = None):
        self.span = span
        self.code = code
        self.hint = hint
        super().__init__(message)

    exit_code = 1


class SettingsError(RuntimeFailure):
    """The settings do not fit the program: a potential without a gain, an override key that
    names no definition or objective."""

    def __init__(self, message: str, hint: str | None = None):
        super().__init__(message, None, code="settings", hint=hint)


class SensorUnavailable(RuntimeFailure):
    """A sensor has no value this cycle (the camera sees no blob): an objective only watched
    records "no value" instead of ending the step; a running controller's step ends as a fault."""


class VocabularyMismatch(RuntimeFailure):
    """The declared vocabulary and the runtime's registry of implementations disagree."""
