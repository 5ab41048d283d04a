"""``cbl vocab``: every potential, sensor and effector of the vocabulary with its type, the thesis
equation it implements, and the class and file that implement it; ``--defs`` adds the defined
controllers (``pi_*``, written in the vocabulary's .cbl files).

    cbl vocab                 # the table
    cbl vocab sigma_fr tau_frx  # only these names
    cbl vocab --format json
"""

from __future__ import annotations

import inspect
import json
import sys
from pathlib import Path

from cbl import CHECKOUT
from cbl.compiler.format import fmt
from cbl.compiler.vocabulary import load_scope
from cbl.runtime.registry import check_vocabulary

ROOT = CHECKOUT


def add_arguments(parser) -> None:
    parser.add_argument("names", nargs="*", help="list only these names (default: all)")
    parser.add_argument("--defs", action="store_true", help="also list the defined controllers (pi_*)")
    parser.add_argument("--format", choices=("text", "json"), default="text")


def _params(params) -> str:
    return ", ".join("|".join(p.kinds) + p.quantifier for p in params)


def _space(ref) -> str:
    return ref.name + (" each" if ref.each else "")


def _where(cls: type) -> str:
    path = Path(inspect.getsourcefile(cls)).resolve()
    line = inspect.getsourcelines(cls)[1]
    try:
        path = path.relative_to(ROOT)
    except ValueError:
        pass
    return f"{path}:{line}"


def vocabulary_rows(defs: bool = False) -> list[dict[str, str]]:
    """One row per vocabulary entry (each overload of a transform its own row)."""
    scope = load_scope(("dexter",))
    reg = check_vocabulary(scope)
    rows: list[dict[str, str]] = []
    for name, domains in scope.potentials.items():
        impl = reg.potentials[name]
        rows.append(_row("potential", name, " | ".join(domains), impl))
    for role, declared, find in (("sensor", scope.sensors, reg.sensor), ("effector", scope.effectors, reg.effector)):
        for name, decls in declared.items():
            for d in decls:
                impl = find(name, {k for p in d.params for k in p.kinds})
                sig = (f"({_params(d.params)}) -> {_space(d.range)}" if role == "sensor"
                       else f"({_params(d.params)}) : {_space(d.rows)} -> {_space(d.output)}")
                rows.append(_row(role, name, sig, impl))
    if defs:
        for name, d in scope.defs.items():
            bar = f"|{d.bar}" if d.bar else ""
            hat = f"^{d.hat}" if d.hat else ""
            refs = f"({', '.join(d.params)})" if d.params else ""
            rows.append({"name": name, "role": "defined", "type": f"{name}{bar}{hat}{refs} = {fmt(d.body)}",
                         "equation": "", "class": "", "file": f"{d.span.file}:{d.span.line}"})
    return rows


def _row(role: str, name: str, type_text: str, impl) -> dict[str, str]:
    cls = type(impl)
    return {"name": name, "role": role, "type": type_text, "equation": cls.equation,
            "class": f"{cls.__module__}.{cls.__qualname__}", "file": _where(cls)}


def run(args) -> int:
    rows = vocabulary_rows(args.defs)
    if args.names:
        unknown = sorted(set(args.names) - {r["name"] for r in rows})
        if unknown:
            print(f"cbl vocab: no vocabulary entry named {', '.join(unknown)}", file=sys.stderr)
            return 2
        rows = [r for r in rows if r["name"] in args.names]
    if args.format == "json":
        print(json.dumps(rows, indent=2))
        return 0
    width = {k: max(len(k), *(len(r[k]) for r in rows)) for k in ("name", "role", "equation")}
    for r in rows:
        eq = f"eq. {r['equation']}" if r["equation"] else "-"
        print(f"{r['name']:{width['name']}}  {r['role']:9}  {eq:{width['equation'] + 4}}  {r['type']}")
        print(f"{'':{width['name']}}  {'':9}  {'':{width['equation'] + 4}}  "
              f"{r['class'] or 'defined in'}  {r['file']}")
    return 0
