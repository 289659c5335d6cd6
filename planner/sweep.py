"""Evaluation sweeps: a grid of closed loops (scenarios x speeds x styles x weights x models) on Dask.

A sweep is a TOML file::

    name = "styles"                    # [A-Za-z0-9][A-Za-z0-9_-]*; names the output folder
    description = "..."                # optional free text
    plant = "st"                       # optional: "mb" (CommonRoad multi-body, default) or "st"
    compile = false                    # optional: compile each planner to C (planner.codegen)

    [grid]
    scenarios = ["single_obstacle_30kmh", "tracks/my_track.toml", "cr/ZAM.xml"]  # required
    speeds_kmh = [30, 60]              # optional: overrides the ego's speed (see below)
    styles = ["prudent", "brisk"]      # optional: driving styles (planner.presets)
    Q = [1.0]                          # optional weight axes Q, S, L, R; each overrides the
    S = [30, 50, 80]                   #   style's and the scenario's value of that weight
    L = [10.0]
    R = [0, 10]
    models = ["data/processed/confidence-model.json", "models:/drivefeel-confidence@champion", "none"]

An axis left out is not varied: the scenario's own value (its speed, its weights, no style) is
used, and ``models`` defaults to ``["none"]``. A scenario is a bundled name, a scenario TOML or a
CommonRoad XML file (:func:`planner.simulate.resolve_scenario`); paths are relative to the
current directory. A model is an export ``FILE.json``, a registered ``models:/NAME@ALIAS`` (or
``/VERSION``) or ``none``. The sweep file alone says what runs: ``[planner]`` settings of
``drivefeel.toml`` do not apply.

The points are the Cartesian product of the axes in the order scenarios, speeds_kmh, styles,
Q, S, L, R, models (the last varying fastest), each axis in the order written; the point's
``index`` is its place in that order. A speed override keeps the scenario's stretch of road:
the run lasts ``duration_s * own_speed / speed``, so it ends where the scenario's own run ends
(never past the road's end) and the car passes the same obstacles at any speed.

Each point has a ``key``: the SHA-256 of the canonical JSON of its parameters, the content
hashes of its inputs (the scenario's file, a bundled scenario's TOML, the model's export) and
the hash of the closed loop's settings and vehicle (:func:`settings_sha256`, which also covers
:data:`FORMAT`, so a change of defaults in the code or of this module's meaning invalidates).

:func:`run_sweep` writes ``<out>/<name>/``:

``points/<key>.json``
    One record per finished point (:func:`run_point`), written by the client, atomically, as
    soon as the point's future completes.
``results.parquet``
    Every point of the grid in grid order (:data:`COLUMNS`), whether it ran now or before.
``sweep.json``
    The spec, the counts of the last invocation and the MLflow parent run per tracking URI (its
    password left out).
``models/<name>.json``
    The export of each ``models:/`` reference, made once by the client before anything is
    submitted, so that workers only read files.

and records the sweep in MLflow experiment :data:`EXPERIMENT`: one parent run per output folder
and tracking store, one child per point record (its parameters and key as params, its numbers as
metrics, status and error as tags).

Failure and resumption. A point that raises on its worker (a scenario file that does not load,
a model file that is not an export, a worker that does not have the same files: their hashes
are checked) is a record with ``status = "failed"`` and its ``error``; the other points go on.
So is a point that no worker could run: Dask reruns the task of a worker that dies on another
worker, and gives up after ``distributed.scheduler.allowed-failures`` deaths (3; a point that
kills every worker it runs on), or a worker that cannot import drivefeel. What the client can check without reading the inputs is refused
before anything runs, as a :class:`SweepError` (a bad sweep file, a scenario name that is not
bundled, a file or a registered model that does not exist). A re-run skips the points whose
record says ``ok`` and runs the rest, failed ones included (a failure may have been the
worker's). A client killed mid-sweep loses nothing but the points that were running; its re-run
completes the rest and logs to MLflow what the killed run could not (a child per record not yet
in the store). Points of an earlier grid that the current one no longer has stay in ``points/``
but not in the table. Only one sweep at a time may write a folder (a lock beside it,
``<out>/.<name>.sweep.lock``); a second one is refused.

The results do not depend on the number of workers: each point is a pure function of its
inputs. Only :data:`VOLATILE_COLUMNS` (solve and wall times, which worker, when) differ.
"""

