"""Closed-loop scenarios: a road, obstacles (static and moving), the ego's start and the planner's cost weights.

A scenario is a TOML file (the bundled ones are in ``planner/scenarios/``; ``docs/scenarios.md``
explains the format with the rules each key is checked by)::

    name = "single_obstacle_60kmh"     # [A-Za-z0-9][A-Za-z0-9_-]*; names the evaluation's folder
    description = "..."                # optional free text
    origin = "..."                     # optional: what the scenario reproduces, and from where
    duration_s = 11.0                  # how long the closed loop runs

    [road]                             # straight, along +x ...
    lanes = 2
    lane_width_m = 3.5
    start_x_m = -20.0                  # optional, default 0
    length_m = 250.0

    [road]                             # ... or a road of sections (instead of length_m)
    lanes = 2
    lane_width_m = 3.5
    start_x_m = -20.0                  # optional start pose of the reference line, default (0, 0, 0)
    start_y_m = 0.0
    start_psi_rad = 0.0
    [[road.sections]]                  # one or more, in the direction of travel
    length_m = 42.8                    # a straight (no radius_m)
    [[road.sections]]
    transition_m = 17.1                # a clothoid this long from the previous section's curvature to this one's
    radius_m = 30.0                    # an arc; signed, ISO 8855: positive turns left, negative right
    length_m = 77.2                    # the arc itself, after its clothoid

    [ego]
    lane = 0                           # 0 = rightmost
    x_m = 0.0                          # by x and y (x default 0 on a straight road; y default the lane's centre there) ...
    y_m = 0.2
    s_m = 20.0                         # ... or by arc length along the reference line and
    d_m = 0.2                          #     offset from it (left positive; default the lane's offset)
    psi_rad = 0.0                      # optional, default the road's heading there
    speed_kmh = 60.0                   # converted once, to m/s

    [[obstacles]]                      # none or more
    name = "obstacle"                  # optional, default "obstacle <entry>"
    x_m = 80.0                         # centre by x_m and lane or y_m (lane on a straight road only) ...
    lane = 0
    s_m = 80.0                         # ... or by s_m and lane or d_m
    psi_rad = 0.0                      # optional, default the road's heading there
    length_m = 4.0
    width_m = 1.8

    [[moving]]                         # none or more: a car driving along a lane at a constant speed
    name = "oncoming car"              # optional, default "moving obstacle <entry>"
    s_m = 90.0                         # where it is at t = 0 (its centre), and its lane or d_m
    lane = 1
    oncoming = true                    # optional, default false: against the lane's direction
    speed_kmh = 50.0                   # along the lane's centre line, which it follows round curves
    length_m = 4.0
    width_m = 1.8

    [weights]                          # optional; each key defaults to Weights'
    S = 50.0

The frame is ISO 8855 seen from above: x forward, y to the left, headings counter-clockwise from
+x. A straight road runs along +x: lanes are numbered from the right, from 0, and ``y = 0`` is the
centre line of the rightmost lane, so an ego starting in lane 0 starts at ``y = 0``. A road of
sections has a reference line (lane 0's centre) integrated from its curvature
(:mod:`vehicle.curves`); lane ``i``'s centre is ``d = i * lane_width_m`` to its left and the edges
half a lane beyond the outer lanes, all as polylines within :data:`CHORD_ERROR_M` of the exact
offsets. Where two sections' curvatures differ, the later one's ``transition_m`` is a clothoid
between them, so that the curvature is continuous. A moving car exists from t = 0 until the run
ends or it reaches its lane's end.

Anything that does not fit is a :class:`ScenarioError` naming the file, the key (``obstacles[2]``
is the second ``[[obstacles]]`` entry) and the rule it breaks.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NoReturn

import numpy as np
import shapely

from planner.reference import ROAD_LINE_STEP_M, ReferencePath
from schemas.units import KMH
from vehicle import curves
from vehicle.footprint import footprints

#: Where the bundled scenarios live.
SCENARIO_DIR = Path(__file__).with_name("scenarios")

_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]*")

#: How far a curved road's lane and edge polylines stray at most from the exact offsets of its
#: reference line: a quarter of the millimetre they are promised to, leaving room for the
#: reference's own integration error (:data:`vehicle.curves.CURVE_STEP_M`).
CHORD_ERROR_M = 0.25e-3

#: Time step of a moving obstacle's trajectory along its lane: at 15 m/s on a 26.5 m radius its
#: chords stray 0.27 mm from the lane's centre line.
TRAJECTORY_STEP_S = 0.05

Points = tuple[tuple[float, float], ...]


class RuleError(ValueError):
    """An input file that cannot be read or breaks a rule; says which file, key and rule."""

    def __init__(self, file: Path | str, key: str, rule: str, message: str):
        self.file, self.key, self.rule, self.message = str(file), key, rule, message
        where = f"{self.file}: {key}" if key else self.file
        super().__init__(f"{where}: {message} (rule {rule})")


class ScenarioError(RuleError):
    """A scenario file that cannot be read or breaks a rule."""


@dataclass(frozen=True)
class Lane:
    """One lane: its centre line and its width.

    Attributes
    ----------
    centre_xy_m : tuple of (x, y)
        The centre line as a polyline, in the direction of travel.
    width_m : float
        Width, from one boundary to the other.
    """

    centre_xy_m: Points
    width_m: float

    @functools.cached_property
    def centre_line(self) -> shapely.LineString:
        return shapely.LineString(self.centre_xy_m)

    @functools.cached_property
    def polygon(self) -> shapely.Polygon:
        """The area between the lane's boundaries (the centre line widened, square at its ends)."""
        return self.centre_line.buffer(self.width_m / 2, cap_style="flat", join_style="mitre")

    def lateral_offset_m(self, x_m, y_m) -> np.ndarray:
        """Signed offset of points from the centre line, positive to the left (ISO 8855).

        The offset is measured square to the segment nearest to each point, so points before the
        start or past the end are measured from the first or last segment extended: on a straight
        lane it is ``y - y_centre`` wherever ``x`` is.
        """
        x, y = np.broadcast_arrays(np.asarray(x_m, dtype=float), np.asarray(y_m, dtype=float))
        nodes = np.asarray(self.centre_xy_m, dtype=float)
        segments = np.diff(nodes, axis=0)
        lengths = np.hypot(segments[:, 0], segments[:, 1])
        along_m = shapely.line_locate_point(self.centre_line, shapely.points(x.ravel(), y.ravel()))
        i = np.clip(np.searchsorted(np.cumsum(lengths), along_m), 0, len(segments) - 1)
        tangent = segments[i] / lengths[i, None]
        dx, dy = x.ravel() - nodes[i, 0], y.ravel() - nodes[i, 1]
        return (tangent[:, 0] * dy - tangent[:, 1] * dx).reshape(x.shape)


