"""A planner evaluation's folder as a Rerun recording: every run's scene, path, plans and signals.

:func:`record_evaluation` reads what :func:`drivefeel.experiments.suite.write_suite` wrote (``summary.json``,
``report.md``, ``logs/<run>.parquet``, ``horizons/<run>.parquet``), checks all of it before it
writes anything, and logs it in the layout of :mod:`review` (recording id
``evaluation:<folder name>``). Each run's scene is rebuilt from its bundled scenario with the
weights it ran with, so the field drawn is the planner's own: ``S * obstacle field + L * road
field`` through :mod:`planner.fields`.

A simulation's folder (``drivefeel simulate``: ``log.parquet``, ``horizons.parquet``,
``summary.json`` at its root) is read the same way, as one run named after its scenario.

The blueprint groups the runs as the suite's tables do (A vs B per scenario, the S sweep per
horizon, the speeds, the double obstacle; a simulation is one group): a tab per group, each with
its scenes from above framed on the manoeuvre (:func:`scene_bounds`), its signals with their limits
and its judges with their thresholds, every run of the group overlaid in its own colour
(:func:`run_colours`: planner A blue, planner B orange, the others from a fixed palette, distinct
within a group) and named
in the view's title; no legends. Table 3's variations (``variations/<scenario>.parquet``, kept by
the suite without their logs) get one tab per scenario, not one per loop: every loop's path
(thin, A blue, B orange) over the road and every variation's obstacles, its a_y and lateral
jerk, and the report's paired differences B - A. Choices the layout leaves open:

- the field's heat map is coloured on a log scale, ``log10(1 + value)`` from 0 to
  ``log10(1 + S_max / xi)``, the highest obstacle peak of the recording's runs: the obstacle field
  peaks at ``1 / xi`` and falls off as an inverse square, so a linear scale shows one bright spot;
  one scale for every run keeps the S sweep's runs comparable. It lies at z = -0.05 m, under the
  lines. It is drawn on straight roads only (the fields are the planner's on a straight frame);
- a straight road's scene is logged a second time under :data:`LATERAL_ROOT` (y scaled by
  :data:`LATERAL_SCALE`, boxes included), shown as the group's "lateral ×5" view;
- ``/runs/<run>/limits/<column>`` holds two scalars per row, ``[+limit, -limit]``, at the log's
  first and last time: two series from one entity; ``/comfort_limits/<check>`` and
  ``/settling_limits/lateral_offset_m`` likewise, over every run's times;
- every temporal entity is on ``time`` and, where the run has an obstacle in its lane, on
  :data:`DISTANCE_TIMELINE` (the car's front past that obstacle's near face along the lane's
  reference line, :func:`past_first_obstacle_m`);
- the heat map is logged once per scenario and S and L (``/fields/<scenario>_S<S>_L<L>``),
  over the framed manoeuvres of the runs that share it and :data:`FIELD_MARGIN_M` more: beyond
  them the field is the road's, the same at every x;
- the car's footprint is logged at every log row (50 Hz; a few hundred rows a run need no
  decimation), as a box 1.5 m high standing on the plane, as are the obstacles; its stretched
  copy only at the rows where the planner solved (10 Hz), as its plans are.
"""

from __future__ import annotations

import dataclasses
import json
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from drivefeel.experiments.judges import (
    NUPLAN_COMFORT,
    SETTLED_OFFSET_M,
    nuplan_signals,
)
from drivefeel.review.recording import (
    DISTANCE_TIMELINE,
    FRAMED_OFFSET_M,
    LABEL_RGB,
    LATERAL_ROOT,
    LATERAL_SCALE,
    TIMELINE,
    ReviewError,
    colormap_rgb,
    framed_eye,
    grid_mesh,
    index_columns,
    log_lateral_root,
    manoeuvre_bounds,
    marker_style,
    past_obstacle_cm,
    send_series,
    series_style,
    series_view,
    write_recording,
)
from foundation.catalog import EvaluationFolder, LoopRunFolder
from foundation.files import read_parquet_metadata
from planner import fields
from planner.fields import FieldSettings
from planner.reference import ReferencePath
from planner.scenario import (
    Road,
    Scenario,
    ScenarioError,
    Weights,
    load_bundled,
)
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
LOG_COLUMNS = ("t_s", "x_m", "y_m", "psi_rad", "ax_mps2", "ay_mps2", "lateral_jerk_mps3", "yaw_rate_radps", "sideslip_rad", "steer_rad", "plan_solve_s")
#: Columns each horizons table must have.
HORIZON_COLUMNS = ("plan", "t_s", "k", "x_m", "y_m", "accepted")
#: Heat-map grid spacing along x and across (m): the field changes over the footprint's half-width across, its half-length along.
FIELD_STEP_M = (0.5, 0.1)
#: The heat map's height: under the road's lines and the path, so they draw on top of it.
FIELD_Z_M = -0.05
#: Half the height of the car's and the obstacles' boxes (m); from above only the footprint shows.
BOX_HALF_HEIGHT_M = 0.75
#: How far the heat map reaches beyond the framed manoeuvre along the road (m): the framing's margin and more.
FIELD_MARGIN_M = 20.0
#: Colours (RGB): planners A and B as in the report's figures (tab:blue, tab:orange); other runs
#: take the palette's colours in turn (tab10 without blue and orange), named in the views' titles.
RUN_RGB = {"A": (31, 119, 180), "B": (255, 127, 14)}
PLANNER_SHADES = {"A": (("blue", RUN_RGB["A"]), ("dark blue", (23, 63, 120))), "B": (("orange", RUN_RGB["B"]), ("dark orange", (178, 80, 0)))}
PALETTE = {"green": (44, 160, 44), "red": (214, 39, 40), "purple": (148, 103, 189), "brown": (140, 86, 75), "pink": (227, 119, 194), "grey": (127, 127, 127), "olive": (188, 189, 34), "cyan": (23, 190, 207)}
ROAD_EDGE_RGB, LANE_BOUNDARY_RGB, LANE_CENTRE_RGB = (235, 235, 235), (170, 170, 170), (120, 120, 120)
OBSTACLE_RGB, MOVING_RGB, NEUTRAL_POINT_RGB, LIMIT_RGB = (128, 128, 128), (200, 80, 200), (190, 190, 190), (150, 150, 150)
ACCEPTED_RGB, REJECTED_RGB = (0, 200, 255), (255, 0, 255)
LAST_POINT_RGB = {"psychological": (148, 103, 189), "physical": (23, 190, 207)}
#: The judges' series per run (``/runs/<run>/judges/<name>``): nuPlan's six signals and the offset from the lane's centre.
JUDGE_SERIES = (*(check.name for check in NUPLAN_COMFORT), "lateral_offset_m")