from __future__ import annotations

import contextlib
import dataclasses
import datetime
import itertools
import json
import math
import os
import re
import socket
import time
import tomllib
import traceback
from dataclasses import dataclass
from pathlib import Path
from collections.abc import Callable
from typing import Any, NoReturn

from pipeline.store import json_ready, remove_stale_temporaries, sha256
from planner.scenario import FileChecks, RuleError

#: The MLflow experiment of the sweeps.
EXPERIMENT = "drivefeel-sweeps"
#: The version of what a point means (the grid's semantics, the record's fields); part of every key.
FORMAT = 1
#: The weight axes, in the grid's order.
WEIGHTS = ("Q", "S", "L", "R")
#: The axes of the grid, outermost first.
AXES = ("scenarios", "speeds_kmh", "styles", *WEIGHTS, "models")
PLANTS = ("mb", "st")
#: The summary entries of a closed loop each record carries, beside :data:`planner.evaluate.RUN_METRICS`.
EXTRA_METRICS = ("left_road", "min_road_margin_m", "final_lateral_offset_m", "planner_solves")
#: Columns that differ between two runs of the same point (timings, where and when it ran).
VOLATILE_COLUMNS = ("planner_solve_median_ms", "planner_solve_p95_ms", "tracker_solve_median_ms", "wall_s", "worker", "finished_at")
_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]*")
_LOCK = ".sweep.lock"


class SweepError(RuleError):
    """A sweep that cannot run as written; says which file (or folder, or scheduler), key and rule."""


@dataclass(frozen=True)
class Grid:
    """The sweep's axes; ``None`` leaves an axis out (the scenario's own value, no style)."""

    scenarios: tuple[str, ...]
    speeds_kmh: tuple[float, ...] | None = None
    styles: tuple[str, ...] | None = None
    Q: tuple[float, ...] | None = None
    S: tuple[float, ...] | None = None
    L: tuple[float, ...] | None = None
    R: tuple[float, ...] | None = None
    models: tuple[str, ...] = ("none",)

    def axes(self) -> list[tuple]:
        """Each axis's values in :data:`AXES` order, ``(None,)`` for one left out."""
        return [getattr(self, name) or (None,) for name in ("scenarios", "speeds_kmh", "styles", *WEIGHTS, "models")]

    def size(self) -> int:
        return math.prod(len(axis) for axis in self.axes())


@dataclass(frozen=True)
class SweepSpec:
    """A sweep file, checked (:func:`load_sweep`).

    Attributes
    ----------
    name : str
        Names the output folder ``<out>/<name>/``.
    grid : Grid
    plant : {"mb", "st"}
    compile : bool
        :attr:`planner.mpc_planner.PlannerSettings.compile`: about 4 s of gcc per distinct
        problem (every scenario, speed and weight is one), cached per machine; it pays only
        for long runs of few distinct problems.
    description : str
    source : str
        The file it was read from (for messages).
    """

    name: str
    grid: Grid
    plant: str = "mb"
    compile: bool = False
    description: str = ""
    source: str = ""

    def loop_settings(self):
        """The closed loop's settings every point of the sweep runs with."""
        return loop_settings(self.plant, self.compile)


def loop_settings(plant: str, compile: bool):
    """The closed loop's settings of a sweep: the defaults, with its plant and compile flag."""
    from planner.mpc_planner import PlannerSettings
    from planner.plant import PlantSettings
    from planner.simulate import LoopSettings

    return LoopSettings(plant=PlantSettings(model=plant), planner=PlannerSettings(compile=compile))


