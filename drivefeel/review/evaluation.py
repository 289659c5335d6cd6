"""A planner evaluation's folder as a Rerun recording: every run's scene, path, plans and signals.

:func:`record_evaluation` reads what :func:`drivefeel.experiments.suite.write_suite` wrote (``summary.json``,
``report.md``, ``logs/<run>.parquet``, ``horizons/<run>.parquet``), checks all of it before it
writes anything, and logs it in the layout of :mod:`review` (recording id
``evaluation:<folder name>``). Each run's scene is rebuilt from its bundled scenario with the
weights it ran with, so the field drawn is the planner's own: ``S * obstacle field + L * road
field`` through :mod:`planner.fields`.

Choices the layout leaves open:

- the field's heat map is coloured on a log scale, ``log10(1 + value)`` from 0 to
  ``log10(1 + S_max / xi)``, the highest obstacle peak of the recording's runs: the obstacle field
  peaks at ``1 / xi`` and falls off as an inverse square, so a linear scale shows one bright spot;
  one scale for every run keeps the S sweep's runs comparable. It lies at z = -0.05 m, under the
  lines;
- ``/runs/<run>/limits/<column>`` holds two scalars per row, ``[+limit, -limit]``, at the log's
  first and last time: two series from one entity;
- the car's footprint is logged at every log row (50 Hz; a few hundred rows a run need no
  decimation), as a box 1.5 m high standing on the plane, as are the obstacles.
"""

from __future__ import annotations

import dataclasses
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from drivefeel.review.recording import (
    LABEL_RGB,
    TIMELINE,
    ReviewError,
    colormap_rgb,
    grid_mesh,
    send_series,
    series_style,
    top_down,
    write_recording,
)
from foundation.catalog import EvaluationFolder
from planner import fields
from planner.fields import FieldSettings
from planner.scenario import Road, Scenario, ScenarioError, Weights, load_bundled
from vehicle.params import DEFAULT_PRESET, PRESETS, VehicleParams, vehicle

#: Signals logged per run: the log's column (or the derived ``plan_solve_ms``) -> legend name.
SIGNALS = {
    "ay_mps2": "a_y (m/s²)",
    "lateral_jerk_mps3": "lateral jerk (m/s³)",
    "yaw_rate_radps": "yaw rate (rad/s)",
    "sideslip_rad": "sideslip (rad)",
    "steer_rad": "front-wheel angle (rad)",
    "plan_solve_ms": "planner solve (ms)",
}
#: The limited signals and where their limit is set: the planner's settings, or (steer) the vehicle.
LIMITS = {"ay_mps2": "max_lateral_acceleration_mps2", "yaw_rate_radps": "max_yaw_rate_radps", "sideslip_rad": "max_sideslip_rad", "steer_rad": "max_steer_rad"}
#: Columns each closed-loop log must have (``label`` is optional: A's and B's).
LOG_COLUMNS = ("t_s", "x_m", "y_m", "psi_rad", "ay_mps2", "lateral_jerk_mps3", "yaw_rate_radps", "sideslip_rad", "steer_rad", "plan_solve_s")
#: Columns each horizons table must have.
HORIZON_COLUMNS = ("plan", "t_s", "k", "x_m", "y_m", "accepted")
#: Heat-map grid spacing along x and across (m): the field changes over the footprint's half-width across, its half-length along.
FIELD_STEP_M = (0.5, 0.1)
#: The heat map's height: under the road's lines and the path, so they draw on top of it.
FIELD_Z_M = -0.05
#: Half the height of the car's and the obstacles' boxes (m); from above only the footprint shows.
BOX_HALF_HEIGHT_M = 0.75
#: Colours (RGB): planners A and B as in the report's figures (tab:blue, tab:orange), every other run as A.
RUN_RGB = {"A": (31, 119, 180), "B": (255, 127, 14)}
ROAD_EDGE_RGB, LANE_BOUNDARY_RGB, LANE_CENTRE_RGB = (235, 235, 235), (170, 170, 170), (120, 120, 120)
OBSTACLE_RGB, NEUTRAL_POINT_RGB, LIMIT_RGB = (128, 128, 128), (190, 190, 190), (150, 150, 150)
ACCEPTED_RGB, REJECTED_RGB = (0, 200, 255), (255, 0, 255)

_RULE_FOLDER = "evaluation_folder"


