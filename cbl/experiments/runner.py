"""The parallel trial runner: a sweep of seeded work items, run by a backend, kept on disk.

:func:`run_sweep` maps :class:`~cbl.experiments.work.WorkItem` s to results through a
:class:`~cbl.experiments.work.Trials`, on the backend :func:`backend_for` picks from
``--workers N`` and ``--ray ADDRESS``. Every item carries its own seed, so the results are the
same, apart from the timing fields, for any worker count and either backend; they come back in
the items' order, each exactly as it reads back from its record.

With an output folder, ``DIR/trials/sweep.json`` records the sweep (its kind, parameters and
items) and each finished item is written to ``DIR/trials/ID.json`` as it finishes (a temporary
file, fsynced, renamed, the folder fsynced): a killed sweep keeps every finished item. With
``resume=True`` the finished items are read back and only the rest run, and the final results
equal those of a run that was never interrupted; a resume against a folder made with other
parameters is refused.

Example:
    >>> from dataclasses import dataclass
    >>> @dataclass(frozen=True)
    ... class Squares(Trials):
    ...     kind = "squares"
    ...     result_type = int
    ...     def run(self, item, state):
    ...         return item.params ** 2 + item.seed
    >>> run_sweep(Squares(), [WorkItem(f"{k}", seed=1, params=k) for k in range(4)])
    [1, 2, 5, 10]
"""

from __future__ import annotations

import json
import re
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from pydantic import TypeAdapter
from pydantic_core import to_jsonable_python

from cbl.errors import UsageError
from cbl.fileio import write_atomic
from cbl.experiments.backend import Backend, InProcess, ProcessPool, default_workers
from cbl.experiments.progress import Progress, Silent
from cbl.experiments.work import Trials, WorkItem

SCHEMA_VERSION = 1
MANIFEST = "sweep.json"
_ID = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.-]*")


class ResumeMismatch(UsageError):
    """``resume`` against a folder whose sweep has other parameters or items."""


class SweepInProgress(UsageError):
    """A new sweep would overwrite the finished items of an unfinished one."""


def backend_for(workers: int | None = None, ray: str | None = None) -> Backend:
    """The backend of ``--workers N`` / ``--ray ADDRESS``: Ray if an address is given, else a
    local pool of ``workers`` processes (default: this machine's cores), in this process for 1.

    Raises:
        UsageError: both given, ``workers`` under 1, or Ray asked for but not installed.
    """
    if ray is not None:
        if workers is not None:
            raise UsageError("--workers and --ray exclude each other: Ray runs one item per CPU of its cluster")
        try:
            from cbl.experiments.ray_backend import RayCluster  # optional extra: only here
        except ImportError:
            raise UsageError("--ray needs Ray: pip install 'cbl[ray]'") from None
        return RayCluster(ray)
    workers = default_workers() if workers is None else workers
    if workers < 1:
        raise UsageError(f"--workers must be at least 1, got {workers}")
    return InProcess() if workers == 1 else ProcessPool(workers)


def run_sweep(trials: Trials, items: Sequence[WorkItem], *, backend: Backend | None = None,
              out: Path | str | None = None, parameters: dict | None = None, resume: bool = False,
              progress: Progress | None = None, records: str = "trials") -> list:
    """Run ``items`` through ``trials`` on ``backend`` (default: in this process).

    Args:
        out: folder for the records (``out/RECORDS/``); None keeps nothing on disk.
        parameters: what the sweep was asked for (the command's options), stored in the
            manifest; a resume must match them and the items exactly.
        resume: read the finished items of ``out`` back instead of running them again.
        progress: told of every finished item (default: silent).
        records: the records' subfolder name (``trials``, ``experiments``).

    Returns:
        The results, in the order of ``items``.

    Raises:
        ResumeMismatch: ``resume`` and ``out`` holds a sweep of other parameters or items.
        SweepInProgress: not ``resume`` and ``out`` holds an unfinished sweep's items.
        TrialFailed: an item raised (the items finished before it are on disk).
    """
    backend = backend or InProcess()
    progress = progress or Silent()
    ids = [item.id for item in items]
    bad = next((i for i in ids if not isinstance(i, str) or not _ID.fullmatch(i)), None)
    if bad is not None:
        raise ValueError(f"work item id {bad!r}: use letters, digits and _.- (it names a file)")
    if len(set(ids)) != len(ids):
        raise ValueError("work item ids must be unique")
    adapter = TypeAdapter(trials.result_type)
    store = None if out is None else _Store(Path(out) / records, trials.kind, adapter)
    results: dict[str, Any] = {}
    if store is not None:
        manifest = _manifest(trials.kind, parameters or {}, items)
        results = store.open(manifest, resume, progress)
    pending = [item for item in items if item.id not in results]
    where = backend.describe() if pending else "nothing left to run"
    progress.start(len(items), len(results), f"{trials.kind}: {len(items)} items, {len(results)} "
                   f"already finished, {len(pending)} to run ({where})" if results
                   else f"{trials.kind}: {len(items)} items ({where})")
    try:
        for item, result in backend.map(trials, pending):
            # what comes back is what a resume would read: the record's JSON, decoded
            data = _encode(adapter, result)
            if store is not None:
                store.write(item, data)
            results[item.id] = adapter.validate_python(json.loads(data))
            progress.advance(trials.describe(item, results[item.id]))
    finally:
        progress.close()
    return [results[i] for i in ids]


