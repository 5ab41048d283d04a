"""What can be known about a checked program without simulating it, but not without the robot
or the world: run by ``cbl check`` after the front end and by ``cbl run`` before it builds the
simulator, so that check passes exactly the programs run accepts at start-up.

* **The scene.** A relative path in ``scene "..."`` is relative to the folder of the program's
  file (never the current directory: the same program names the same file wherever it is run
  from); an absolute path is used as written. The file must exist and be a valid scene
  (:func:`cbl.world.scene.load_scene`); a fault is reported at the program's ``scene`` line, or,
  for ``cbl run --scene FILE``, at the file itself (a path given on the command line is relative
  to the current directory, as command-line paths are).
* **The resources.** Every resource the program's scope declares (the robot vocabulary's and the
  file's own) is implemented by the robot that ``use`` names: a contact by a fingertip, a camera
  by an optical frame, a head or joint group by joints of the declared number. Virtual contacts
  are implemented when their members are. A file without ``use`` names no robot, and ``check``
  does not judge its resources; ``cbl run`` always runs Dexter.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from cbl.compiler import ast
from cbl.compiler.diagnostics import Diagnostic, Label, error
from cbl.errors import SceneError
from cbl.robot.resources import ACTUATED_GROUPS, CAMERAS, CONTACTS, GRAVITY, HEAD_RESOURCES

if TYPE_CHECKING:
    from cbl.world.scene import Scene

SCENE_HINT = "check the file with cbl scene check FILE"
PATH_HINT = "a scene path is relative to the program's folder; " + SCENE_HINT


def dexter_resources() -> dict[str, tuple[str, int | None]]:
    """Dexter's physical resources, name -> (kind, number of joints or None), as the runtime
    implements them (:mod:`cbl.robot.resources`, the head table of the gaze sensor)."""
    out: dict[str, tuple[str, int | None]] = {c: ("contact", None) for c in CONTACTS}
    out[GRAVITY] = ("gravity", None)
    out.update({c: ("camera", None) for c in CAMERAS})
    out.update({h: ("head", len(joints)) for h, (_, joints) in HEAD_RESOURCES.items()})
    out.update({g: ("joints", len(dofs)) for g, dofs in ACTUATED_GROUPS.items()})
    return out


NO_SCENE = "(empty)"

# robot vocabulary (the name ``use`` gives) -> its implemented resources
ROBOTS = {"dexter": dexter_resources}


@dataclass
class Preflight:
    """The outcome: diagnostics (errors when the program cannot run), and the scene to run in.

    Attributes:
        scene_path: the scene file as a progress line names it, ``(empty)`` without one.
        loaded: the validated scene the program (or ``--scene``) names; None when it names none
            or the file is at fault.
    """

    diagnostics: list[Diagnostic] = field(default_factory=list)
    scene_path: str = NO_SCENE
    loaded: Scene | None = None

    @property
    def ok(self) -> bool:
        return not any(d.is_error for d in self.diagnostics)

    @property
    def scene(self) -> Scene | None:
        """The scene to run in: the named one, Dexter at an empty table when none is named
        (built only here, so that `cbl check` of such a program never loads the robot
        parameters), or None when the named file is at fault."""
        return empty_scene() if self.scene_path == NO_SCENE else self.loaded


def empty_scene() -> Scene:
    """Dexter at an empty table: the scene of a program that names none."""
    from cbl.world.scene import Scene as WorldScene  # the robot parameters: see _check_scene

    return WorldScene.model_validate({"schema_version": 1, "objects": [], "robot": {"pose": "ready"}})


def scene_file(name: str, program: str | Path) -> Path:
    """The file a program's ``scene "NAME"`` names: NAME if absolute, else relative to the folder
    of the program's file."""
    p = Path(name)
    return p if p.is_absolute() else Path(os.path.normpath(Path(program).parent / p))