@dataclass(frozen=True)
class Run:
    """One closed loop of the folder: its scenario (with the weights it ran with), log and plans."""

    scenario: Scenario
    log: pd.DataFrame
    horizons: pd.DataFrame


@dataclass(frozen=True)
class Evaluation:
    """What a recording is made from: the folder's report, runs, vehicle and planner settings.

    ``limits`` maps each of :data:`LIMITS` to its value; ``notes`` are told in the info document.
    """

    name: str
    report: str
    runs: dict[str, Run]
    vehicle: VehicleParams
    field_settings: FieldSettings
    limits: dict[str, float]
    notes: tuple[str, ...]


def _key(path: Path, document: dict, dotted: str):
    """``document``'s value at ``a.b.c``, or a ReviewError naming the file and the key."""
    value = document
    for part in dotted.split("."):
        if not isinstance(value, dict) or part not in value:
            raise ReviewError(f"{path}: {dotted} missing (rule: summary_keys) — the folder is not one drivefeel evaluate writes")
        value = value[part]
    return value


def _number(path: Path, document: dict, dotted: str) -> float:
    """``document``'s number at ``a.b.c``, or a ReviewError naming the file and the key."""
    value = _key(path, document, dotted)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ReviewError(f"{path}: {dotted}: {value!r} is not a number (rule: summary_keys)")
    return float(value)


def _table(path: Path, columns: tuple[str, ...]) -> pd.DataFrame:
    """A parquet table with at least ``columns`` and one row, or a ReviewError naming what is wrong."""
    if not path.is_file():
        raise ReviewError(f"{path}: missing (rule: {_RULE_FOLDER}) — run drivefeel evaluate again (older folders have no horizons/)")
    try:
        frame = pd.read_parquet(path)
    except (OSError, ValueError) as error:  # pyarrow's ArrowInvalid is a ValueError
        raise ReviewError(f"{path}: not a parquet table ({error}) (rule: parquet)") from None
    missing = [c for c in columns if c not in frame.columns]
    if missing:
        raise ReviewError(f"{path}: columns {', '.join(missing)} missing (rule: columns)")
    if frame.empty:
        raise ReviewError(f"{path}: no rows (rule: non_empty)")
    return frame


