"""Programs: checked ``run`` steps lowered before the simulator starts, then run in order.

A failed step (not converged, stalled, timed out, a fault) ends the program, unless the
:class:`Hooks` a harness passes to :meth:`Program.run` say to go on. The objectives M of the
state bits (eq. 3.39) are the program's named objectives (a conjunction contributes each term,
``grasped[1]``, ``grasped[2]``) followed by every objective of every step's controller not named
already, in order of appearance.

A step is named by the objective it runs ``until`` (``run pi_sgx|(r1, r23) until grasped`` is
the step ``grasped``), else by the defined controller it runs (``run pi_gm|(r1, r2, r3)(x)`` is
``pi_gm``); :meth:`Program.step` finds a step by that name, so a harness never counts steps.

Given a schema (:class:`cbl.runtime.abstract_state.SchemaOfRun`), a run also computes the
schema's abstract state f(s) (eq. 6.22) after every control cycle from the same tracks, and the
result records it per step and each time it changes.
"""

from __future__ import annotations

import dataclasses
import math
import time
from dataclasses import dataclass
from pathlib import Path

from cbl.compiler import ast
from cbl.compiler.check import step_name
from cbl.compiler.format import fmt
from cbl.errors import PhysicsFault, RuntimeFailure
from cbl.runtime.abstract_state import AbstractState, SchemaOfRun
from cbl.runtime.convergence import state_bits
from cbl.runtime.endings import Status
from cbl.runtime.execute import Executor, StepOutcome, plan_primitives
from cbl.runtime.plan import PlanContext, check_executable, lower, lower_objective
from cbl.runtime.plots import plot_step
from cbl.runtime.registry import check_vocabulary
from cbl.runtime.result import AbstractStateChange, ObjectiveResult, RunResult, StepResult
from cbl.runtime.settings import Settings


@dataclass(frozen=True)
class LoweredStep:
    """A step ready to run; ``name`` as the module docstring says (None: neither)."""

    index: int
    step: object  # TypedStep
    plan: object
    controller_text: str
    until: tuple[str, ...] | None
    until_text: str
    timeout_s: float
    holding: tuple[str, ...] | None = None
    holding_text: str | None = None
    duration_s: float | None = None
    name: str | None = None

    def run(self, executor: Executor, interrupted=None, on_cycle=None) -> StepOutcome:
        """Run this step on ``executor``, with its ``until``, ``while``, ``timeout`` or ``for``."""
        return executor.run_step(self.plan, list(self.until) if self.until else None, self.timeout_s,
                                 interrupted, list(self.holding) if self.holding else None, self.duration_s,
                                 on_cycle)

    def tracks(self, executor: Executor, potential: str) -> list:
        """The tracks of this step's running primitives of ``potential`` (``phi_f``)."""
        return [executor.track(p.ident) for p in plan_primitives(self.plan) if p.potential.name == potential]


class Hooks:
    """What a harness sees of a running program (:meth:`Program.run`); override what you need.

    Every method gets the step and the program's :class:`Executor` (its tracks: ``executor.objective(name)``).
    An objective that a step neither runs nor watches is tracked every
    ``Settings.idle_objective_period_s`` and on the step's last cycle; a harness that reads one
    after every cycle names it in ``every_cycle``.
    """

    every_cycle: tuple[str, ...] = ()  # objective names read in after_cycle

    def before_step(self, step: LoweredStep, executor: Executor) -> None:
        """Before ``step`` starts."""

    def after_cycle(self, step: LoweredStep, executor: Executor) -> None:
        """After every physics step of ``step`` (one control period)."""

    def after_step(self, step: LoweredStep, outcome: StepOutcome, executor: Executor) -> None:
        """After ``step`` ended with ``outcome``."""

    def go_on(self, step: LoweredStep, outcome: StepOutcome) -> bool:
        """Whether the program goes on after ``step``: by default only when it succeeded."""
        return outcome.converged


