"""The closed loop: planner, path tracker and plant, with fallbacks that never crash a run.

In the manner of do-mpc's simulator: the planner (:mod:`planner.mpc_planner`) replans every
``planner_period_s``, from the plan in force's own state at that time while the car is within
the stitching distances of it (trajectory stitching, as Apollo's planner does), else from the
plant's measured state; its predicted path becomes the reference of
the tracker (:mod:`planner.mpc_tracker`), which steers every ``tracker.dt_s``; the plant
(:mod:`vehicle.plant`, CommonRoad's multi-body model by default, single-track as the fast option)
integrates at its own step in between. The plant is not the planner's model: it has nonlinear
tyres (multi-body), a steering actuator with lag and a rate limit, and a speed holder.

A plan is accepted when the solver succeeded and the plan is safe: the vehicle's footprint along
the predicted path touches no obstacle and stays on the road (checked with shapely on the real
footprints, since the planner's own constraints are soft and can be given up under pressure).
Otherwise the loop falls back, and records each fallback with the solver's status and the reason:

``shifted_plan``
    Keep following the last accepted plan, shifted to now, while it still reaches a vehicle
    length ahead of the car and the car could still stop at ``comfortable_brake_mps2`` short of
    the nearest obstacle ahead in its lane one period from now; the planner is asked again at
    every period.
``lane_keeping_brake``
    Otherwise: follow the centre of the lane the car is in and brake, at
    ``comfortable_brake_mps2`` or harder (up to ``max_brake_mps2``) when an obstacle ahead in that
    lane needs it, commanding the plant's deceleration directly. The planner plans at constant
    speed, so braking is final: the run ends when the car is down to ``stop_speed_mps`` (status
    ``stopped``).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import shapely

from drivefeel.experiments import judges
from drivefeel.experiments.settings import LoopSettings
from foundation.catalog import LoopRunFolder
from foundation.files import write_json, write_parquet
from planner.commonroad import read_commonroad
from planner.mpc_planner import PEAK_INDICES, RESCUED, PathPlanner, Plan
from planner.mpc_tracker import PathTracker, ReferencePath
from planner.scenario import (
    Scenario,
    ScenarioError,
    load_bundled,
    load_scenario,
)
from schemas.signals import INDEX_COLUMNS
from vehicle import footprint
from vehicle.conditioning import Conditioning, conditioned, settled_low_pass_samples
from vehicle.indices import (
    DERIVED,
    DerivativeFilter,
    aggregate,
    derivative,
    settled_samples,
)
from vehicle.params import VehicleParams
from vehicle.plant import Plant
from vehicle.steering_point import (
    lateral_offset_needed_m,
    physical_last_point_to_steer_m,
    psychological_last_point_to_steer_m,
)

#: The states of a plan's horizon, in the planner's order (see :mod:`planner.prediction`).
HORIZON_STATES = ("x_m", "y_m", "psi_rad", "vy_mps", "yaw_rate_radps", "steer_rad")
#: Loop modes, in the log's ``mode`` column.
PLAN, SHIFTED_PLAN, LANE_KEEPING_BRAKE = "plan", "shifted_plan", "lane_keeping_brake"
#: A plan whose comfort slack exceeds this (m/s² of lateral acceleration) used more than comfort.
COMFORT_TOLERANCE_MPS2 = 1e-3
#: How a run ended, the summary's ``status``.
COMPLETED, STOPPED = "completed", "stopped"




@dataclass
class LoopResult:
    """A closed-loop run.

    Attributes
    ----------
    log : pandas.DataFrame
        One row per control step: the plant's measured and true signals, the command, the loop's
        mode, and the planner's and tracker's status, iterations and solve times (the planner's
        on the steps where it was asked, NaN between; ``plan_stitched`` is 1 where the plan
        started from the plan in force, 0 where from the measured state).
    horizons : pandas.DataFrame
        Every plan's predicted horizon: ``plan``, ``t_s`` (when it was made), ``k``, ``t_pred_s``,
        :data:`HORIZON_STATES`, ``steer_rate_radps`` (NaN at the last point), ``accepted`` and
        ``stitched`` (the plan started from the plan in force, not from the measured state).
    fallbacks : pandas.DataFrame
        One row per fallback: ``t_s``, ``fallback``, ``status`` (the solver's), ``reason``.
    summary : dict
        :func:`summarise`'s one-screen summary.
    """

    log: pd.DataFrame
    horizons: pd.DataFrame
    fallbacks: pd.DataFrame
    summary: dict


def _reference(x: np.ndarray, y: np.ndarray, tangent: np.ndarray) -> ReferencePath:
    """A tracker reference through the points with the given tangent; the curvature is its
    derivative along the path."""
    s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(y)))])
    return ReferencePath(x, y, tangent, np.gradient(tangent, s))


def polyline_reference(x_m: np.ndarray, y_m: np.ndarray) -> ReferencePath:
    """A tracker reference along a polyline, its tangent from the chords."""
    x, y = np.asarray(x_m, float), np.asarray(y_m, float)
    chord = np.unwrap(np.arctan2(np.diff(y), np.diff(x)))
    return _reference(x, y, np.concatenate([chord[:1], (chord[1:] + chord[:-1]) / 2, chord[-1:]]))


def plan_reference(states: np.ndarray, speed_mps: float) -> ReferencePath:
    """The tracker's reference from a plan's predicted states (:data:`HORIZON_STATES`).

    The path's tangent is the direction of the centre of gravity's velocity, the yaw angle plus
    the sideslip angle, not the yaw angle: at 10 km/h the kinematic sideslip of a lane change
    reaches 0.2 rad, and a tracker told the yaw angle was the tangent steered the wrong way.
    """
    return _reference(states[:, 0], states[:, 1], np.unwrap(states[:, 2] + np.arctan2(states[:, 3], speed_mps)))


def stitched_state(states: np.ndarray, times_s: np.ndarray, elapsed_s: float, measured: np.ndarray, settings: LoopSettings) -> np.ndarray:
    """Where a replan starts: the plan in force's own state ``elapsed_s`` after it was made, while
    the measured state lies within the stitching distances of it (across and along its heading),
    else the measured state (:class:`~drivefeel.experiments.settings.LoopSettings`)."""
    planned = np.array([np.interp(elapsed_s, times_s, states[:, j]) for j in range(states.shape[1])])
    dx, dy = measured[0] - planned[0], measured[1] - planned[1]
    along = dx * np.cos(planned[2]) + dy * np.sin(planned[2])
    across = -dx * np.sin(planned[2]) + dy * np.cos(planned[2])
    if abs(across) <= settings.stitch_lateral_m and abs(along) <= settings.stitch_longitudinal_m and elapsed_s <= times_s[-1]:
        return planned
    return measured


def path_indices(log: pd.DataFrame, conditioning: Conditioning = Conditioning()) -> pd.DataFrame:
    """The five indices at every point of an executed path, per sample as at ingestion: the
    signals conditioned as the run logs were (the low-pass of ``[ingest.conditioning]``'s
    defaults), then the two derivatives from the ingestion's differentiator. The log's own
    ``lateral_jerk_mps3`` (of the unfiltered a_y, for the summary) is not this index."""
    t = log["t_s"].to_numpy()
    frame = conditioned(log[["t_s", "vx_mps", "ay_mps2", "yaw_rate_radps"]].reset_index(drop=True), conditioning)
    frame["lateral_jerk_mps3"] = _derivative(t, frame["ay_mps2"].to_numpy())
    frame["yaw_acc_radps2"] = _derivative(t, frame["yaw_rate_radps"].to_numpy())
    return frame[list(INDEX_COLUMNS)].set_axis(log.index)


def _derivative(t_s: np.ndarray, values: np.ndarray) -> np.ndarray:
    return derivative(t_s, values, DerivativeFilter()) if len(values) > 3 else np.zeros(len(values))


def executed_peaks(rows: list[dict], names, aggregates, finished: bool = False, conditioning: Conditioning = Conditioning()) -> np.ndarray:
    """The executed manoeuvre's aggregates (peaks) of ``names`` so far, as the training rows define
    them. While the run goes on (``finished=False``), a derived index counts only its settled
    samples (:func:`vehicle.indices.settled_samples`): the differentiator's edge at the newest
    sample is not yet what the finished run's derivative will be there (at 10 km/h it put
    spurious peaks of lateral jerk into the planner's past, which then spent them), nor, for
    every index, the low-pass's (:func:`vehicle.conditioning.settled_low_pass_samples`).
    ``conditioning`` is how the rows are conditioned first (the ingestion's, as the plant's
    signals are raw; off for samples that were conditioned already)."""
    frame = pd.DataFrame(rows, columns=["t_s", "vx_mps", "ay_mps2", "yaw_rate_radps"])
    indices = path_indices(frame, conditioning)
    n = len(frame)
    dt = float(np.median(np.diff(frame["t_s"]))) if n > 1 else 0.0
    low_passed = n if finished or n < 2 else settled_low_pass_samples(n, dt, conditioning)
    derived = n if finished or n < 2 else min(low_passed, settled_samples(n, dt, DerivativeFilter()))
    peaks = []
    for name in names:
        values = indices[name].to_numpy()
        if not finished:
            values = values[: derived if name in DERIVED else low_passed]
        peaks.append(aggregate(values, getattr(aggregates, name)) if len(values) else 0.0)
    return np.array(peaks)


class _Safety:
    """Footprint checks against the scenario's obstacles and road (shapely, real geometry)."""

    def __init__(self, scenario: Scenario, vehicle: VehicleParams):
        self.scenario, self.vehicle = scenario, vehicle
        self.obstacles = [o.polygon for o in scenario.obstacles]
        self.road = scenario.road.polygon
        shapely.prepare(self.road)

    def shapes(self, x_m, y_m, psi_rad) -> np.ndarray:
        return footprint.footprints(x_m, y_m, psi_rad, self.vehicle.length_m, self.vehicle.width_m)

    def before_the_end(self, x_m, y_m) -> np.ndarray:
        """Where the whole footprint is short of the road's end: past it is not off the road (a
        run's last plans and a CommonRoad run's last metres reach beyond it). The margin is the
        footprint's half-diagonal, its farthest corner: with half a length only, a turned car's
        corner poked past the end and a 100 m plan on a 150 m road was refused as leaving it."""
        line = self.scenario.ego_lane.centre_line
        along = shapely.line_locate_point(line, shapely.points(np.asarray(x_m, float), np.asarray(y_m, float)))
        return along < line.length - math.hypot(self.vehicle.length_m, self.vehicle.width_m) / 2

    def unsafe(self, states: np.ndarray) -> str:
        """Why a predicted path is unsafe, or ``""``."""
        shapes = self.shapes(states[:, 0], states[:, 1], states[:, 2])
        for obstacle, polygon in zip(self.scenario.obstacles, self.obstacles):
            if shapely.intersects(shapes, polygon).any():
                return f"the plan runs into {obstacle.name}"
        if not shapely.within(shapes[self.before_the_end(states[:, 0], states[:, 1])], self.road).all():
            return "the plan leaves the road"
        return ""

    def gap_ahead_m(self, x_m: float, y_m: float, psi_rad: float, lane) -> float:
        """Distance from the car to the nearest obstacle ahead that overlaps ``lane`` (inf if none)."""
        car = self.shapes([x_m], [y_m], [psi_rad])[0]
        heading = np.array([math.cos(psi_rad), math.sin(psi_rad)])
        gaps = [
            shapely.distance(car, polygon)
            for o, polygon in zip(self.scenario.obstacles, self.obstacles)
            if shapely.intersects(polygon, lane.polygon) and np.dot([o.x_m - x_m, o.y_m - y_m], heading) > 0
        ]
        return min(gaps, default=math.inf)


def _nearest_lane(scenario: Scenario, x_m: float, y_m: float):
    return min(scenario.road.lanes, key=lambda lane: abs(float(lane.lateral_offset_m(x_m, y_m))))


def _lane_ahead(lane, x_m: float, y_m: float, length_m: float) -> ReferencePath:
    """The lane's centre line from the car's position on, ``length_m`` long (at least)."""
    line = lane.centre_line
    start = line.project(shapely.Point(x_m, y_m))
    stations = np.linspace(start, min(start + length_m, line.length), 40)
    if stations[-1] - stations[0] < 1.0:  # at the lane's end: straight on along its last chord
        stations = np.linspace(line.length - 2.0, line.length, 2)
    points = shapely.get_coordinates(shapely.line_interpolate_point(line, stations))
    return polyline_reference(points[:, 0], points[:, 1])


def run_closed_loop(scenario: Scenario, vehicle: VehicleParams, confidence=None, settings: LoopSettings = LoopSettings()) -> LoopResult:
    """Drive ``scenario`` for its duration; never raises on a solver failure (see the module).

    Parameters
    ----------
    scenario : Scenario
    vehicle : VehicleParams
        Both the controllers' model and the plant's vehicle (the plant runs CommonRoad's model of it).
    confidence : models.export.ConfidenceModel or None
        The champion's export for the planner's ``J_confidence``; ``None`` leaves it out.
    settings : LoopSettings
    """
    speed = scenario.ego.speed_mps
    planner_settings = dataclasses.replace(settings.planner, replan_period_s=settings.planner_period_s)
    planner = PathPlanner(scenario, vehicle, confidence, planner_settings)
    tracker = PathTracker(vehicle, settings.tracker)
    plant = Plant(vehicle, settings.plant, speed_mps=speed, x_m=scenario.ego.x_m, y_m=scenario.ego.y_m, psi_rad=scenario.ego.psi_rad)
    safety = _Safety(scenario, vehicle)
    dt = settings.tracker.dt_s
    per_plan = max(1, int(round(settings.planner_period_s / dt)))
    steps = int(round(scenario.duration_s / dt))
    deceleration = 0.0
    rows, horizons, fallbacks = [], [], []
    reference: ReferencePath | None = None
    accepted: np.ndarray | None = None  # the states of the plan in force, made at accepted_at
    accepted_at = 0.0
    mode, status, brake_lane, n_plans = PLAN, COMPLETED, None, 0
    for k in range(steps + 1):
        m = plant.measure() | {"t_s": k * dt}  # the step's time without the plant's summed rounding
        planned: Plan | None = None
        if k % per_plan == 0 and mode != LANE_KEEPING_BRAKE:
            state = np.array([m["x_m"], m["y_m"], m["psi_rad"], m["vy_mps"], m["yaw_rate_radps"], m["steer_rad"]])
            measured = state
            if mode == PLAN and accepted is not None:
                state = stitched_state(accepted, planner.times_s, m["t_s"] - accepted_at, state, settings)
            past = executed_peaks([*rows, m], PEAK_INDICES, confidence.aggregates) if planner.uses_confidence else None
            planned = planner.plan(state, past, m["t_s"])
            reason = "" if planned.success else f"solver: {planned.status}"
            reason = reason or safety.unsafe(planned.states)
            horizons.append(_horizon_rows(n_plans, m["t_s"], planner.times_s, planned, accepted=not reason, stitched=state is not measured))
            n_plans += 1
            if not reason:
                reference, mode = plan_reference(planned.states, speed), PLAN
                accepted, accepted_at = planned.states, m["t_s"]
            else:
                lane = _nearest_lane(scenario, m["x_m"], m["y_m"])
                gap = safety.gap_ahead_m(m["x_m"], m["y_m"], m["psi_rad"], lane) - settings.planner.limits.clearance_m
                stopping = m["vx_mps"] * settings.planner_period_s + m["vx_mps"] ** 2 / (2 * settings.comfortable_brake_mps2)
                usable = reference is not None and reference.x_m[-1] - m["x_m"] > vehicle.length_m and gap > stopping
                mode = SHIFTED_PLAN if usable else LANE_KEEPING_BRAKE
                fallbacks.append({"t_s": m["t_s"], "fallback": mode, "status": planned.status, "reason": reason})
        if mode == LANE_KEEPING_BRAKE:
            brake_lane = brake_lane or _nearest_lane(scenario, m["x_m"], m["y_m"])
            reference = _lane_ahead(brake_lane, m["x_m"], m["y_m"], max(10.0, 2 * m["vx_mps"]))
            gap = safety.gap_ahead_m(m["x_m"], m["y_m"], m["psi_rad"], brake_lane)
            needed = m["vx_mps"] ** 2 / (2 * max(gap - settings.planner.limits.clearance_m, 0.1))
            deceleration = min(max(needed, settings.comfortable_brake_mps2), settings.max_brake_mps2)
        out = tracker.step(m, reference)
        rows.append(
            {
                **m,
                "steer_cmd_rad": out.steer_cmd_rad,
                "brake_mps2": deceleration if mode == LANE_KEEPING_BRAKE else 0.0,
                "mode": mode,
                "plan_status": planned.status if planned else None,
                "plan_iterations": planned.iterations if planned else np.nan,
                "plan_solve_s": planned.solve_time_s if planned else np.nan,
                "plan_stitched": float(state is not measured) if planned else np.nan,
                "plan_comfort_excess_mps2": planned.comfort_excess_mps2 if planned and not reason else np.nan,
                "tracker_status": out.status,
                "tracker_solve_s": out.solve_time_s,
            }
        )
        if mode == LANE_KEEPING_BRAKE and m["vx_mps"] <= settings.stop_speed_mps:
            status = STOPPED
            break
        if k < steps:
            plant.advance(out.steer_cmd_rad, dt, acceleration_mps2=-deceleration if mode == LANE_KEEPING_BRAKE else None)
    log = pd.DataFrame(rows)
    log["lateral_jerk_mps3"] = _derivative(log["t_s"].to_numpy(), log["ay_mps2"].to_numpy())
    horizon_frame = _horizon_frame(horizons)
    fallback_frame = pd.DataFrame(fallbacks, columns=["t_s", "fallback", "status", "reason"])
    summary = summarise(scenario, vehicle, log, fallback_frame, planner, settings, status)
    return LoopResult(log, horizon_frame, fallback_frame, summary)


def _horizon_rows(index: int, t_s: float, times_s: np.ndarray, plan: Plan, accepted: bool, stitched: bool) -> np.ndarray:
    """One plan's rows of the horizons table (numbers; the frame is built once, at the end)."""
    k = np.arange(len(plan.states))
    return np.column_stack([np.full(k.size, index), np.full(k.size, t_s), k, t_s + times_s, plan.states, np.append(plan.inputs, np.nan), np.full(k.size, accepted), np.full(k.size, stitched)])


def _horizon_frame(rows: list[np.ndarray]) -> pd.DataFrame:
    frame = pd.DataFrame(np.vstack(rows) if rows else np.empty((0, 12)), columns=["plan", "t_s", "k", "t_pred_s", *HORIZON_STATES, "steer_rate_radps", "accepted", "stitched"])
    return frame.astype({"plan": int, "k": int, "accepted": bool, "stitched": bool})


def summarise(scenario: Scenario, vehicle: VehicleParams, log: pd.DataFrame, fallbacks: pd.DataFrame, planner: PathPlanner, settings: LoopSettings, status: str) -> dict:
    """The one-screen summary of a run: safety, comfort, timing of steering, solver times.

    Steering onset is where the car's front was when the road-wheel angle first reached
    ``onset_steer_rad`` towards the passing side, measured back from the near face of the first
    obstacle in the ego's lane; beside it the two last points to steer for that obstacle.
    "Back in lane" is the first time after which the whole footprint stays inside the original
    lane (0 if it never left, ``None`` if it never came back). ``horizon_m`` is how far ahead the
    planner looks (its horizon at the scenario's speed). ``judges`` holds the independent judges of
    :mod:`drivefeel.experiments.judges`: nuPlan's comfort checks, settling and weave, and the onset
    of the avoidance manoeuvre (``manoeuvre_onset_m``, which a steering wiggle cannot set).
    """
    safety = _Safety(scenario, vehicle)
    shapes = safety.shapes(log["x_m"], log["y_m"], log["psi_rad"])
    clearances = [footprint.clearance_m(shapes, polygon) for polygon in safety.obstacles]
    minimum = float(min(c.min() for c in clearances)) if clearances else None
    lane = scenario.ego_lane
    stretch = safety.before_the_end(log["x_m"], log["y_m"])
    road_margin = footprint.road_margin_m(shapes[stretch], safety.road)
    outside = np.flatnonzero(footprint.road_margin_m(shapes[stretch], lane.polygon) <= 0)
    times = log["t_s"].to_numpy()[stretch]
    if not len(outside):
        back_s = 0.0
    elif outside[-1] + 1 < len(times):
        back_s = float(times[outside[-1] + 1])
    else:
        back_s = None
    onset = {"steering_onset_m": None, "psychological_last_point_m": None, "physical_last_point_m": None}
    x_m, _ = planner.frame.to_frenet(log["x_m"].to_numpy(), log["y_m"].to_numpy())  # along the road: the planner's frame's arc length
    offset_m = lane.lateral_offset_m(log["x_m"].to_numpy(), log["y_m"].to_numpy())
    manoeuvre_onset = None
    ahead = [o for o in planner.obstacles if planner.in_the_way(o)]  # in the frame: x_m along the road, y_m across
    speed = scenario.ego.speed_mps
    if ahead:
        first = min(ahead, key=lambda o: o.x_m)
        near_face = first.x_m - first.length_m / 2
        steering = planner.side * log["steer_rad"].to_numpy() >= settings.planner.onset_steer_rad
        if steering.any():
            onset["steering_onset_m"] = float(near_face - (x_m[np.argmax(steering)] + vehicle.length_m / 2))
        manoeuvre_onset = judges.manoeuvre_onset_m(x_m, offset_m, planner.side, near_face, vehicle.length_m / 2)
        offset = lateral_offset_needed_m(first.y_m, first.width_m, 0.0, vehicle.width_m, settings.planner.limits.clearance_m)
        try:
            onset["psychological_last_point_m"] = psychological_last_point_to_steer_m(speed)
        except ValueError:  # outside the paper's table (10-80 km/h)
            pass
        onset["physical_last_point_m"] = physical_last_point_to_steer_m(speed, offset, settings.planner.limits)
    solves = log["plan_solve_s"].dropna().to_numpy() * 1e3
    return {
        "scenario": scenario.name,
        "status": status,
        "duration_s": float(log["t_s"].iloc[-1]),
        "collision": minimum is not None and minimum <= 0.0,
        "min_clearance_m": minimum,
        "left_road": bool((road_margin <= 0).any()),
        "min_road_margin_m": float(road_margin.min()),
        "max_abs_ay_mps2": float(log["ay_mps2"].abs().max()),
        "max_abs_lateral_jerk_mps3": float(log["lateral_jerk_mps3"].abs().max()),
        **onset,
        "back_in_lane_s": back_s,
        "final_lateral_offset_m": float(lane.lateral_offset_m(log["x_m"].iloc[-1], log["y_m"].iloc[-1])),
        "horizon_m": planner.horizon_m,
        "plans_beyond_comfort": int((log["plan_comfort_excess_mps2"] > COMFORT_TOLERANCE_MPS2).sum()),
        "max_plan_comfort_excess_mps2": float(np.nan_to_num(log["plan_comfort_excess_mps2"].max(), nan=0.0)),
        "planner_solves": int(len(solves)),
        "plans_stitched": int((log["plan_stitched"] == 1).sum()),
        "planner_rescues": int(log["plan_status"].astype(str).str.startswith(RESCUED).sum()),
        "planner_solve_median_ms": float(np.median(solves)) if len(solves) else None,
        "planner_solve_p95_ms": float(np.percentile(solves, 95)) if len(solves) else None,
        "planner_solve_max_ms": float(solves.max()) if len(solves) else None,
        "tracker_solve_median_ms": float(log["tracker_solve_s"].median() * 1e3),
        "fallbacks": int(len(fallbacks)),
        "fallbacks_by_kind": {str(k): int(v) for k, v in fallbacks["fallback"].value_counts().items()},
        "judges": {
            "nuplan": judges.nuplan_comfort(log),
            **judges.settling(log["t_s"].to_numpy(), offset_m, log["ay_mps2"].to_numpy()),
            "manoeuvre_onset_m": manoeuvre_onset,
        },
        "settings": dataclasses.asdict(settings),
    }


def resolve_scenario(name_or_path: str) -> Scenario:
    """A scenario from a bundled name, a TOML file or a CommonRoad XML file.

    Raises :class:`~planner.scenario.ScenarioError` naming the file, the key and the rule.
    """
    from pathlib import Path

    path = Path(name_or_path)
    if path.suffix.lower() == ".xml":
        return read_commonroad(path)
    if path.suffix.lower() == ".toml" or path.exists():
        return load_scenario(path)
    try:
        return load_bundled(name_or_path)
    except ScenarioError as error:
        raise ScenarioError(name_or_path, "", "scenario_exists", f"neither a file nor {error.message.removeprefix('no ')}") from None


def write_run(result: LoopResult, out_dir, provenance: dict) -> dict:
    """Write a run's ``log.parquet``, ``horizons.parquet``, ``fallbacks.parquet`` and ``summary.json``
    into ``out_dir`` (each written to a temporary file and renamed); returns the paths."""
    folder = LoopRunFolder(Path(out_dir))
    paths = {"log": folder.log, "horizons": folder.horizons, "fallbacks": folder.fallbacks}
    for name, frame in (("log", result.log), ("horizons", result.horizons), ("fallbacks", result.fallbacks)):
        write_parquet(paths[name], frame)
    paths["summary"] = folder.summary
    write_json(paths["summary"], {**result.summary, "provenance": provenance})
    return paths


def format_summary(summary: dict) -> str:
    """The summary on one screen."""

    def number(value, unit: str = "", digits: int = 2) -> str:
        return "n/a" if value is None else f"{value:.{digits}f}{unit}"

    lines = [
        f"scenario {summary['scenario']}: {summary['status']} after {summary['duration_s']:.2f} s",
        f"  collision          {'YES' if summary['collision'] else 'no'} (min clearance {number(summary['min_clearance_m'], ' m')})",
        f"  road edge          {'crossed' if summary['left_road'] else 'never crossed'} (min margin {number(summary['min_road_margin_m'], ' m')})",
        f"  max |ay|           {number(summary['max_abs_ay_mps2'], ' m/s^2')}",
        f"  max |lateral jerk| {number(summary['max_abs_lateral_jerk_mps3'], ' m/s^3')}",
        f"  steering onset     {number(summary['steering_onset_m'], ' m')} before the obstacle"
        f" (last point to steer: psychological {number(summary['psychological_last_point_m'], ' m')}, physical {number(summary['physical_last_point_m'], ' m')};"
        f" the planner sees {number(summary['horizon_m'], ' m')} ahead)",
    ]
    back = summary["back_in_lane_s"]
    lines.append(f"  back in lane       {'never left it' if back == 0.0 else ('not by the end' if back is None else f'at {back:.2f} s')} (final offset {summary['final_lateral_offset_m']:+.2f} m)")
    lines.append(
        f"  planner solves     {summary['planner_solves']} ({summary['planner_rescues']} rescued by IPOPT after fatrop failed), median {number(summary['planner_solve_median_ms'], ' ms')}, p95 {number(summary['planner_solve_p95_ms'], ' ms')}, max {number(summary['planner_solve_max_ms'], ' ms')}; tracker median {number(summary['tracker_solve_median_ms'], ' ms', 3)}"
    )
    kinds = ", ".join(f"{count} {kind}" for kind, count in summary["fallbacks_by_kind"].items())
    lines.append(f"  fallbacks          {summary['fallbacks']}" + (f" ({kinds})" if kinds else ""))
    return "\n".join(lines)