def load_evaluation(folder: Path | str) -> Evaluation:
    """Read and check an evaluation folder; every problem is a ReviewError naming the file, key and rule."""

    folder = Path(folder)
    summary_path = EvaluationFolder(folder).summary
    if not summary_path.is_file():
        raise ReviewError(f"{summary_path}: missing (rule: {_RULE_FOLDER}) — run drivefeel evaluate first")
    try:
        summary = json.loads(summary_path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        raise ReviewError(f"{summary_path}: not JSON ({error}) (rule: json)") from None
    report_path = EvaluationFolder(folder).report
    if not report_path.is_file():
        raise ReviewError(f"{report_path}: missing (rule: {_RULE_FOLDER}) — run drivefeel evaluate again")
    planner_key = "settings.loop.planner"
    try:
        field_settings = FieldSettings(**_key(summary_path, summary, f"{planner_key}.fields"))
    except (TypeError, ValueError) as error:
        raise ReviewError(f"{summary_path}: {planner_key}.fields: {error} (rule: field_settings)") from None
    notes = []
    try:
        name = _key(summary_path, summary, "provenance.vehicle")
    except ReviewError:
        name = None
    if name not in PRESETS:
        notes.append(f"The folder's vehicle {name!r} is not a preset; the scenes use the default, {DEFAULT_PRESET}.")
        name = DEFAULT_PRESET
    car = vehicle(name)
    limits = {column: car.max_steer_rad if key == "max_steer_rad" else _number(summary_path, summary, f"{planner_key}.{key}") for column, key in LIMITS.items()}
    scenarios = _key(summary_path, summary, "scenarios")
    if not isinstance(scenarios, dict) or not scenarios:
        raise ReviewError(f"{summary_path}: scenarios: no runs (rule: summary_keys)")
    runs = {}
    for run in scenarios:
        try:
            scenario = load_bundled(_key(summary_path, summary, f"scenarios.{run}.scenario"))
        except ScenarioError as error:
            raise ReviewError(f"{summary_path}: scenarios.{run}.scenario: {error.message} (rule: known_scenario)") from None
        try:
            scenario = dataclasses.replace(scenario, weights=Weights(**_key(summary_path, summary, f"scenarios.{run}.weights")))
        except TypeError as error:
            raise ReviewError(f"{summary_path}: scenarios.{run}.weights: {error} (rule: weights)") from None
        log_path = EvaluationFolder(folder).log(run)
        log = _table(log_path, LOG_COLUMNS)
        if "label" in log.columns and not set(log["label"]) <= set(LABEL_RGB):
            raise ReviewError(f"{log_path}: label: {sorted(set(log['label']) - set(LABEL_RGB))} not one of {', '.join(LABEL_RGB)} (rule: labels)")
        horizons = _table(EvaluationFolder(folder).horizons(run), HORIZON_COLUMNS).sort_values(["plan", "k"], kind="stable")
        runs[run] = Run(scenario, log, horizons)
    return Evaluation(folder.resolve().name, report_path.read_text(encoding="utf-8"), runs, car, field_settings, limits, tuple(notes))


def road_edges_y_m(scenario: Scenario) -> tuple[float, float]:
    """The straight road's right and left edges (y), as the planner reads them."""
    return float(scenario.road.right_edge_xy_m[0][1]), float(scenario.road.left_edge_xy_m[0][1])


def field_axes(scenario: Scenario, x_range_m: tuple[float, float]) -> tuple[np.ndarray, np.ndarray]:
    """The heat map's grid: x over ``x_range_m`` (widened to whole steps), y from edge to edge."""
    dx, dy = FIELD_STEP_M
    right, left = road_edges_y_m(scenario)
    x = np.arange(np.floor(x_range_m[0] / dx), np.ceil(x_range_m[1] / dx) + 1) * dx
    return x, np.linspace(right, left, int(round((left - right) / dy)) + 1)


def cost_field(scenario: Scenario, vehicle: VehicleParams, field_settings: FieldSettings, x_m: np.ndarray, y_m: np.ndarray) -> np.ndarray:
    """``S * obstacle field + L * road field`` on the grid x_m by y_m, the planner's fields (:mod:`planner.fields`)
    with the run's weights: the part of its cost that the scene alone sets. Shape (len(y_m), len(x_m))."""

    right, left = road_edges_y_m(scenario)
    scene = fields.scene_field(list(scenario.obstacles), right, left, vehicle.length_m, vehicle.width_m, scenario.weights.S, scenario.weights.L, field_settings)
    return fields.on_grid(scene, x_m, y_m)


def field_rgb(values: np.ndarray, top: float) -> np.ndarray:
    """The heat map's colours: ``log10(1 + value)`` over [0, log10(1 + top)] (see the module)."""
    return colormap_rgb(np.log10(1.0 + np.asarray(values, float)), 0.0, float(np.log10(1.0 + top)))


def field_top(evaluation: Evaluation) -> float:
    """The top of every run's colour scale: the highest obstacle peak, ``S_max / xi``."""
    return max(run.scenario.weights.S for run in evaluation.runs.values()) / evaluation.field_settings.xi


def yaw_quaternions(psi_rad) -> np.ndarray:
    """Rotations about z by ``psi_rad`` as quaternions (x, y, z, w), one row per angle."""
    half = np.asarray(psi_rad, float).ravel() / 2
    return np.column_stack([np.zeros_like(half), np.zeros_like(half), np.sin(half), np.cos(half)])


def plane(x_m, y_m, z_m: float = 0.0) -> np.ndarray:
    """Points of the plane as 3D positions (n x 3) at height ``z_m``."""
    x = np.asarray(x_m, float)
    return np.column_stack([x, np.asarray(y_m, float), np.full(x.shape, z_m)])


def road_strips(road: Road) -> tuple[list[np.ndarray], list[tuple[int, int, int]]]:
    """The road's edges and the boundaries between its lanes, as 3D strips at z = 0, with their colours."""
    strips = [plane(*np.asarray(edge, float).T) for edge in (road.right_edge_xy_m, road.left_edge_xy_m)]
    colours = [ROAD_EDGE_RGB, ROAD_EDGE_RGB]
    for lane in road.lanes[:-1]:
        boundary = np.asarray(lane.centre_line.offset_curve(lane.width_m / 2).coords)
        strips.append(plane(boundary[:, 0], boundary[:, 1]))
        colours.append(LANE_BOUNDARY_RGB)
    return strips, colours


def horizon_strips(horizons: pd.DataFrame) -> tuple[np.ndarray, list[np.ndarray], np.ndarray]:
    """Each plan's time, its predicted path as a 3D strip, and whether it was accepted."""
    plans = [group for _, group in horizons.groupby("plan", sort=True)]
    times = np.array([group["t_s"].iloc[0] for group in plans], float)
    accepted = np.array([bool(group["accepted"].iloc[0]) for group in plans])
    return times, [plane(group["x_m"], group["y_m"]) for group in plans], accepted


def signal_values(log: pd.DataFrame, column: str) -> tuple[np.ndarray, np.ndarray]:
    """A signal's times and values; the planner's solve time (ms) only at the rows where it solved."""
    if column == "plan_solve_ms":
        solved = log["plan_solve_s"].notna()
        return log.loc[solved, "t_s"].to_numpy(float), log.loc[solved, "plan_solve_s"].to_numpy(float) * 1e3
    return log["t_s"].to_numpy(float), log[column].to_numpy(float)


def scene_eye(run: Run) -> tuple[tuple[float, float], float]:
    """Where a run's scene is seen from: above the middle of its path and road, high enough for all of it."""
    right, left = road_edges_y_m(run.scenario)
    x0, x1 = float(run.log["x_m"].min()), float(run.log["x_m"].max())
    return ((x0 + x1) / 2, (right + left) / 2), max(0.9 * (x1 - x0), 10.0)


def _rgb_column(rgb: tuple[int, int, int], n: int) -> np.ndarray:
    return np.tile(np.asarray(rgb, np.uint8), (n, 1))


def log_run(stream, name: str, run: Run, evaluation: Evaluation, top: float) -> None:
    """Log one run under ``/runs/<name>``: scene, field, path, car, plans, signals and limits."""
    import rerun as rr

    root, log, car = f"/runs/{name}", run.log, evaluation.vehicle
    rgb = RUN_RGB.get(name, RUN_RGB["A"])
    stream.log(root, rr.ViewCoordinates.FLU, static=True)
    strips, colours = road_strips(run.scenario.road)
    stream.log(f"{root}/scene/road", rr.LineStrips3D(strips, colors=colours), static=True)
    centres = [plane(*np.asarray(lane.centre_xy_m, float).T) for lane in run.scenario.road.lanes]
    stream.log(f"{root}/scene/lanes", rr.LineStrips3D(centres, colors=[LANE_CENTRE_RGB] * len(centres)), static=True)
    obstacles = run.scenario.obstacles
    if obstacles:
        stream.log(
            f"{root}/scene/obstacles",
            rr.Boxes3D(
                centers=[(o.x_m, o.y_m, BOX_HALF_HEIGHT_M) for o in obstacles],
                half_sizes=[(o.length_m / 2, o.width_m / 2, BOX_HALF_HEIGHT_M) for o in obstacles],
                quaternions=yaw_quaternions([o.psi_rad for o in obstacles]),
                colors=[OBSTACLE_RGB] * len(obstacles),
                labels=[o.name for o in obstacles],
                fill_mode=rr.components.FillMode.Solid,
            ),
            static=True,
        )
    x, y = field_axes(run.scenario, (float(log["x_m"].min()), float(log["x_m"].max())))
    stream.log(f"{root}/scene/field", grid_mesh(x, y, field_rgb(cost_field(run.scenario, car, evaluation.field_settings, x, y), top), z=FIELD_Z_M), static=True)
    path = plane(log["x_m"], log["y_m"])
    stream.log(f"{root}/path", rr.LineStrips3D([path], colors=[rgb]), static=True)
    points_rgb = np.array([LABEL_RGB[label] for label in log["label"]], np.uint8) if "label" in log.columns else _rgb_column(NEUTRAL_POINT_RGB, len(log))
    stream.log(f"{root}/path_points", rr.Points3D(path, colors=points_rgb, radii=0.1), static=True)
    time = [rr.TimeColumn(TIMELINE, duration=log["t_s"].to_numpy(float))]
    footprint = _rgb_column(rgb, len(log))
    stream.send_columns(
        f"{root}/car",
        indexes=time,
        columns=rr.Boxes3D.columns(
            centers=plane(log["x_m"], log["y_m"], BOX_HALF_HEIGHT_M),
            half_sizes=np.tile([car.length_m / 2, car.width_m / 2, BOX_HALF_HEIGHT_M], (len(log), 1)),
            quaternions=yaw_quaternions(log["psi_rad"]),
            colors=footprint,
        ),
    )
    plan_times, plans, accepted = horizon_strips(run.horizons)
    plan_rgb = np.where(accepted[:, None], np.asarray(ACCEPTED_RGB, np.uint8), np.asarray(REJECTED_RGB, np.uint8))
    stream.send_columns(f"{root}/horizon", indexes=[rr.TimeColumn(TIMELINE, duration=plan_times)], columns=rr.LineStrips3D.columns(strips=plans, colors=plan_rgb))
    t0, t1 = float(log["t_s"].iloc[0]), float(log["t_s"].iloc[-1])
    for column, legend in SIGNALS.items():
        t, values = signal_values(log, column)
        send_series(stream, f"{root}/signals/{column}", t, values)
        series_style(stream, f"{root}/signals/{column}", f"{name} {legend}", rgb)
        if column in LIMITS:
            limit = evaluation.limits[column]
            send_series(stream, f"{root}/limits/{column}", [t0, t1], [[limit, -limit], [limit, -limit]])
            stream.log(f"{root}/limits/{column}", rr.SeriesLines(names=[f"{name} +limit", f"{name} -limit"], colors=[LIMIT_RGB, LIMIT_RGB]), static=True)


def log_evaluation(stream, evaluation: Evaluation) -> None:
    """Log the whole evaluation: the info document, then every run."""
    import rerun as rr

    text = "\n\n".join([*evaluation.notes, evaluation.report]) if evaluation.notes else evaluation.report
    stream.log("/evaluation/info", rr.TextDocument(text, media_type=rr.MediaType.MARKDOWN), static=True)
    top = field_top(evaluation)
    for name, run in evaluation.runs.items():
        log_run(stream, name, run, evaluation, top)


def _signal_views(runs: list[str]):
    """One time series per signal, each with the runs' series and the first run's limits (the same for all)."""
    import rerun.blueprint as rrb

    views = []
    for column, legend in SIGNALS.items():
        contents = [f"/runs/{run}/signals/{column}" for run in runs] + ([f"/runs/{runs[0]}/limits/{column}"] if column in LIMITS else [])
        views.append(rrb.TimeSeriesView(origin="/", contents=contents, name=legend))
    return rrb.Grid(*views, grid_columns=3)


def evaluation_blueprint(eyes: dict[str, tuple[tuple[float, float], float]]):
    """The layout: planners A and B side by side over their signals, a tab per other run, the report.

    ``eyes`` maps each run (in the folder's order) to where its scene is seen from (:func:`scene_eye`).
    Without a planner B (a suite without a model), the first tab shows A alone.
    """
    import rerun.blueprint as rrb

    def scene(run: str, title: str):
        centre, height = eyes[run]
        return rrb.Spatial3DView(origin=f"/runs/{run}", name=title, eye_controls=top_down(centre, height), line_grid=False)

    pair = [run for run in ("A", "B") if run in eyes]
    first = rrb.Vertical(rrb.Horizontal(*(scene(run, f"planner {run}") for run in pair)), _signal_views(pair), row_shares=[0.55, 0.45], name=" and ".join(f"planner {run}" for run in pair))
    others = [rrb.Vertical(scene(run, run), _signal_views([run]), row_shares=[0.55, 0.45], name=run) for run in eyes if run not in pair]
    report = rrb.TextDocumentView(origin="/evaluation/info", name="report")
    return rrb.Blueprint(rrb.Tabs(first, *others, report, active_tab=0), rrb.BlueprintPanel(state="collapsed"), rrb.SelectionPanel(state="collapsed"), rrb.TimePanel(state="expanded", timeline=TIMELINE))


def record_evaluation(folder: Path | str, out: Path | str | None = None) -> Path:
    """Record the evaluation in ``folder`` to ``out`` (default ``<folder>/recording.rrd``) and return its path.

    The folder is read and checked whole before anything is written, so bad input is a
    ReviewError and leaves no file.
    """
    folder = Path(folder)
    evaluation = load_evaluation(folder)
    out = EvaluationFolder(folder).recording if out is None else Path(out)
    blueprint = evaluation_blueprint({name: scene_eye(run) for name, run in evaluation.runs.items()})
    return write_recording(out, f"evaluation:{evaluation.name}", f"drivefeel evaluation {evaluation.name}", blueprint, lambda stream: log_evaluation(stream, evaluation))