_RULE_FOLDER = "evaluation_folder"


@dataclass(frozen=True)
class Run:
    """One closed loop of the folder: its scenario (with the weights it ran with), log, plans and summary."""

    scenario: Scenario
    log: pd.DataFrame
    horizons: pd.DataFrame
    summary: dict


@dataclass(frozen=True)
class Evaluation:
    """What a recording is made from: the folder's report, runs, vehicle and planner settings.

    ``limits`` maps each of :data:`LIMITS` to its value; ``groups`` the tabs' titles to their runs;
    ``notes`` are told in the info document.
    """

    name: str
    report: str
    runs: dict[str, Run]
    vehicle: VehicleParams
    field_settings: FieldSettings
    limits: dict[str, float]
    notes: tuple[str, ...]
    groups: dict[str, tuple[str, ...]]
    planners: dict[str, str]  # the A/B table's runs: planner A or B
    varied: dict[str, "Varied"] = dataclasses.field(default_factory=dict)


@dataclass(frozen=True)
class Varied:
    """One scenario's Table 3 variations (``variations/<scenario>.parquet``): each closed loop as a
    :class:`Run` without plans or summary, by (variation, planner), and the report's paired
    differences (``table3``) with each loop's judged figures (``figures``)."""

    runs: dict[tuple[int, str], Run]
    table3: pd.DataFrame
    figures: pd.DataFrame


def _key(path: Path, document: dict, dotted: str):
    """``document``'s value at ``a.b.c``, or a ReviewError naming the file and the key."""
    value = document
    for part in dotted.split("."):
        if not isinstance(value, dict) or part not in value:
            raise ReviewError(f"{path}: {dotted} missing (rule: summary_keys) — the folder is not one drivefeel evaluate or simulate writes")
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


def _summary(path: Path, missing: str) -> dict:
    if not path.is_file():
        raise ReviewError(f"{path}: missing (rule: {_RULE_FOLDER}) — {missing}")
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        raise ReviewError(f"{path}: not JSON ({error}) (rule: json)") from None


def _log(path: Path) -> pd.DataFrame:
    log = _table(path, LOG_COLUMNS)
    if "label" in log.columns and not set(log["label"]) <= set(LABEL_RGB):
        raise ReviewError(f"{path}: label: {sorted(set(log['label']) - set(LABEL_RGB))} not one of {', '.join(LABEL_RGB)} (rule: labels)")
    return log


def _vehicle_and_settings(summary_path: Path, summary: dict, planner_key: str, notes: list[str]) -> tuple[VehicleParams, FieldSettings, dict[str, float]]:
    try:
        field_settings = FieldSettings(**_key(summary_path, summary, f"{planner_key}.fields"))
    except (TypeError, ValueError) as error:
        raise ReviewError(f"{summary_path}: {planner_key}.fields: {error} (rule: field_settings)") from None
    try:
        name = _key(summary_path, summary, "provenance.vehicle")
    except ReviewError:
        name = None
    if name not in PRESETS:
        notes.append(f"The folder's vehicle {name!r} is not a preset; the scenes use the default, {DEFAULT_PRESET}.")
        name = DEFAULT_PRESET
    car = vehicle(name)
    limits = {column: car.max_steer_rad if key == "max_steer_rad" else _number(summary_path, summary, f"{planner_key}.{key}") for column, key in LIMITS.items()}
    return car, field_settings, limits


def suite_groups(tables: dict, runs: dict[str, Run]) -> dict[str, tuple[str, ...]]:
    """The suite's runs as its tables group them: A vs B per scenario, the S sweep per horizon,
    the speeds, the double obstacle; a run no table names gets a group of its own."""
    groups: dict[str, tuple[str, ...]] = {}
    for scenario, rows in pd.DataFrame(tables.get("ab", [])).groupby("scenario", sort=False) if tables.get("ab") else ():
        groups[f"A vs B, {scenario}"] = tuple(rows["run"])
    for horizon, rows in pd.DataFrame(tables.get("s_sweep", [])).groupby("horizon_s", sort=False) if tables.get("s_sweep") else ():
        groups[f"S sweep, horizon {horizon:g} s"] = tuple(rows["run"])
    speeds = [row["scenario"] for row in tables.get("speeds", [])]
    if speeds:
        by_scenario = {}
        for scenario in speeds:  # the speed's run: the one named after its scenario, else B's (the suite runs B's scenario once)
            named = [name for name, run in runs.items() if run.scenario.name == scenario]
            if named:
                by_scenario[scenario] = scenario if scenario in runs else "B" if "B" in named else named[0]
        groups["speeds " + ", ".join(f"{runs[by_scenario[s]].scenario.ego.speed_mps * 3.6:.0f}" for s in speeds if s in by_scenario) + " km/h"] = tuple(by_scenario[s] for s in speeds if s in by_scenario)
    if "double_obstacle" in runs:
        groups["double obstacle"] = ("double_obstacle",)
    grouped = {run for members in groups.values() for run in members}
    groups |= {name: (name,) for name in runs if name not in grouped}
    return {title: tuple(r for r in members if r in runs) for title, members in groups.items() if any(r in runs for r in members)}


