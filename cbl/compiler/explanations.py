"""The long explanation of every diagnostic code (``cbl check --explain CODE``, as ``rustc
--explain``): what it means, an example that makes it, and how to fix it.

``EXPLANATIONS`` has one entry per code of :data:`cbl.compiler.diagnostics.CODES`. For a code
the checker gives, ``example`` is a program that makes it and ``fixed`` the same program
corrected; ``tests/compiler/test_explain.py`` checks every example (through ``cbl check``, so
the scene and robot checks of :mod:`cbl.runtime.preflight` count too) and that its fix is free
of the code. Codes that are about the command line or a file as a whole (``io``, ``usage``,
``encoding``), about Python (``bind``) or about cbl itself (``internal``) show a command or a
call instead, with ``example_kind`` saying so.
"""

from __future__ import annotations

import textwrap
from dataclasses import dataclass


@dataclass(frozen=True)
class Explanation:
    """One code's explanation.

    Attributes:
        meaning: what the diagnostic says is wrong, and why it is an error (or a warning).
        example: a program (or, see ``example_kind``, a command or Python call) that makes it.
        fix: how to fix it, in words.
        fixed: the example corrected ("" when the fix is not a program).
        example_kind: ``program`` (checked by the tests), ``command``, ``python`` or ``none``.
    """

    meaning: str
    example: str
    fix: str
    fixed: str = ""
    example_kind: str = "program"




def _schema(classes: str = "classes hold", policy: str = "0 -> hold", absorbing: str = "1",
            context: str | None = None) -> str:
    """A one-class schema that checks clean with the defaults; each argument can break it."""
    extra = f"    context {context}\n" if context else ""
    return (f"use dexter\nclass hold = pi_gf|A*\nschema S {{\n    {classes}\n    policy {policy}\n"
            f"    absorbing {absorbing}\n{extra}    hold <- pi_gf|(r1, r23)\n}}\n")


_HELD = "use dexter\nobjective held = phi_f^sigma_f(left, right)(sigma_c(left, right))\n"
_TWO = ("use dexter\nclass reach = phi_p|tau_p(A*)^sigma_p(A*)(_)\nclass hold = pi_gf|A*\nschema S {\n"
        "    classes reach, hold\n    policy 00 -> reach, 01 -> hold\n    absorbing 11\n"
        "    reach <- phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1, 0.2])\n    hold <- pi_gf|(r1, r23)\n}\n")
_RANGE = ("use dexter\nclass reach = phi_p|tau_p(A*)^sigma_p(A*)(_)\nschema S {{\n    classes reach\n"
          "    policy 0 -> reach\n    absorbing 1\n"
          "    reach <- phi_p|tau_p(r1)^sigma_p(r1)([x, 0, 0.9]) with x in {}\n}}\n")

