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
``swerve_and_brake``
    Where the solver found a plan that is not safe (it gave up a keep-out under pressure) and the
    car could no longer stop short of the obstacle ahead in its lane even at ``max_brake_mps2``:
    follow that plan and brake at ``max_brake_mps2``; the planner is asked again at every period,
    at the lower speed, where the same road allows a sharper path. A safe plan ends it.
``lane_keeping_brake``
    Otherwise: follow the centre of the lane the car is in and brake, at
    ``comfortable_brake_mps2`` or harder (up to ``max_brake_mps2``) when an obstacle ahead in that
    lane needs it, commanding the plant's deceleration directly. This braking is final: the run
    ends when the car is down to ``stop_speed_mps`` (status ``stopped``).

Speed: the plant's speed holder follows a reference that rises at ``comfortable_acceleration_mps2``
towards the target speed (:func:`target_speed_mps`: the start speed held, or the goal's speed
interval) and restarts from the measured speed after a brake. A run from rest starts the plant at
``stop_speed_mps`` (its models are singular at standstill) and follows its lane's centre without a
plan up to ``min_planning_speed_mps`` (once it has planned, it plans on below that speed, at it).
The planner predicts at the speed it measures, held over its
horizon, as the paper's planner does; the loop keeps one planner per ``speed_band_mps`` from the
start speed (built on first use, :class:`_Planners`), so a run at a held speed uses one planner at
exactly its speed, as before.

Moving obstacles (``Scenario.moving``) are judged where they are when it matters: at the plan's
predicted times in the plan check, at the current time for the brake's gap ahead and the collision
check. A run ends at the first logged time at which the ego collides, leaves the road or is in the
goal region, at the braking fallback's stop, or at ``duration_s`` (the summary's ``outcome``, see
:class:`Outcome`); the summary gives each obstacle's least clearance and nuPlan's time to
collision (:meth:`_Safety.time_to_collision_s`).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import shapely
from threadpoolctl import threadpool_limits

from drivefeel.experiments import judges
from drivefeel.experiments.settings import LoopSettings
from drivefeel.experiments.solution import SolutionHeader, write_solution
from foundation.catalog import LoopRunFolder
from foundation.files import write_json, write_parquet
from planner.commonroad import read_commonroad
from planner.mpc_planner import (
    PEAK_INDICES,
    RESCUED,
    SAFETY_INSISTED,
    PathPlanner,
    Plan,
)
from planner.mpc_tracker import PathTracker, ReferencePath, steady_state_per_curvature
from planner.scenario import (
    Scenario,
    ScenarioError,
    load_bundled,
    load_scenario,
)
from schemas.signals import INDEX_COLUMNS
from vehicle import footprint
from vehicle.conditioning import (
    LOW_PASSED,
    Conditioning,
    low_passed_run,
    settled_low_pass_samples,
)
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
#: The measured signals an executed path's indices are made of (:func:`executed_peaks`' columns).
PAST_SIGNALS = ("t_s", "vx_mps", "ay_mps2", "yaw_rate_radps")
#: Loop modes, in the log's ``mode`` column.
PLAN, SHIFTED_PLAN, LANE_KEEPING_BRAKE = "plan", "shifted_plan", "lane_keeping_brake"
#: The loop's modes besides those: following the lane without a plan below the planning speed
#: (from rest), and following an unsafe plan while braking hard (no room left to stop in the lane).
LANE_FOLLOWING, SWERVE_AND_BRAKE = "lane_following", "swerve_and_brake"
#: A plan whose comfort slack exceeds this (m/s² of lateral acceleration) used more than comfort.
COMFORT_TOLERANCE_MPS2 = 1e-3
#: How the loop's control ended, the summary's ``status``: braked to a stop, or not.
COMPLETED, STOPPED = "completed", "stopped"
#: How a run ended, the summary's ``outcome`` (besides :data:`STOPPED`, the braking fallback's end).
GOAL_REACHED, COLLISION, LEFT_ROAD, TIME_LIMIT = "goal_reached", "collision", "left_road", "time_limit"
#: The kinds of obstacle in the summary's per-obstacle table.
STATIC, MOVING = "static", "moving"
#: nuPlan's ``time_to_collision_within_bound``: the projection's step and horizon (its metric's
#: ``time_step_size`` and ``time_horizon``), the bearing within which an obstacle is ahead
#: (``is_agent_ahead``) and beyond which it is behind (``is_agent_behind``), and the speed at or
#: below which the ego counts as stopped (``stopped_speed_threshold``).
TTC_STEP_S, TTC_HORIZON_S = 0.1, 3.0
TTC_AHEAD_RAD, TTC_NOT_BEHIND_RAD = math.radians(20.0), math.radians(150.0)
TTC_STOPPED_MPS = 5e-3
#: nuPlan's ``least_min_ttc``: the run is within bound while every time to collision exceeds it.
TTC_LEAST_MIN_S = 0.95
#: How many of the nearest obstacles the printed summary names (summary.json has them all).
SUMMARY_OBSTACLES = 3
#: The plan check's spacing of footprints along a plan (m): less than any obstacle's length that matters.
PLAN_CHECK_STEP_M = 0.5


@dataclass(frozen=True)
class Outcome:
    """How a run ended (:data:`GOAL_REACHED`, :data:`COLLISION`, :data:`LEFT_ROAD`,
    :data:`TIME_LIMIT` or :data:`STOPPED`), at which logged time, and, for a collision, with which
    obstacles."""

    kind: str
    t_s: float
    collided_with: tuple[str, ...] = ()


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