def load_evaluation(folder: Path | str) -> Evaluation:
    """Read and check an evaluation folder (or a simulation's, :func:`load_simulation`); every
    problem is a ReviewError naming the file, key and rule."""

    folder = Path(folder)
    if LoopRunFolder(folder).log.is_file():
        return load_simulation(folder)
    summary_path = EvaluationFolder(folder).summary
    summary = _summary(summary_path, "run drivefeel evaluate first")
    report_path = EvaluationFolder(folder).report
    if not report_path.is_file():
        raise ReviewError(f"{report_path}: missing (rule: {_RULE_FOLDER}) — run drivefeel evaluate again")
    notes: list[str] = []
    car, field_settings, limits = _vehicle_and_settings(summary_path, summary, "settings.loop.planner", notes)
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
        log = _log(EvaluationFolder(folder).log(run))
        horizons = _table(EvaluationFolder(folder).horizons(run), HORIZON_COLUMNS).sort_values(["plan", "k"], kind="stable")
        runs[run] = Run(scenario, log, horizons, _key(summary_path, summary, f"runs.{run}"))
    tables = summary.get("tables", {})
    varied = {scenario: load_varied(EvaluationFolder(folder), scenario, pd.DataFrame(rows)) for scenario, rows in pd.DataFrame(tables.get("table3", [])).groupby("scenario", sort=False)} if tables.get("table3") else {}
    return Evaluation(folder.resolve().name, report_path.read_text(encoding="utf-8"), runs, car, field_settings, limits, tuple(notes), suite_groups(tables, runs), ab_planners(tables), varied)


def load_varied(folder: EvaluationFolder, scenario: str, table3: pd.DataFrame) -> Varied:
    """A scenario's Table 3 variations, each loop's scenario the bundled one with the variation's obstacles."""
    from planner.scenario import StaticObstacle

    path = folder.variations(scenario)
    traces = _table(path, ("variation", "planner", "t_s", "x_m", "y_m", "ay_mps2", "lateral_jerk_mps3"))
    obstacles = read_parquet_metadata(path).get("obstacles")
    if not isinstance(obstacles, list):
        raise ReviewError(f"{path}: the schema's metadata has no obstacles (rule: variation_obstacles) — run drivefeel evaluate again")
    try:
        base = load_bundled(scenario)
        drawn = [dataclasses.replace(base, obstacles=tuple(StaticObstacle(**o) for o in moved)) for moved in obstacles]
    except (ScenarioError, TypeError) as error:
        raise ReviewError(f"{path}: metadata obstacles or scenario {scenario!r}: {error} (rule: variation_obstacles)") from None
    runs = {}
    for (variation, planner), log in traces.groupby(["variation", "planner"], sort=True):
        if not 0 <= variation < len(drawn):
            raise ReviewError(f"{path}: variation {variation} has no obstacles in the metadata ({len(drawn)} variations) (rule: variation_obstacles)")
        runs[(int(variation), str(planner))] = Run(drawn[variation], log.astype({c: float for c in log.columns if c not in ("variation", "planner")}).reset_index(drop=True), pd.DataFrame(columns=list(HORIZON_COLUMNS)), {})
    return Varied(runs, table3.reset_index(drop=True), _table(folder.variation_judges(scenario), ("variation", "planner")))


def load_simulation(folder: Path | str) -> Evaluation:
    """Read and check a ``drivefeel simulate`` folder: one run, named after its scenario.

    The scenario is the one ``provenance.scenario`` names (bundled, or the TOML file, as
    ``simulate`` resolved it) with its own weights: ``[planner]`` overrides the run had are not
    applied again, so a heat map of an overridden S or L is the scenario's (the info says so).
    """
    from drivefeel.experiments.closedloop import format_summary, resolve_scenario

    folder = LoopRunFolder(Path(folder))
    summary = _summary(folder.summary, "run drivefeel simulate first")
    notes = ["The field is drawn with the scenario's own weights S and L (a simulation's summary does not record [planner] overrides)."]
    car, field_settings, limits = _vehicle_and_settings(folder.summary, summary, "settings.planner", notes)
    source = _key(folder.summary, summary, "provenance.scenario")
    try:
        scenario = resolve_scenario(str(source))
    except ScenarioError as error:
        raise ReviewError(f"{folder.summary}: provenance.scenario: {error.message} (rule: known_scenario)") from None
    horizons = _table(folder.horizons, HORIZON_COLUMNS).sort_values(["plan", "k"], kind="stable")
    name = scenario.name
    try:
        told = format_summary(summary)
    except (KeyError, TypeError, ValueError):  # an older summary: the judges' table still tells the run
        told = f"outcome {summary.get('outcome')}"
    report = "\n".join([f"# Simulation {name}", "", f"Scenario `{source}`.", "", "```", told, "```", ""])
    return Evaluation(folder.root.resolve().name, report, {name: Run(scenario, _log(folder.log), horizons, summary)}, car, field_settings, limits, tuple(notes), {name: (name,)}, {})


def is_straight(road: Road) -> bool:
    """Whether the road runs straight along x (every line at one y): the field and the lateral ×5 view need that."""
    lines = [road.right_edge_xy_m, road.left_edge_xy_m, *(lane.centre_xy_m for lane in road.lanes)]
    return all(np.ptp(np.asarray(line, float)[:, 1]) < 1e-9 for line in lines)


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