@dataclass(frozen=True)
class SweepPoint:
    """One point of the grid, as the client hands it to a worker.

    ``scenario``, ``model`` and the axes are as written in the sweep file (``None`` for an axis
    left out); ``scenario_source`` and ``model_file`` are what the worker reads (an absolute
    path, or a bundled scenario's name), checked against the client's hashes.
    """

    index: int
    key: str
    scenario: str
    speed_kmh: float | None
    style: str | None
    Q: float | None
    S: float | None
    L: float | None
    R: float | None
    model: str
    plant: str
    compile: bool
    scenario_source: str
    scenario_sha256: str
    model_file: str | None
    model_sha256: str | None
    settings_sha256: str

    def params(self) -> dict:
        """The point's parameters as written in the grid (what its key hashes besides the inputs)."""
        return {"scenario": self.scenario, "speed_kmh": self.speed_kmh, "style": self.style, **{w: getattr(self, w) for w in WEIGHTS}, "model": self.model, "plant": self.plant, "compile": self.compile}

    def label(self) -> str:
        """A short readable name: ``single_obstacle_30kmh v60 S30 R10 model``."""
        parts = [Path(self.scenario).stem if ("/" in self.scenario or "." in self.scenario) else self.scenario]
        parts += [f"v{self.speed_kmh:g}"] if self.speed_kmh is not None else []
        parts += [self.style] if self.style is not None else []
        parts += [f"{w}{getattr(self, w):g}" for w in WEIGHTS if getattr(self, w) is not None]
        parts.append("none" if self.model == "none" else Path(self.model.removeprefix("models:/")).stem)
        return " ".join(parts)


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

    table: Any
    folder: Path
    paths: dict[str, Path]
    ran: int
    skipped: int
    parent_run_id: str | None

    @property
    def failed(self):
        """The failed points' rows."""
        return self.table[self.table["status"] == "failed"]


# ----------------------------------------------------------------------------- the sweep file


class _Reader(FileChecks):
    """Checks of one sweep file's values; each failure names the file, the key and the rule."""

    error = SweepError

    def values(self, key: str, value: Any, check: Callable[[str, Any], Any]) -> tuple:
        """A non-empty list of distinct values, each checked by ``check(key[i], value)`` (1-based)."""
        if not isinstance(value, list):
            self.fail(key, "list", f"must be a list, got {value!r}")
        if not value:
            self.fail(key, "non_empty", "must hold at least one value (leave the axis out to keep the scenario's own)")
        checked = tuple(check(f"{key}[{i}]", v) for i, v in enumerate(value, start=1))
        for i, v in enumerate(checked, start=1):
            if v in checked[: i - 1]:
                self.fail(f"{key}[{i}]", "unique", f"{v!r} is already on the axis; every point must differ")
        return checked

    def text(self, key: str, value: Any) -> str:
        if not isinstance(value, str) or not value:
            self.fail(key, "text", f"must be non-empty text, got {value!r}")
        return value

    def numbers(self, rule: str) -> Callable[[str, Any], float]:
        """The check of one number on an axis: finite, and ``rule`` (``positive``, ``non_negative``)."""
        return lambda key, value: self.number(key, value, rule)

    def style(self, key: str, value: Any) -> str:
        from planner.presets import DRIVING_STYLES

        if value not in DRIVING_STYLES:
            self.fail(key, "known_style", f"unknown driving style {value!r}; known: {', '.join(DRIVING_STYLES)}")
        return value

    def spec(self, document: dict) -> SweepSpec:
        top = self.table("", document, {"name", "grid"}, {"description", "plant", "compile"})
        name = self.text("name", top["name"])
        if not _NAME.fullmatch(name):
            self.fail("name", "id_pattern", f"must match {_NAME.pattern}, got {name!r}")
        plant = top.get("plant", "mb")
        if plant not in PLANTS:
            self.fail("plant", "known_plant", f"must be one of {', '.join(PLANTS)}, got {plant!r}")
        compile_ = top.get("compile", False)
        if not isinstance(compile_, bool):
            self.fail("compile", "boolean", f"must be true or false, got {compile_!r}")
        description = top.get("description", "")
        if not isinstance(description, str):
            self.fail("description", "text", f"must be text, got {description!r}")
        grid = self.table("grid", top["grid"], {"scenarios"}, set(AXES) - {"scenarios"})
        axes: dict[str, Any] = {"scenarios": self.values("grid.scenarios", grid["scenarios"], self.text)}
        if "speeds_kmh" in grid:
            axes["speeds_kmh"] = self.values("grid.speeds_kmh", grid["speeds_kmh"], self.numbers("positive"))
        if "styles" in grid:
            axes["styles"] = self.values("grid.styles", grid["styles"], self.style)
        for weight in WEIGHTS:
            if weight in grid:
                axes[weight] = self.values(f"grid.{weight}", grid[weight], self.numbers("non_negative"))
        if "models" in grid:
            axes["models"] = self.values("grid.models", grid["models"], self.text)
        return SweepSpec(name=name, grid=Grid(**axes), plant=plant, compile=compile_, description=description, source=str(self.path))