class Program:
    """A checked program lowered against a registry (raises :class:`RuntimeFailure` with the
    ``.cbl`` span of the first step that cannot be lowered).

    Args:
        check: the :class:`cbl.compiler.check.CheckResult` (must be ``ok``).
        settings: runtime settings.
        scene: the :class:`cbl.world.scene.Scene` it will run in (for plan-time checks).
        schema: a schema whose abstract state f(s) each run computes every cycle (None: none).
    """

    def __init__(self, check, settings: Settings | None = None, scene=None, registry=None,
                 schema: SchemaOfRun | None = None):
        self.check = check
        self.settings = settings or Settings()
        self.registry = check_vocabulary(check.scope, registry)
        self.settings.check_names(list(check.scope.defs) + list(check.objectives), check.scope.potentials,
                                  check.module.path if check.module is not None else "the program")
        ctx = PlanContext(check.scope, self.registry, self.settings, scene)
        self.objectives: list[tuple[str, object]] = []
        seen: set[str] = set()

        def add(name: str, probe) -> None:
            if probe.ident not in seen:
                seen.add(probe.ident)
                self.objectives.append((name, probe))

        def watched(objective, source) -> tuple[str, ...] | None:
            """Track a step's ``until`` / ``while`` objective; its idents, or None."""
            if objective is None:
                return None
            probes = lower_objective(objective, ctx, source.name if isinstance(source, ast.Name) else None)
            for probe in probes:
                add(probe.ident, probe)
            return tuple(p.ident for p in probes)

        for name, objective in check.objectives.items():
            probes = lower_objective(objective, ctx, name)
            for i, probe in enumerate(probes):
                add(name if len(probes) == 1 else f"{name}[{i + 1}]", probe)
        _refuse_dropped_steps(check)
        self.steps: list[LoweredStep] = []
        for i, step in enumerate(check.steps):
            try:
                check_executable(step, ctx)
                plan = lower(step.controller, ctx)
            except RuntimeFailure as exc:
                raise _at_step(exc, step) from None
            for p in plan_primitives(plan):
                add(p.ident, _probe_of(p))
            until, holding = watched(step.until, step.source.until), watched(step.holding, step.source.holding)
            until_text = fmt(step.source.until) if step.until is not None else "converged"
            holding_text = fmt(step.source.holding) if step.holding is not None else None
            if step.duration_s is not None:
                until_text, timeout = f"{step.duration_s:g} s", step.duration_s
            else:
                timeout = step.timeout_s if step.timeout_s is not None else self.settings.default_timeout_s
            self.steps.append(LoweredStep(i + 1, step, plan, fmt(step.source.controller), until, until_text,
                                          timeout, holding, holding_text, step.duration_s, step_name(step)))
        self.abstract = None if schema is None else AbstractState(
            schema, [(ls.step.expanded, [p.ident for p in plan_primitives(ls.plan)]) for ls in self.steps])

    def step(self, name: str) -> LoweredStep:
        """The step named ``name`` (see the module docstring); raises KeyError if no step or
        several have that name."""
        found = [ls for ls in self.steps if ls.name == name]
        if len(found) != 1:
            names = ", ".join(ls.name for ls in self.steps if ls.name) or "none"
            raise KeyError(f"{'no' if not found else 'several'} steps named {name!r}; the named steps are {names}")
        return found[0]

    def run(self, robot, *, progress=None, plot_dir: Path | None = None, program_path: str = "",
            scene_path: str = "", seed: int = 0, interrupted=None, hooks: Hooks | None = None,
            on_step=None) -> RunResult:
        """Run the steps on ``robot`` in order; a failed step ends the program unless
        ``hooks.go_on`` says otherwise. A KeyboardInterrupt (Ctrl-C, SIGTERM) during a step ends
        the program with that step interrupted when ``interrupted`` is given, else it propagates. ``hooks`` see every step and cycle. ``on_step`` is called
        with the result so far (status ``running``) after each step that is not the last one run,
        so a caller can store it before the next step starts."""
        executor = Executor(robot, self.settings, self.objectives)
        if hooks is not None:
            executor.every_cycle = frozenset(t.ident for name in hooks.every_cycle for t in executor.objective(name))
        self.executor = executor
        f = self.abstract
        if f is not None:
            f.bind({t.ident: t for t in executor.tracks})
        results: list[StepResult] = []
        wall0, sim0 = time.perf_counter(), robot.time_s
        ok = True
        self.interrupted = False
        for ls in self.steps:
            if progress:
                progress(f"step {ls.index}/{len(self.steps)}: {_step_text(ls)}")
            on_cycle = None
            if hooks is not None:
                hooks.before_step(ls, executor)
                on_cycle = lambda ls=ls: hooks.after_cycle(ls, executor)  # noqa: E731
            if f is not None:
                on_cycle = _with_abstract_state(on_cycle, f, robot, ls.index)
            fault = None
            try:
                outcome = ls.run(executor, interrupted, on_cycle)
            except RuntimeFailure as exc:
                fault = _at_step(exc, ls.step)
                outcome = StepOutcome(Status.FAULT, False, 0, 0.0, 0.0, str(exc))
            except PhysicsFault as exc:
                outcome = StepOutcome(Status.PHYSICS_FAULT, False, 0, 0.0, 0.0, str(exc))
            except KeyboardInterrupt:
                # A caller that watches for interruption (``interrupted``: `cbl run`) gets the
                # interrupted step in its result; any other (an experiment running many
                # programs) gets the interrupt, so that Ctrl-C or SIGTERM stops it, not just
                # the step that was running.
                if interrupted is None:
                    raise
                outcome = StepOutcome(Status.INTERRUPTED, False, 0, 0.0, 0.0, "interrupted (Ctrl-C)")
            if f is not None:   # the step's last cycle ended it before its on_cycle
                f.update(robot.time_s, ls.index)
            if outcome.status == Status.INTERRUPTED:
                self.interrupted = True
            if hooks is not None and fault is None:
                hooks.after_step(ls, outcome, executor)
            result = self._step_result(ls, outcome, executor, plot_dir)
            results.append(result)
            if progress:
                progress(_progress_line(result))
            if fault is not None:
                fault.partial = self._run_result(results, False, program_path, scene_path, seed, robot,
                                                 wall0, sim0)
                raise fault
            if not result.converged:
                ok = False
                if self.interrupted or outcome.status == Status.PHYSICS_FAULT or hooks is None \
                        or not hooks.go_on(ls, outcome):
                    break
            if on_step is not None and len(results) < len(self.steps):
                on_step(self._run_result(results, False, program_path, scene_path, seed, robot, wall0, sim0,
                                         status="running"))
        return self._run_result(results, ok, program_path, scene_path, seed, robot, wall0, sim0)

    def _run_result(self, results, ok, program_path, scene_path, seed, robot, wall0, sim0,
                    status: str | None = None) -> RunResult:
        wall = time.perf_counter() - wall0
        sim = robot.time_s - sim0
        stepping = sum(r.wall_s for r in results) or wall
        ok = ok and len(results) == len(self.steps) and not self.interrupted
        if status is None:
            status = "interrupted" if self.interrupted else "completed" if ok else "failed"
        f = self.abstract
        return RunResult(program=program_path, scene=scene_path, seed=seed, status=status, ok=ok,
                         steps=results, objectives=[name for name, _ in self.objectives],
                         state_bits=state_bits(self.executor.tracks), simulated_s=round(sim, 6), wall_s=wall,
                         real_time_factor=sim / stepping if stepping > 0 else 0.0,
                         action_schema=None if f is None else f.name,
                         classes=None if f is None else list(f.classes),
                         abstract_state=None if f is None or not f.changes else f.bits(),
                         abstract_states=None if f is None else [AbstractStateChange(**c._asdict()) for c in f.changes])

    @staticmethod
    def _until_names(executor: Executor, ls: LoweredStep) -> dict[str, str]:
        """ident -> name for the objective the step runs ``until`` when no track bears its name:
        an objective of the same definition as one declared before it shares that one's track
        (one state bit, named for the first), and the step's result then names it as the step
        was written. An objective with a track of its own, or one term of it, keeps the names
        it has."""
        source = ls.step.source.until
        if ls.until is None or not isinstance(source, ast.Name):
            return {}
        try:
            executor.objective(source.name)
            return {}
        except KeyError:
            n = len(ls.until)
            return {ident: source.name if n == 1 else f"{source.name}[{i + 1}]" for i, ident in enumerate(ls.until)}

    def _step_result(self, ls: LoweredStep, outcome, executor: Executor, plot_dir) -> StepResult:
        idents = [p.ident for p in plan_primitives(ls.plan)] + list(ls.until or ()) + list(ls.holding or ())
        idents = list(dict.fromkeys(idents))
        tracks = [executor.track(i) for i in idents]
        named = self._until_names(executor, ls)
        objectives = [ObjectiveResult(name=named.get(t.ident, t.name), error=None if math.isnan(t.error) else float(t.error), low_error_threshold=t.low_error,
                                      converged=t.converged, low_error=bool(t.low)) for t in tracks]
        plot = None
        if plot_dir is not None and tracks and tracks[0].times:
            plot = f"step_{ls.index:02d}.png"
            plot_step(Path(plot_dir) / plot, f"step {ls.index}: {ls.controller_text}", tracks)
        return StepResult(index=ls.index, line=ls.step.source.span.line, controller=ls.controller_text,
                          until=ls.until_text, timeout_s=ls.timeout_s, holding=ls.holding_text,
                          duration_s=ls.duration_s, status=str(outcome.status),
                          converged=outcome.converged, low_error=all(o.low_error for o in objectives),
                          cycles=outcome.cycles, simulated_s=round(outcome.simulated_s, 6),
                          wall_s=outcome.wall_s, objectives=objectives, state_bits=state_bits(executor.tracks),
                          abstract_state=None if self.abstract is None or not self.abstract.changes
                          else self.abstract.bits(),
                          action_class=None if self.abstract is None else self.abstract.step_classes[ls.index - 1],
                          message=outcome.message, plot=plot)