def without_timing(trials: Trials, result) -> dict:
    """``result`` as JSON-ready data without its timing fields: what must match between runs.

    Example:
        >>> from dataclasses import dataclass
        >>> @dataclass(frozen=True)
        ... class Ok(Trials):
        ...     kind = "ok"
        ...     result_type = dict
        ...     def run(self, item, state):
        ...         return {}
        >>> without_timing(Ok(), {"x": 1.5, "wall_s": 2.0})
        {'x': 1.5}
    """
    data = json.loads(_encode(TypeAdapter(trials.result_type), result))
    return {k: v for k, v in data.items() if k not in trials.timing_fields}


def _encode(adapter: TypeAdapter, value) -> str:
    # Python's JSON keeps NaN and infinities (NaN, Infinity), which pydantic's would turn into
    # null and then fail to read back as floats.
    return json.dumps(adapter.dump_python(value, mode="json"), allow_nan=True)


def _canonical(value) -> str:
    return json.dumps(to_jsonable_python(value), sort_keys=True, allow_nan=True)


def _manifest(kind: str, parameters: dict, items: Sequence[WorkItem]) -> dict:
    return {"schema_version": SCHEMA_VERSION, "kind": kind,
            "parameters": json.loads(_canonical(parameters)),
            "items": [{"id": i.id, "seed": i.seed, "params": json.loads(_canonical(i.params))} for i in items]}


def _differences(old: dict, new: dict) -> str:
    """The parameters of two manifests that differ, as text."""
    if old.get("kind") != new["kind"]:
        return f"it holds a {old.get('kind')!r} sweep, this is {new['kind']!r}"
    a, b = old.get("parameters", {}), new["parameters"]
    diffs = [f"{k} {json.dumps(a.get(k))} there, {json.dumps(b.get(k))} here"
             for k in sorted(set(a) | set(b)) if _canonical(a.get(k)) != _canonical(b.get(k))]
    if diffs:
        return "; ".join(diffs)
    old_items = {i["id"]: i for i in old.get("items", [])}
    for item in new["items"]:
        if _canonical(old_items.get(item["id"])) != _canonical(item):
            return f"its item {item['id']} differs from this run's (the code that draws the items changed)"
    return f"it has {len(old_items)} items, this run {len(new['items'])}"


class _Store:
    """The records folder of one sweep."""

    def __init__(self, folder: Path, kind: str, adapter: TypeAdapter):
        self.folder, self.kind, self.adapter = folder, kind, adapter

    def path(self, item_id: str) -> Path:
        return self.folder / f"{item_id}.json"

    def open(self, manifest: dict, resume: bool, progress: Progress) -> dict[str, Any]:
        """Prepare the folder for ``manifest``; return the finished results to keep."""
        self.folder.mkdir(parents=True, exist_ok=True)
        for tmp in self.folder.glob(".*.tmp"):  # a write that a kill interrupted
            tmp.unlink()
        old = self._read_manifest()
        if old is not None and _canonical(old) != _canonical(manifest):
            if resume:
                raise ResumeMismatch(f"{self.folder.parent}: cannot resume: a different sweep made it "
                                     f"({_differences(old, manifest)}). Resume with the parameters it was "
                                     "made with, or start this sweep in another folder.")
        if old is not None:
            ids = [i["id"] for i in old.get("items", [])]
            finished = [i for i in ids if self.path(i).exists()]
            if not resume:
                if finished and len(finished) < len(ids):
                    raise SweepInProgress(
                        f"{self.folder.parent}: holds {len(finished)} of {len(ids)} finished items of an "
                        f"unfinished sweep: resume it (--resume), or remove {self.folder} to start over")
                for i in finished:  # a finished sweep is replaced, as its results files are
                    self.path(i).unlink()
        elif resume and any(self.folder.glob("*.json")):
            raise ResumeMismatch(f"{self.folder}: has records but no {MANIFEST}: not a sweep this can resume")
        write_atomic(self.folder / MANIFEST, json.dumps(manifest, indent=1, allow_nan=True) + "\n")
        if not resume:
            return {}
        kept = {}
        for item in manifest["items"]:
            path = self.path(item["id"])
            if not path.exists():
                continue
            try:
                kept[item["id"]] = self._read(path, item)
            except (ValueError, KeyError, TypeError) as exc:
                progress.note(f"{path}: damaged record ({_short(exc)}); running {item['id']} again")
        if kept:
            progress.note(f"resuming {self.folder.parent}: {len(kept)} of {len(manifest['items'])} items finished")
        return kept

    def _read_manifest(self) -> dict | None:
        path = self.folder / MANIFEST
        if not path.exists():
            return None
        try:
            return json.loads(path.read_text(encoding="utf-8"))
        except ValueError as exc:
            raise UsageError(f"{path}: damaged sweep manifest ({_short(exc)}); remove {self.folder} to start over") from None

    def _read(self, path: Path, item: dict):
        record = json.loads(path.read_text(encoding="utf-8"))
        if record.get("kind") != self.kind or record.get("id") != item["id"] or record.get("seed") != item["seed"]:
            raise ValueError(f"it is the record of {record.get('kind')} {record.get('id')} seed {record.get('seed')}")
        return self.adapter.validate_python(record["result"])

    def write(self, item: WorkItem, result_json: str) -> None:
        record = (f'{{"schema_version": {SCHEMA_VERSION}, "kind": {json.dumps(self.kind)}, '
                  f'"id": {json.dumps(item.id)}, "seed": {item.seed}, "result": {result_json}}}\n')
        write_atomic(self.path(item.id), record)


def _short(exc: Exception) -> str:
    text = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
    return text[:160]