def first_obstacle(scenario: Scenario, car: VehicleParams, frame: ReferencePath):
    """The first static obstacle ahead of the start that a car on the lane's centre line would
    touch, with its near face's arc length on ``frame``; None when there is none."""
    start, _ = frame.to_frenet(scenario.ego.x_m, scenario.ego.y_m)
    ahead = []
    for o in scenario.obstacles:
        s, d = frame.to_frenet(o.x_m, o.y_m)
        if s > start and abs(float(d)) < (o.width_m + car.width_m) / 2:
            ahead.append((float(s) - o.length_m / 2, o))
    return min(ahead, key=lambda pair: pair[0]) if ahead else None


def past_first_obstacle_m(run: Run, car: VehicleParams, frame: ReferencePath, t_s) -> np.ndarray | None:
    """How far the car's front is past the first obstacle's near face (:func:`first_obstacle`)
    along ``frame`` at the times ``t_s`` (negative before it), or None without one."""
    found = first_obstacle(run.scenario, car, frame)
    if found is None:
        return None
    s, _ = frame.to_frenet(run.log["x_m"].to_numpy(float), run.log["y_m"].to_numpy(float))
    return np.interp(np.asarray(t_s, float), run.log["t_s"].to_numpy(float), s + car.length_m / 2 - found[0])


def last_points_xy(run: Run, car: VehicleParams, frame: ReferencePath) -> dict[str, tuple[float, float]]:
    """Where on the lane's centre line the car's front is at each last point to steer the run's
    summary gives (its distance before the first obstacle's near face)."""
    found = first_obstacle(run.scenario, car, frame)
    points = {}
    for point in ("psychological", "physical"):
        metres = run.summary.get(f"{point}_last_point_m")
        if found is not None and metres is not None:
            x, y = frame.to_cartesian(found[0] - metres, 0.0)
            points[point] = (float(x), float(y))
    return points


def moving_boxes(run: Run, t_s: np.ndarray) -> tuple[list[int], np.ndarray, np.ndarray, np.ndarray]:
    """The moving obstacles present at each of ``t_s``: how many per time, their centres, half sizes and quaternions."""
    lengths, centres, halves, yaws = [], [], [], []
    for t in t_s:
        here = [o for o in run.scenario.moving if bool(o.trajectory.present(t))]
        lengths.append(len(here))
        for o in here:
            x, y, psi = o.trajectory.pose_at(t)
            centres.append((float(x), float(y), BOX_HALF_HEIGHT_M))
            halves.append((o.length_m / 2, o.width_m / 2, BOX_HALF_HEIGHT_M))
            yaws.append(float(psi))
    return lengths, np.reshape(centres, (-1, 3)), np.reshape(halves, (-1, 3)), yaw_quaternions(yaws)


