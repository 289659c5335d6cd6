"""The sweep, in the client: the lock on its folder, the points already done, the rest on Dask,
the results table, ``sweep.json`` and the MLflow record (files in :mod:`drivefeel.experiments.sweep`)."""

from __future__ import annotations

import contextlib
import dataclasses
import json
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

import pandas as pd
from filelock import FileLock, Timeout
from tqdm import tqdm

from drivefeel.experiments.settings import LoopSettings
from drivefeel.experiments.sweep.grid import FORMAT, SweepPoint, expand
from drivefeel.experiments.sweep.point import failed_record, now, run_point
from drivefeel.experiments.sweep.spec import SweepError, SweepSpec, spec_document
from drivefeel.experiments.sweep.table import results_table
from drivefeel.experiments.sweep.tracking import EXPERIMENT, log_sweep
from foundation.catalog import SweepFolder
from foundation.cluster import ClusterError, dask_client
from foundation.files import (
    json_ready,
    remove_stale_temporaries,
    write_json,
    write_parquet,
)
from foundation.tracking import redacted

_LOCK = ".sweep.lock"


@dataclass
class SweepResult:
    """What :func:`run_sweep` did.

    Attributes
    ----------
    table : pandas.DataFrame
        Every point's record in grid order (``results.parquet``).
    folder : Path
        ``<out>/<name>/``.
    paths : dict
        ``results``, ``sweep`` (``sweep.json``) and ``points`` (the folder of the records).
    ran : int
        Points run by this call (failed ones included).
    skipped : int
        Points already done (``ok``) before this call.
    parent_run_id : str or None
        The MLflow parent run (None without a tracking URI).
    """

    table: pd.DataFrame
    folder: Path
    paths: dict[str, Path]
    ran: int
    skipped: int
    parent_run_id: str | None

    @property
    def failed(self) -> pd.DataFrame:
        """The failed points' rows."""
        return self.table[self.table["status"] == "failed"]


def _read_record(path: Path) -> dict | None:
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


@contextlib.contextmanager
def _sweep_lock(out_dir: Path, name: str) -> Iterator[None]:
    """Hold ``<out>/.<name>.sweep.lock``; refused at once (no waiting) while another sweep holds it."""
    lock = FileLock(out_dir / f".{name}{_LOCK}")
    try:
        lock.acquire(timeout=0)
    except Timeout:
        raise SweepError(out_dir / name, "", "one_sweep_at_a_time", "another sweep is writing this folder") from None
    try:
        yield
    finally:
        lock.release()


@contextlib.contextmanager
def _cluster(client, workers: int, on_wait: Callable[[str], None] | None):
    """The Dask client a sweep runs on: the caller's (left open), one connected to a scheduler's
    address, or a local cluster of ``workers`` processes (:func:`foundation.cluster.dask_client`)."""
    if client is not None and not isinstance(client, str):
        yield client
        return
    try:
        with dask_client(client, workers) as dask:
            if client is not None and not dask.scheduler_info()["workers"] and on_wait:
                on_wait(f"the scheduler at {client} has no workers yet; the points wait for one")
            yield dask
    except ClusterError as error:
        raise SweepError(client, "", "scheduler_reachable", error.reason) from None