@dataclass(frozen=True)
class Road:
    """The drivable surface: its lanes, right to left, between two edges.

    Attributes
    ----------
    lanes : tuple of Lane
        The lanes in order from the right (index 0) to the left.
    right_edge_xy_m, left_edge_xy_m : tuple of (x, y)
        The road's edges as polylines in the direction of travel.
    reference : vehicle.curves.Curve or None
        The reference line (lane 0's centre) as its curvature profile, where the road was built
        from one (:meth:`along`); None for :meth:`straight` roads and CommonRoad's lanelets.
    """

    lanes: tuple[Lane, ...]
    right_edge_xy_m: Points
    left_edge_xy_m: Points
    reference: curves.Curve | None = None

    @classmethod
    def straight(cls, lanes: int, lane_width_m: float, length_m: float, start_x_m: float = 0.0) -> Road:
        """A straight road along +x with ``lanes`` equal lanes, lane 0 centred on ``y = 0``."""
        end_x_m = start_x_m + length_m

        def line(y_m: float) -> Points:
            return ((start_x_m, y_m), (end_x_m, y_m))

        return cls(
            lanes=tuple(Lane(line(i * lane_width_m), lane_width_m) for i in range(lanes)),
            right_edge_xy_m=line(-lane_width_m / 2),
            left_edge_xy_m=line((lanes - 0.5) * lane_width_m),
        )

    @classmethod
    def along(cls, reference: curves.Curve, lanes: int, lane_width_m: float) -> Road:
        """``lanes`` equal lanes offset from ``reference`` to the left, lane 0 centred on it, the
        edges half a lane beyond the outer lanes; every line a polyline within
        :data:`CHORD_ERROR_M` of its exact offset."""

        def line(d_m: float) -> Points:
            return tuple(map(tuple, reference.offset_polyline(d_m, CHORD_ERROR_M).tolist()))

        return cls(
            lanes=tuple(Lane(line(i * lane_width_m), lane_width_m) for i in range(lanes)),
            right_edge_xy_m=line(-lane_width_m / 2),
            left_edge_xy_m=line((lanes - 0.5) * lane_width_m),
            reference=reference,
        )

    @functools.cached_property
    def polygon(self) -> shapely.Polygon:
        """The road's area, for :func:`vehicle.footprint.road_margin_m`."""
        return shapely.Polygon(self.right_edge_xy_m + self.left_edge_xy_m[::-1])