def load_sweep(path: Path | str) -> SweepSpec:
    """Read a sweep file (format in the module docstring), checking every key and value.

    Raises :class:`SweepError` naming the file, the key (``grid.S[2]`` is the second value of
    the S axis) and the rule.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SweepError(path, "", "file_exists", "no such file") from None
    except (OSError, UnicodeDecodeError) as error:
        raise SweepError(path, "", "readable", str(error)) from None
    try:
        document = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise SweepError(path, "", "toml_syntax", str(error)) from None
    return _Reader(path).spec(document)


def spec_document(spec: SweepSpec) -> dict:
    """The spec as plain data (``sweep.json``, MLflow)."""
    return json.loads(json.dumps(dataclasses.asdict(spec)))


# ----------------------------------------------------------------------------- the points


def _canonical(document) -> bytes:
    return json.dumps(document, sort_keys=True, separators=(",", ":"), ensure_ascii=True, allow_nan=False).encode()


def settings_sha256(spec: SweepSpec) -> str:
    """Hash of everything a point runs with besides its parameters and inputs: the closed loop's
    settings (plant, planner, tracker, every default), the vehicle and :data:`FORMAT`."""
    from planner.vehicle import vehicle

    return sha256(_canonical({"format": FORMAT, "loop": dataclasses.asdict(spec.loop_settings()), "vehicle": dataclasses.asdict(vehicle())}))


def _is_file_reference(reference: str) -> bool:
    """Whether a scenario reference names a file (as :func:`planner.simulate.resolve_scenario` decides)."""
    path = Path(reference)
    return path.suffix.lower() in (".xml", ".toml") or path.exists()


def _file_input(spec: SweepSpec, key: str, path: Path, what: str, reference: str) -> tuple[str, str]:
    """(the absolute path the worker reads, the content hash) of an input file; refused if missing."""
    try:
        return str(path.resolve()), sha256(path.read_bytes())
    except FileNotFoundError:
        raise SweepError(spec.source, key, "file_exists", f"no such {what} file {reference!r}") from None
    except OSError as error:
        raise SweepError(spec.source, key, "readable", f"{reference}: {error.strerror or error}") from None


def _scenario_input(spec: SweepSpec, i: int, reference: str) -> tuple[str, str]:
    """(what the worker resolves, the content hash) of a scenario reference; refused if missing."""
    from planner.scenario import bundled

    key = f"grid.scenarios[{i}]"
    if _is_file_reference(reference):
        return _file_input(spec, key, Path(reference), "scenario", reference)
    known = {p.stem: p for p in bundled()}
    if reference not in known:
        raise SweepError(spec.source, key, "known_scenario", f"{reference!r} is neither a file nor a bundled scenario; bundled: {', '.join(known)}")
    return reference, sha256(known[reference].read_bytes())


def _model_input(spec: SweepSpec, i: int, reference: str, folder: Path, tracking_uri: str | None, exported: dict) -> tuple[str | None, str | None]:
    """(the export file the worker reads, its hash) of a model reference; a registered model is
    exported into ``folder/models/`` once; refused if missing."""
    key = f"grid.models[{i}]"
    if reference == "none":
        return None, None
    if reference.startswith("models:/"):
        if reference not in exported:
            from models.export import ExportError
            from models.training import export_model, quiet_mlflow

            mlflow = quiet_mlflow()
            path = folder / "models" / (re.sub(r"[^A-Za-z0-9_.@-]+", "-", reference.removeprefix("models:/")).strip("-") + ".json")
            try:
                export_model(reference, path, tracking_uri)
            except (ExportError, OSError, mlflow.exceptions.MlflowException) as error:
                raise SweepError(spec.source, key, "registered_model", f"{reference}: {error}") from None
            exported[reference] = path
        path = exported[reference]
    else:
        path = Path(reference)
    return _file_input(spec, key, path, "model", reference)


def expand(spec: SweepSpec, folder: Path | str, tracking_uri: str | None = None) -> list[SweepPoint]:
    """The grid's points in grid order, each with its key.

    Hashes every input (so a missing one is a :class:`SweepError` here, before anything runs) and
    exports each ``models:/`` reference to ``folder/models/`` (MLflow at ``tracking_uri``).
    """
    folder = Path(folder)
    settings_hash = settings_sha256(spec)
    scenarios = {ref: _scenario_input(spec, i, ref) for i, ref in enumerate(spec.grid.scenarios, start=1)}
    exported: dict[str, Path] = {}
    models = {ref: _model_input(spec, i, ref, folder, tracking_uri, exported) for i, ref in enumerate(spec.grid.models, start=1)}
    points = []
    for index, (scenario, speed, style, Q, S, L, R, model) in enumerate(itertools.product(*spec.grid.axes())):
        source, scenario_hash = scenarios[scenario]
        model_file, model_hash = models[model]
        params = {"scenario": scenario, "speed_kmh": speed, "style": style, "Q": Q, "S": S, "L": L, "R": R, "model": model, "plant": spec.plant, "compile": spec.compile}
        key = sha256(_canonical({"params": params, "inputs": {"scenario_sha256": scenario_hash, "model_sha256": model_hash}, "settings_sha256": settings_hash}))
        points.append(SweepPoint(index, key, scenario, speed, style, Q, S, L, R, model, spec.plant, spec.compile, source, scenario_hash, model_file, model_hash, settings_hash))
    return points


def point_scenario(scenario, point: SweepPoint):
    """The scenario a point runs: the style's weights, then the point's own weights, then its speed.

    A speed keeps the scenario's stretch of road: the run lasts ``duration_s * own / new``
    seconds, so it ends where the scenario's own run ends.
    """
    from planner.evaluate import styled
    from planner.presets import PlannerConfig
    from planner.steering_point import KMH

    scenario = styled(scenario, PlannerConfig(style=point.style or "default", **{w: getattr(point, w) for w in WEIGHTS}))
    if point.speed_kmh is not None:
        speed = point.speed_kmh * KMH
        scenario = dataclasses.replace(scenario, ego=dataclasses.replace(scenario.ego, speed_mps=speed), duration_s=round(scenario.duration_s * scenario.ego.speed_mps / speed, 9))
    return scenario


# ----------------------------------------------------------------------------- one point, on a worker


class InputMismatch(RuntimeError):
    """A worker read an input whose content differs from the client's (another file by that path)."""