def run_sweep(
    spec: SweepSpec,
    out_dir: Path | str,
    client=None,
    workers: int = 1,
    tracking_uri: str | None = None,
    progress: bool = False,
    on_point: Callable[[dict], None] | None = None,
    on_wait: Callable[[str], None] | None = None,
    loop: LoopSettings = LoopSettings(),
) -> SweepResult:
    """Run the sweep's points not yet done on Dask and collect every point's record.

    Parameters
    ----------
    spec : SweepSpec
    out_dir : path
        The sweep writes ``out_dir/<name>/`` (see :mod:`drivefeel.experiments.sweep`).
    client : distributed.Client, str or None
        A client to submit to (left open), a scheduler's address (``tcp://HOST:8786``), or
        ``None`` for a local cluster of ``workers`` processes, one thread each. No cluster is
        started when every point is done.
    workers : int
        The local cluster's processes.
    tracking_uri : str or None
        MLflow store for the parent run and its children; ``None`` logs nothing.
    progress : bool
        Show a progress bar of the points done (tqdm, on stderr).
    on_point : callable, optional
        Called with each record as soon as it is written.
    on_wait : callable, optional
        Told (a message) when the scheduler has no workers yet.
    loop : LoopSettings
        The closed loop's settings the points start from; the sweep file sets its plant model
        and compile flag (:func:`drivefeel.experiments.sweep.spec.loop_settings`). Part of every
        point's key.

    Raises
    ------
    SweepError
        A missing input, another sweep writing the folder, an unreachable scheduler, or MLflow
        failing at the end (the results are written by then; a re-run logs them).
    """
    out_dir = Path(out_dir)
    files = SweepFolder(out_dir / spec.name)
    folder = files.root
    out_dir.mkdir(parents=True, exist_ok=True)
    with _sweep_lock(out_dir, spec.name):
        points = expand(spec, folder, tracking_uri, loop)
        files.points.mkdir(parents=True, exist_ok=True)
        remove_stale_temporaries(folder)  # left by a writer that was killed
        records: dict[str, dict] = {}
        for point in points:
            found = _read_record(files.point(point.key))
            if found is not None and found.get("key") == point.key and found.get("status") == "ok":
                records[point.key] = found
        skipped = len(records)
        todo = [p for p in points if p.key not in records]
        if todo:
            with _cluster(client, workers, on_wait) as dask, tqdm(total=len(points), initial=skipped, unit="point", desc=f"sweep {spec.name}", disable=not progress, leave=False) as bar:
                _submit_and_collect(dask, todo, files, records, bar, on_point)
        table = results_table([{**records[p.key], "index": p.index} for p in points])
        paths = {"results": files.results, "sweep": files.document, "points": files.points}
        write_parquet(paths["results"], table)
        document = _sweep_document(spec, folder, points, table, len(todo), skipped)
        write_json(paths["sweep"], document)
        parent = None
        if tracking_uri:
            try:
                parent = log_sweep(spec, table, paths, tracking_uri, document)
            except Exception as error:  # MLflow's errors are many; the results are safe on disk
                raise SweepError(redacted(tracking_uri), "", "mlflow", f"{type(error).__name__}: {error}; the results are in {paths['results']}, a re-run logs them") from None
            document["mlflow"][redacted(tracking_uri)] = {"experiment": EXPERIMENT, "parent_run_id": parent}
            write_json(paths["sweep"], document)
        return SweepResult(table, folder, paths, len(todo), skipped, parent)


def _submit_and_collect(client, todo: list[SweepPoint], files: SweepFolder, records: dict, bar, on_point) -> None:
    """Submit every point, and write each record as its future completes (a lost worker's point
    is recorded as failed once Dask gives up on it)."""
    # heavy (Dask), and only needed when there is something to run
    from distributed import as_completed

    futures = {client.submit(run_point, point, key=f"drivefeel-sweep-{point.key}", pure=False): point for point in todo}
    try:
        for future in as_completed(futures, loop=client.loop):  # the client need not be the default one
            point = futures[future]
            try:
                record = future.result()
            except Exception as error:  # KilledWorker, a worker that cannot import drivefeel, ...
                record = {k: json_ready(v) for k, v in failed_record(point, error).items()}
            write_json(files.point(point.key), record)
            records[point.key] = record
            future.release()
            bar.update()
            if on_point is not None:
                on_point(record)
    finally:
        for future in futures:
            future.release()


def _sweep_document(spec: SweepSpec, folder: Path, points: list[SweepPoint], table: pd.DataFrame, ran: int, skipped: int) -> dict:
    """``sweep.json``: the spec, the closed loop's effective settings, the counts, and the MLflow
    parents recorded so far."""
    previous = _read_record(SweepFolder(folder).document) or {}
    counts = table["status"].value_counts()
    return {
        "spec": spec_document(spec),
        "format": FORMAT,
        "settings_sha256": points[0].settings_sha256 if points else None,
        "loop": json_ready(dataclasses.asdict(points[0].loop)) if points else None,
        "points": len(points),
        "ok": int(counts.get("ok", 0)),
        "failed": int(counts.get("failed", 0)),
        "last_run": {"ran": ran, "skipped": skipped, "finished_at": now()},
        "mlflow": previous.get("mlflow", {}),
    }