def _with_abstract_state(on_cycle, f: AbstractState, robot, step: int):
    """``on_cycle`` followed by f(s) of this cycle (eq. 6.22)."""
    if on_cycle is None:
        return lambda: f.update(robot.time_s, step)

    def both():
        on_cycle()
        f.update(robot.time_s, step)
    return both


def _step_text(ls: LoweredStep) -> str:
    """The step as its progress line names it: ``run C until X [while H] timeout T`` or
    ``run C [while H] for T``."""
    text = f"run {ls.controller_text}"
    if ls.duration_s is None:
        text += f" until {ls.until_text}"
    if ls.holding_text:
        text += f" while {ls.holding_text}"
    return text + (f" for {ls.duration_s:g}" if ls.duration_s is not None else f" timeout {ls.timeout_s:g}")


def _refuse_dropped_steps(check) -> None:
    """Never run a program with fewer steps than it has ``run`` lines: a step the checker left
    out without a diagnostic is refused here, naming its line."""
    kept = {id(step.source) for step in check.steps}
    for st in check.module.statements if check.module is not None else ():
        if isinstance(st, ast.RunStep) and id(st) not in kept:
            raise RuntimeFailure("this step did not type-check, but the checker reported no error; "
                                 "refusing to run the program without it", st.span, code="dropped-step",
                                 hint="probably a front-end bug: constants of the vocabulary (kappa_f, kappa_gm) are "
                                 "not visible to checked programs; write the value instead")