def _base_record(point: SweepPoint) -> dict:
    """The record's columns that do not need a run: the point's parameters (as in the grid) and hashes."""
    record = dict.fromkeys(COLUMNS)
    record |= {"index": point.index, "key": point.key, "label": point.label(), "scenario": point.scenario, "speed_kmh": point.speed_kmh, "style": point.style, **{w: getattr(point, w) for w in WEIGHTS}}
    record |= {"model": point.model, "plant": point.plant, "scenario_sha256": point.scenario_sha256, "model_sha256": point.model_sha256, "settings_sha256": point.settings_sha256}
    return record


def _now() -> str:
    return datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="microseconds")


def failed_record(point: SweepPoint, error: BaseException, started: float | None = None, worker: str | None = None) -> dict:
    """The record of a point that raised ``error`` on ``worker`` (``None``: in the client, for a
    point whose worker was lost or could not run it)."""
    record = _base_record(point)
    text = traceback.format_exception(type(error), error, error.__traceback__)
    record |= {"status": "failed", "error": f"{type(error).__name__}: {' '.join(str(error).split())}", "traceback": "".join(text)}
    record |= {"wall_s": None if started is None else time.perf_counter() - started, "worker": worker, "finished_at": _now()}
    return record


def _worker() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def _check_input(source: str, expected: str | None, what: str) -> None:
    from planner.scenario import SCENARIO_DIR

    path = Path(source) if Path(source).is_absolute() else SCENARIO_DIR / f"{source}.toml"
    try:
        actual = sha256(path.read_bytes())
    except OSError as error:
        raise InputMismatch(f"this worker cannot read the {what} {path}: {error.strerror or error}") from None
    if actual != expected:
        raise InputMismatch(f"this worker's {what} {path} (sha256 {actual[:12]}) is not the client's (sha256 {(expected or '')[:12]}); workers need the same files by the same paths")