@dataclass(frozen=True)
class StaticObstacle:
    """A rectangle that does not move, centred on ``(x_m, y_m)`` and turned by ``psi_rad``.

    Attributes
    ----------
    x_m, y_m : float
        Centre.
    length_m, width_m : float
        Size along and across its heading.
    psi_rad : float
        Heading; 0 lies along the road.
    name : str
        What reports call it.
    outline_xy_m : tuple of (x, y) or None
        The true shape where it is not this rectangle (a CommonRoad polygon or circle); the
        rectangle then covers it, for the planner, and the outline is what collisions and
        clearances are measured to.
    """

    x_m: float
    y_m: float
    length_m: float
    width_m: float
    psi_rad: float = 0.0
    name: str = "obstacle"
    outline_xy_m: Points | None = None

    @functools.cached_property
    def polygon(self) -> shapely.Polygon:
        """The obstacle's shape (its outline, else its rectangle), for :func:`vehicle.footprint.clearance_m`."""
        if self.outline_xy_m is not None:
            return shapely.Polygon(self.outline_xy_m)
        return footprints([self.x_m], [self.y_m], [self.psi_rad], self.length_m, self.width_m)[0]


@dataclass(frozen=True)
class Trajectory:
    """Poses over time: a moving obstacle's path, as its file gives it or as predicted.

    Attributes
    ----------
    t_s : tuple of float
        Times from the scenario's start, strictly increasing; at least one.
    x_m, y_m, psi_rad : tuple of float
        The centre and heading at each time.

    Between two times the pose is interpolated linearly (the heading along its shortest turn);
    before the first time the obstacle is not there yet, and after the last it is gone
    (CommonRoad's semantics: an obstacle exists over its trajectory's time interval only).
    """

    t_s: tuple[float, ...]
    x_m: tuple[float, ...]
    y_m: tuple[float, ...]
    psi_rad: tuple[float, ...]

    def __post_init__(self):
        sizes = {len(self.t_s), len(self.x_m), len(self.y_m), len(self.psi_rad)}
        if len(sizes) != 1 or not self.t_s:
            raise ValueError(f"a trajectory needs as many times, x, y and headings, at least one; got {sorted(sizes)}")
        if len(self.t_s) > 1 and not (np.diff(self.t_s) > 0).all():
            raise ValueError("a trajectory's times must increase strictly")

    @classmethod
    def constant_velocity(cls, x_m: float, y_m: float, psi_rad: float, speed_mps: float, t0_s: float, t1_s: float, dt_s: float = 0.1) -> Trajectory:
        """Straight on along ``psi_rad`` at ``speed_mps`` from ``t0_s`` to ``t1_s`` (the prediction
        for an obstacle that has only an initial state)."""
        t = np.append(np.arange(t0_s, t1_s, dt_s), t1_s) if t1_s > t0_s else np.array([t0_s])
        d = speed_mps * (t - t0_s)
        return cls(tuple(t), tuple(x_m + d * math.cos(psi_rad)), tuple(y_m + d * math.sin(psi_rad)), tuple(np.full(t.size, psi_rad)))

    def present(self, t_s) -> np.ndarray:
        """Whether the obstacle exists at each of ``t_s``."""
        t = np.asarray(t_s, float)
        return (t >= self.t_s[0] - 1e-9) & (t <= self.t_s[-1] + 1e-9)

    def pose_at(self, t_s) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(x, y, psi)`` at each of ``t_s``, clamped to the first and last pose outside the
        interval (ask :meth:`present` whether it is there)."""
        t = np.asarray(t_s, float)
        times = np.asarray(self.t_s, float)
        psi = np.unwrap(np.asarray(self.psi_rad, float))
        return np.interp(t, times, self.x_m), np.interp(t, times, self.y_m), np.interp(t, times, psi)


@dataclass(frozen=True)
class MovingObstacle:
    """A rectangle that moves along a :class:`Trajectory` (its centre and heading).

    Attributes
    ----------
    trajectory : Trajectory
    length_m, width_m : float
        Size along and across its heading.
    name : str
        What reports call it.
    predicted : bool
        True where the trajectory is drivefeel's constant-velocity prediction from the initial
        state, not the file's own.
    """

    trajectory: Trajectory
    length_m: float
    width_m: float
    name: str = "moving obstacle"
    predicted: bool = False

    def polygons_at(self, t_s) -> np.ndarray:
        """Its rectangle at each of ``t_s`` (None where it is not there)."""
        x, y, psi = self.trajectory.pose_at(t_s)
        shapes = footprints(np.atleast_1d(x), np.atleast_1d(y), np.atleast_1d(psi), self.length_m, self.width_m)
        return np.where(self.trajectory.present(np.atleast_1d(t_s)), shapes, None)


@dataclass(frozen=True)
class Goal:
    """Where and when a run succeeds: CommonRoad's goal region of the planning problem.

    Attributes
    ----------
    outline_xy_m : tuple of polylines
        The region as one or more closed outlines; the ego's centre in any of them counts.
    time_s : (float, float) or None
        The time interval in which it must get there; None for any time.
    speed_mps : (float, float) or None
        The speed interval it must have there; None for any speed.
    """

    outline_xy_m: tuple[Points, ...]
    time_s: tuple[float, float] | None = None
    speed_mps: tuple[float, float] | None = None

    @functools.cached_property
    def region(self):
        return shapely.union_all([shapely.Polygon(points) for points in self.outline_xy_m])

    def reached(self, x_m, y_m, t_s, speed_mps) -> np.ndarray:
        """Whether each sample is in the region, in the time interval and in the speed interval."""
        x, y, t, v = np.broadcast_arrays(*(np.asarray(a, float) for a in (x_m, y_m, t_s, speed_mps)))
        inside = shapely.covers(self.region, shapely.points(x.ravel(), y.ravel())).reshape(x.shape)
        if self.time_s is not None:
            inside &= (t >= self.time_s[0]) & (t <= self.time_s[1])
        if self.speed_mps is not None:
            inside &= (v >= self.speed_mps[0]) & (v <= self.speed_mps[1])
        return inside


@dataclass(frozen=True)
class EgoStart:
    """Where and how fast the ego starts.

    Attributes
    ----------
    lane : int
        The lane it starts in and tracks (0 = rightmost).
    x_m, y_m : float
        Position of its centre of gravity.
    speed_mps : float
        Speed, held for the whole run.
    psi_rad : float
        Heading; 0 lies along the road.
    """

    lane: int
    x_m: float
    y_m: float
    speed_mps: float
    psi_rad: float = 0.0


@dataclass(frozen=True)
class Weights:
    """The planner's cost weights. Only their ratios matter; each is dimensionless.

    Attributes
    ----------
    Q : float
        Tracking of the ego lane's centre line. 1 is the reference the other weights are relative to.
    S : float
        The obstacles' potential field. The paper sweeps S from 30 to 80 for one obstacle; 50 is
        taken from inside that sweep as the nominal. Its double-obstacle case uses S = 20 (set in
        ``double_obstacle_30kmh.toml``), so that one obstacle's field does not push the car into
        the other.
    L : float
        The road edges' potential field. No source available here gives it; 10 is drivefeel's
        choice, to tune with the planner.
    R : float
        Occupant confidence (the exported classifier's cost). No source available here gives
        it; 10 is drivefeel's choice, to tune with the planner.
    """

    Q: float = 1.0
    S: float = 50.0
    L: float = 10.0
    R: float = 10.0


@dataclass(frozen=True)
class Scenario:
    """Everything a closed-loop run needs besides the vehicle and the planner's settings.

    Attributes
    ----------
    name : str
        Identifier; names the evaluation's output folder.
    road : Road
    ego : EgoStart
    duration_s : float
        How long the closed loop runs.
    obstacles : tuple of StaticObstacle
    weights : Weights
    moving : tuple of MovingObstacle
        Obstacles that move, each over its own time interval.
    goal : Goal or None
        Where the run succeeds; None: it runs for ``duration_s``.
    description : str
        What happens in it.
    origin : str
        What it reproduces and where its numbers come from (a paper's test, a CommonRoad file,
        drivefeel's own choice), so that no result passes for more than it is.
    """

    name: str
    road: Road
    ego: EgoStart
    duration_s: float
    obstacles: tuple[StaticObstacle, ...] = ()
    weights: Weights = field(default_factory=Weights)
    description: str = ""
    origin: str = ""
    moving: tuple[MovingObstacle, ...] = ()
    goal: Goal | None = None

    @property
    def ego_lane(self) -> Lane:
        return self.road.lanes[self.ego.lane]

    @functools.cached_property
    def frame(self) -> ReferencePath:
        """The ego lane's centre line with continuous curvature: the planner's frame, and the one
        the variations move obstacles in and the review draws fields in. Sampled from the road's
        exact reference curve where it was built from one (its curvature as designed, offset to the
        lane: ``kappa / (1 - d kappa)``); else fitted through the lane's polyline
        (:meth:`ReferencePath.road_line`, which overshot the bundled 30 m arc's curvature by 3 %)."""
        reference = self.road.reference
        if reference is None:
            return ReferencePath.road_line(self.ego_lane.centre_xy_m)
        start = self.ego_lane.centre_xy_m[0]
        d_m = float(reference.stations(start[0], start[1])[1])
        s_m = np.linspace(0.0, reference.length_m, max(2, math.ceil(reference.length_m / ROAD_LINE_STEP_M) + 1))
        x_m, y_m = reference.offset_at(s_m, d_m)
        samples = reference.samples
        psi_rad = np.interp(s_m, samples["s_m"], samples["psi_rad"])
        kappa = np.interp(s_m, samples["s_m"], samples["curvature_1pm"])
        return ReferencePath(x_m, y_m, psi_rad, kappa / (1.0 - d_m * kappa))


def trajectory_along(reference: curves.Curve, s_m: float, d_m: float, speed_mps: float, t1_s: float, oncoming: bool = False, dt_s: float = TRAJECTORY_STEP_S) -> Trajectory:
    """A car's poses driving at ``speed_mps`` along the line ``d_m`` left of ``reference`` (a lane's
    centre line) from where ``s_m`` crosses it, from t = 0 to ``t1_s`` or until it reaches the
    line's end (then it is gone); ``oncoming`` drives against the line's direction.

    The speed is along the line itself, whose length differs from the reference's on a curve (by
    ``1 - d kappa``), and the heading is the line's tangent, so the car follows the lane's curve.
    """
    p = reference.samples
    x, y = reference.offset_at(p["s_m"], d_m)
    along = reference.offset_lengths_m(d_m)
    start = float(np.interp(s_m, p["s_m"], along))
    room_m = start if oncoming else along[-1] - start
    t_end = t1_s if speed_mps == 0 else min(t1_s, room_m / speed_mps)
    t = np.arange(0.0, t_end, dt_s) if t_end > 0 else np.zeros(1)
    if t_end - t[-1] > 1e-9:
        t = np.append(t, t_end)
    position = start + (-speed_mps if oncoming else speed_mps) * t
    psi = np.interp(position, along, p["psi_rad"]) + (math.pi if oncoming else 0.0)
    return Trajectory(tuple(t.tolist()), tuple(np.interp(position, along, x).tolist()), tuple(np.interp(position, along, y).tolist()), tuple(psi.tolist()))


def read_toml(path: Path, error: type[RuleError]) -> dict:
    """A TOML file's document; a missing, unreadable or malformed file is ``error`` naming the rule."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise error(path, "", "file_exists", "no such file") from None
    except (OSError, UnicodeDecodeError) as reason:
        raise error(path, "", "readable", str(reason)) from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as reason:
        raise error(path, "", "toml_syntax", str(reason)) from None


def load_scenario(path: Path | str) -> Scenario:
    """Read a scenario file (schema in the module docstring), checking every key and value."""
    path = Path(path)
    return _Reader(path).scenario(read_toml(path, ScenarioError))


def bundled() -> list[Path]:
    """The scenario files that ship with drivefeel, by name."""
    return sorted(SCENARIO_DIR.glob("*.toml"))


def load_bundled(name: str) -> Scenario:
    """The bundled scenario called ``name`` (its file's stem)."""
    known = {path.stem: path for path in bundled()}
    if name not in known:
        raise ScenarioError(SCENARIO_DIR, "name", "known_scenario", f"no bundled scenario {name!r}; known: {', '.join(known)}")
    return load_scenario(known[name])


class FileChecks:
    """Checks of one TOML file's values; each failure raises :attr:`error` naming the file, the
    key and the rule. The scenario's reader and the sweep's build on it."""

    error: type[RuleError] = ScenarioError

    def __init__(self, path: Path):
        self.path = path

    def fail(self, key: str, rule: str, message: str) -> NoReturn:
        raise self.error(self.path, key, rule, message)

    def table(self, key: str, value: Any, required: set[str], optional: set[str]) -> dict:
        if not isinstance(value, dict):
            self.fail(key, "table", f"must be a table, got {value!r}")
        prefix = f"{key}." if key else ""
        for name in value:
            if name not in required | optional:
                self.fail(prefix + name, "known_key", f"unknown key; known: {', '.join(sorted(required | optional))}")
        for name in sorted(required - set(value)):
            self.fail(prefix + name, "required_key", "missing")
        return value

    def number(self, key: str, value: Any, rule: str | None = None) -> float:
        """A finite number; ``rule`` ``positive`` (> 0) or ``non_negative`` (>= 0) bounds it."""
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            self.fail(key, "number", f"must be a finite number, got {value!r}")
        if rule == "positive" and not value > 0:
            self.fail(key, rule, f"must be > 0, got {value!r}")
        if rule == "non_negative" and not value >= 0:
            self.fail(key, rule, f"must be >= 0, got {value!r}")
        return float(value)

    def text(self, key: str, value: Any) -> str:
        if not isinstance(value, str):
            self.fail(key, "text", f"must be text, got {value!r}")
        return value



class _Reader(FileChecks):
    """A scenario file's checks."""

    def lane(self, key: str, value: Any, road: Road) -> int:
        if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value < len(road.lanes):
            self.fail(key, "lane_index", f"must be an integer from 0 (rightmost) to {len(road.lanes) - 1}, got {value!r}")
        return value

    def scenario(self, document: dict) -> Scenario:
        top = self.table("", document, {"name", "duration_s", "road", "ego"}, {"description", "origin", "obstacles", "moving", "weights"})
        name = self.text("name", top["name"])
        if not _NAME.fullmatch(name):
            self.fail("name", "id_pattern", f"must match {_NAME.pattern}, got {name!r}")
        road, reference = self.road(top["road"])
        ego = self.ego(top["ego"], road, reference)
        duration_s = self.number("duration_s", top["duration_s"], "positive")
        lane = road.lanes[ego.lane].centre_line
        ahead_m = lane.length - shapely.line_locate_point(lane, shapely.Point(ego.x_m, ego.y_m))
        if ego.speed_mps * duration_s > ahead_m:
            self.fail("duration_s", "road_length", f"at {ego.speed_mps / KMH:g} km/h for {duration_s:g} s the ego drives {ego.speed_mps * duration_s:.1f} m, past the end of lane {ego.lane} {ahead_m:.1f} m ahead")
        obstacles = tuple(self.obstacle(f"obstacles[{i}]", entry, i, road, reference, ego) for i, entry in self.entries(top, "obstacles"))
        moving = tuple(self.moving(f"moving[{i}]", entry, i, road, reference, ego, duration_s) for i, entry in self.entries(top, "moving"))
        return Scenario(
            name=name,
            road=road,
            ego=ego,
            duration_s=duration_s,
            obstacles=obstacles,
            weights=self.weights(top.get("weights", {})),
            description=self.text("description", top.get("description", "")),
            origin=self.text("origin", top.get("origin", "")),
            moving=moving,
        )

    def entries(self, top: dict, key: str) -> list[tuple[int, Any]]:
        value = top.get(key, [])
        if not isinstance(value, list):
            self.fail(key, "table_array", f"must be [[{key}]] tables")
        return list(enumerate(value, start=1))

    def road(self, value: Any) -> tuple[Road, curves.Curve]:
        """The road, and its reference line (lane 0's centre) to place things along; a straight
        road's is the line along +x from ``(start_x_m, 0)``."""
        table = self.table("road", value, {"lanes", "lane_width_m"}, {"length_m", "start_x_m", "sections", "start_y_m", "start_psi_rad"})
        lanes = table["lanes"]
        if isinstance(lanes, bool) or not isinstance(lanes, int) or lanes < 1:
            self.fail("road.lanes", "lane_count", f"must be an integer >= 1, got {lanes!r}")
        lane_width_m = self.number("road.lane_width_m", table["lane_width_m"], "positive")
        if ("length_m" in table) == ("sections" in table):
            self.fail("road", "length_or_sections", "give length_m (a straight road along +x) or [[road.sections]] (straights and arcs joined by clothoids), one of the two")
        start_x_m = self.number("road.start_x_m", table.get("start_x_m", 0.0))
        if "length_m" in table:
            for key in ("start_y_m", "start_psi_rad"):
                if key in table:
                    self.fail(f"road.{key}", "sections_only", "places a road of [[road.sections]]; a straight road (length_m) runs along +x from (start_x_m, 0)")
            length_m = self.number("road.length_m", table["length_m"], "positive")
            return Road.straight(lanes, lane_width_m, length_m, start_x_m), curves.Curve((curves.straight(length_m),), x0_m=start_x_m)
        offsets_m = {"right": lane_width_m / 2, "left": (lanes - 0.5) * lane_width_m}
        reference = curves.Curve(
            self.sections(table["sections"], offsets_m),
            x0_m=start_x_m,
            y0_m=self.number("road.start_y_m", table.get("start_y_m", 0.0)),
            psi0_rad=self.number("road.start_psi_rad", table.get("start_psi_rad", 0.0)),
        )
        road = Road.along(reference, lanes, lane_width_m)
        lines = [shapely.LineString(line) for line in (road.right_edge_xy_m, road.left_edge_xy_m)]
        if not road.polygon.is_valid or not all(line.is_simple for line in lines):
            where = shapely.is_valid_reason(road.polygon)
            self.fail("road.sections", "self_crossing", f"the road crosses or overlaps itself ({where}); shorten or straighten its sections")
        return road, reference

    def sections(self, value: Any, offsets_m: dict[str, float]) -> tuple[curves.Piece, ...]:
        """The ``[[road.sections]]`` as pieces, a clothoid before each section that has a ``transition_m``."""
        if not isinstance(value, list) or not value:
            self.fail("road.sections", "table_array", "must be one or more [[road.sections]] tables")
        pieces: list[curves.Piece] = []
        previous: float | None = None
        for i, entry in enumerate(value, start=1):
            key = f"road.sections[{i}]"
            table = self.table(key, entry, {"length_m"}, {"radius_m", "transition_m"})
            length_m = self.number(f"{key}.length_m", table["length_m"], "positive")
            curvature = 0.0
            if "radius_m" in table:
                radius_m = self.number(f"{key}.radius_m", table["radius_m"])
                side = "left" if radius_m > 0 else "right"
                if radius_m == 0:
                    self.fail(f"{key}.radius_m", "radius_nonzero", "must not be 0: positive turns left, negative right; leave radius_m out for a straight")
                if abs(radius_m) <= offsets_m[side]:
                    self.fail(
                        f"{key}.radius_m",
                        "radius_too_tight",
                        f"a {side} curve of radius {abs(radius_m):g} m folds the road's {side} edge, {offsets_m[side]:g} m to the {side} of the reference line (lane 0's centre), back on itself; give a radius above {offsets_m[side]:g} m",
                    )
                curvature = 1.0 / radius_m
            transition_m = self.number(f"{key}.transition_m", table.get("transition_m", 0.0), "non_negative")
            if previous is None and transition_m > 0:
                self.fail(f"{key}.transition_m", "first_transition", "the first section has no section before it to lead in from: leave transition_m out")
            if previous is not None and curvature != previous and transition_m == 0:
                self.fail(
                    key,
                    "clothoid_transition",
                    f"its curvature {curvature:.4g} 1/m differs from the previous section's {previous:.4g} 1/m: give transition_m > 0, the length of the clothoid between them, so that the curvature is continuous",
                )
            if transition_m > 0:
                pieces.append(curves.clothoid(transition_m, previous, curvature))
            pieces.append(curves.Piece(length_m, curvature, curvature))
            previous = curvature
        return tuple(pieces)

    def place(self, key: str, table: dict, road: Road, reference: curves.Curve, lane: int | None) -> tuple[float, float, float]:
        """``(x, y, the road's heading there)`` of an entry placed by ``s_m`` with ``lane`` or
        ``d_m``, or by ``x_m`` with ``lane`` or ``y_m``; ``lane`` is the ego's (always given) or
        None for an obstacle (which then needs ``lane`` in the table, or ``d_m``/``y_m``)."""
        straight, is_ego = road.reference is None, lane is not None
        by_s, by_x = "s_m" in table or "d_m" in table, "x_m" in table or "y_m" in table
        if by_s and by_x:
            self.fail(key, "s_or_x", "place it by s_m (along the road's reference line, with lane or d_m) or by x_m and y_m, not both")
        if not by_s and not by_x and not straight:
            self.fail(key, "s_or_x", "on a road of sections, place it by s_m (along the road's reference line, with lane or d_m) or by x_m and y_m")
        lateral = "d_m" if by_s else "y_m"
        if lane is None:
            if ("lane" in table) == (lateral in table):
                what = "moving obstacle" if key.startswith("moving") else "obstacle"
                self.fail(key, "lane_or_d" if by_s else "lane_or_y", f"give the {what}'s lane or its {lateral}, one of the two")
            if "lane" in table:
                lane = self.lane(f"{key}.lane", table["lane"], road)
        if by_s:
            if "s_m" not in table:
                self.fail(f"{key}.s_m", "required_key", "missing: d_m says how far across the road, s_m where along it")
            s_m = self.number(f"{key}.s_m", table["s_m"])
            if not 0 <= s_m <= reference.length_m:
                self.fail(f"{key}.s_m", "along_road", f"must lie on the road, from 0 to its length {reference.length_m:g} m, got {s_m:g}")
            d_m = self.number(f"{key}.d_m", table["d_m"]) if "d_m" in table else lane * road.lanes[0].width_m
            x, y = reference.offset_at(s_m, d_m)
            return float(x), float(y), float(reference.pose_at(s_m)[2])
        if "y_m" not in table and not straight:
            self.fail(key, "y_required", "on a road of sections a lane has no single y: give y_m with x_m, or place it by s_m and lane")
        if "x_m" not in table and not (is_ego and straight):
            self.fail(f"{key}.x_m", "required_key", "missing: y_m says how far across, x_m where along")
        x_m = self.number(f"{key}.x_m", table.get("x_m", 0.0))
        y_m = self.number(f"{key}.y_m", table["y_m"]) if "y_m" in table else road.lanes[lane].centre_xy_m[0][1]
        s_m, _ = reference.stations(x_m, y_m)
        return x_m, y_m, float(reference.pose_at(s_m)[2])

    def ego(self, value: Any, road: Road, reference: curves.Curve) -> EgoStart:
        table = self.table("ego", value, {"lane", "speed_kmh"}, {"x_m", "y_m", "s_m", "d_m", "psi_rad"})
        lane = self.lane("ego.lane", table["lane"], road)
        x_m, y_m, heading_rad = self.place("ego", table, road, reference, lane)
        if not road.lanes[lane].polygon.covers(shapely.Point(x_m, y_m)):
            given = next((f"ego.{k}" for k in ("d_m", "y_m", "s_m") if k in table), "ego.x_m")
            self.fail(given, "in_lane", f"({x_m:g}, {y_m:g}) m is not in lane {lane}")
        speed_mps = self.number("ego.speed_kmh", table["speed_kmh"], "positive") * KMH
        psi_rad = self.number("ego.psi_rad", table.get("psi_rad", heading_rad))
        return EgoStart(lane=lane, x_m=x_m, y_m=y_m, speed_mps=speed_mps, psi_rad=psi_rad)

    def obstacle(self, key: str, value: Any, entry: int, road: Road, reference: curves.Curve, ego: EgoStart) -> StaticObstacle:
        table = self.table(key, value, {"length_m", "width_m"}, {"name", "lane", "x_m", "y_m", "s_m", "d_m", "psi_rad"})
        x_m, y_m, heading_rad = self.place(key, table, road, reference, None)
        obstacle = StaticObstacle(
            x_m=x_m,
            y_m=y_m,
            length_m=self.number(f"{key}.length_m", table["length_m"], "positive"),
            width_m=self.number(f"{key}.width_m", table["width_m"], "positive"),
            psi_rad=self.number(f"{key}.psi_rad", table.get("psi_rad", heading_rad)),
            name=self.text(f"{key}.name", table.get("name", f"obstacle {entry}")),
        )
        self.clear(key, obstacle.polygon, road, ego)
        return obstacle

    def moving(self, key: str, value: Any, entry: int, road: Road, reference: curves.Curve, ego: EgoStart, duration_s: float) -> MovingObstacle:
        """A car that drives along its lane's centre line (or a line ``d_m`` off the reference) at
        a constant speed, with the lane or against it, until the run ends or it reaches the road's end."""
        table = self.table(key, value, {"s_m", "speed_kmh", "length_m", "width_m"}, {"name", "lane", "d_m", "oncoming"})
        x_m, y_m, _ = self.place(key, table, road, reference, None)
        s_m = float(table["s_m"])
        d_m = float(table["d_m"]) if "d_m" in table else table["lane"] * road.lanes[0].width_m
        oncoming = table.get("oncoming", False)
        if not isinstance(oncoming, bool):
            self.fail(f"{key}.oncoming", "boolean", f"must be true (it drives against the lane's direction) or false, got {oncoming!r}")
        speed_mps = self.number(f"{key}.speed_kmh", table["speed_kmh"], "non_negative") * KMH
        obstacle = MovingObstacle(
            trajectory=trajectory_along(reference, s_m, d_m, speed_mps, duration_s, oncoming),
            length_m=self.number(f"{key}.length_m", table["length_m"], "positive"),
            width_m=self.number(f"{key}.width_m", table["width_m"], "positive"),
            name=self.text(f"{key}.name", table.get("name", f"moving obstacle {entry}")),
        )
        self.clear(key, obstacle.polygons_at(0.0)[0], road, ego)
        return obstacle

    def clear(self, key: str, polygon, road: Road, ego: EgoStart) -> None:
        """An obstacle's shape (at the start) must lie on the road and not on the ego's start."""
        x_m, y_m = shapely.centroid(polygon).x, shapely.centroid(polygon).y
        if not road.polygon.covers(polygon):
            self.fail(key, "on_road", f"the obstacle at ({x_m:g}, {y_m:g}) m is not wholly on the road")
        if polygon.covers(shapely.Point(ego.x_m, ego.y_m)):
            self.fail(key, "ego_clear", f"the ego starts inside the obstacle at ({x_m:g}, {y_m:g}) m")

    def weights(self, value: Any) -> Weights:
        names = {f.name for f in dataclasses.fields(Weights)}
        table = self.table("weights", value, set(), names)
        return Weights(**{name: self.number(f"weights.{name}", v, "non_negative") for name, v in table.items()})
