"""One point of the grid, run on a worker: its scenario, its closed loop and its record."""

from __future__ import annotations

import dataclasses
import datetime
import os
import socket
import time
import traceback
from pathlib import Path

from drivefeel.experiments.sweep.grid import SweepPoint
from drivefeel.experiments.sweep.spec import WEIGHTS
from drivefeel.experiments.sweep.table import COLUMNS, EXTRA_METRICS
from foundation.files import json_ready, sha256
from models import export
from planner.scenario import SCENARIO_DIR
from planner.settings import PlannerConfig
from schemas.units import KMH
from vehicle.params import vehicle


class InputMismatch(RuntimeError):
    """A worker read an input whose content differs from the client's (another file by that path)."""


def now() -> str:
    """The time a record is finished (its ``finished_at``): UTC, ISO 8601, microseconds."""
    return datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="microseconds")


def point_scenario(scenario, point: SweepPoint):
    """The scenario a point runs: the style's weights, then the point's own weights, then its speed.

    A speed keeps the scenario's stretch of road: the run lasts ``duration_s * own / new``
    seconds, so it ends where the scenario's own run ends.
    """
    # heavy: the suite imports the closed loop (CasADi)
    from drivefeel.experiments.suite import styled

    scenario = styled(scenario, PlannerConfig(style=point.style or "default", **{w: getattr(point, w) for w in WEIGHTS}))
    if point.speed_kmh is not None:
        speed = point.speed_kmh * KMH
        scenario = dataclasses.replace(scenario, ego=dataclasses.replace(scenario.ego, speed_mps=speed), duration_s=round(scenario.duration_s * scenario.ego.speed_mps / speed, 9))
    return scenario


def _base_record(point: SweepPoint) -> dict:
    """The record's columns that do not need a run: the point's parameters (as in the grid) and hashes."""
    record = dict.fromkeys(COLUMNS)
    record |= {"index": point.index, "key": point.key, "label": point.label(), "scenario": point.scenario, "speed_kmh": point.speed_kmh, "style": point.style, **{w: getattr(point, w) for w in WEIGHTS}}
    record |= {"model": point.model, "plant": point.plant, "scenario_sha256": point.scenario_sha256, "model_sha256": point.model_sha256, "settings_sha256": point.settings_sha256}
    return record


def failed_record(point: SweepPoint, error: BaseException, started: float | None = None, worker: str | None = None) -> dict:
    """The record of a point that raised ``error`` on ``worker`` (``None``: in the client, for a
    point whose worker was lost or could not run it)."""
    record = _base_record(point)
    text = traceback.format_exception(type(error), error, error.__traceback__)
    record |= {"status": "failed", "error": f"{type(error).__name__}: {' '.join(str(error).split())}", "traceback": "".join(text)}
    record |= {"wall_s": None if started is None else time.perf_counter() - started, "worker": worker, "finished_at": now()}
    return record


def _worker() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def _check_input(source: str, expected: str | None, what: str) -> None:
    path = Path(source) if Path(source).is_absolute() else SCENARIO_DIR / f"{source}.toml"
    try:
        actual = sha256(path.read_bytes())
    except OSError as error:
        raise InputMismatch(f"this worker cannot read the {what} {path}: {error.strerror or error}") from None
    if actual != expected:
        raise InputMismatch(f"this worker's {what} {path} (sha256 {actual[:12]}) is not the client's (sha256 {(expected or '')[:12]}); workers need the same files by the same paths")


def run_point(point: SweepPoint) -> dict:
    """Run one point's closed loop and return its record (:data:`~drivefeel.experiments.sweep.table.COLUMNS`, JSON-ready).

    Never raises for what goes wrong inside the point (a scenario or model that does not load,
    an input that is not the client's, a failing run): that is a record with ``status`` "failed",
    its ``error`` (the exception's type and message, on one line) and its ``traceback``. The record's ``speed_kmh``
    and weights are the values the run used (the scenario's own where the grid left an axis out).
    """
    started = time.perf_counter()
    try:
        # heavy, and inside the try so that a worker that cannot import them fails the point: CasADi
        # (the closed loop, which the suite imports) and matplotlib (the figures)
        from drivefeel.experiments.closedloop import resolve_scenario, run_closed_loop
        from drivefeel.experiments.figures import label_counts
        from drivefeel.experiments.judges import judge_metrics
        from drivefeel.experiments.suite import RUN_METRICS, path_labels

        _check_input(point.scenario_source, point.scenario_sha256, "scenario")
        scenario = point_scenario(resolve_scenario(point.scenario_source), point)
        model = None
        if point.model_file is not None:
            _check_input(point.model_file, point.model_sha256, "model export")
            model = export.load(Path(point.model_file))
        result = run_closed_loop(scenario, vehicle(), model, point.loop)
        summary = result.summary
        record = _base_record(point)
        record |= {"status": "ok", "scenario_name": scenario.name, "speed_kmh": point.speed_kmh if point.speed_kmh is not None else round(scenario.ego.speed_mps / KMH, 9), "duration_s": scenario.duration_s}
        record |= {w: getattr(scenario.weights, w) for w in WEIGHTS}
        record |= {"classifier": model.classifier if model is not None else None, "loop_status": summary["status"], "points": len(result.log)}
        record |= {k: summary[k] for k in (*RUN_METRICS, *EXTRA_METRICS, "planner_solve_median_ms", "planner_solve_p95_ms", "tracker_solve_median_ms")}
        record |= judge_metrics(summary)
        if model is not None:
            record |= label_counts(path_labels(result.log, model))
        record |= {"wall_s": time.perf_counter() - started, "worker": _worker(), "finished_at": now()}
    except Exception as error:  # a failing point is a record, not a failed sweep
        record = failed_record(point, error, started, _worker())
    return {k: json_ready(record[k]) for k in COLUMNS}