def run_point(point: SweepPoint) -> dict:
    """Run one point's closed loop and return its record (:data:`COLUMNS`, JSON-ready).

    Never raises for what goes wrong inside the point (a scenario or model that does not load,
    an input that is not the client's, a failing run): that is a record with ``status`` "failed",
    its ``error`` (the exception's type and message, on one line) and its ``traceback``. The record's ``speed_kmh``
    and weights are the values the run used (the scenario's own where the grid left an axis out).
    """
    started = time.perf_counter()
    try:
        from models import export
        from planner.evaluate import RUN_METRICS, path_labels
        from planner.figures import label_counts
        from planner.simulate import resolve_scenario, run_closed_loop
        from planner.steering_point import KMH
        from planner.vehicle import vehicle

        _check_input(point.scenario_source, point.scenario_sha256, "scenario")
        scenario = point_scenario(resolve_scenario(point.scenario_source), point)
        model = None
        if point.model_file is not None:
            _check_input(point.model_file, point.model_sha256, "model export")
            model = export.load(Path(point.model_file))
        result = run_closed_loop(scenario, vehicle(), model, loop_settings(point.plant, point.compile))
        summary = result.summary
        record = _base_record(point)
        record |= {"status": "ok", "scenario_name": scenario.name, "speed_kmh": point.speed_kmh if point.speed_kmh is not None else round(scenario.ego.speed_mps / KMH, 9), "duration_s": scenario.duration_s}
        record |= {w: getattr(scenario.weights, w) for w in WEIGHTS}
        record |= {"classifier": model.classifier if model is not None else None, "loop_status": summary["status"], "points": len(result.log)}
        record |= {k: summary[k] for k in (*RUN_METRICS, *EXTRA_METRICS, "planner_solve_median_ms", "planner_solve_p95_ms", "tracker_solve_median_ms")}
        if model is not None:
            record |= label_counts(path_labels(result.log, model))
        record |= {"wall_s": time.perf_counter() - started, "worker": _worker(), "finished_at": _now()}
    except Exception as error:  # a failing point is a record, not a failed sweep
        record = failed_record(point, error, started, _worker())
    return {k: json_ready(record[k]) for k in COLUMNS}


#: The record's (and ``results.parquet``'s) columns in order, with their types.
COLUMN_TYPES = {
    "index": "Int64",
    "key": "string",
    "label": "string",
    "status": "string",
    "error": "string",
    "scenario": "string",
    "scenario_name": "string",
    "speed_kmh": "float64",
    "duration_s": "float64",
    "style": "string",
    "Q": "float64",
    "S": "float64",
    "L": "float64",
    "R": "float64",
    "model": "string",
    "classifier": "string",
    "plant": "string",
    "loop_status": "string",
    "collision": "boolean",
    "min_clearance_m": "float64",
    "max_abs_ay_mps2": "float64",
    "max_abs_lateral_jerk_mps3": "float64",
    "steering_onset_m": "float64",
    "psychological_last_point_m": "float64",
    "physical_last_point_m": "float64",
    "horizon_m": "float64",
    "back_in_lane_s": "float64",
    "fallbacks": "Int64",
    "left_road": "boolean",
    "min_road_margin_m": "float64",
    "final_lateral_offset_m": "float64",
    "planner_solves": "Int64",
    "points": "Int64",
    "good": "Int64",
    "normal": "Int64",
    "poor": "Int64",
    "planner_solve_median_ms": "float64",
    "planner_solve_p95_ms": "float64",
    "tracker_solve_median_ms": "float64",
    "wall_s": "float64",
    "worker": "string",
    "finished_at": "string",
    "scenario_sha256": "string",
    "model_sha256": "string",
    "settings_sha256": "string",
    "traceback": "string",
}
COLUMNS = tuple(COLUMN_TYPES)


def results_table(records: list[dict]):
    """Records as the results table: :data:`COLUMNS` in order, nullable types, one row per record."""
    import pandas as pd

    frame = pd.DataFrame([{k: r.get(k) for k in COLUMNS} for r in records], columns=list(COLUMNS))
    return frame.astype(COLUMN_TYPES)


# ----------------------------------------------------------------------------- the sweep, in the client


def _read_record(path: Path) -> dict | None:
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