def densified_plan(states: np.ndarray, t_s: np.ndarray, step_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """``(x, y, psi, t)`` along a plan's states (:data:`HORIZON_STATES`, at the times ``t_s``),
    each step between its points cut into pieces of at most ``step_m`` of its chord: the
    positions on cubic splines in time through the points (a chord of a 5 m step on a 30 m
    radius cuts 0.1 m inside the arc), the yaw angle interpolated."""
    from scipy.interpolate import CubicSpline

    chords = np.hypot(np.diff(states[:, 0]), np.diff(states[:, 1]))
    pieces = np.maximum(np.ceil(chords / step_m), 1).astype(int)
    within = np.arange(pieces.sum()) - np.repeat(np.cumsum(pieces) - pieces, pieces)  # each piece's index in its step
    t = np.concatenate([within * np.repeat(np.diff(t_s) / pieces, pieces) + np.repeat(t_s[:-1], pieces), t_s[-1:]])  # np.linspace's, step by step
    if len(t_s) < 3:
        return np.interp(t, t_s, states[:, 0]), np.interp(t, t_s, states[:, 1]), np.interp(t, t_s, states[:, 2]), t
    xy = CubicSpline(t_s, states[:, :2])(t)
    return xy[:, 0], xy[:, 1], np.interp(t, t_s, np.unwrap(states[:, 2])), t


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


def path_indices(log: pd.DataFrame, conditioning: Conditioning = Conditioning(), derivatives: DerivativeFilter = DerivativeFilter()) -> pd.DataFrame:
    """The five indices at every point of an executed path (the log's :data:`PAST_SIGNALS`),
    per sample as at ingestion (:func:`_indices`). The log's own ``lateral_jerk_mps3`` (of the
    unfiltered a_y, for the summary) is not this index."""
    return pd.DataFrame(_indices(log[list(PAST_SIGNALS)].to_numpy(float), conditioning, derivatives), index=log.index)[list(INDEX_COLUMNS)]


def _indices(signals: np.ndarray, conditioning: Conditioning, derivatives: DerivativeFilter) -> dict[str, np.ndarray]:
    """The five indices of signals (one column per :data:`PAST_SIGNALS`), per sample as at
    ingestion: conditioned as the run logs were, then the two derivatives from the ingestion's
    differentiator (a confidence model's export says which: :attr:`models.export.ConfidenceModel.conditioning`
    and ``derivatives``; the defaults are ``[ingest]``'s). The plant's signals are in vehicle axes
    and hold no gravity, so of the conditioning (:func:`vehicle.conditioning.conditioned`) its
    low-pass is what applies (:func:`vehicle.conditioning.low_passed_run`, ingestion's run by run);
    arrays, not frames, since the closed loop reads its executed past at every plan."""
    t = signals[:, 0]
    filtered = [k for k, name in enumerate(PAST_SIGNALS) if name in LOW_PASSED]
    signals = signals.copy()
    signals[:, filtered] = low_passed_run(t, signals[:, filtered], conditioning)
    columns = dict(zip(PAST_SIGNALS[1:], signals[:, 1:].T))
    columns["lateral_jerk_mps3"] = _derivative(t, columns["ay_mps2"], derivatives)
    columns["yaw_acc_radps2"] = _derivative(t, columns["yaw_rate_radps"], derivatives)
    return columns


def _derivative(t_s: np.ndarray, values: np.ndarray, derivatives: DerivativeFilter = DerivativeFilter()) -> np.ndarray:
    return derivative(t_s, values, derivatives) if len(values) > 3 else np.zeros(len(values))


def executed_peaks(signals: np.ndarray, names, aggregates, finished: bool = False, conditioning: Conditioning = Conditioning(), derivatives: DerivativeFilter = DerivativeFilter()) -> np.ndarray:
    """The executed manoeuvre's aggregates (peaks) of ``names`` so far, as the training rows define
    them, from its signals (one row per sample, one column per :data:`PAST_SIGNALS`). While the
    run goes on (``finished=False``), a derived index counts only its settled samples
    (:func:`vehicle.indices.settled_samples`): the differentiator's edge at the newest sample is
    not yet what the finished run's derivative will be there (at 10 km/h it put spurious peaks of
    lateral jerk into the planner's past, which then spent them), nor, for every index, the
    low-pass's (:func:`vehicle.conditioning.settled_low_pass_samples`). ``conditioning`` is how the
    rows are conditioned first (the training rows', as the plant's signals are raw; off for
    samples that were conditioned already), ``derivatives`` the differentiator."""
    signals = np.asarray(signals, float).reshape(-1, len(PAST_SIGNALS))
    indices = _indices(signals, conditioning, derivatives)
    n = len(signals)
    dt = float(np.median(np.diff(signals[:, 0]))) if n > 1 else 0.0
    low_passed = n if finished or n < 2 else settled_low_pass_samples(n, dt, conditioning)
    derived = n if finished or n < 2 else min(low_passed, settled_samples(n, dt, derivatives))
    peaks = []
    for name in names:
        values = indices[name]
        if not finished:
            values = values[: derived if name in DERIVED else low_passed]
        peaks.append(aggregate(values, getattr(aggregates, name)) if len(values) else 0.0)
    return np.array(peaks)


class _Safety:
    """Footprint checks against the scenario's obstacles, static and moving, and its road
    (shapely, real geometry).

    The obstacles are in one order throughout, the static ones first, then the moving ones
    (:attr:`names`, :attr:`kinds`); a moving obstacle's shape at a time is its rectangle there, or
    None where it does not exist then (:meth:`planner.scenario.MovingObstacle.polygons_at`), which
    shapely measures as no contact and a NaN distance.
    """

    def __init__(self, scenario: Scenario, vehicle: VehicleParams):
        self.scenario, self.vehicle = scenario, vehicle
        self.obstacles = [o.polygon for o in scenario.obstacles]
        self.names = [o.name for o in scenario.obstacles] + [o.name for o in scenario.moving]
        self.kinds = [STATIC] * len(scenario.obstacles) + [MOVING] * len(scenario.moving)
        self.road = scenario.road.polygon
        shapely.prepare(self.road)

    def shapes(self, x_m, y_m, psi_rad) -> np.ndarray:
        return footprint.footprints(x_m, y_m, psi_rad, self.vehicle.length_m, self.vehicle.width_m)

    def obstacle_shapes(self, t_s) -> list[np.ndarray]:
        """Each obstacle's shape at each of ``t_s`` (None where a moving one is not there)."""
        t = np.atleast_1d(np.asarray(t_s, float))
        static = [np.full(t.size, polygon, dtype=object) for polygon in self.obstacles]
        return static + [o.polygons_at(t) for o in self.scenario.moving]

    def obstacle_centres(self, t_s: float) -> list[tuple[float, float] | None]:
        """Each obstacle's centre at ``t_s`` (None where a moving one is not there)."""
        centres = [(o.x_m, o.y_m) for o in self.scenario.obstacles]
        for o in self.scenario.moving:
            x, y, _ = o.trajectory.pose_at(t_s)
            centres.append((float(x), float(y)) if o.trajectory.present(t_s) else None)
        return centres

    def clearances_m(self, shapes: np.ndarray, t_s) -> np.ndarray:
        """Distance from each footprint (at its time of ``t_s``) to each obstacle, one row per
        obstacle; 0 where they touch or overlap, NaN where a moving obstacle is not there."""
        return np.array([footprint.clearance_m(shapes, polygons) for polygons in self.obstacle_shapes(t_s)], dtype=float).reshape(len(self.names), len(shapes))

    def before_the_end(self, x_m, y_m) -> np.ndarray:
        """Where the whole footprint is short of the road's end: past it is not off the road (a
        run's last plans and a CommonRoad run's last metres reach beyond it). The margin is the
        footprint's half-diagonal, its farthest corner: with half a length only, a turned car's
        corner poked past the end and a 100 m plan on a 150 m road was refused as leaving it.
        Along the ego lane's centre line as the planner's frame projects onto it (its arc length,
        run on along the end tangent beyond the end): shapely's ``line_locate_point`` on the
        lane's polyline took 3 ms for a plan's 31 points on the 50 m curve (1156 vertices), half
        of the plan check's time."""
        frame = self.scenario.frame
        along, _ = frame.to_frenet(x_m, y_m)
        return along < frame.length_m - math.hypot(self.vehicle.length_m, self.vehicle.width_m) / 2

    def road_margin_m(self, shapes: np.ndarray, x_m, y_m) -> np.ndarray:
        """How far each footprint stays inside the road (:func:`vehicle.footprint.road_margin_m`,
        negative outside), NaN past the road's end (:meth:`before_the_end`)."""
        margin = np.full(len(shapes), np.nan)
        stretch = self.before_the_end(x_m, y_m)
        if stretch.any():
            margin[stretch] = footprint.road_margin_m(shapes[stretch], self.road)
        return margin

    def unsafe(self, states: np.ndarray, t_s: np.ndarray) -> str:
        """Why a predicted path is unsafe, or ``""``; ``t_s`` are its points' times, at which the
        moving obstacles are placed. The footprints are checked every :data:`PLAN_CHECK_STEP_M`
        at most along the path (:func:`densified_plan`), not only at the plan's points, which are
        up to 5.5 m apart on the coarse steps at 80 km/h, more than a car's length: between two
        footprints there a post or a cyclist had room.

        The road is checked step by step: the convex hull of a step's footprints inside the road
        proves them all inside, and only the steps whose hull is not are checked footprint by
        footprint (within the road, 191 footprints of a plan on the overtaking curve took 9 ms, and
        where each lies along the lane 14 ms). Footprints between two plan points of which one
        lies past the road's end (:meth:`before_the_end`) count as past it."""
        x, y, psi, t = densified_plan(states, t_s, PLAN_CHECK_STEP_M)
        shapes = self.shapes(x, y, psi)
        for name, polygons in zip(self.names, self.obstacle_shapes(t)):
            if shapely.intersects(shapes, polygons).any():
                return f"the plan runs into {name}"
        k = np.clip(np.searchsorted(t_s, t, side="right") - 1, 0, len(t_s) - 1)  # each footprint's step
        on_road = self.before_the_end(states[:, 0], states[:, 1])
        checked = on_road[k] & on_road[np.minimum(k + 1, len(t_s) - 1)]
        if not checked.any():
            return ""
        corners = shapely.get_coordinates(shapes[checked]).reshape(-1, 5, 2)[:, :4].reshape(-1, 2)
        steps, group = np.unique(np.repeat(k[checked], 4), return_inverse=True)
        hulls = shapely.convex_hull(shapely.multipoints(corners, indices=group))
        out = steps[~shapely.within(hulls, self.road)]
        suspect = checked & np.isin(k, out)
        if suspect.any() and not shapely.within(shapes[suspect], self.road).all():
            return "the plan leaves the road"
        return ""

    def gap_ahead_m(self, x_m: float, y_m: float, psi_rad: float, lane, t_s: float) -> float:
        """Distance from the car to the nearest obstacle ahead that overlaps ``lane`` (inf if
        none), a moving one where it is at ``t_s``."""
        car = self.shapes([x_m], [y_m], [psi_rad])[0]
        heading = np.array([math.cos(psi_rad), math.sin(psi_rad)])
        gaps = [
            shapely.distance(car, polygons[0])
            for polygons, centre in zip(self.obstacle_shapes([t_s]), self.obstacle_centres(t_s))
            if centre is not None and shapely.intersects(polygons[0], lane.polygon) and np.dot([centre[0] - x_m, centre[1] - y_m], heading) > 0
        ]
        return min(gaps, default=math.inf)

    def ending(self, m: dict) -> Outcome | None:
        """Whether the run ends at the measured state ``m``: on a collision (with which obstacles),
        off the road, or in the goal region (:meth:`planner.scenario.Goal.reached` on the ego's
        centre, the time and its speed), in that order; None if it goes on."""
        x, y, t = m["x_m"], m["y_m"], m["t_s"]
        shape = self.shapes([x], [y], [m["psi_rad"]])
        touched = tuple(name for name, clearance in zip(self.names, self.clearances_m(shape, [t])[:, 0]) if clearance <= 0.0)
        if touched:
            return Outcome(COLLISION, t, touched)
        # inside the road, the margin is the distance to its edge, > 0 but where it just touches
        if not shapely.within(shape[0], self.road) and self.road_margin_m(shape, [x], [y])[0] <= 0.0:
            return Outcome(LEFT_ROAD, t)
        goal = self.scenario.goal
        if goal is not None and goal.reached(x, y, t, math.hypot(m["vx_mps"], m["vy_mps"])):
            return Outcome(GOAL_REACHED, t)
        return None

    def time_to_collision_s(self, log: pd.DataFrame) -> tuple[np.ndarray, np.ndarray]:
        """nuPlan's time to collision at each logged time, and with which obstacle (index into
        :attr:`names`, -1 where none); NaN where no projection collides.

        The definition is nuPlan's metric ``time_to_collision_within_bound``
        (``nuplan/planning/metrics/evaluation_metrics/common/time_to_collision_within_bound.py``,
        parameters from ``config/common/simulation_metric/high_level/
        time_to_collision_within_bound_statistics.yaml``): the ego and every relevant obstacle are
        projected at constant velocity, each straight on along its heading at its speed (the
        ego's centre and heading, its speed ``hypot(vx, vy)``; a moving obstacle's heading and
        the speed of its trajectory there; a static one stays), every :data:`TTC_STEP_S` from one
        step up to :data:`TTC_HORIZON_S` exclusive (``np.arange(0.1, 3.0, 0.1)``, the last at
        2.9 s), and the first projected time at which the footprints overlap is the time to
        collision. Relevant are the obstacles ahead: the direction from the ego's rear axle to
        the obstacle's centre within :data:`TTC_AHEAD_RAD` (20°) of the ego's heading
        (``is_agent_ahead``); where the ego's footprint is not inside one lane (nuPlan: not in
        its route's lanes, as in a lane change), also those not behind (``is_agent_behind``,
        beyond :data:`TTC_NOT_BEHIND_RAD`, 150°). While the ego is in a collision the time is 0,
        and an obstacle collided with counts no more after that. None is computed while the
        ego's speed is at most :data:`TTC_STOPPED_MPS` (nuPlan's ``stopped_speed_threshold``).
        nuPlan's prefilter by boxes stretched over the horizon only saves work and is left out.
        """
        n = len(log)
        t = log["t_s"].to_numpy(float)
        x, y, psi = (log[c].to_numpy(float) for c in ("x_m", "y_m", "psi_rad"))
        speed = np.hypot(log["vx_mps"].to_numpy(float), log["vy_mps"].to_numpy(float))
        ego = self.shapes(x, y, psi)
        touching = self.clearances_m(ego, t) <= 0.0  # (obstacles, rows); NaN compares False
        earlier = np.cumsum(touching, axis=1) - touching > 0  # collided with before this row
        in_one_lane = np.zeros(n, bool)
        for lane in self.scenario.road.lanes:
            in_one_lane |= shapely.within(ego, lane.polygon)
        heading = np.column_stack([np.cos(psi), np.sin(psi)])
        rear = np.column_stack([x, y]) - self.vehicle.cog_to_rear_axle_m * heading
        lead = np.arange(1, round(TTC_HORIZON_S / TTC_STEP_S)) * TTC_STEP_S  # 0.1 ... 2.9 s
        ex = (x[:, None] + speed[:, None] * lead * np.cos(psi)[:, None]).ravel()
        ey = (y[:, None] + speed[:, None] * lead * np.sin(psi)[:, None]).ravel()
        projected_ego = self.shapes(ex, ey, np.repeat(psi, lead.size))
        first = np.full((len(self.names), n), np.inf)  # per obstacle and row
        for i, (cx, cy, opsi, ospeed, shape_of) in enumerate(self._projectable(t)):
            present = ~np.isnan(cx)
            to = np.column_stack([cx - rear[:, 0], cy - rear[:, 1]])
            distance = np.hypot(to[:, 0], to[:, 1])
            cosine = np.einsum("ij,ij->i", heading, to) / np.where(distance > 0, distance, 1.0)
            angle = np.arccos(np.clip(cosine, -1.0, 1.0))
            relevant = present & ~earlier[i] & (speed > TTC_STOPPED_MPS) & ((angle < TTC_AHEAD_RAD) | (~in_one_lane & ~(angle > TTC_NOT_BEHIND_RAD)))
            rows = np.flatnonzero(relevant)
            if rows.size:
                px = (cx[rows, None] + ospeed[rows, None] * lead * np.cos(opsi)[rows, None]).ravel()
                py = (cy[rows, None] + ospeed[rows, None] * lead * np.sin(opsi)[rows, None]).ravel()
                others = shape_of(px, py, np.repeat(opsi[rows], lead.size))
                ego_rows = projected_ego.reshape(n, lead.size)[rows].ravel()
                hits = shapely.intersects(ego_rows, others).reshape(rows.size, lead.size)
                hit = hits.any(axis=1)
                first[i, rows[hit]] = lead[np.argmax(hits[hit], axis=1)]
            first[i, touching[i] & ~earlier[i]] = 0.0
        if not self.names:
            return np.full(n, np.nan), np.full(n, -1)
        which = np.argmin(first, axis=0)
        ttc = first[which, np.arange(n)]
        found = np.isfinite(ttc)
        return np.where(found, ttc, np.nan), np.where(found, which, -1)

    def _projectable(self, t_s: np.ndarray):
        """Per obstacle, what the time to collision projects: its centre, heading and speed at
        each of ``t_s`` (NaN centre where it is not there) and how to place its shape at projected
        poses (a static one's shape stays where it is)."""
        n = t_s.size
        for o, polygon in zip(self.scenario.obstacles, self.obstacles):
            yield np.full(n, o.x_m), np.full(n, o.y_m), np.full(n, o.psi_rad), np.zeros(n), lambda px, py, psi, p=polygon: np.full(px.size, p, dtype=object)
        for o in self.scenario.moving:
            x, y, psi = o.trajectory.pose_at(t_s)
            x = np.where(o.trajectory.present(t_s), x, np.nan)
            yield x, y, psi, _speed_mps(o.trajectory, t_s), lambda px, py, psi, o=o: footprint.footprints(px, py, psi, o.length_m, o.width_m)


def _speed_mps(trajectory, t_s: np.ndarray) -> np.ndarray:
    """A trajectory's speed at each of ``t_s``: its segment's length over its duration (the
    poses are interpolated linearly; at a pose, the segment that starts there; 0 for one pose)."""
    times = np.asarray(trajectory.t_s, float)
    if times.size < 2:
        return np.zeros(len(t_s))
    segment = np.clip(np.searchsorted(times, t_s, side="right") - 1, 0, times.size - 2)
    return (np.hypot(np.diff(trajectory.x_m), np.diff(trajectory.y_m)) / np.diff(times))[segment]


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
    """Drive ``scenario`` until it ends; never raises on a solver failure (see the module).

    A run ends at the first logged time at which the ego collides with an obstacle, static or
    moving, leaves the road, or is in the goal region (:meth:`_Safety.ending`), at the braking
    fallback's stop, or else at ``scenario.duration_s`` (:class:`Outcome`; the summary's
    ``outcome``).

    Parameters
    ----------
    scenario : Scenario
    vehicle : VehicleParams
        Both the controllers' model and the plant's vehicle (the plant runs CommonRoad's model of it).
    confidence : models.export.ConfidenceModel or None
        The champion's export for the planner's ``J_confidence``; ``None`` leaves it out.
    settings : LoopSettings

    The loop runs with one BLAS thread. Its linear algebra is small (the tracker's condensed
    prediction is 250 x 50), where OpenBLAS's threads cost more than they give: building it took
    12-14 ms with the two threads of this machine's two cores and 3.4 ms with one.
    """
    with threadpool_limits(limits=1, user_api="blas"):
        return _drive(scenario, vehicle, confidence, settings)


def _drive(scenario: Scenario, vehicle: VehicleParams, confidence, settings: LoopSettings) -> LoopResult:
    """:func:`run_closed_loop`'s loop."""
    target = target_speed_mps(scenario, settings)
    start_speed = max(scenario.ego.speed_mps, settings.stop_speed_mps)
    planners = _Planners(scenario, vehicle, confidence, settings)
    planner = planners.at(max(start_speed, settings.min_planning_speed_mps))
    first_planner = planner
    tracker = PathTracker(vehicle, settings.tracker)
    plant = Plant(vehicle, settings.plant, speed_mps=start_speed, x_m=scenario.ego.x_m, y_m=scenario.ego.y_m, psi_rad=scenario.ego.psi_rad)
    safety = _Safety(scenario, vehicle)
    dt = settings.tracker.dt_s
    per_plan = max(1, int(round(settings.planner_period_s / dt)))
    steps = int(round(scenario.duration_s / dt))
    deceleration, speed_reference = 0.0, start_speed
    rows, horizons, fallbacks = [], [], []
    executed = np.empty((steps + 1, len(PAST_SIGNALS)))  # the executed past's signals, row k at step k
    reference: ReferencePath | None = None
    accepted: np.ndarray | None = None  # the states of the plan in force, made at accepted_at by accepted_by
    accepted_at, accepted_by = 0.0, planner
    mode, outcome, brake_lane, n_plans = PLAN, None, None, 0
    for k in range(steps + 1):
        m = plant.measure() | {"t_s": k * dt}  # the step's time without the plant's summed rounding
        executed[k] = [m[name] for name in PAST_SIGNALS]
        planned: Plan | None = None
        if k % per_plan == 0 and mode != LANE_KEEPING_BRAKE and not n_plans and m["vx_mps"] < settings.min_planning_speed_mps:
            mode, reference, accepted = LANE_FOLLOWING, _lane_ahead(scenario.ego_lane, m["x_m"], m["y_m"], max(10.0, 2 * m["vx_mps"])), None
        elif k % per_plan == 0 and mode != LANE_KEEPING_BRAKE:
            planner = planners.at(m["vx_mps"])
            state = np.array([m["x_m"], m["y_m"], m["psi_rad"], m["vy_mps"], m["yaw_rate_radps"], m["steer_rad"]])
            measured = state
            if mode == PLAN and accepted is not None:
                state = stitched_state(accepted, accepted_by.times_s, m["t_s"] - accepted_at, state, settings)
            past = executed_peaks(executed[: k + 1], PEAK_INDICES, confidence.aggregates, conditioning=confidence.conditioning, derivatives=confidence.derivatives) if planner.uses_confidence else None
            planned = planner.plan(state, past, m["t_s"])
            reason = "" if planned.success else f"solver: {planned.status}"
            reason = reason or safety.unsafe(planned.states, m["t_s"] + planner.times_s)
            horizons.append(_horizon_rows(n_plans, m["t_s"], planner.times_s, planned, accepted=not reason, stitched=state is not measured))
            n_plans += 1
            if not reason:
                reference, mode = plan_reference(planned.states, planner.speed_mps), PLAN
                accepted, accepted_at, accepted_by = planned.states, m["t_s"], planner
            else:
                lane = _nearest_lane(scenario, m["x_m"], m["y_m"])
                gap = safety.gap_ahead_m(m["x_m"], m["y_m"], m["psi_rad"], lane, m["t_s"]) - settings.planner.limits.clearance_m
                reach = m["vx_mps"] * settings.planner_period_s
                stopping, hardest = (reach + m["vx_mps"] ** 2 / (2 * brake) for brake in (settings.comfortable_brake_mps2, settings.max_brake_mps2))
                usable = reference is not None and reference.x_m[-1] - m["x_m"] > vehicle.length_m and gap > stopping
                if usable:
                    mode = SHIFTED_PLAN
                elif planned.success and gap <= hardest:
                    mode, reference = SWERVE_AND_BRAKE, plan_reference(planned.states, planner.speed_mps)
                else:
                    mode = LANE_KEEPING_BRAKE
                fallbacks.append({"t_s": m["t_s"], "fallback": mode, "status": planned.status, "reason": reason})
        if mode == LANE_KEEPING_BRAKE:
            brake_lane = brake_lane or _nearest_lane(scenario, m["x_m"], m["y_m"])
            reference = _lane_ahead(brake_lane, m["x_m"], m["y_m"], max(10.0, 2 * m["vx_mps"]))
            gap = safety.gap_ahead_m(m["x_m"], m["y_m"], m["psi_rad"], brake_lane, m["t_s"])
            needed = m["vx_mps"] ** 2 / (2 * max(gap - settings.planner.limits.clearance_m, 0.1))
            deceleration = min(max(needed, settings.comfortable_brake_mps2), settings.max_brake_mps2)
        elif mode == SWERVE_AND_BRAKE:
            deceleration = settings.max_brake_mps2
        else:
            deceleration = 0.0
        braking = mode in (LANE_KEEPING_BRAKE, SWERVE_AND_BRAKE)
        out = tracker.step(m, reference)
        rows.append(
            {
                **m,
                "steer_cmd_rad": out.steer_cmd_rad,
                "brake_mps2": deceleration,
                "speed_reference_mps": np.nan if braking else speed_reference,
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
        outcome = safety.ending(m)
        if outcome is None and mode == LANE_KEEPING_BRAKE and m["vx_mps"] <= settings.stop_speed_mps:
            outcome = Outcome(STOPPED, m["t_s"])
        if outcome is not None:
            break
        if k < steps:
            if braking:
                speed_reference = m["vx_mps"]  # after the brake the reference rises again from here
                plant.advance(out.steer_cmd_rad, dt, acceleration_mps2=-deceleration)
            else:
                step = settings.comfortable_acceleration_mps2 * dt
                speed_reference = float(np.clip(target, speed_reference - step, speed_reference + step))
                plant.advance(out.steer_cmd_rad, dt, target_speed_mps=speed_reference)
    log = pd.DataFrame(rows)
    log["lateral_jerk_mps3"] = _derivative(log["t_s"].to_numpy(), log["ay_mps2"].to_numpy())
    horizon_frame = _horizon_frame(horizons)
    fallback_frame = pd.DataFrame(fallbacks, columns=["t_s", "fallback", "status", "reason"])
    summary = summarise(scenario, vehicle, log, fallback_frame, first_planner, settings, outcome or Outcome(TIME_LIMIT, rows[-1]["t_s"]))
    return LoopResult(log, horizon_frame, fallback_frame, summary)


def target_speed_mps(scenario: Scenario, settings: LoopSettings) -> float:
    """The speed the loop's reference rises or falls to: the start speed held, brought into the
    goal's speed interval where it has one; from rest, the interval's middle or ``cruise_speed_mps``."""
    speed, goal = scenario.ego.speed_mps, scenario.goal
    interval = goal.speed_mps if goal is not None else None
    if speed > 0:
        return float(np.clip(speed, *interval)) if interval is not None else speed
    return float(np.mean(interval)) if interval is not None else settings.cruise_speed_mps


class _Planners:
    """One planner per speed band (``speed_band_mps`` wide, from the start speed), built on first
    use: the planner predicts at a held speed, which the band's is. A band's planner taken up
    after another's warm-starts from the other's last plan (:meth:`PathPlanner.continue_from`)."""

    def __init__(self, scenario: Scenario, vehicle: VehicleParams, confidence, settings: LoopSettings):
        self.scenario, self.vehicle, self.confidence, self.settings = scenario, vehicle, confidence, settings
        self.anchor_mps = max(scenario.ego.speed_mps, settings.min_planning_speed_mps)
        self._built: dict[float, PathPlanner] = {}
        self._last: PathPlanner | None = None

    def at(self, speed_mps: float) -> PathPlanner:
        """The planner of the band ``speed_mps`` is in (never below ``min_planning_speed_mps``)."""
        band = round((speed_mps - self.anchor_mps) / self.settings.speed_band_mps)
        speed = max(self.anchor_mps + band * self.settings.speed_band_mps, self.settings.min_planning_speed_mps)
        key = round(speed, 9)
        if key not in self._built:
            scenario = dataclasses.replace(self.scenario, ego=dataclasses.replace(self.scenario.ego, speed_mps=speed))
            settings = dataclasses.replace(self.settings.planner, replan_period_s=self.settings.planner_period_s)
            self._built[key] = PathPlanner(scenario, self.vehicle, self.confidence, settings)
        planner = self._built[key]
        if self._last is not None and self._last is not planner:
            planner.continue_from(self._last)
        self._last = planner
        return planner


def _horizon_rows(index: int, t_s: float, times_s: np.ndarray, plan: Plan, accepted: bool, stitched: bool) -> np.ndarray:
    """One plan's rows of the horizons table (numbers; the frame is built once, at the end)."""
    k = np.arange(len(plan.states))
    return np.column_stack([np.full(k.size, index), np.full(k.size, t_s), k, t_s + times_s, plan.states, np.append(plan.inputs, np.nan), np.full(k.size, accepted), np.full(k.size, stitched)])


def _horizon_frame(rows: list[np.ndarray]) -> pd.DataFrame:
    frame = pd.DataFrame(np.vstack(rows) if rows else np.empty((0, 12)), columns=["plan", "t_s", "k", "t_pred_s", *HORIZON_STATES, "steer_rate_radps", "accepted", "stitched"])
    return frame.astype({"plan": int, "k": int, "accepted": bool, "stitched": bool})


def summarise(scenario: Scenario, vehicle: VehicleParams, log: pd.DataFrame, fallbacks: pd.DataFrame, planner: PathPlanner, settings: LoopSettings, outcome: Outcome) -> dict:
    """The one-screen summary of a run: how it ended, safety, comfort, timing of steering, solver times.

    ``outcome`` is how and when the run ended (:class:`Outcome`); ``status`` stays what it was,
    ``stopped`` where the braking fallback ended the run and ``completed`` otherwise.
    ``min_clearance_m`` is over every obstacle, static and moving (a moving one where it exists),
    and ``obstacles`` gives each one's (name, kind, its least clearance and when, its least time to
    collision and when); ``min_time_to_collision_s`` is nuPlan's (:meth:`_Safety.time_to_collision_s`)
    at every logged time, ``None`` where no projection collides, and
    ``time_to_collision_within_bound`` nuPlan's verdict on it (every one above :data:`TTC_LEAST_MIN_S`).
    Steering onset is where the car's front was when the road-wheel angle first reached
    ``onset_steer_rad`` towards the passing side beyond the steady steering the bend calls for
    there, measured back along the road from the near face of the first obstacle in the ego's
    lane; beside it the two last points to steer for that obstacle.
    "Back in lane" is the first time after which the whole footprint stays inside the original
    lane (0 if it never left, ``None`` if it never came back). ``horizon_m`` is how far ahead the
    planner looks (its horizon at the scenario's speed). ``judges`` holds the independent judges of
    :mod:`drivefeel.experiments.judges`: nuPlan's comfort checks, settling and weave, and the onset
    of the avoidance manoeuvre (``manoeuvre_onset_m``, which a steering wiggle cannot set).
    """
    safety = _Safety(scenario, vehicle)
    times_s = log["t_s"].to_numpy()
    shapes = safety.shapes(log["x_m"], log["y_m"], log["psi_rad"])
    clearances = safety.clearances_m(shapes, times_s)
    ttc, ttc_with = safety.time_to_collision_s(log)
    worst = None if np.isnan(ttc).all() else int(np.nanargmin(ttc))
    table = [_obstacle_row(name, kind, clearances[i], ttc, ttc_with == i, times_s) for i, (name, kind) in enumerate(zip(safety.names, safety.kinds))]
    measured = [row["min_clearance_m"] for row in table if row["min_clearance_m"] is not None]
    minimum = min(measured) if measured else None
    lane = scenario.ego_lane
    stretch = safety.before_the_end(log["x_m"], log["y_m"])
    road_margin = safety.road_margin_m(shapes, log["x_m"], log["y_m"])[stretch]
    outside = np.flatnonzero(footprint.road_margin_m(shapes[stretch], lane.polygon) <= 0)
    times = times_s[stretch]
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
    speed = target_speed_mps(scenario, settings)  # the speed it avoids at: the held speed, or the one a run from rest speeds up to
    if ahead:
        first = min(ahead, key=lambda o: o.x_m)
        near_face = first.x_m - first.length_m / 2
        # the steering beyond what the bend calls for (the linear bicycle's steady steering at kappa(s)), as the planner's onset constraint reads it
        steady_steer = steady_state_per_curvature(vehicle, speed)[4] * planner.frame.curvature_at(x_m)
        steering = planner.side * (log["steer_rad"].to_numpy() - steady_steer) >= settings.planner.onset_steer_rad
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
        "status": STOPPED if outcome.kind == STOPPED else COMPLETED,
        "outcome": outcome.kind,
        "outcome_s": outcome.t_s,
        "collided_with": list(outcome.collided_with),
        "duration_s": float(log["t_s"].iloc[-1]),
        "collision": minimum is not None and minimum <= 0.0,
        "min_clearance_m": minimum,
        "obstacles": table,
        "min_time_to_collision_s": None if worst is None else float(ttc[worst]),
        "min_time_to_collision_at_s": None if worst is None else float(times_s[worst]),
        "min_time_to_collision_with": None if worst is None else safety.names[ttc_with[worst]],
        "time_to_collision_within_bound": worst is None or bool(ttc[worst] > TTC_LEAST_MIN_S),
        "left_road": bool((road_margin <= 0).any()),
        "min_road_margin_m": float(road_margin.min()) if len(road_margin) else None,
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
        "plans_safety_insisted": int(log["plan_status"].astype(str).str.contains(SAFETY_INSISTED, regex=False).sum()),
        "planner_solve_median_ms": float(np.median(solves)) if len(solves) else None,
        "planner_solve_p95_ms": float(np.percentile(solves, 95)) if len(solves) else None,
        "planner_solve_max_ms": float(solves.max()) if len(solves) else None,
        "tracker_solve_median_ms": float(log["tracker_solve_s"].median() * 1e3),
        "fallbacks": int(len(fallbacks)),
        "fallbacks_by_kind": {str(k): int(v) for k, v in fallbacks["fallback"].value_counts().items()},
        "judges": {
            "nuplan": judges.nuplan_comfort(log),
            **judges.settling(log["t_s"].to_numpy(), offset_m, log["ay_mps2"].to_numpy() - judges.road_lateral_acceleration_mps2(planner.frame, x_m, np.hypot(log["vx_mps"], log["vy_mps"]).to_numpy())),
            "manoeuvre_onset_m": manoeuvre_onset,
        },
        "settings": dataclasses.asdict(settings),
    }


def time_to_collision_s(scenario: Scenario, vehicle: VehicleParams, log: pd.DataFrame) -> tuple[np.ndarray, list[str | None]]:
    """nuPlan's time to collision at each of the log's rows (NaN where no projection collides) and
    the obstacle it is with (None there); see :meth:`_Safety.time_to_collision_s`."""
    safety = _Safety(scenario, vehicle)
    ttc, which = safety.time_to_collision_s(log)
    return ttc, [safety.names[i] if i >= 0 else None for i in which]


def _obstacle_row(name: str, kind: str, clearance_m: np.ndarray, ttc_s: np.ndarray, with_it: np.ndarray, t_s: np.ndarray) -> dict:
    """One obstacle's row of the summary's table: its least clearance (None if it never existed
    during the run) and least time to collision (None if no projection collided with it), and when."""
    row = {"name": name, "kind": kind, "min_clearance_m": None, "min_clearance_at_s": None, "min_time_to_collision_s": None, "min_time_to_collision_at_s": None}
    if not np.isnan(clearance_m).all():
        i = int(np.nanargmin(clearance_m))
        row |= {"min_clearance_m": float(clearance_m[i]), "min_clearance_at_s": float(t_s[i])}
    if with_it.any():
        i = int(np.flatnonzero(with_it)[np.argmin(ttc_s[with_it])])
        row |= {"min_time_to_collision_s": float(ttc_s[i]), "min_time_to_collision_at_s": float(t_s[i])}
    return row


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


def write_run(result: LoopResult, out_dir, provenance: dict, solution: tuple[VehicleParams, SolutionHeader] | None = None) -> dict:
    """Write a run's ``log.parquet``, ``horizons.parquet``, ``fallbacks.parquet`` and ``summary.json``
    into ``out_dir``, and with ``solution`` (the vehicle and the benchmark) the CommonRoad
    ``solution.xml`` of the driven trajectory (:mod:`drivefeel.experiments.solution`); each file is
    written to a temporary file and renamed. Returns the paths."""
    folder = LoopRunFolder(Path(out_dir))
    paths = {"log": folder.log, "horizons": folder.horizons, "fallbacks": folder.fallbacks}
    for name, frame in (("log", result.log), ("horizons", result.horizons), ("fallbacks", result.fallbacks)):
        write_parquet(paths[name], frame)
    paths["summary"] = folder.summary
    write_json(paths["summary"], {**result.summary, "provenance": provenance})
    if solution is not None:
        paths["solution"] = write_solution(folder.solution, result.log, *solution, computation_time_s=float(result.log["plan_solve_s"].sum()))
    return paths


def format_summary(summary: dict) -> str:
    """The summary on one screen."""

    def number(value, unit: str = "", digits: int = 2) -> str:
        return "n/a" if value is None else f"{value:.{digits}f}{unit}"

    collided = f" with {', '.join(summary['collided_with'])}" if summary["collided_with"] else ""
    measured = sorted((row for row in summary["obstacles"] if row["min_clearance_m"] is not None), key=lambda row: row["min_clearance_m"])
    closest = "; ".join(f"{row['name']} {row['min_clearance_m']:.2f} m at {row['min_clearance_at_s']:.2f} s" for row in measured[:SUMMARY_OBSTACLES])
    closest += f"; {len(measured) - SUMMARY_OBSTACLES} more" if len(measured) > SUMMARY_OBSTACLES else ""
    ttc = summary["min_time_to_collision_s"]
    lines = [
        f"scenario {summary['scenario']}: {summary['outcome']}{collided} after {summary['duration_s']:.2f} s ({summary['status']})",
        f"  collision          {'YES' if summary['collision'] else 'no'} (min clearance {number(summary['min_clearance_m'], ' m')}{'; ' + closest if closest else ''})",
        "  time to collision  " + ("none projected (nuPlan's, 3 s ahead)" if ttc is None else f"min {ttc:.2f} s at {summary['min_time_to_collision_at_s']:.2f} s, with {summary['min_time_to_collision_with']} ({'within' if summary['time_to_collision_within_bound'] else 'under'} nuPlan's {TTC_LEAST_MIN_S} s bound)"),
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
        f"  planner solves     {summary['planner_solves']} ({summary['planner_rescues']} rescued by IPOPT after fatrop failed; {summary['plans_safety_insisted']} solved again insisting on safety), median {number(summary['planner_solve_median_ms'], ' ms')}, p95 {number(summary['planner_solve_p95_ms'], ' ms')}, max {number(summary['planner_solve_max_ms'], ' ms')}; tracker median {number(summary['tracker_solve_median_ms'], ' ms', 3)}"
    )
    kinds = ", ".join(f"{count} {kind}" for kind, count in summary["fallbacks_by_kind"].items())
    lines.append(f"  fallbacks          {summary['fallbacks']}" + (f" ({kinds})" if kinds else ""))
    return "\n".join(lines)