def _at_step(exc: RuntimeFailure, step) -> RuntimeFailure:
    """Point a failure at the user's ``run`` line when it arose in a vocabulary definition."""
    user = step.source.span
    if exc.span is None or exc.span.file != user.file:
        inside = f" (in {exc.span.file}:{exc.span.line})" if exc.span is not None and exc.span.line > 0 else ""
        exc.args = (f"{exc.args[0]}{inside}",)
        exc.span = user
    return exc


def _probe_of(p):
    """A running primitive as an objective probe: the same (phi, sigma, reference), no effector."""
    return dataclasses.replace(p, effector=None)


def _progress_line(r: StepResult) -> str:
    errs = ", ".join(f"{o.name}: " + ("no value" if o.error is None else f"{o.error:.4g}") for o in r.objectives[:4])
    more = f" (+{len(r.objectives) - 4} more)" if len(r.objectives) > 4 else ""
    low = "low error" if r.low_error else "error not low"
    return (f"  {r.status} ({low}) after {r.cycles} cycles, {r.simulated_s:.3f} s simulated, "
            f"{r.wall_s:.2f} s wall; errors {errs}{more}; state {r.state_bits}"
            + (f"; abstract state {r.abstract_state}" + (f" (a {r.action_class} action)" if r.action_class else "")
               if r.abstract_state is not None else "")
            + (f"\n  {r.message}" if r.message and r.status != Status.CONVERGED else ""))