@contextlib.contextmanager
def _cluster(client, workers: int, on_wait: Callable[[str], None] | None):
    """The Dask client a sweep runs on: the caller's (left open), one connected to a scheduler's
    address, or a local cluster of ``workers`` processes (:func:`pipeline.cluster.dask_client`)."""
    from pipeline.cluster import ClusterError, dask_client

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
) -> SweepResult:
    """Run the sweep's points not yet done on Dask and collect every point's record.

    Parameters
    ----------
    spec : SweepSpec
    out_dir : path
        The sweep writes ``out_dir/<name>/`` (see the module).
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

    Raises
    ------
    SweepError
        A missing input, another sweep writing the folder, an unreachable scheduler, or MLflow
        failing at the end (the results are written by then; a re-run logs them).
    """
    from filelock import FileLock, Timeout
    from tqdm import tqdm

    from pipeline.store import write_json, write_parquet

    out_dir = Path(out_dir)
    folder = out_dir / spec.name
    points_dir = folder / "points"
    out_dir.mkdir(parents=True, exist_ok=True)
    lock = FileLock(out_dir / f".{spec.name}{_LOCK}")
    try:
        lock.acquire(timeout=0)
    except Timeout:
        raise SweepError(folder, "", "one_sweep_at_a_time", "another sweep is writing this folder") from None
    try:
        points = expand(spec, folder, tracking_uri)
        points_dir.mkdir(parents=True, exist_ok=True)
        remove_stale_temporaries(folder)  # left by a writer that was killed
        records: dict[str, dict] = {}
        for point in points:
            found = _read_record(points_dir / f"{point.key}.json")
            if found is not None and found.get("key") == point.key and found.get("status") == "ok":
                records[point.key] = found
        skipped = len(records)
        todo = [p for p in points if p.key not in records]
        if todo:
            with _cluster(client, workers, on_wait) as dask, tqdm(total=len(points), initial=skipped, unit="point", desc=f"sweep {spec.name}", disable=not progress, leave=False) as bar:
                _submit_and_collect(dask, todo, points_dir, records, bar, on_point)
        table = results_table([{**records[p.key], "index": p.index} for p in points])
        paths = {"results": folder / "results.parquet", "sweep": folder / "sweep.json", "points": points_dir}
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
    finally:
        lock.release()


def _submit_and_collect(client, todo: list[SweepPoint], points_dir: Path, records: dict, bar, on_point) -> None:
    """Submit every point, and write each record as its future completes (a lost worker's point
    is recorded as failed once Dask gives up on it)."""
    from distributed import as_completed

    from pipeline.store import write_json

    futures = {client.submit(run_point, point, key=f"drivefeel-sweep-{point.key}", pure=False): point for point in todo}
    try:
        for future in as_completed(futures, loop=client.loop):  # the client need not be the default one
            point = futures[future]
            try:
                record = future.result()
            except Exception as error:  # KilledWorker, a worker that cannot import drivefeel, ...
                record = {k: json_ready(v) for k, v in failed_record(point, error).items()}
            write_json(points_dir / f"{point.key}.json", record)
            records[point.key] = record
            future.release()
            bar.update()
            if on_point is not None:
                on_point(record)
    finally:
        for future in futures:
            future.release()


def _sweep_document(spec: SweepSpec, folder: Path, points: list[SweepPoint], table, ran: int, skipped: int) -> dict:
    """``sweep.json``: the spec, the counts, and the MLflow parents recorded so far."""
    previous = _read_record(folder / "sweep.json") or {}
    counts = table["status"].value_counts()
    return {
        "spec": spec_document(spec),
        "format": FORMAT,
        "settings_sha256": points[0].settings_sha256 if points else None,
        "points": len(points),
        "ok": int(counts.get("ok", 0)),
        "failed": int(counts.get("failed", 0)),
        "last_run": {"ran": ran, "skipped": skipped, "finished_at": _now()},
        "mlflow": previous.get("mlflow", {}),
    }


def _parent_run(client, experiment_id: str, spec: SweepSpec, document: dict, tracking_uri: str):
    """The folder's parent run in this store: the one ``sweep.json`` names if it still exists, else a new one."""
    from mlflow.entities import RunTag

    known = document.get("mlflow", {}).get(redacted(tracking_uri), {}).get("parent_run_id")
    parent = None
    if known:
        try:
            run = client.get_run(known)
            if run.info.experiment_id == experiment_id and run.info.lifecycle_stage == "active":
                parent = run.info.run_id
        except Exception:  # deleted, or another store: start a new parent
            pass
    if parent is None:
        parent = client.create_run(experiment_id, run_name=f"sweep {spec.name}").info.run_id
    # tags, not params: a re-run may change the file's path, its plant or compile flag
    tags = {"drivefeel.sweep": spec.name, "plant": spec.plant, "compile": spec.compile, "settings_sha256": document["settings_sha256"], "source": spec.source}
    client.log_batch(parent, tags=[RunTag(k, str(v)) for k, v in tags.items()])
    return parent