def scene_bounds(evaluation: Evaluation, runs: tuple[str, ...], edges: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """What a group's scene is framed on: where its cars are more than :data:`FRAMED_OFFSET_M` off
    their lane's centre, the obstacles (static, and moving ones while a car is off centre) and
    the last points to steer; the whole paths where no car left its lane's centre. With
    ``edges``, a straight road's width too (not in the stretched view: five road widths would
    set its height)."""
    return runs_bounds([evaluation.runs[name] for name in runs], evaluation.vehicle, edges)


def runs_bounds(runs: list[Run], car: VehicleParams, edges: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """:func:`scene_bounds` of these runs."""
    chosen, everything = [], []
    for run in runs:
        log = run.log
        xy = log[["x_m", "y_m"]].to_numpy(float)
        everything.append(xy)
        off = np.abs(run.scenario.ego_lane.lateral_offset_m(xy[:, 0], xy[:, 1])) > FRAMED_OFFSET_M
        chosen.append(xy[off])
        if off.any():
            x0, x1 = xy[off, 0].min(), xy[off, 0].max()
            for o in run.scenario.obstacles:
                corners = np.asarray(o.polygon.exterior.coords)
                if corners[:, 0].max() >= x0 - 30.0 and corners[:, 0].min() <= x1 + 30.0:
                    chosen.append(corners)
            _, centres, _, _ = moving_boxes(run, log["t_s"].to_numpy(float)[off][::10])
            chosen.append(centres[:, :2])
        chosen.append(np.reshape(list(last_points_xy(run, car, run.scenario.frame).values()), (-1, 2)))
    low, high = manoeuvre_bounds(np.vstack(chosen), np.vstack(everything))
    straight = [run.scenario for run in runs if is_straight(run.scenario.road)]
    if edges and len(straight) == len(runs):  # and the road from edge to edge: where the car could have gone
        edges = np.array([road_edges_y_m(scenario) for scenario in straight])
        low[1], high[1] = min(low[1], edges.min()), max(high[1], edges.max())
    return low, high


def ab_planners(tables: dict) -> dict[str, str]:
    """The runs of the A/B table and their planner, A or B."""
    return {row["run"]: "A" if str(row["planner"]).startswith("A") else "B" for row in tables.get("ab", [])}


def run_colours(evaluation: Evaluation) -> dict[str, tuple[str, tuple[int, int, int]]]:
    """Each run's colour and its name, distinct within every group: the A/B table's planner A blue
    and B orange (darker in its second and later pairs, so that two B runs in the speeds' tab
    differ); the other runs the palette's, the i-th of a group its i-th colour unless taken (the
    two sweeps' runs of one S share a colour)."""
    colours: dict[str, tuple[str, tuple[int, int, int]]] = {}
    seen = {"A": 0, "B": 0}
    for name, planner in evaluation.planners.items():
        shades = PLANNER_SHADES[planner]
        colours[name] = shades[min(seen[planner], len(shades) - 1)]
        seen[planner] += 1
    names = list(PALETTE)
    for runs in evaluation.groups.values():
        taken = {colours[r][0] for r in runs if r in colours}
        for i, run in enumerate(runs):
            if run not in colours:
                free = [n for n in names[i:] + names[:i] if n not in taken] or names
                colours[run] = (free[0], PALETTE[free[0]])
                taken.add(free[0])
    return colours


def _rgb_column(rgb: tuple[int, int, int], n: int) -> np.ndarray:
    return np.tile(np.asarray(rgb, np.uint8), (n, 1))


def judges_markdown(title: str, evaluation: Evaluation, runs: tuple[str, ...]) -> str:
    """A group's judges, one row per run: nuPlan's six checks (peak, passed), settling and weave, onsets."""
    def number(value, digits: int = 2) -> str:
        return "–" if value is None else f"{value:.{digits}f}"

    checks = [check.name for check in NUPLAN_COMFORT]
    lines = [f"# Judges: {title}", "", "nuPlan's comfort checks (peak; ✗ where outside the bound), bounds: " + ", ".join(f"{c.name} {c.low:g}..{c.high:g} {c.unit}" for c in NUPLAN_COMFORT) + ".", ""]
    lines += ["| run | " + " | ".join(checks) + " | comfortable | settling (s) | RMS a_y last 3 s (m/s²) | crossings after return | manoeuvre onset (m) | psychological / physical last point (m) |"]
    lines += ["| " + " | ".join(["---"] * (len(checks) + 7)) + " |"]
    for name in runs:
        summary = evaluation.runs[name].summary
        judged = summary.get("judges", {})
        nuplan = judged.get("nuplan", {}).get("checks", {})
        cells = [f"{number(nuplan[c]['peak'])}{'' if nuplan[c]['passed'] else ' ✗'}" if c in nuplan else "–" for c in checks]
        lines.append(f"| {name} | " + " | ".join(cells) + f" | {'yes' if judged.get('nuplan', {}).get('comfortable') else 'no'} | {number(judged.get('settling_s'))} | {number(judged.get('rms_ay_last_3s_mps2'), 3)} | {judged.get('offset_crossings_after_return', '–')} | {number(judged.get('manoeuvre_onset_m'))} | {number(summary.get('psychological_last_point_m'))} / {number(summary.get('physical_last_point_m'))} |")
    return "\n".join(lines) + "\n"


def field_entity(run: Run) -> str:
    """Where a run's heat map is: one per scenario and S and L, shared by the runs that have the same (A and B, the two horizons' sweeps)."""
    w = run.scenario.weights
    return f"/fields/{group_key(f'{run.scenario.name} S{w.S:g} L{w.L:g}')}"


def log_fields(stream, evaluation: Evaluation) -> None:
    """The heat map of every straight-road scenario and S and L, over the framed manoeuvres of its runs and :data:`FIELD_MARGIN_M` more."""
    spans: dict[str, tuple[Run, float, float]] = {}
    for name, run in evaluation.runs.items():
        if is_straight(run.scenario.road):
            low, high = scene_bounds(evaluation, (name,))
            entity = field_entity(run)
            _, x0, x1 = spans.get(entity, (run, np.inf, -np.inf))
            spans[entity] = (run, min(x0, float(low[0]) - FIELD_MARGIN_M), max(x1, float(high[0]) + FIELD_MARGIN_M))
    top = field_top(evaluation)
    for entity, (run, x0, x1) in spans.items():
        x, y = field_axes(run.scenario, (x0, x1))
        stream.log(entity, grid_mesh(x, y, field_rgb(cost_field(run.scenario, evaluation.vehicle, evaluation.field_settings, x, y), top), z=FIELD_Z_M), static=True)


def log_run(stream, name: str, run: Run, evaluation: Evaluation, rgb: tuple[int, int, int]) -> None:
    """Log one run under ``/runs/<name>`` (and its scene under :data:`LATERAL_ROOT` on a straight road): scene, path, car, plans, signals, limits and judges."""
    import rerun as rr

    root, log, car = f"/runs/{name}", run.log, evaluation.vehicle
    scenes = ("", LATERAL_ROOT) if is_straight(run.scenario.road) else ("",)
    frame = run.scenario.frame
    t_log = log["t_s"].to_numpy(float)

    def past_cm(t_s):
        past = past_first_obstacle_m(run, car, frame, t_s)
        return None if past is None else past_obstacle_cm(past)

    stream.log(root, rr.ViewCoordinates.FLU, static=True)
    strips, colours = road_strips(run.scenario.road)
    centres = [plane(*np.asarray(lane.centre_xy_m, float).T) for lane in run.scenario.road.lanes]
    obstacles = run.scenario.obstacles
    plan_times, plans, accepted = horizon_strips(run.horizons)
    plan_rgb = np.where(accepted[:, None], np.asarray(ACCEPTED_RGB, np.uint8), np.asarray(REJECTED_RGB, np.uint8))
    lengths, moving_centres, moving_halves, moving_yaws = moving_boxes(run, t_log)
    last_points = last_points_xy(run, car, frame)
    path = plane(log["x_m"], log["y_m"])
    for scene in scenes:
        at = f"{scene}{root}"
        stream.log(f"{at}/scene/road", rr.LineStrips3D(strips, colors=colours), static=True)
        stream.log(f"{at}/scene/lanes", rr.LineStrips3D(centres, colors=[LANE_CENTRE_RGB] * len(centres)), static=True)
        if obstacles:
            stream.log(
                f"{at}/scene/obstacles",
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
        if run.scenario.moving:
            stream.send_columns(f"{at}/scene/moving", indexes=index_columns(t_log, past_cm(t_log)), columns=rr.Boxes3D.columns(centers=moving_centres, half_sizes=moving_halves, quaternions=moving_yaws, colors=_rgb_column(MOVING_RGB, len(moving_centres)), fill_mode=[rr.components.FillMode.Solid] * len(moving_centres)).partition(lengths))
        if last_points:
            stream.log(f"{at}/last_points", rr.Points3D([(x, y, 0.0) for x, y in last_points.values()], colors=[LAST_POINT_RGB[p] for p in last_points], labels=[f"{name}: {p} last point to steer" for p in last_points], show_labels=False, radii=rr.components.Radius.ui_points(7.0)), static=True)
        stream.log(f"{at}/path", rr.LineStrips3D([path], colors=[rgb]), static=True)
        rows = np.arange(len(log)) if not scene else np.flatnonzero(log["plan_solve_s"].notna().to_numpy())  # the stretched copy at the planner's rate
        stream.send_columns(
            f"{at}/car",
            indexes=index_columns(t_log[rows], None if past_cm(t_log) is None else past_cm(t_log)[rows]),
            columns=rr.Boxes3D.columns(
                centers=plane(log["x_m"].to_numpy()[rows], log["y_m"].to_numpy()[rows], BOX_HALF_HEIGHT_M),
                half_sizes=np.tile([car.length_m / 2, car.width_m / 2, BOX_HALF_HEIGHT_M], (len(rows), 1)),
                quaternions=yaw_quaternions(log["psi_rad"].to_numpy()[rows]),
                colors=_rgb_column(rgb, len(rows)),
            ),
        )
        stream.send_columns(f"{at}/horizon", indexes=index_columns(plan_times, past_cm(plan_times)), columns=rr.LineStrips3D.columns(strips=plans, colors=plan_rgb))
    points_rgb = np.array([LABEL_RGB[label] for label in log["label"]], np.uint8) if "label" in log.columns else _rgb_column(NEUTRAL_POINT_RGB, len(log))
    stream.log(f"{root}/path_points", rr.Points3D(path, colors=points_rgb, radii=0.1), static=True)
    t0, t1 = float(log["t_s"].iloc[0]), float(log["t_s"].iloc[-1])
    for column, legend in SIGNALS.items():
        t, values = signal_values(log, column)
        send_series(stream, f"{root}/signals/{column}", t, values, past_cm(t))
        series_style(stream, f"{root}/signals/{column}", f"{name} {legend}", rgb)
        if column in LIMITS:
            limit = evaluation.limits[column]
            send_series(stream, f"{root}/limits/{column}", [t0, t1], [[limit, -limit], [limit, -limit]], past_cm([t0, t1]))
            series_style(stream, f"{root}/limits/{column}", [f"{name} +limit", f"{name} -limit"], [LIMIT_RGB, LIMIT_RGB])
    judged = nuplan_signals(log)
    grid = judged["t_s"].to_numpy(float)
    for check in NUPLAN_COMFORT:
        send_series(stream, f"{root}/judges/{check.name}", grid, judged[check.name].to_numpy(float), past_cm(grid))
        series_style(stream, f"{root}/judges/{check.name}", f"{name} nuPlan {check.name} ({check.unit})", rgb)
    offset = run.scenario.ego_lane.lateral_offset_m(log["x_m"].to_numpy(float), log["y_m"].to_numpy(float))
    send_series(stream, f"{root}/judges/lateral_offset_m", t_log, offset, past_cm(t_log))
    series_style(stream, f"{root}/judges/lateral_offset_m", f"{name} offset from the lane's centre (m)", rgb)
    settling_s = run.summary.get("judges", {}).get("settling_s")
    if settling_s is not None:
        entity = f"{root}/judges/settled"
        marker_style(stream, entity, f"{name} settled from {settling_s:.2f} s", rgb)
        send_series(stream, entity, [t0 + settling_s], [0.0], past_cm([t0 + settling_s]))
    if last_points:
        for point in last_points:
            metres = run.summary[f"{point}_last_point_m"]
            entity = f"{root}/markers/{point}"
            marker_style(stream, entity, f"{name}: {point} last point to steer, {metres:.2f} m before the obstacle", LAST_POINT_RGB[point])
            stream.send_columns(entity, indexes=[rr.TimeColumn(DISTANCE_TIMELINE, sequence=past_obstacle_cm([-metres]))], columns=rr.Scalars.columns(scalars=[0.0]))


#: The signals of Table 3's variations the recording plots (the suite keeps these, :data:`drivefeel.experiments.suite.VARIATION_COLUMNS`).
VARIED_SIGNALS = {"ay_mps2": "a_y (m/s²)", "lateral_jerk_mps3": "lateral jerk (m/s³)"}
#: The paired differences of the report's Table 3 shown beside the variations.
TABLE3_COLUMNS = ("judge", "n", "mean_a", "mean_b", "mean_diff", "diff_low", "diff_high", "verdict")


def varied_root(scenario: str) -> str:
    return f"/variations/{group_key(scenario)}"


def varied_markdown(scenario: str, varied: Varied) -> str:
    """The report's Table 3 rows of a scenario (B - A with its interval), then each loop's judged figures."""

    def cell(value) -> str:
        return "–" if value is None or (isinstance(value, float) and not np.isfinite(value)) else f"{value:.3f}" if isinstance(value, float) else str(value)

    def rows(table: pd.DataFrame) -> list[str]:
        return ["| " + " | ".join(table.columns) + " |", "| " + " | ".join(["---"] * len(table.columns)) + " |"] + ["| " + " | ".join(cell(v) for v in row) + " |" for row in table.itertuples(index=False)]

    paired = varied.table3[[c for c in TABLE3_COLUMNS if c in varied.table3.columns]]
    count = len({v for v, _ in varied.runs})
    lines = [f"# Table 3 variations, {scenario}", "", f"A and B on the same {count} variations; B - A paired, mean with its bootstrap interval (the report's Table 3).", "", *rows(paired), "", "## Each loop's judged figures", "", *rows(varied.figures)]
    return "\n".join(lines) + "\n"


def log_varied(stream, scenario: str, varied: Varied, car: VehicleParams) -> None:
    """A scenario's Table 3 variations under :func:`varied_root` (the scene again under
    :data:`LATERAL_ROOT` on a straight road): the road once, every variation's obstacles as
    outlines, every loop's path as a thin line, its a_y and lateral jerk, and the judges' table."""
    import rerun as rr

    root = varied_root(scenario)
    first = next(iter(varied.runs.values()))
    scenes = ("", LATERAL_ROOT) if is_straight(first.scenario.road) else ("",)
    strips, colours = road_strips(first.scenario.road)
    drawn = {v: run.scenario.obstacles for (v, _), run in varied.runs.items()}
    boxes = [o for obstacles in drawn.values() for o in obstacles]
    for scene in scenes:
        stream.log(f"{scene}{root}/scene/road", rr.LineStrips3D(strips, colors=colours), static=True)
        if boxes:
            stream.log(f"{scene}{root}/scene/obstacles", rr.Boxes3D(centers=[(o.x_m, o.y_m, BOX_HALF_HEIGHT_M) for o in boxes], half_sizes=[(o.length_m / 2, o.width_m / 2, BOX_HALF_HEIGHT_M) for o in boxes], quaternions=yaw_quaternions([o.psi_rad for o in boxes]), colors=[OBSTACLE_RGB] * len(boxes)), static=True)
        for (variation, planner), run in varied.runs.items():
            path = plane(run.log["x_m"], run.log["y_m"])
            stream.log(f"{scene}{root}/scene/paths/{planner}/v{variation}", rr.LineStrips3D([path], colors=[RUN_RGB[planner]], radii=rr.components.Radius.ui_points(1.0)), static=True)
    for (variation, planner), run in varied.runs.items():
        t = run.log["t_s"].to_numpy(float)
        past = past_first_obstacle_m(run, car, run.scenario.frame, t)
        for column, legend in VARIED_SIGNALS.items():
            entity = f"{root}/signals/{column}/{planner}/v{variation}"
            send_series(stream, entity, t, run.log[column].to_numpy(float), None if past is None else past_obstacle_cm(past))
            series_style(stream, entity, f"{planner} variation {variation} {legend}", RUN_RGB[planner])
    stream.log(f"{root}/judges", rr.TextDocument(varied_markdown(scenario, varied), media_type=rr.MediaType.MARKDOWN), static=True)


def varied_tab(scenario: str, varied: Varied, car: VehicleParams):
    """A scenario's variations tab: the paths from above (lateral ×5 on a straight road, and true
    scale) framed on every loop's manoeuvre, over a_y and lateral jerk and the judges' table."""
    import rerun.blueprint as rrb

    root, title = varied_root(scenario), f"Table 3 variations, {scenario}"
    runs = list(varied.runs.values())
    count = len({v for v, _ in varied.runs})
    key = f"{count} variations, A blue, B orange"
    scenes = []
    if is_straight(runs[0].scenario.road):
        scenes.append(rrb.Spatial3DView(origin="/", contents=[f"{LATERAL_ROOT}{root}/scene/**"], name=f"{title}, lateral ×{LATERAL_SCALE:g}: {key}", eye_controls=framed_eye(*runs_bounds(runs, car), LATERAL_SCALE), line_grid=False))
    scenes.append(rrb.Spatial3DView(origin="/", contents=[f"{root}/scene/**"], name=f"{title}, true scale: {key}", eye_controls=framed_eye(*runs_bounds(runs, car, edges=True)), line_grid=False))
    plots = [series_view(f"{legend}, {title}: {key}", [f"{root}/signals/{column}/**"]) for column, legend in VARIED_SIGNALS.items()]
    below = rrb.Horizontal(rrb.Vertical(*plots), rrb.TextDocumentView(origin=f"{root}/judges", name=f"judges, {title}"), column_shares=[2, 1])
    return rrb.Vertical(rrb.Horizontal(*scenes), below, row_shares=[0.45, 0.55], name=title)


def log_evaluation(stream, evaluation: Evaluation) -> None:
    """Log the whole evaluation: the info document, every run, the judges' bounds and each group's judges."""
    import rerun as rr

    text = "\n\n".join([*evaluation.notes, evaluation.report]) if evaluation.notes else evaluation.report
    stream.log("/evaluation/info", rr.TextDocument(text, media_type=rr.MediaType.MARKDOWN), static=True)
    stream.log("/", rr.ViewCoordinates.FLU, static=True)
    log_lateral_root(stream)
    log_fields(stream, evaluation)
    colours = run_colours(evaluation)
    spans_t, spans_past = [], []
    for name, run in evaluation.runs.items():
        log_run(stream, name, run, evaluation, colours[name][1])
        t = run.log["t_s"].to_numpy(float)
        spans_t += [t[0], t[-1]]
        past = past_first_obstacle_m(run, evaluation.vehicle, run.scenario.frame, t[[0, -1]])
        if past is not None:
            spans_past += list(past)
    t_span = [min(spans_t), max(spans_t)]
    past_span = past_obstacle_cm([min(spans_past), max(spans_past)]) if spans_past else None
    bounds = [(f"/comfort_limits/{c.name}", c.low, c.high, f"nuPlan bound, {c.unit}") for c in NUPLAN_COMFORT]
    bounds.append(("/settling_limits/lateral_offset_m", -SETTLED_OFFSET_M, SETTLED_OFFSET_M, "settled band, m"))
    for entity, low, high, what in bounds:
        send_series(stream, entity, t_span, [[high, low], [high, low]], past_span)
        series_style(stream, entity, [f"{what} {high:+g}", f"{what} {low:+g}"], [LIMIT_RGB, LIMIT_RGB])
    for title, runs in evaluation.groups.items():
        stream.log(f"/groups/{group_key(title)}/judges", rr.TextDocument(judges_markdown(title, evaluation, runs), media_type=rr.MediaType.MARKDOWN), static=True)
    for scenario, varied in evaluation.varied.items():
        log_varied(stream, scenario, varied, evaluation.vehicle)


def group_key(title: str) -> str:
    """A group's title as an entity path part."""
    return re.sub(r"[^A-Za-z0-9]+", "_", title).strip("_")


def evaluation_blueprint(evaluation: Evaluation):
    """The layout: a tab per group (:attr:`Evaluation.groups`), its scenes from above framed on the
    manoeuvre side by side (lateral ×5 on a straight road, and true scale with the field and the
    points by label) over its signals and, in a second tab, its judges; then the report.

    The plots follow the time panel's timeline: :data:`DISTANCE_TIMELINE` when every run has an
    obstacle in its lane (runs line up on it), else ``time``.
    """
    import rerun.blueprint as rrb

    colours = run_colours(evaluation)
    tabs = []
    for title, runs in evaluation.groups.items():
        key = ", ".join(f"{run} {colours[run][0]}" for run in runs)
        low, high = scene_bounds(evaluation, runs)
        scenes = []
        if all(is_straight(evaluation.runs[r].scenario.road) for r in runs):
            contents = [f"{LATERAL_ROOT}/runs/{r}/**" for r in runs]
            scenes.append(rrb.Spatial3DView(origin="/", contents=contents, name=f"{title}, lateral ×{LATERAL_SCALE:g}: {key}", eye_controls=framed_eye(low, high, LATERAL_SCALE), line_grid=False))
        field = is_straight(evaluation.runs[runs[0]].scenario.road)
        contents = [f"/runs/{r}/**" for r in runs] + ([field_entity(evaluation.runs[runs[0]])] if field else [])
        about = f"; points by label; field of {runs[0]}" if field and len(runs) > 1 else "; points by label"
        scenes.append(rrb.Spatial3DView(origin="/", contents=contents, name=f"{title}, true scale: {key}{about}", eye_controls=framed_eye(*scene_bounds(evaluation, runs, edges=True)), line_grid=False))
        markers = [f"/runs/{r}/markers/{point}" for r in runs for point in ("psychological", "physical")]
        signals = [series_view(f"{legend}, {title}: {key}", [f"/runs/{r}/signals/{column}" for r in runs] + ([f"/runs/{runs[0]}/limits/{column}"] if column in LIMITS else []) + markers) for column, legend in SIGNALS.items()]
        judges = [series_view(f"nuPlan {c.name} ({c.unit}), bound {c.low:g}..{c.high:g}, {title}: {key}", [f"/runs/{r}/judges/{c.name}" for r in runs] + [f"/comfort_limits/{c.name}"]) for c in NUPLAN_COMFORT]
        judges.append(series_view(f"offset from the lane's centre (m), settled band ±{SETTLED_OFFSET_M:g} m, diamonds: settled, {title}: {key}", [f"/runs/{r}/judges/lateral_offset_m" for r in runs] + [f"/runs/{r}/judges/settled" for r in runs] + ["/settling_limits/lateral_offset_m"]))
        below = rrb.Tabs(rrb.Grid(*signals, grid_columns=3, name="signals and limits"), rrb.Horizontal(rrb.Grid(*judges, grid_columns=4), rrb.TextDocumentView(origin=f"/groups/{group_key(title)}/judges", name=f"judges, {title}"), column_shares=[3, 1], name="judges"))
        tabs.append(rrb.Vertical(rrb.Horizontal(*scenes), below, row_shares=[0.45, 0.55], name=title))
    tabs += [varied_tab(scenario, varied, evaluation.vehicle) for scenario, varied in evaluation.varied.items()]
    tabs.append(rrb.TextDocumentView(origin="/evaluation/info", name="report"))
    aligned = all(first_obstacle(run.scenario, evaluation.vehicle, run.scenario.frame) is not None for run in evaluation.runs.values())
    return rrb.Blueprint(rrb.Tabs(*tabs, active_tab=0), rrb.BlueprintPanel(state="collapsed"), rrb.SelectionPanel(state="collapsed"), rrb.TimePanel(state="expanded", timeline=DISTANCE_TIMELINE if aligned else TIMELINE))


def record_evaluation(folder: Path | str, out: Path | str | None = None, simulation: bool = False) -> Path:
    """Record the evaluation (or, with ``simulation`` or a ``log.parquet`` there, the simulation)
    in ``folder`` to ``out`` (default ``<folder>/recording.rrd``) and return its path.

    The folder is read and checked whole before anything is written, so bad input is a
    ReviewError and leaves no file.
    """
    folder = Path(folder)
    evaluation = load_simulation(folder) if simulation else load_evaluation(folder)
    out = EvaluationFolder(folder).recording if out is None else Path(out)
    return write_recording(out, f"evaluation:{evaluation.name}", f"drivefeel evaluation {evaluation.name}", evaluation_blueprint(evaluation), lambda stream: log_evaluation(stream, evaluation))