def preflight(check, program: str | Path, scene_override: str | None = None,
              default_robot: str | None = None) -> Preflight:
    """Check a front-end result against the robot and the world (see the module docstring).

    Args:
        check: a :class:`cbl.compiler.check.CheckResult` (may have errors; what it parsed is
            checked).
        program: the program's file (relative scene paths start from its folder).
        scene_override: ``cbl run --scene FILE``: this scene instead of the program's.
        default_robot: the robot whose resources to judge when the file has no ``use``
            (``cbl run`` passes ``dexter``); None judges none then.
    """
    out = Preflight()
    if check.module is not None:
        _check_scene(check, program, scene_override, out)
    if check.scope is not None:
        out.diagnostics += resource_problems(check, default_robot)
    return out


def _scene_decl(check) -> ast.SceneDecl | None:
    return next((st for st in check.module.statements if isinstance(st, ast.SceneDecl)), None)


def _check_scene(check, program, override: str | None, out: Preflight) -> None:
    decl = _scene_decl(check)
    if override is not None:
        path, span = Path(override), None
    elif decl is not None:
        path, span = scene_file(decl.path, program), decl.span
    else:
        return
    out.scene_path = str(path)
    # Imported only for a program with a scene: cbl.world.scene validates against the robot
    # parameters (numpy, pydantic models, the parameter file), half a second that every
    # `cbl check` of a program without a scene would pay. cbl.world is a layer below; no cycle.
    from cbl.world.scene import load_scene

    try:
        out.loaded = load_scene(path)
    except SceneError as exc:
        out.diagnostics += _scene_diagnostics(exc, path, span)


def _scene_diagnostics(exc: SceneError, path: Path, span) -> list[Diagnostic]:
    """One diagnostic per problem: at the ``scene`` line, or (span None) in the scene file at
    the fault's line and column (0 when the fault is a field, not a place in the text)."""
    line, column = getattr(exc, "line", 0), getattr(exc, "column", 0)
    messages = str(exc).splitlines()
    if span is None:
        at = ast.Span(str(path), line, column, line, column + 1 if line else 0)
        return [error("scene", m, at, SCENE_HINT) for m in messages]
    return [error("scene", m, span, PATH_HINT) for m in messages]


def resource_problems(check, default_robot: str | None = None) -> list[Diagnostic]:
    """An error at each declared resource the robot named by ``use`` does not implement, or
    implements with a different kind or number of joints."""
    scope = check.scope
    robot = next((u for u in reversed(scope.used) if u in ROBOTS), None) or default_robot
    if robot is None:
        return []
    have = ROBOTS[robot]()
    uses = _first_uses(check)
    diags: list[Diagnostic] = []
    for name, res in scope.resources.items():
        if res.is_virtual:
            continue
        span = scope.where.get(name)
        if span is None:
            continue
        impl = have.get(name)
        same_kind = sorted(n for n, (k, _) in have.items() if k == res.kind)
        if impl is None:
            listed = ", ".join(same_kind) if same_kind else "none"
            msg = f"resource {name} ({res.kind}) has no implementation on {robot}"
            hint = f"{robot}'s {res.kind} resources are {listed} (cbl robot info lists them)"
        elif impl[0] != res.kind:
            msg = f"resource {name} is declared a {res.kind} but {robot}'s {name} is a {impl[0]}"
            hint = f"declare it as 'resource {impl[0]} {name}'"
        elif impl[1] is not None and res.dim is not None and impl[1] != res.dim:
            msg = f"resource {name} is declared with {res.dim} joints but {robot}'s {name} has {impl[1]}"
            hint = f"declare it as {name}({impl[1]})"
        else:
            continue
        labels = (Label(uses[name], f"{name} is used here"),) if name in uses else ()
        diags.append(error("no-implementation", msg, span, hint, labels=labels))
    return diags


def _first_uses(check) -> dict[str, ast.Span]:
    """The first span of each resource name in the program's steps and objectives."""
    found: dict[str, ast.Span] = {}

    def walk(node) -> None:
        if isinstance(node, ast.ResourceName):
            found.setdefault(node.name, node.span)
            return
        if isinstance(node, (list, tuple)):
            for x in node:
                walk(x)
        elif hasattr(node, "__dataclass_fields__"):
            for f in node.__dataclass_fields__:
                if f != "span":
                    walk(getattr(node, f))

    walk([st for st in check.module.statements if isinstance(st, (ast.RunStep, ast.ObjectiveDecl))]
         if check.module is not None else [])
    return found