def _child_runs(client, experiment_id: str, parent: str) -> set[tuple[str, str]]:
    """(key, finished_at) of every child of ``parent``."""
    found, token = set(), None
    while True:
        page = client.search_runs([experiment_id], f"tags.mlflow.parentRunId = '{parent}'", max_results=1000, page_token=token)
        found |= {(r.data.tags.get("drivefeel.key", ""), r.data.tags.get("drivefeel.finished_at", "")) for r in page}
        token = page.token
        if not token:
            return found


def log_sweep(spec: SweepSpec, table, paths: dict[str, Path], tracking_uri: str, document: dict) -> str:
    """Record the sweep in experiment :data:`EXPERIMENT`: the folder's parent run (the spec, the
    results table, counts per invocation as metrics) and a child for every record not logged yet
    (params: the point's parameters, key and hashes; metrics: its numbers; tags: status, error,
    worker). Returns the parent's run id."""
    from models.training import ensure_experiment, quiet_mlflow

    mlflow = quiet_mlflow()
    from mlflow.entities import Metric, Param

    client = mlflow.MlflowClient(tracking_uri)
    experiment_id = ensure_experiment(EXPERIMENT, tracking_uri)  # safe when two sweeps create it at once
    parent = _parent_run(client, experiment_id, spec, document, tracking_uri)
    logged = _child_runs(client, experiment_id, parent)
    now = int(time.time() * 1000)
    params_of = ("index", "key", "label", "scenario", "scenario_name", "speed_kmh", "duration_s", "style", *WEIGHTS, "model", "classifier", "plant", "scenario_sha256", "model_sha256", "settings_sha256")
    text_of = {"status", "error", "worker", "finished_at", "loop_status", "traceback", *params_of}
    for row in table.to_dict(orient="records"):
        row = {k: (None if _missing(v) else v) for k, v in row.items()}
        if (row["key"], row["finished_at"] or "") in logged:
            continue
        label = f"{row['index']:04d} {row['label']}"
        tags = {"mlflow.parentRunId": parent, "drivefeel.key": row["key"], "drivefeel.finished_at": row["finished_at"] or "", "status": row["status"], "worker": row["worker"] or ""}
        if row["error"]:
            tags["error"] = row["error"][:5000]
        run = client.create_run(experiment_id, run_name=label, tags=tags)
        params = [Param(k, "" if row[k] is None else str(row[k])) for k in params_of]
        metrics = [Metric(k, float(v), now, 0) for k, v in row.items() if k not in text_of and v is not None]
        client.log_batch(run.info.run_id, metrics=metrics, params=params)
        if row["traceback"]:
            client.log_text(run.info.run_id, row["traceback"], "traceback.txt")
        client.set_terminated(run.info.run_id, "FINISHED" if row["status"] == "ok" else "FAILED")
    invocation = len(client.get_metric_history(parent, "points"))
    counts = table["status"].value_counts()
    last = document["last_run"]
    metrics = {"points": len(table), "ok": int(counts.get("ok", 0)), "failed": int(counts.get("failed", 0)), "ran": last["ran"], "skipped": last["skipped"]}
    client.log_batch(parent, metrics=[Metric(k, float(v), now, invocation) for k, v in metrics.items()])
    client.log_dict(parent, {**document, "mlflow": None}, "sweep.json")
    client.log_artifact(parent, str(paths["results"]))
    client.set_terminated(parent, "FINISHED")
    return parent


def redacted(uri: str) -> str:
    """A tracking URI without its password (``postgresql://user:***@host/db``), for files and messages."""
    from urllib.parse import urlsplit, urlunsplit

    parts = urlsplit(uri)
    if parts.password is None:
        return uri
    netloc = f"{parts.username}:***@{parts.hostname}" + (f":{parts.port}" if parts.port else "")
    return urlunsplit(parts._replace(netloc=netloc))


def _missing(value) -> bool:
    """None, NaN or pandas.NA."""
    import pandas as pd

    return value is None or (not isinstance(value, str) and bool(pd.isna(value)))