EXPLANATIONS: dict[str, Explanation] = {
    "syntax": Explanation(
        "The text does not follow the grammar of cbl (section 3.4.1, eq. 3.33-3.35, with declarations and "
        "run steps). The message names what was found and, in the language's words, what could come there; "
        "common mistakes (a resource list without parentheses, '<|' twice, run-step clauses out of order) get "
        "a message of their own. Every statement is parsed on its own, so one syntax error hides nothing else.",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1, 0.2]) < pi_gf|(left, right)\n",
        "Write the operator the notation has: '<|' (or '◁') is 'subject to'.",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1, 0.2]) <| pi_gf|(left, right)\n"),
    "unbalanced": Explanation(
        "An opening bracket '(', '[' or '{' is never closed, or a closing one has no opening bracket. The "
        "error points at the bracket that is left open, with a note where the statement ends.",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1, 0.2]\n",
        "Close the bracket where its contents end.",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1, 0.2])\n"),
    "stray-char": Explanation(
        "A character that is no part of the language: cbl uses letters, digits, '_', brackets, ',', '|', '^', "
        "'<|', '+-', the arithmetic operators, '&' and '='. Look-alike Unicode characters have their own code, "
        "look-alike.",
        "use dexter\nconst x = 3 $ 4\n",
        "Remove the character, or write the operator you meant.",
        "use dexter\nconst x = 3 * 4\n"),
    "unknown-name": Explanation(
        "A name that is not declared in scope: a resource, a transform, a potential, a definition, a constant, "
        "an objective or a vocabulary. Names come from the vocabularies 'use' brings in (the prelude always) and "
        "from the file's own declarations. The help offers the closest declared name of the same category.",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r9)([0.5, 0.1, 0.2])\n",
        "Use a declared name (cbl vocab lists the vocabulary), or declare it.",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1, 0.2])\n"),
    "wrong-category": Explanation(
        "A declared name in a position that needs another category: the prefix of a primitive's parts decides "
        "(phi_ potentials, sigma_ sensor transforms, tau_ effector transforms, pi_ definitions), and a controller "
        "is written potential|effector^sensor.",
        "use dexter\nrun phi_p|sigma_p(r1)^tau_p(r1)([0.5, 0.1, 0.2])\n",
        "Put each transform in its place: the effector after '|', the sensor after '^'.",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1, 0.2])\n"),
    "duplicate": Explanation(
        "A name declared twice in one scope: a constant, definition, objective, class, schema or resource. "
        "The note points at the first declaration, which is the one in force.",
        "use dexter\nconst k = 1\nconst k = 2\n",
        "Rename one of them, or delete the second.",
        "use dexter\nconst k = 1\nconst k2 = 2\n"),
    "missing-sensor": Explanation(
        "A controller phi|tau without a sensor transform: the potential needs the sensed state sigma(gamma) to "
        "compute its error and gradient (eq. 3.2), so a primitive controller is phi|tau^sigma.",
        "use dexter\nrun phi_p|tau_p(r1)([0.5, 0.1, 0.2])\n",
        "Add the sensor after '^': the one whose range is the potential's domain.",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1, 0.2])\n"),
    "sensor-mismatch": Explanation(
        "The sensor transform's range is not the potential's domain (eq. 3.2): phi_p measures a Position, so "
        "its sensor must yield one; sigma_f yields a Force.",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_f(r1)([0.5, 0.1, 0.2])\n",
        "Use a sensor whose output space is the potential's domain (cbl vocab phi_p shows it).",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1, 0.2])\n"),
    "effector-mismatch": Explanation(
        "The effector transform's row space is not the potential's domain (eq. 3.4): the gradient of the "
        "potential is mapped to joint commands through the effector's Jacobian, so the effector must act on "
        "the space the potential measures.",
        "use dexter\nrun phi_p|tau_f(r1)^sigma_p(r1)([0.5, 0.1, 0.2])\n",
        "Use an effector over the potential's domain: tau_p for a position potential.",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1, 0.2])\n"),
    "reference-mismatch": Explanation(
        "The reference given to a controller is not a value of the potential's domain (eq. 3.5): a Position "
        "reference of phi_p over one contact is three numbers [m]; a controller used as a reference must "
        "output that space (eq. 3.27, 3.29).",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1])\n",
        "Give a reference of the domain's size and kind.",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1, 0.2])\n"),
    "output-mismatch": Explanation(
        "The terms of a subject-to composition (section 3.3) output different spaces. The subordinate is "
        "projected into the superior's null space (eq. 3.30), which needs both to command the same joints.",
        "use dexter\nrun pi_g|(r1, r23) <| phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.0, 0.1])\n",
        "Compose controllers that act on the same resources, or run them in separate steps.",
        "use dexter\nrun pi_gf|(r1, r23) <| pi_sgx|(r1, r23)\n"),
    "resource-kind": Explanation(
        "A resource of a kind the transform does not take (section 4.4.2): each parameter of a sensor or "
        "effector declares its kinds (contact, gravity, camera, head, joints), and an effector cannot actuate "
        "a sensed-only resource such as gravity.",
        "use dexter\nrun phi_fr|tau_fr(r1, grav)^sigma_fr(r1, grav)\n",
        "Pass resources of the declared kinds (cbl vocab tau_fr lists them).",
        "use dexter\nrun phi_fr|tau_fr(r1, r23)^sigma_fr(r1, grav)\n"),
    "virtual-contact": Explanation(
        "A virtual contact {a, b} (thesis 4.5.1) whose members are not all of one kind: it stands for the "
        "members together (their mean position, their summed force), which only means something for contacts.",
        "use dexter\nrun phi_fr|tau_fr(r1, {r2, cam_l})^sigma_fr(r1, r23)\n",
        "Group contacts only.",
        "use dexter\nrun phi_fr|tau_fr(r1, {r2, r3})^sigma_fr(r1, r23)\n"),
    "arity": Explanation(
        "A definition called with another number of resource lists or references than it declares: "
        "'def pi_sgx|T' takes one resource list after '|'.",
        "use dexter\nrun pi_sgx\n",
        "Give the lists and references the definition declares (the note shows its declaration).",
        "use dexter\nrun pi_sgx|(r1, r23)\n"),
    "recursive": Explanation(
        "A definition that refers to itself, directly or through others. Definitions are macros expanded "
        "before typing, so a cycle would never end.",
        "use dexter\ndef pi_loop|T = pi_loop|T <| pi_gf|T\nrun pi_loop|(r1, r23)\n",
        "Write the body with other definitions or primitives only.",
        "use dexter\ndef pi_hold|T = pi_gf|T <| pi_sgx|T\nrun pi_hold|(r1, r23)\n"),
    "non-finite": Explanation(
        "A number that is not finite (1e999 is infinity in floating point). It would make every potential "
        "and gradient that uses it infinite or NaN, so it is an error wherever it is written, even unused.",
        "use dexter\nconst big = 1e999\n",
        "Write a finite number.",
        "use dexter\nconst big = 1e9\n"),
    "type": Explanation(
        "An operation on values whose types do not agree: adding a Position to a Force, or point arithmetic "
        "outside the affine rules (p - q is a Displacement, 0.5 * (p + q) is a Position, p + q alone is not).",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)(sigma_p(r1) + sigma_f(r1))\n",
        "Combine values of one space, following the affine rules for points.",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)(0.5 * (sigma_p(r1) + sigma_p(r2)))\n"),
    "not-controller": Explanation(
        "An expression used where a controller is expected (after 'run', in a subject-to list) that is not "
        "one: a number, a vector, a sensor value, or an objective, which has no effector.",
        "use dexter\nrun [0.5, 0.1, 0.2]\n",
        "Run a controller: potential|effector^sensor(reference), or a definition's call.",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1, 0.2])\n"),
    "not-objective": Explanation(
        "An expression used as an objective (after 'until' or 'while', or in 'objective') that is not one: "
        "an objective is a potential with its sensor, phi^sigma(reference), or a conjunction of them "
        "(section 3.4.2); its convergence is a state bit.",
        "use dexter\nobjective q = [1, 2, 3]\n",
        "Write a potential with its sensor and reference.",
        "use dexter\nobjective q = phi_p^sigma_p(r1)([0.5, 0.1, 0.2])\n"),
    "not-executable": Explanation(
        "A controller run on its own whose output is not an actuator space. Such a controller outputs a "
        "reference for another (eq. 3.29): pi_gx outputs contact positions, not joint commands.",
        "use dexter\nrun pi_gx|(r1, r23)\n",
        "Use it as the reference of a controller that outputs joint commands, e.g. phi_p|tau_p(...)^sigma_p(...)(pi_gx|(...)).",
        "use dexter\nrun pi_sgx|(r1, r23)\n"),
    "step": Explanation(
        "A run step whose clauses do not fit together: 'for SECONDS' runs for a fixed time, so it cannot also "
        "end 'until' an objective; 'timeout' bounds an 'until'.",
        _HELD + "run pi_gf|(left, right) until held for 2\n",
        "Use 'until OBJECTIVE timeout SECONDS', or 'for SECONDS' alone.",
        _HELD + "run pi_gf|(left, right) until held timeout 2\n"),
    "pattern": Explanation(
        "A class pattern (eq. 6.15) that cannot be read: a pattern is a sequence of controller tokens over the "
        "alphabet Xi, with 'Xi*' for any sequence, 'A*' and declared sets for resource lists and '_' for any "
        "reference.",
        "use dexter\nclass reach =\n",
        "Write a pattern after '=', on the same line.",
        "use dexter\nclass reach = Xi* phi_p|tau_p(A*)^sigma_p(A*)(_)\n"),
    "class-overlap": Explanation(
        "Two classes of one file share a controller (a warning). Eq. 6.15 wants the classes of a schema "
        "disjoint, so that each controller belongs to one; the message gives a controller in both, or says "
        "that one class lies inside the other.",
        "use dexter\nclass anygf = Xi* pi_gf|A* Xi*\nclass hold = pi_gf|(r1, r23)\n",
        "Narrow one pattern so that no well-typed controller matches both.",
        "use dexter\nclass gf_left = pi_gf|(left, right)\nclass hold = pi_gf|(r1, r23)\n"),
    "class-empty": Explanation(
        "A class whose pattern no well-typed controller of the vocabulary matches (a warning): every member "
        "would be a type error, so the class can never be used.",
        "use dexter\nclass nothing = phi_p|tau_f(r1)^sigma_p(r1)(_)\n",
        "Fix the pattern so that it matches well-typed controllers.",
        "use dexter\nclass reach1 = phi_p|tau_p(r1)^sigma_p(r1)(_)\n"),
    "vocabulary": Explanation(
        "An inconsistent vocabulary declaration (kind, space, resource, potential, sensor or effector): a "
        "resource of an undeclared kind, a space tangent to an undeclared space, a potential over an unknown "
        "space. Vocabularies are .cbl files too (cbl/vocab/), checked like programs.",
        "use dexter\nresource widget w1\n",
        "Declare what the declaration refers to first, or use a declared kind or space.",
        "use dexter\nkind widget\nresource widget w1\n"),
    "scene": Explanation(
        "The scene file a program names ('scene \"FILE\"', relative to the program's folder) is missing or "
        "is not a valid scene: cbl check judges it as cbl run would (cbl/runtime/preflight.py), at the scene "
        "line, or in the file itself for cbl run --scene FILE.",
        "use dexter\nscene \"no_such_scene.json\"\nrun pi_gf|(left, right)\n",
        "Name an existing scene file (cbl scene check FILE validates one), or drop the line for an empty table.",
        "use dexter\nrun pi_gf|(left, right)\n"),
    "no-implementation": Explanation(
        "A declared resource that the robot named by 'use' does not have, or has with another kind or number "
        "of joints (cbl/runtime/preflight.py): the program would check but could not run.",
        "use dexter\nresource contact r7\nrun phi_p|tau_p(r7)^sigma_p(r7)([0.5, -0.3, 0.9])\n",
        "Use one of the robot's resources (cbl robot info lists them).",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.5, -0.3, 0.9])\n"),
    "repeated-resource": Explanation(
        "A transform that lists one resource twice (a warning): the second copy adds nothing but a repeated "
        "row to the Jacobian.",
        "use dexter\nrun pi_gf|(r1, r1)\n",
        "List each resource once.",
        "use dexter\nrun pi_gf|(r1, r23)\n"),
    "resource-mismatch": Explanation(
        "An effector that moves a resource its sensor does not sense (a warning): the controller senses one "
        "contact and moves another, so its error may never fall. Sensing more than is moved is fine: "
        "gravity, or a contact held still while another slides against it (pi_sgx|(left)^(left, right)).",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r2)([0.5, 0.1, 0.2])\n",
        "Sense and move the same resources.",
        "use dexter\nrun phi_p|tau_p(r2)^sigma_p(r2)([0.5, 0.1, 0.2])\n"),
    "look-alike": Explanation(
        "A Unicode character that looks like one of the language's but is not: the minus sign U+2212, "
        "fullwidth brackets, smart quotes (what word processors and PDF copies insert).",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.5, \u22120.1, 0.2])\n",
        "Type the ASCII character the help names.",
        "use dexter\nrun phi_p|tau_p(r1)^sigma_p(r1)([0.5, -0.1, 0.2])\n"),
    "unused-param": Explanation(
        "A definition parameter that the body never uses (a warning): every call must still pass it.",
        "use dexter\ndef pi_unused|T(x) = phi_p|tau_p(T)^sigma_p(T)([0.5, 0.0, 0.1])\n",
        "Use the parameter in the body, or drop it.",
        "use dexter\ndef pi_used|T(x) = phi_p|tau_p(T)^sigma_p(T)(x)\n"),
    "bind": Explanation(
        "A value bound from Python (cbl.compiler.bind.bind, how experiments and learners set a program's "
        "parameters) to a constant the program does not declare, or of another shape than the declared one.",
        "bind(check_source(\"use dexter\\nconst x = [0.5, -0.2, 0.1]\\n\"), {\"y\": 1.0})",
        "Bind only declared constants, with values of their declared shape.",
        example_kind="python"),
    "encoding": Explanation(
        "A file that is not UTF-8 text. The error points at the first byte that is not UTF-8 (a Latin-1 'é' "
        "is the byte 0xe9). A leading byte-order mark is accepted.",
        "printf 'use dexter\\n# caf\\xe9\\n' > latin1.cbl && cbl check latin1.cbl",
        "Save the file as UTF-8.", example_kind="command"),
    "io": Explanation(
        "A file that cannot be read: missing, a folder, without permission, larger than the limit, or not a "
        "regular file (a device such as /dev/zero, a pipe). The other files are still checked; the exit "
        "status is 2.",
        "cbl check missing.cbl", "Name an existing regular file.", example_kind="command"),
    "used-file": Explanation(
        "A file named by 'use \"file.cbl\"' that cannot lend its declarations: it has errors of its own (they are "
        "shown with the using file's), it uses, directly or through others, the file that uses it, or it holds a "
        "statement that belongs to one program (a run step, a scene, a schema). A used file holds declarations "
        "only and is checked on its own, so it means the same in every program that uses it. Using one file "
        "twice is a warning: the second line adds nothing.",
        'use dexter\nuse "example.cbl"\n',
        "Fix the used file's errors, break the cycle, or move the program's own statements into the program.",
        "use dexter\n"),
    "usage": Explanation(
        "A command line that cbl cannot act on: no files and no --expr, an unknown --explain code. With "
        "--format json it is reported as a diagnostic like the others; the exit status is 2.",
        "cbl check --format json", "See cbl check --help.", example_kind="command"),
    "too-deep": Explanation(
        "An expression nested deeper than the front end's limit (cbl.compiler.depth.LIMIT levels): each "
        "bracket, unary minus, nested controller and term of one sum counts as a level. Real programs nest "
        "under 20; the limit keeps every pass within Python's stack.",
        "use dexter\nconst k = " + "(" * 101 + "1" + ")" * 101 + "\n",
        "Name the inner parts: a 'const' for numbers, a 'def' for controllers.",
        "use dexter\nconst k = 1\n"),
    "schema-structure": Explanation(
        "A schema (section 6.6, eq. 6.15-6.23) whose entries do not fit together: 'classes' missing or listing "
        "a class twice, 'absorbing', 'start' or 'graded' missing, repeated or naming what is not there.",
        _schema("classes hold, hold"),
        "List each class once in 'classes', and name only declared classes.",
        _schema()),
    "schema-overlap": Explanation(
        "Two classes of one schema share a controller: eq. 6.15 partitions controllers into the schema's "
        "classes, so an instantiation must belong to exactly one.",
        "use dexter\nclass hold = pi_gf|A*\nclass anygf = Xi* pi_gf|A* Xi*\nschema S {\n    classes hold, anygf\n"
        "    policy 00 -> hold, 01 -> anygf\n    absorbing 11\n    hold <- pi_gf|(r1, r23)\n"
        "    anygf <- pi_gf|(r1, r2, r3)\n}\n",
        "Narrow the patterns until the classes are disjoint.",
        _TWO),
    "schema-instance": Explanation(
        "An instantiation listed under a class it does not belong to (eq. 6.17: g^{-1}(c) lists members of "
        "c), or two instantiations with one key.",
        _TWO.replace("    reach <- phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1, 0.2])", "    reach <- pi_gf|(r1, r2, r3)"),
        "List the instantiation under its own class.",
        _TWO),
    "schema-state": Explanation(
        "An abstract state that is not a bit string of the schema's width (eq. 6.21): a schema with n classes "
        "has states of n bits, bit i for the i-th class of 'classes'.",
        _schema(absorbing="11"),
        "Write states with one bit per class.",
        _schema()),
    "schema-policy": Explanation(
        "The abstract policy (eq. 7.22) names an unknown class, misses a reachable state or has an entry for "
        "a state that cannot be reached.",
        _schema(policy="0 -> grip"),
        "Map every reachable state to one of the schema's classes.",
        _schema()),
    "schema-range": Explanation(
        "A parameter range of an instantiation that is not finite and non-empty ([low, high] with low <= "
        "high), or a parameter declared twice or never used by the instantiation.",
        _RANGE.format("[0.6, 0.4]"),
        "Write the range low to high, and use each parameter.",
        _RANGE.format("[0.4, 0.6]")),
    "schema-context": Explanation(
        "A context entry (section 7.2.3, the features a learner sees) that is not a sensor transform of "
        "declared resources.",
        _schema(context="bad = phi_p|tau_p(r1)^sigma_p(r1)"),
        "Give a sensor transform, e.g. sigma_cent3(cam_l, cam_r).",
        _schema(context="centroid = sigma_cent3(cam_l, cam_r)")),
    "internal": Explanation(
        "A bug in cbl: the checker failed on this input. cbl check never raises on bad input; it reports "
        "this instead, and the fuzzer (benchmarks/fuzz.py) counts it as a finding.",
        "", "Report it with the input that caused it (CBL_DEBUG=1 prints the traceback).", example_kind="none"),
}


# Paragraphs are wrapped at this many columns; examples are shown as written.
WIDTH = 96


def render(code: str, summary: str) -> str:
    """The text ``cbl check --explain CODE`` prints."""
    e = EXPLANATIONS[code]
    out = [f"{code}: {summary}", "", textwrap.fill(e.meaning, WIDTH)]
    if e.example:
        label = {"program": "For example, this program", "command": "For example, this command",
                 "python": "For example, this call"}[e.example_kind]
        out += ["", f"{label}:", "", *("    " + line for line in e.example.rstrip("\n").split("\n"))]
    out += ["", textwrap.fill(f"How to fix it: {e.fix}", WIDTH)]
    if e.fixed:
        out += ["", *("    " + line for line in e.fixed.rstrip("\n").split("\n"))]
    return "\n".join(out)
