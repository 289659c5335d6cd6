"""Closed-loop scenarios: a road, static obstacles, the ego's start and the planner's cost weights.

A scenario is a TOML file (the bundled ones are in ``planner/scenarios/``)::

    name = "single_obstacle_60kmh"     # [A-Za-z0-9][A-Za-z0-9_-]*; names the evaluation's folder
    description = "..."                # optional free text
    origin = "..."                     # optional: what the scenario reproduces, and from where
    duration_s = 11.0                  # how long the closed loop runs

    [road]                             # straight, along +x
    lanes = 2
    lane_width_m = 3.5
    start_x_m = -20.0                  # optional, default 0
    length_m = 250.0

    [ego]
    lane = 0                           # 0 = rightmost
    x_m = 0.0                          # optional, default 0
    y_m = 0.2                          # optional, default the lane's centre; must lie in the lane
    psi_rad = 0.0                      # optional, default 0
    speed_kmh = 60.0                   # converted once, to m/s

    [[obstacles]]                      # none or more
    name = "obstacle"                  # optional, default "obstacle <entry>"
    x_m = 80.0                         # centre
    lane = 0                           # centred in a lane, or y_m = ... (one of the two)
    psi_rad = 0.0                      # optional, default 0
    length_m = 4.0
    width_m = 1.8

    [weights]                          # optional; each key defaults to Weights'
    S = 50.0

The frame is the road's, ISO 8855 seen from above: x along the road, y to the left, headings
counter-clockwise from +x. Lanes are numbered from the right, from 0, and ``y = 0`` is the centre
line of the rightmost lane, so an ego starting in lane 0 starts at ``y = 0``.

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

from schemas.units import KMH
from vehicle.footprint import footprints

#: Where the bundled scenarios live.
SCENARIO_DIR = Path(__file__).with_name("scenarios")

_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9_-]*")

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
    """

    lanes: tuple[Lane, ...]
    right_edge_xy_m: Points
    left_edge_xy_m: Points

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
        top = self.table("", document, {"name", "duration_s", "road", "ego"}, {"description", "origin", "obstacles", "weights"})
        name = self.text("name", top["name"])
        if not _NAME.fullmatch(name):
            self.fail("name", "id_pattern", f"must match {_NAME.pattern}, got {name!r}")
        road = self.road(top["road"])
        ego = self.ego(top["ego"], road)
        duration_s = self.number("duration_s", top["duration_s"], "positive")
        end_x_m = road.right_edge_xy_m[-1][0]
        if ego.x_m + ego.speed_mps * duration_s > end_x_m:
            self.fail("duration_s", "road_length", f"at {ego.speed_mps / KMH:g} km/h for {duration_s:g} s the ego passes the road's end at x = {end_x_m:g} m")
        entries = top.get("obstacles", [])
        if not isinstance(entries, list):
            self.fail("obstacles", "table_array", "must be [[obstacles]] tables")
        obstacles = tuple(self.obstacle(f"obstacles[{i}]", entry, i, road, ego) for i, entry in enumerate(entries, start=1))
        return Scenario(
            name=name,
            road=road,
            ego=ego,
            duration_s=duration_s,
            obstacles=obstacles,
            weights=self.weights(top.get("weights", {})),
            description=self.text("description", top.get("description", "")),
            origin=self.text("origin", top.get("origin", "")),
        )

    def road(self, value: Any) -> Road:
        table = self.table("road", value, {"lanes", "lane_width_m", "length_m"}, {"start_x_m"})
        lanes = table["lanes"]
        if isinstance(lanes, bool) or not isinstance(lanes, int) or lanes < 1:
            self.fail("road.lanes", "lane_count", f"must be an integer >= 1, got {lanes!r}")
        return Road.straight(
            lanes,
            self.number("road.lane_width_m", table["lane_width_m"], "positive"),
            self.number("road.length_m", table["length_m"], "positive"),
            self.number("road.start_x_m", table.get("start_x_m", 0.0)),
        )

    def ego(self, value: Any, road: Road) -> EgoStart:
        table = self.table("ego", value, {"lane", "speed_kmh"}, {"x_m", "y_m", "psi_rad"})
        lane = self.lane("ego.lane", table["lane"], road)
        centre = road.lanes[lane]
        x_m = self.number("ego.x_m", table.get("x_m", 0.0))
        y_m = self.number("ego.y_m", table.get("y_m", centre.centre_xy_m[0][1]))
        if not centre.polygon.covers(shapely.Point(x_m, y_m)):
            self.fail("ego.y_m" if "y_m" in table else "ego.x_m", "in_lane", f"({x_m:g}, {y_m:g}) m is not in lane {lane}")
        speed_mps = self.number("ego.speed_kmh", table["speed_kmh"], "positive") * KMH
        return EgoStart(lane=lane, x_m=x_m, y_m=y_m, speed_mps=speed_mps, psi_rad=self.number("ego.psi_rad", table.get("psi_rad", 0.0)))

    def obstacle(self, key: str, value: Any, entry: int, road: Road, ego: EgoStart) -> StaticObstacle:
        table = self.table(key, value, {"x_m", "length_m", "width_m"}, {"name", "lane", "y_m", "psi_rad"})
        if ("lane" in table) == ("y_m" in table):
            self.fail(key, "lane_or_y", "give the obstacle's lane or its y_m, one of the two")
        if "lane" in table:
            y_m = road.lanes[self.lane(f"{key}.lane", table["lane"], road)].centre_xy_m[0][1]
        else:
            y_m = self.number(f"{key}.y_m", table["y_m"])
        obstacle = StaticObstacle(
            x_m=self.number(f"{key}.x_m", table["x_m"]),
            y_m=y_m,
            length_m=self.number(f"{key}.length_m", table["length_m"], "positive"),
            width_m=self.number(f"{key}.width_m", table["width_m"], "positive"),
            psi_rad=self.number(f"{key}.psi_rad", table.get("psi_rad", 0.0)),
            name=self.text(f"{key}.name", table.get("name", f"obstacle {entry}")),
        )
        if not road.polygon.covers(obstacle.polygon):
            self.fail(key, "on_road", f"the obstacle at ({obstacle.x_m:g}, {obstacle.y_m:g}) m is not wholly on the road")
        if obstacle.polygon.covers(shapely.Point(ego.x_m, ego.y_m)):
            self.fail(key, "ego_clear", f"the ego starts inside the obstacle at ({obstacle.x_m:g}, {obstacle.y_m:g}) m")
        return obstacle

    def weights(self, value: Any) -> Weights:
        names = {f.name for f in dataclasses.fields(Weights)}
        table = self.table("weights", value, set(), names)
        return Weights(**{name: self.number(f"weights.{name}", v, "non_negative") for name, v in table.items()})
