"""CommonRoad scenario files (XML, 2018b and 2020a) read into a :class:`~planner.scenario.Scenario`.

drivefeel reads the XML itself with :mod:`xml.etree.ElementTree`. The CommonRoad libraries do not
fit one environment with mlflow (which pins ``protobuf`` 7 here, and needs ``protobuf>=5``):
``commonroad-io`` 2026.1 requires ``protobuf==3.20.2``; ``commonroad-route-planner`` 2025.1.0 and
``commonroad-clcs`` 2025.2.0 both require ``commonroad-io`` (and the route planner also
``commonroad-clcs``), so they bring the same pin. ``docs/commonroad.md`` says more. What a
closed-loop run needs is read:

Route -> :class:`~planner.scenario.Road`
    The route starts at a lanelet under the ego. With a goal on the network it is the shortest
    chain, breadth-first, of successors and lane changes (to an ``adjacentLeft`` /
    ``adjacentRight`` running the same way) from there to a lanelet the goal lies on (and on
    through successors the goal region still lies on), starting from the lanelet heading most
    nearly the ego's way from which the goal can be reached (at a junction, where lanelets
    overlap, the one turning towards the goal). Without a goal it starts on the lanelet heading
    most nearly the ego's way and follows the first successor to the network's end (or to a
    lanelet it has passed already). The route is cut into sections where it steps to a
    successor; each section's row is its lanelet and those beside it, through the adjacencies,
    from the ego's right to its left. The rows are lined up by the route's steps, and a lane is a
    position that has a lanelet in every row, each the successor of the one before: the road is
    the widest band of such lanes around the ego's, so it runs the whole route. Lanelets of a
    row outside the band (a lane that starts or ends part-way) are left out and listed in
    :attr:`CommonRoadScenario.skipped_other`; a route that itself needs such a lane (the ego's
    lane ends and the route changes lanes before it does) is refused (rule ``lane_continuity``).
    A neighbour whose width varies by more than :data:`WIDTH_SPREAD_TOLERANCE_M` ends the band
    there too (and is listed); a lane of the route's that does is refused (rule ``lane_width``).

    Directions are the ego's: a lanelet running against the ego (``drivingDir="opposite"``) is read
    backwards: its points reversed, its left and right bounds swapped, its predecessors taken as
    its successors. A lane's bounds are its lanelets' bounds joined end to start (the joint's
    second point dropped; the ends must meet within :data:`JOINT_TOLERANCE_M`, rule
    ``lanelet_joint``); its centre line is the mean of its bounds point by point (bounds with
    different numbers of points are resampled to the same fractions of their lengths), its width
    the mean distance between them, which may vary along the lane by at most
    :data:`WIDTH_SPREAD_TOLERANCE_M` (rule ``lane_width``). The road's edges are the outer bounds
    of its outermost lanes. The road may bend: the planner works along the lanes' centre lines.

Obstacles
    Static: 2018b ``<obstacle>`` with ``<role>static</role>`` and 2020a ``<staticObstacle>``.
    Dynamic: 2018b ``<role>dynamic</role>`` and 2020a ``<dynamicObstacle>`` become
    :class:`~planner.scenario.MovingObstacle`: the initial state (2018b files may give none: then
    the trajectory's first state is it) and the ``<trajectory>`` states as a
    :class:`~planner.scenario.Trajectory`; times are steps of the file's ``timeStepSize``,
    converted once to seconds. A state's value may be exact or an interval (its midpoint is
    taken; a position given as a region, an uncertain position, at the region's centroid). Without
    a trajectory, the initial state's ``velocity`` is held:
    :meth:`Trajectory.constant_velocity` to the end of the run, marked ``predicted``. An
    ``occupancySet`` (a set-based prediction) is refused (rule ``obstacle_prediction``) rather
    than dropped, so that no run is planned as if the road were empty.

    Shapes: a ``<shape>`` holds one or more ``<rectangle>``, ``<circle>`` and ``<polygon>`` (more
    than one is a shape group), in the obstacle's own frame: placed at the state's position and
    turned by its orientation. The planner needs a rectangle: one ``<rectangle>`` is taken as it
    is; anything else gets its covering rectangle (a circle's square, else shapely's minimum
    rotated rectangle, turned the way nearest the obstacle's heading), and a static obstacle keeps
    the true shape in :attr:`~planner.scenario.StaticObstacle.outline_xy_m` (a circle as a 64-gon
    inside it, 0.12 % of the radius short of it; a group's union, or the union's convex hull where
    the parts do not touch) for collisions and clearances. A moving obstacle is its covering
    rectangle only (:class:`~planner.scenario.MovingObstacle` has no outline).

Planning problem -> :class:`~planner.scenario.EgoStart` and :class:`~planner.scenario.Goal`
    The first ``<planningProblem>``'s ``initialState``: ``position/point``, ``orientation/exact``
    and ``velocity/exact`` (zero, a start at rest, is accepted). The position is taken as the
    centre of gravity, where :mod:`vehicle.params` centres the footprint. Its first
    ``<goalState>``: the position (rectangles, circles, polygons, or lanelet references, whose
    lanelets' areas are the region; without one, the whole road), the time interval (steps ->
    seconds) and the velocity interval; a missing interval is None. The goal's orientation
    interval is not kept (:class:`~planner.scenario.Goal` has none; it is listed in
    ``skipped_other``).

Duration
    By default the goal's latest time, where it gives one, but never longer than the time to drive
    the road ahead of the ego at its initial speed (so that the run stays on the road, as
    :func:`planner.scenario.load_scenario` demands with its ``road_length`` rule); without a goal
    time, that time to the road's end. An explicit ``duration_s`` must be positive and must not
    take the ego past that end either.

Frame: the geometry stays in the file's global frame (ISO 8855 seen from above, x east, y north,
headings counter-clockwise from global +x). Code that reads the distance along the road must
measure along a lane's centre line, as :func:`distance_ahead_m` does.

Anything that does not fit is a :class:`~planner.scenario.ScenarioError` naming the file, the
element (XPath-like: ``obstacle[@id='1402']/shape/rectangle/length``) and the rule it breaks.
"""

from __future__ import annotations

import dataclasses
import math
import re
import xml.etree.ElementTree as ET
from collections import deque
from dataclasses import dataclass
from pathlib import Path
from typing import NoReturn

import numpy as np
import shapely

from planner.scenario import (
    EgoStart,
    Goal,
    Lane,
    MovingObstacle,
    Points,
    Road,
    Scenario,
    ScenarioError,
    StaticObstacle,
    Trajectory,
    Weights,
)
from vehicle.footprint import footprints

_NAME_CHARACTER = re.compile(r"[^A-Za-z0-9_-]")

#: The weights a CommonRoad scenario gets unless told otherwise (CommonRoad has none): Weights()'s.
DEFAULT_WEIGHTS = Weights()

#: How far apart the ends of a lanelet's bounds and the starts of its successor's may lie. 0.1 m:
#: maps converted to CommonRoad are rounded to centimetres, and a step of 0.1 m in a road edge is
#: well inside the margins the planner keeps; a larger gap is a break in the road.
JOINT_TOLERANCE_M = 0.1

#: How much a lane's width may vary along the route (largest minus smallest). A lane is one width
#: (:class:`~planner.scenario.Lane`, the mean), so its polygon's edges then lie within half of
#: this, 0.5 m, of the file's bounds: less than the 0.85 m a 1.8 m wide car has on either side of
#: a 3.5 m lane. The road's edges and the lanes' centre lines are the file's own either way. Real
#: maps need it: lanes of commonroad-io's test scenarios vary by 0.22 m (ARG_Carcarana-4_5),
#: 0.49 m (USA_US101-4_1) and 0.64 m (DEU_A9-3_1); 4.2 m (a lanelet of USA_US101-3_3 that widens
#: into a ramp) is refused.
WIDTH_SPREAD_TOLERANCE_M = 1.0

#: Segments a circle's outline gets per quarter turn (shapely's ``quad_segs``): a 64-gon, whose
#: edges fall short of the circle by r (1 - cos(pi / 64)) = 0.12 % of the radius.
CIRCLE_QUAD_SEGMENTS = 16


@dataclass(frozen=True)
class CommonRoadScenario(Scenario):
    """A :class:`~planner.scenario.Scenario` read from a CommonRoad file, and what was left out.

    Attributes
    ----------
    source : str
        The file it was read from.
    benchmark_id : str
        The file's ``benchmarkID`` (it may differ from the file's name, which names the scenario).
    commonroad_version : str
        The file's ``commonRoadVersion``, e.g. ``"2018b"``.
    time_step_s : float or None
        The file's ``timeStepSize``, the length of one of its time steps (None where absent).
    planning_problem_id : str
        The id of the planning problem the ego is read from (the file's first).
    problem_start_xy_m : (float, float) or None
        Where that problem's ego starts; a variation of the scenario may move ``ego``, this stays.
    route_lanelet_ids : tuple of str
        The lanelets the route runs through, from the ego's to the goal's (lane changes included).
    lane_lanelet_ids : tuple of tuple of str
        Each lane's lanelets along the route, from the right (lane 0) to the left.
    opposite_lanelet_ids : tuple of str
        The lanelets that run against the ego's direction and were read backwards.
    skipped_other : tuple of str
        What was not read, each with its reason where it is not plain, e.g. ``"lanelet 7"``
        (not on the route), ``"environmentObstacle 3"``, ``"planningProblem 2"`` (only the first
        is read).
    """

    source: str = ""
    benchmark_id: str = ""
    commonroad_version: str = ""
    time_step_s: float | None = None
    planning_problem_id: str = ""
    problem_start_xy_m: tuple[float, float] | None = None
    route_lanelet_ids: tuple[str, ...] = ()
    lane_lanelet_ids: tuple[tuple[str, ...], ...] = ()
    opposite_lanelet_ids: tuple[str, ...] = ()
    skipped_other: tuple[str, ...] = ()


def read_commonroad(path: Path | str, duration_s: float | None = None, weights: Weights = DEFAULT_WEIGHTS) -> CommonRoadScenario:
    """Read a CommonRoad XML file (see the module docstring for what is read and how).

    Parameters
    ----------
    path : path
        The ``.xml`` file.
    duration_s : float, optional
        How long the closed loop runs; by default the goal's latest time, capped by the road ahead.
    weights : Weights
        The planner's cost weights (CommonRoad has none); by default ``Weights()``.
    """
    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise ScenarioError(path, "", "file_exists", "no such file") from None
    except OSError as error:
        raise ScenarioError(path, "", "readable", str(error)) from None
    try:
        root = ET.fromstring(data)
    except ET.ParseError as error:
        raise ScenarioError(path, "", "xml_syntax", f"not well-formed XML: {error}") from None
    return _Reader(path).scenario(root, duration_s, weights)


def road_length_m(road: Road) -> float:
    """The road's length: the mean of its two edges' lengths."""
    return (shapely.LineString(road.right_edge_xy_m).length + shapely.LineString(road.left_edge_xy_m).length) / 2


def distance_ahead_m(lane: Lane, x_m: float, y_m: float) -> float:
    """How far along ``lane``'s centre line its end lies beyond the point nearest to ``(x_m, y_m)``."""
    return float(lane.centre_line.length - lane.centre_line.project(shapely.Point(x_m, y_m)))


def summary(scenario: Scenario) -> str:
    """A plain-text account of any scenario (bundled TOML or CommonRoad): road, ego, obstacles, goal, run.

    It needs nothing but the scenario: no files, no CLI, no logging.
    """
    ego = scenario.ego
    lines = [f"scenario {scenario.name}"]
    if scenario.origin:
        lines.append(f"  origin: {scenario.origin}")
    if scenario.description:
        lines.append(f"  description: {scenario.description}")
    road = scenario.road
    lines.append(f"  road: {len(road.lanes)} lane(s), {road_length_m(road):.1f} m long, {road.polygon.area:.0f} m^2")
    route = getattr(scenario, "route_lanelet_ids", ())
    if route:
        lines.append(f"  route: lanelets {' -> '.join(route)}")
    lane_lanelets = getattr(scenario, "lane_lanelet_ids", ())
    opposite = set(getattr(scenario, "opposite_lanelet_ids", ()))
    for index, lane in enumerate(road.lanes):
        start, end = lane.centre_xy_m[0], lane.centre_xy_m[-1]
        notes = []
        if index < len(lane_lanelets):
            ids = lane_lanelets[index]
            notes.append(f"lanelet{'s' if len(ids) > 1 else ''} {', '.join(ids)}" + (", read backwards" if opposite & set(ids) else ""))
        if index == ego.lane:
            notes.append("ego's lane")
        note = f" ({'; '.join(notes)})" if notes else ""
        lines.append(
            f"    lane {index}: {lane.width_m:.3f} m wide, {lane.centre_line.length:.1f} m from ({start[0]:.2f}, {start[1]:.2f}) to ({end[0]:.2f}, {end[1]:.2f}){note}"
        )
    lines.append(
        f"  ego: lane {ego.lane} at ({ego.x_m:.3f}, {ego.y_m:.3f}) m, heading {ego.psi_rad:.5f} rad ({math.degrees(ego.psi_rad):.2f} deg), "
        f"{ego.speed_mps:.2f} m/s ({ego.speed_mps * 3.6:.1f} km/h), "
        f"{scenario.ego_lane.lateral_offset_m(ego.x_m, ego.y_m):+.3f} m from its lane's centre"
    )
    lines.append(f"  static obstacles: {len(scenario.obstacles)}")
    start_point = shapely.Point(ego.x_m, ego.y_m)
    for obstacle in scenario.obstacles:
        where = "on the road" if road.polygon.covers(obstacle.polygon) else "partly or wholly off the road"
        shape = "" if obstacle.outline_xy_m is None else f", true outline of {len(obstacle.outline_xy_m)} points inside it"
        lines.append(
            f"    {obstacle.name}: {obstacle.length_m:g} x {obstacle.width_m:g} m at ({obstacle.x_m:.3f}, {obstacle.y_m:.3f}) m, "
            f"heading {obstacle.psi_rad:.5f} rad{shape}, {where}, {shapely.distance(obstacle.polygon, start_point):.1f} m from the ego's start"
        )
    lines.append(f"  moving obstacles: {len(scenario.moving)}")
    for moving in scenario.moving:
        t, x, y = moving.trajectory.t_s, moving.trajectory.x_m, moving.trajectory.y_m
        kind = "predicted at constant velocity from its initial state" if moving.predicted else f"{len(t)} states from the file"
        lines.append(
            f"    {moving.name}: {moving.length_m:g} x {moving.width_m:g} m, from ({x[0]:.2f}, {y[0]:.2f}) m at {t[0]:.2f} s "
            f"to ({x[-1]:.2f}, {y[-1]:.2f}) m at {t[-1]:.2f} s, {kind}"
        )
    goal = scenario.goal
    if goal is not None:
        region = goal.region
        parts = [f"{region.area:.0f} m^2 around ({region.centroid.x:.2f}, {region.centroid.y:.2f}) m"]
        parts.append("at any time" if goal.time_s is None else f"from {goal.time_s[0]:.2f} to {goal.time_s[1]:.2f} s")
        parts.append("at any speed" if goal.speed_mps is None else f"at {goal.speed_mps[0]:.2f} to {goal.speed_mps[1]:.2f} m/s")
        lines.append(f"  goal: {', '.join(parts)}")
    skipped_other = getattr(scenario, "skipped_other", ())
    if skipped_other:
        lines.append(f"  skipped: {', '.join(skipped_other)}")
    lines.append(f"  run: {scenario.duration_s:.2f} s, {ego.speed_mps * scenario.duration_s:.1f} m at the start speed")
    w = scenario.weights
    lines.append(f"  weights: Q {w.Q:g}, S {w.S:g}, L {w.L:g}, R {w.R:g}")
    return "\n".join(lines)


# --- reading ---------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Lanelet:
    id: str
    key: str
    left: np.ndarray  # (n, 2), in the lanelet's own direction
    right: np.ndarray
    adjacent: dict  # "left" / "right" -> (ref, drivingDir) or absent
    successors: tuple[str, ...]
    predecessors: tuple[str, ...]

    def centre(self) -> np.ndarray:
        return (self.left + self.right) / 2

    def polygon(self) -> shapely.Polygon:
        return shapely.Polygon(np.vstack([self.left, self.right[::-1]]))

    def bounds(self, flipped: bool) -> tuple[np.ndarray, np.ndarray]:
        """``(left, right)`` in the ego's direction: read backwards, reversed and swapped."""
        return (self.right[::-1], self.left[::-1]) if flipped else (self.left, self.right)


#: A lanelet as the ego sees it: its id and whether it runs against the ego (read backwards).
_Node = tuple[str, bool]


@dataclass(frozen=True)
class _Shape:
    """A shape in its obstacle's own frame: the planner's rectangle and the true outline."""

    x_m: float
    y_m: float
    psi_rad: float
    length_m: float
    width_m: float
    outline: shapely.Polygon | None  # None: the rectangle is the shape

    def placed(self, x_m: float, y_m: float, psi_rad: float) -> tuple[float, float, float]:
        """The rectangle's centre and heading for an obstacle at ``(x_m, y_m)`` heading ``psi_rad``."""
        cos, sin = math.cos(psi_rad), math.sin(psi_rad)
        return x_m + cos * self.x_m - sin * self.y_m, y_m + sin * self.x_m + cos * self.y_m, psi_rad + self.psi_rad

    def outline_at(self, x_m: float, y_m: float, psi_rad: float) -> Points | None:
        if self.outline is None:
            return None
        local = np.asarray(self.outline.exterior.coords)[:-1]
        cos, sin = math.cos(psi_rad), math.sin(psi_rad)
        return tuple((float(x_m + cos * x - sin * y), float(y_m + sin * x + cos * y)) for x, y in local)


def _heading_of(points: np.ndarray, x_m: float, y_m: float) -> float:
    """The heading of the polyline's segment nearest to the point."""
    segments = np.diff(points, axis=0)
    a, d = points[:-1], segments
    t = np.clip(((x_m - a[:, 0]) * d[:, 0] + (y_m - a[:, 1]) * d[:, 1]) / np.maximum((d**2).sum(axis=1), 1e-300), 0, 1)
    distance = np.hypot(a[:, 0] + t * d[:, 0] - x_m, a[:, 1] + t * d[:, 1] - y_m)
    dx, dy = d[int(np.argmin(distance))]
    return math.atan2(dy, dx)


def _angle_between(a: float, b: float) -> float:
    return abs(math.remainder(a - b, math.tau))


def _resampled(points: np.ndarray, n: int) -> np.ndarray:
    """``points`` resampled to ``n`` points at equal fractions of its length."""
    lengths = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])
    fractions = np.linspace(0.0, 1.0, n)
    return np.column_stack([np.interp(fractions * lengths[-1], lengths, points[:, i]) for i in range(2)])


def _without_repeats(points: np.ndarray) -> Points:
    """The polyline without consecutive repeated points (a zero-length segment has no direction)."""
    keep = np.concatenate([[True], np.hypot(*np.diff(points, axis=0).T) > 1e-9])
    return tuple((float(x), float(y)) for x, y in points[keep])


def _joined(parts: list[np.ndarray]) -> np.ndarray:
    """Polylines joined end to start, each joint's second point dropped."""
    return np.vstack([parts[0], *(part[1:] for part in parts[1:])])


def _covering_rectangle(shape: shapely.Polygon) -> tuple[float, float, float, float, float]:
    """``(x, y, psi, length, width)`` of the minimum rotated rectangle around ``shape``, its length
    along the side whose direction lies nearest to 0 (the obstacle's own heading)."""
    corners = np.asarray(shapely.oriented_envelope(shape).exterior.coords)[:4]
    sides = [corners[1] - corners[0], corners[2] - corners[1]]
    lengths = [float(np.hypot(*side)) for side in sides]
    candidates = []
    for i, side in enumerate(sides):
        angle = math.atan2(side[1], side[0])
        for turn in (0.0, math.pi):
            candidates.append((abs(math.remainder(angle + turn, math.tau)), math.remainder(angle + turn, math.tau), lengths[i], lengths[1 - i]))
    _, psi, length, width = min(candidates)
    centre = corners.mean(axis=0)
    return float(centre[0]), float(centre[1]), psi, length, width


class _Reader:
    """Reading of one file; each failure names the file, the element and the rule."""

    def __init__(self, path: Path):
        self.path = path
        self.time_step_s: float | None = None
        self.time_step_key = "commonRoad/@timeStepSize"

    def fail(self, key: str, rule: str, message: str) -> NoReturn:
        raise ScenarioError(self.path, key, rule, message)

    # -- values --

    def child(self, element: ET.Element, tag: str, key: str) -> ET.Element:
        found = element.find(tag)
        if found is None:
            self.fail(f"{key}/{tag}", "required_element", f"missing <{tag.split('/')[-1]}>")
        return found

    def number(self, element: ET.Element, tag: str, key: str, rule: str | None = None) -> float:
        """The finite number in ``element/tag``; ``rule`` ``positive`` or ``non_negative`` bounds it."""
        found = element.find(tag)
        if found is None:
            self.fail(f"{key}/{tag}", "required_element", f"missing <{tag.split('/')[-1]}>")
        text = (found.text or "").strip()
        try:
            value = float(text)
        except ValueError:
            self.fail(f"{key}/{tag}", "number", f"must be a number, got {text!r}")
        if not math.isfinite(value):
            self.fail(f"{key}/{tag}", "number", f"must be a finite number, got {text!r}")
        if rule == "positive" and not value > 0:
            self.fail(f"{key}/{tag}", rule, f"must be > 0, got {value:g}")
        if rule == "non_negative" and not value >= 0:
            self.fail(f"{key}/{tag}", rule, f"must be >= 0, got {value:g}")
        return value

    def optional_number(self, element: ET.Element, tag: str, key: str, default: float) -> float:
        return default if element.find(tag) is None else self.number(element, tag, key)

    def exact(self, state: ET.Element, tag: str, key: str, rule: str | None = None) -> float:
        """A state's ``<tag><exact>``; intervals are not a start state."""
        value = self.child(state, tag, key)
        if value.find("exact") is None:
            self.fail(f"{key}/{tag}/exact", "exact_value", f"<{tag}> must hold an exact value, not an interval or a set")
        return self.number(state, f"{tag}/exact", key, rule)

    def interval(self, element: ET.Element, tag: str, key: str) -> tuple[float, float]:
        """``<tag>``'s ``intervalStart`` and ``intervalEnd``, or its ``exact`` value twice."""
        value = self.child(element, tag, key)
        if value.find("exact") is not None:
            exact = self.number(value, "exact", f"{key}/{tag}")
            return exact, exact
        start, end = self.number(value, "intervalStart", f"{key}/{tag}"), self.number(value, "intervalEnd", f"{key}/{tag}")
        if end < start:
            self.fail(f"{key}/{tag}", "interval_order", f"intervalEnd {end:g} lies before intervalStart {start:g}")
        return start, end

    def value(self, element: ET.Element, tag: str, key: str) -> float:
        """An obstacle state's value: ``exact``, or the midpoint of its interval."""
        start, end = self.interval(element, tag, key)
        return (start + end) / 2

    def seconds(self, steps: float, key: str) -> float:
        """A time in the file's steps, in seconds (``timeStepSize`` must be there)."""
        if self.time_step_s is None:
            self.fail(self.time_step_key, "time_step_size", f"{key} gives a time in steps, and the root <commonRoad> has no timeStepSize to turn it into seconds")
        if steps < 0:
            self.fail(key, "non_negative", f"a time must be >= 0 steps, got {steps:g}")
        return steps * self.time_step_s

    def point(self, state: ET.Element, key: str) -> tuple[float, float]:
        position = self.child(state, "position", key)
        if position.find("point") is None:
            self.fail(f"{key}/position/point", "position_point", "the position must be a <point>, not a shape")
        return self.number(position, "point/x", f"{key}/position"), self.number(position, "point/y", f"{key}/position")

    def obstacle_position(self, state: ET.Element, key: str) -> tuple[float, float]:
        """An obstacle state's position: its ``<point>``, or the centroid of the region an uncertain
        position is given as (as an interval's midpoint is taken for a value)."""
        position = self.child(state, "position", key)
        if position.find("point") is not None:
            return self.point(state, key)
        centre = shapely.union_all([polygon for _, polygon, _ in self.parts(position, f"{key}/position", "obstacle_shape")]).centroid
        return float(centre.x), float(centre.y)

    def bound(self, lanelet: ET.Element, tag: str, key: str) -> np.ndarray:
        bound = self.child(lanelet, tag, key)
        points = bound.findall("point")
        if len(points) < 2:
            self.fail(f"{key}/{tag}", "bound_points", f"needs at least 2 points, has {len(points)}")
        return np.array([(self.number(p, "x", f"{key}/{tag}/point[{i}]"), self.number(p, "y", f"{key}/{tag}/point[{i}]")) for i, p in enumerate(points, 1)])

    # -- shapes --

    def parts(self, shape: ET.Element, key: str, rule: str) -> list[tuple[str, shapely.Polygon, tuple | None]]:
        """The shapes in ``shape`` (a ``<shape>`` or a goal's ``<position>``), each as its tag, its
        polygon and, for a rectangle or a circle, ``(x, y, psi, length, width)`` of its rectangle."""
        parts = []
        for index, element in enumerate(shape, 1):
            where = f"{key}/{element.tag}"
            if element.tag == "rectangle":
                length_m = self.number(element, "length", where, "positive")
                width_m = self.number(element, "width", where, "positive")
                psi = self.optional_number(element, "orientation", where, 0.0)
                x, y = self.optional_number(element, "center/x", where, 0.0), self.optional_number(element, "center/y", where, 0.0)
                parts.append(("rectangle", footprints([x], [y], [psi], length_m, width_m)[0], (x, y, psi, length_m, width_m)))
            elif element.tag == "circle":
                radius = self.number(element, "radius", where, "positive")
                x, y = self.optional_number(element, "center/x", where, 0.0), self.optional_number(element, "center/y", where, 0.0)
                parts.append(("circle", shapely.Point(x, y).buffer(radius, quad_segs=CIRCLE_QUAD_SEGMENTS), (x, y, 0.0, 2 * radius, 2 * radius)))
            elif element.tag == "polygon":
                points = element.findall("point")
                if len(points) < 3:
                    self.fail(f"{where}[{index}]", rule, f"a <polygon> needs at least 3 points, has {len(points)}")
                polygon = shapely.Polygon([(self.number(p, "x", f"{where}[{index}]/point[{i}]"), self.number(p, "y", f"{where}[{index}]/point[{i}]")) for i, p in enumerate(points, 1)])
                if not polygon.is_valid or not polygon.area > 0:
                    reason = "encloses no area" if polygon.is_valid else shapely.is_valid_reason(polygon)
                    self.fail(f"{where}[{index}]", rule, f"the <polygon> is not a simple polygon with an area: {reason}")
                parts.append(("polygon", polygon, None))
            else:
                self.fail(where, rule, f"<{element.tag}> is not a shape drivefeel reads; a shape is <rectangle>, <circle> or <polygon>")
        if not parts:
            self.fail(key, rule, "holds no <rectangle>, <circle> or <polygon>")
        return parts

    def obstacle_shape(self, element: ET.Element, key: str) -> _Shape:
        """An obstacle's ``<shape>`` in its own frame: the planner's rectangle and the true outline."""
        parts = self.parts(self.child(element, "shape", key), f"{key}/shape", "obstacle_shape")
        if len(parts) == 1 and parts[0][0] == "rectangle":
            return _Shape(*parts[0][2], outline=None)
        if len(parts) == 1 and parts[0][0] == "circle":
            return _Shape(*parts[0][2], outline=parts[0][1])
        union = shapely.union_all([polygon for _, polygon, _ in parts])
        outline = union if isinstance(union, shapely.Polygon) else union.convex_hull
        outline = shapely.Polygon(outline.exterior)  # holes filled: nothing drives through them
        return _Shape(*_covering_rectangle(outline), outline=outline)

    # -- elements --

    def lanelets(self, root: ET.Element) -> dict[str, _Lanelet]:
        elements = root.findall("lanelet")
        if not elements:
            self.fail("lanelet", "has_lanelet", "the file has no <lanelet>, so no road")
        lanelets = {}
        for element in elements:
            id_ = element.get("id")
            if not id_:
                self.fail("lanelet", "id", "a <lanelet> has no id")
            key = f"lanelet[@id='{id_}']"
            if id_ in lanelets:
                self.fail(key, "unique_id", "two lanelets have this id")
            left, right = self.bound(element, "leftBound", key), self.bound(element, "rightBound", key)
            if len(left) != len(right):
                n = max(len(left), len(right))
                left, right = _resampled(left, n), _resampled(right, n)
            adjacent = {}
            for side in ("left", "right"):
                tag = f"adjacent{side.title()}"
                found = element.find(tag)
                if found is None:
                    continue
                ref, direction = found.get("ref"), found.get("drivingDir")
                if not ref:
                    self.fail(f"{key}/{tag}", "adjacent_ref", "has no ref")
                if direction not in ("same", "opposite"):
                    self.fail(f"{key}/{tag}", "driving_dir", f'drivingDir must be "same" or "opposite", got {direction!r}')
                adjacent[side] = (ref, direction)
            links = {}
            for tag in ("successor", "predecessor"):
                refs = [found.get("ref") for found in element.findall(tag)]
                if not all(refs):
                    self.fail(f"{key}/{tag}", "lanelet_ref", "has no ref")
                links[tag] = tuple(refs)
            lanelets[id_] = _Lanelet(id_, key, left, right, adjacent, links["successor"], links["predecessor"])
        for lanelet in lanelets.values():
            for side, (ref, _) in lanelet.adjacent.items():
                if ref not in lanelets:
                    self.fail(f"{lanelet.key}/adjacent{side.title()}", "adjacent_ref", f"refers to lanelet {ref}, which the file does not have")
            for tag, refs in (("successor", lanelet.successors), ("predecessor", lanelet.predecessors)):
                for ref in refs:
                    if ref not in lanelets:
                        self.fail(f"{lanelet.key}/{tag}[@ref='{ref}']", "lanelet_ref", f"refers to lanelet {ref}, which the file does not have")
        # a link may be written at one end only: each lanelet's successors include those that name it their predecessor, and back
        successors = {id_: list(lanelet.successors) for id_, lanelet in lanelets.items()}
        predecessors = {id_: list(lanelet.predecessors) for id_, lanelet in lanelets.items()}
        for id_, lanelet in lanelets.items():
            for ref in lanelet.successors:
                predecessors[ref].append(id_)
            for ref in lanelet.predecessors:
                successors[ref].append(id_)
        return {
            id_: dataclasses.replace(lanelet, successors=tuple(dict.fromkeys(successors[id_])), predecessors=tuple(dict.fromkeys(predecessors[id_])))
            for id_, lanelet in lanelets.items()
        }

    def planning_problem(self, root: ET.Element) -> tuple[ET.Element, str, list[str]]:
        problems = root.findall("planningProblem")
        if not problems:
            self.fail("planningProblem", "has_planning_problem", "the file has no <planningProblem>, so no ego start")
        return problems[0], f"planningProblem[@id='{problems[0].get('id', '')}']", [f"planningProblem {p.get('id', '?')}" for p in problems[1:]]

    def ego_lanelets(self, lanelets: dict[str, _Lanelet], x_m: float, y_m: float, psi_rad: float, key: str) -> list[_Node]:
        """The lanelets under the ego, the one heading most nearly its way first, each with
        whether it runs backwards (against the ego)."""
        point = shapely.Point(x_m, y_m)
        under = [lanelet for lanelet in lanelets.values() if lanelet.polygon().buffer(1e-9).covers(point)]
        if not under:
            self.fail(f"{key}/position", "ego_on_lanelet", f"the ego at ({x_m:g}, {y_m:g}) m is on no lanelet")
        turns = [_angle_between(_heading_of(lanelet.centre(), x_m, y_m), psi_rad) for lanelet in under]
        order = sorted(range(len(under)), key=lambda i: min(turns[i], math.pi - turns[i]))
        return [(under[i].id, turns[i] > math.pi / 2) for i in order]

    # -- the route --

    @staticmethod
    def forward(lanelets: dict[str, _Lanelet], node: _Node) -> list[_Node]:
        """The lanelets that follow ``node`` in the ego's direction (its predecessors when read backwards)."""
        id_, flipped = node
        return [(ref, flipped) for ref in (lanelets[id_].predecessors if flipped else lanelets[id_].successors)]

    @staticmethod
    def beside(lanelets: dict[str, _Lanelet], node: _Node, towards: str) -> _Node | None:
        """The lanelet to the ego's ``towards`` side of ``node`` ("left" or "right"), if any."""
        id_, flipped = node
        side = towards if not flipped else {"left": "right", "right": "left"}[towards]
        if side not in lanelets[id_].adjacent:
            return None
        ref, direction = lanelets[id_].adjacent[side]
        return ref, flipped != (direction == "opposite")

    def row(self, lanelets: dict[str, _Lanelet], start: _Node) -> list[_Node]:
        """The lanelets beside ``start``, from the ego's right to its left."""
        row, seen = [start], {start[0]}
        for towards in ("right", "left"):
            node = start
            while (node := self.beside(lanelets, node, towards)) is not None and node[0] not in seen:
                seen.add(node[0])
                row.insert(0, node) if towards == "right" else row.append(node)
        return row

    def route(self, lanelets: dict[str, _Lanelet], starts: list[_Node], goal_ids: set[str] | None, goal_key: str) -> list[list[_Node]]:
        """The route's sections (a new one at each step to a successor), each the lanelets it
        passes in order (more than one where it changes lanes). Without a goal it starts on the
        first of ``starts``; with one, on the first from which the goal can be reached (where
        lanelets overlap, at a junction, the one that turns towards the goal)."""
        if goal_ids is None:
            path, seen = [starts[0]], {starts[0][0]}
            while (ahead := self.forward(lanelets, path[-1])) and ahead[0][0] not in seen:
                path.append(ahead[0])
                seen.add(ahead[0][0])
            return [[node] for node in path]
        for start in starts:
            sections = self.route_to_goal(lanelets, start, goal_ids)
            if sections is not None:
                return sections
        self.fail(
            goal_key,
            "goal_reachable",
            f"no chain of successors and lane changes from the ego's lanelet{'s' if len(starts) > 1 else ''} {', '.join(id_ for id_, _ in starts)} reaches the goal's lanelets ({', '.join(sorted(goal_ids))})",
        )

    def route_to_goal(self, lanelets: dict[str, _Lanelet], start: _Node, goal_ids: set[str]) -> list[list[_Node]] | None:
        """The shortest route (breadth-first) from ``start`` to a goal lanelet, or None."""
        parents: dict[_Node, tuple[_Node, bool] | None] = {start: None}
        queue = deque([start])
        while queue:
            node = queue.popleft()
            if node[0] in goal_ids:
                break
            steps = [(n, True) for n in self.forward(lanelets, node)]
            steps += [(n, False) for n in (self.beside(lanelets, node, "left"), self.beside(lanelets, node, "right")) if n is not None and n[1] == start[1]]
            for step, ahead in steps:
                if step not in parents:
                    parents[step] = (node, ahead)
                    queue.append(step)
        else:
            return None
        sections, last = [[node]], node
        while parents[node] is not None:
            node, ahead = parents[node]
            if ahead:
                sections.insert(0, [node])
            else:
                sections[0].insert(0, node)
        # on along successors the goal region still lies on, so that the road holds all of it
        seen = {id_ for section in sections for id_, _ in section}
        while ahead := [n for n in self.forward(lanelets, last) if n[0] in goal_ids and n[0] not in seen]:
            last = ahead[0]
            sections.append([last])
            seen.add(last[0])
        return sections

    def lanes(self, lanelets: dict[str, _Lanelet], sections: list[list[_Node]]) -> tuple[list[list[_Node]], int, dict[str, str]]:
        """The lanes that run the whole route, right to left, each its lanelets along the route;
        the ego's lane among them; the rows' lanelets left out, each with the reason."""
        rows = [self.row(lanelets, section[0]) for section in sections]
        offsets = [0]
        for i in range(1, len(rows)):
            offsets.append(offsets[-1] + rows[i - 1].index(sections[i - 1][-1]) - rows[i].index(sections[i][0]))

        def at(i: int, position: int) -> _Node | None:
            index = position - offsets[i]
            return rows[i][index] if 0 <= index < len(rows[i]) else None

        def breaks(position: int) -> str | None:
            """Why the lane at ``position`` does not run the whole route (None where it does)."""
            for i in range(len(rows)):
                node = at(i, position)
                if node is None:
                    return f"has no lanelet beside lanelet {sections[i][0][0]}"
                if i > 0 and node not in self.forward(lanelets, at(i - 1, position)):
                    return f"goes from lanelet {at(i - 1, position)[0]} to lanelet {node[0]}, which is not its successor"
            return None

        ego = rows[0].index(sections[0][0])
        route_positions = {p for i, section in enumerate(sections) for p in (rows[i].index(n) + offsets[i] for n in section)}
        for position in sorted(route_positions):
            reason = breaks(position)
            if reason is not None:
                node = at(0, position) or sections[0][0]
                self.fail(
                    lanelets[node[0]].key,
                    "lane_continuity",
                    f"the route needs the lane of lanelet {node[0]}, and that lane {reason}: a lane that starts or ends part-way (a merge, a lane drop) is not read",
                )
        def widens(position: int) -> bool:
            """Whether the lane at ``position`` varies in width by more than the tolerance (a
            neighbour that does is left out; the route's own lanes are refused by :meth:`road`)."""
            left, right = self.joined_bounds(lanelets, [at(i, position) for i in range(len(rows))])
            return bool(np.ptp(np.hypot(*(left - right).T)) > WIDTH_SPREAD_TOLERANCE_M)

        low, high = min(route_positions), max(route_positions)
        left_out = {}
        for step in (-1, 1):
            edge = low if step < 0 else high
            while breaks(edge + step) is None:
                if widens(edge + step):
                    left_out |= {at(i, edge + step)[0]: f"its lane varies in width by more than {WIDTH_SPREAD_TOLERANCE_M} m" for i in range(len(rows))}
                    break
                edge += step
            low, high = (edge, high) if step < 0 else (low, edge)
        kept = [[at(i, position) for i in range(len(rows))] for position in range(low, high + 1)]
        in_lanes = {node for lane in kept for node in lane}
        for node in (node for row in rows for node in row if node not in in_lanes):
            left_out.setdefault(node[0], "its lane does not run the route's length")
        return kept, ego - low, left_out

    @staticmethod
    def joined_bounds(lanelets: dict[str, _Lanelet], lane: list[_Node]) -> tuple[np.ndarray, np.ndarray]:
        """A lane's left and right bounds in the ego's direction, its lanelets' joined end to start."""
        bounds = [lanelets[id_].bounds(flipped) for id_, flipped in lane]
        return _joined([b[0] for b in bounds]), _joined([b[1] for b in bounds])

    def road(self, lanelets: dict[str, _Lanelet], lanes: list[list[_Node]]) -> Road:
        edges = []
        built = []
        for lane in lanes:
            bounds = [lanelets[id_].bounds(flipped) for id_, flipped in lane]
            for (before, (left, right)), after in zip(zip(lane, bounds), lane[1:]):
                next_left, next_right = lanelets[after[0]].bounds(after[1])
                gap = max(float(np.hypot(*(left[-1] - next_left[0]))), float(np.hypot(*(right[-1] - next_right[0]))))
                if gap > JOINT_TOLERANCE_M:
                    self.fail(
                        lanelets[before[0]].key,
                        "lanelet_joint",
                        f"its end and the start of its successor lanelet {after[0]} lie {gap:.3f} m apart (tolerance {JOINT_TOLERANCE_M} m): the lanelets do not meet",
                    )
            left, right = self.joined_bounds(lanelets, lane)
            widths = np.hypot(*(left - right).T)
            ids = ", ".join(id_ for id_, _ in lane)
            if not widths.mean() > 0:
                self.fail(lanelets[lane[0][0]].key, "positive_width", "its bounds coincide")
            if widths.max() - widths.min() > WIDTH_SPREAD_TOLERANCE_M:
                # name the lanelet whose own width varies most (where the lane narrows or widens)
                spreads = [np.ptp(np.hypot(*(lanelet_left - lanelet_right).T)) for lanelet_left, lanelet_right in bounds]
                self.fail(
                    lanelets[lane[int(np.argmax(spreads))][0]].key,
                    "lane_width",
                    f"the lane of lanelets {ids} is {widths.min():.2f} to {widths.max():.2f} m wide along the route (tolerance {WIDTH_SPREAD_TOLERANCE_M} m): a lane has one width, so its neighbours would no longer line up",
                )
            centre_xy = _without_repeats((left + right) / 2)
            if len(centre_xy) < 2:
                self.fail(lanelets[lane[0][0]].key, "bound_points", "its centre line has no length")
            built.append(Lane(centre_xy, float(widths.mean())))
            edges.append((left, right))
        road = Road(lanes=tuple(built), right_edge_xy_m=_without_repeats(edges[0][1]), left_edge_xy_m=_without_repeats(edges[-1][0]))
        if not road.polygon.is_valid:
            ids = ", ".join(id_ for lane in lanes for id_, _ in lane)
            self.fail("lanelet", "road_polygon", f"the area between the road's edges (lanelets {ids}) is not a simple polygon: {shapely.is_valid_reason(road.polygon)}")
        return road

    # -- the goal --

    def goal(self, problem: ET.Element, key: str) -> tuple[ET.Element | None, str, list[str]]:
        """The first ``<goalState>`` and its key, and the others as skipped."""
        goals = problem.findall("goalState")
        if not goals:
            return None, key, []
        return goals[0], f"{key}/goalState[1]", [f"goalState {i} of {key} (only the first is read)" for i in range(2, len(goals) + 1)]

    def goal_region(self, lanelets: dict[str, _Lanelet], goal: ET.Element, key: str) -> tuple[tuple[Points, ...] | None, set[str] | None]:
        """The goal's outlines and the lanelets it lies on (None, None: no position)."""
        position = goal.find("position")
        if position is None:
            return None, None
        refs = position.findall("lanelet")
        if refs:
            ids = [ref.get("ref") for ref in refs]
            for i, id_ in enumerate(ids, 1):
                if id_ not in lanelets:
                    self.fail(f"{key}/position/lanelet[{i}]", "lanelet_ref", f"refers to lanelet {id_}, which the file does not have")
            outlines = tuple(tuple(map(tuple, np.asarray(lanelets[id_].polygon().exterior.coords)[:-1].tolist())) for id_ in ids)
            return outlines, set(ids)
        if position.find("point") is not None:
            self.fail(f"{key}/position/point", "goal_shape", "a goal's position is a region (<rectangle>, <circle>, <polygon> or <lanelet>), not a <point>")
        parts = self.parts(position, f"{key}/position", "goal_shape")
        region = shapely.union_all([polygon for _, polygon, _ in parts])
        on = {lanelet.id for lanelet in lanelets.values() if lanelet.polygon().intersection(region).area > 0}
        if not on:
            c = region.centroid
            self.fail(f"{key}/position", "goal_reachable", f"the goal region around ({c.x:.2f}, {c.y:.2f}) m lies on no lanelet")
        outlines = tuple(tuple((float(x), float(y)) for x, y in np.asarray(polygon.exterior.coords)[:-1]) for _, polygon, _ in parts)
        return outlines, on

    # -- obstacles --

    def obstacles(self, root: ET.Element, duration_s: float) -> tuple[list[StaticObstacle], list[MovingObstacle], list[str]]:
        static, moving, other = [], [], []
        for element in root:
            id_ = element.get("id", "?")
            if element.tag == "obstacle":  # 2018b
                key = f"obstacle[@id='{id_}']"
                role = (element.findtext("role") or "").strip()
                if role == "static":
                    static.append(self.static_obstacle(element, key))
                elif role == "dynamic":
                    moving.append(self.moving_obstacle(element, key, duration_s))
                else:
                    self.fail(f"{key}/role", "obstacle_role", f'must be "static" or "dynamic", got {role!r}')
            elif element.tag == "staticObstacle":  # 2020a
                static.append(self.static_obstacle(element, f"staticObstacle[@id='{id_}']"))
            elif element.tag == "dynamicObstacle":
                moving.append(self.moving_obstacle(element, f"dynamicObstacle[@id='{id_}']", duration_s))
            elif element.tag in ("environmentObstacle", "phantomObstacle"):
                other.append(f"{element.tag} {id_}")
        return static, moving, other

    def static_obstacle(self, element: ET.Element, key: str) -> StaticObstacle:
        shape = self.obstacle_shape(element, key)
        state_key = f"{key}/initialState"
        state = self.child(element, "initialState", key)
        x_m, y_m = self.obstacle_position(state, state_key)
        psi_rad = self.value(state, "orientation", state_key)
        x, y, psi = shape.placed(x_m, y_m, psi_rad)
        return StaticObstacle(
            x_m=x, y_m=y, length_m=shape.length_m, width_m=shape.width_m, psi_rad=psi, name=f"obstacle {element.get('id', '?')}", outline_xy_m=shape.outline_at(x_m, y_m, psi_rad)
        )

    def moving_obstacle(self, element: ET.Element, key: str, duration_s: float) -> MovingObstacle:
        shape = self.obstacle_shape(element, key)
        name = f"obstacle {element.get('id', '?')}"
        if element.find("occupancySet") is not None:
            self.fail(f"{key}/occupancySet", "obstacle_prediction", "a set-based prediction (<occupancySet>) is not read; give the obstacle a <trajectory>, or only its initial state with a velocity")
        states = []  # (element, key)
        if element.find("initialState") is not None:
            states.append((element.find("initialState"), f"{key}/initialState"))
        trajectory = element.find("trajectory")
        if trajectory is not None:
            states += [(state, f"{key}/trajectory/state[{i}]") for i, state in enumerate(trajectory.findall("state"), 1)]
        if not states:
            self.fail(f"{key}/initialState", "required_element", "missing <initialState> (and no <trajectory> to start from)")
        poses = []  # of the obstacle's reference point: (t, x, y, psi)
        for state, state_key in states:
            x_m, y_m = self.obstacle_position(state, state_key)
            poses.append((self.seconds(self.value(state, "time", state_key), f"{state_key}/time"), x_m, y_m, self.value(state, "orientation", state_key)))
        for (t0, *_), (t1, *_), (_, state_key) in zip(poses, poses[1:], states[1:]):
            if not t1 > t0:
                self.fail(f"{state_key}/time", "trajectory_times", f"the states' times must increase, and this one, {t1:g} s, follows {t0:g} s")
        if poses[0][0] > duration_s:
            self.fail(f"{states[0][1]}/time", "trajectory_in_time", f"the obstacle first appears at {poses[0][0]:g} s, after the run ends at {duration_s:g} s")
        predicted = len(poses) == 1
        if predicted:  # straight on along its heading, as the shape turned with it
            state, state_key = states[0]
            held = Trajectory.constant_velocity(*poses[0][1:], self.value(state, "velocity", state_key), poses[0][0], duration_s, self.time_step_s)
            poses = list(zip(held.t_s, held.x_m, held.y_m, held.psi_rad))
        t, x, y, psi = (tuple(column) for column in zip(*((t, *shape.placed(x, y, psi)) for t, x, y, psi in poses)))
        return MovingObstacle(Trajectory(t, x, y, psi), shape.length_m, shape.width_m, name=name, predicted=predicted)

    # -- the whole --

    def scenario(self, root: ET.Element, duration_s: float | None, weights: Weights) -> CommonRoadScenario:
        if root.tag != "commonRoad":
            self.fail(root.tag, "commonroad_root", f"the root element must be <commonRoad>, got <{root.tag}>")
        step = root.get("timeStepSize")
        if step is not None:
            try:
                self.time_step_s = float(step)
            except ValueError:
                self.time_step_s = math.nan
            if not (math.isfinite(self.time_step_s) and self.time_step_s > 0):
                self.fail(self.time_step_key, "time_step_size", f"must be a number > 0 (seconds per step), got {step!r}")
        lanelets = self.lanelets(root)
        problem, problem_key, other_problems = self.planning_problem(root)
        key = f"{problem_key}/initialState"
        state = self.child(problem, "initialState", problem_key)
        x_m, y_m = self.point(state, key)
        psi_rad = self.exact(state, "orientation", key)
        speed_mps = self.exact(state, "velocity", key, "non_negative")

        goal_state, goal_key, other_goals = self.goal(problem, problem_key)
        outlines, goal_ids = (None, None) if goal_state is None else self.goal_region(lanelets, goal_state, goal_key)
        starts = self.ego_lanelets(lanelets, x_m, y_m, psi_rad, key)
        sections = self.route(lanelets, starts, goal_ids, f"{goal_key}/position")
        lanes, ego_lane, left_out = self.lanes(lanelets, sections)
        road = self.road(lanelets, lanes)
        if not road.lanes[ego_lane].polygon.covers(shapely.Point(x_m, y_m)):
            self.fail(f"{key}/position", "in_lane", f"the ego at ({x_m:g}, {y_m:g}) m is not in its lane's polygon")
        ego = EgoStart(lane=ego_lane, x_m=x_m, y_m=y_m, speed_mps=speed_mps, psi_rad=psi_rad)

        goal, skipped_goal = None, []
        if goal_state is not None:
            time_s = None
            if goal_state.find("time") is not None:
                steps = self.interval(goal_state, "time", goal_key)
                time_s = (self.seconds(steps[0], f"{goal_key}/time"), self.seconds(steps[1], f"{goal_key}/time"))
            speed = self.interval(goal_state, "velocity", goal_key) if goal_state.find("velocity") is not None else None
            if outlines is None:
                outlines = (road.polygon.exterior.coords[:-1],)
            goal = Goal(outline_xy_m=tuple(tuple(map(tuple, o)) for o in outlines), time_s=time_s, speed_mps=speed)
            if goal_state.find("orientation") is not None:
                low, high = self.interval(goal_state, "orientation", goal_key)
                skipped_goal.append(f"the goal's orientation interval [{low:g}, {high:g}] rad (not checked)")

        ahead_m = distance_ahead_m(road.lanes[ego.lane], x_m, y_m)
        to_road_end_s = ahead_m / speed_mps if speed_mps > 0 else math.inf
        if duration_s is None:
            duration_s = min(goal.time_s[1], to_road_end_s) if goal is not None and goal.time_s is not None else to_road_end_s
            if not math.isfinite(duration_s):
                self.fail(f"{key}/velocity/exact", "duration_known", "the ego starts at rest and the goal gives no time, so the run's length is unknown: give duration_s")
        elif not (isinstance(duration_s, (int, float)) and not isinstance(duration_s, bool) and math.isfinite(duration_s) and duration_s > 0):
            self.fail("duration_s", "positive", f"must be a finite number > 0, got {duration_s!r}")
        elif speed_mps * duration_s > ahead_m * (1 + 1e-12):
            self.fail("duration_s", "road_length", f"at {speed_mps:g} m/s for {duration_s:g} s the ego drives {speed_mps * duration_s:.1f} m, past its lane's end {ahead_m:.1f} m ahead")
        duration_s = float(duration_s)

        static, moving, other = self.obstacles(root, duration_s)
        point = shapely.Point(x_m, y_m)
        for obstacle in static:
            if obstacle.polygon.covers(point):
                self.fail(f"{key}/position", "ego_clear", f"the ego starts inside {obstacle.name}")
        for obstacle in moving:
            (shape,) = obstacle.polygons_at([0.0])
            if shape is not None and shape.covers(point):
                self.fail(f"{key}/position", "ego_clear", f"the ego starts inside {obstacle.name}")

        on_road = {id_ for lane in lanes for id_, _ in lane}
        route_ids = [id_ for section in sections for id_, _ in section]
        other = [f"lanelet {id_}" + (f" ({left_out[id_]})" if id_ in left_out else "") for id_ in lanelets if id_ not in on_road] + other + other_problems + other_goals + skipped_goal
        version, benchmark = root.get("commonRoadVersion", "?"), root.get("benchmarkID", "")
        name = _NAME_CHARACTER.sub("_", self.path.stem).lstrip("_-") or "commonroad"
        origin = f"CommonRoad {version} file {self.path.name}" + (f" (benchmarkID {benchmark})" if benchmark else "")
        origin += "; road along the planning problem's route, obstacles, ego start and goal as in the file, in its global frame"
        predicted = sum(m.predicted for m in moving)
        description = (
            f"{len(road.lanes)} lane(s) along lanelets {' -> '.join(route_ids)}, {len(static)} static and {len(moving)} moving obstacle(s)"
            + (f" ({predicted} predicted at constant velocity)" if predicted else "")
            + f"; the ego starts in lane {ego.lane} at {speed_mps:g} m/s"
            + ("; no goal" if goal is None else "; the goal is the planning problem's")
        )
        return CommonRoadScenario(
            name=name,
            road=road,
            ego=ego,
            duration_s=duration_s,
            obstacles=tuple(static),
            weights=weights,
            description=description,
            origin=origin,
            moving=tuple(moving),
            goal=goal,
            source=str(self.path),
            benchmark_id=benchmark,
            commonroad_version=version,
            time_step_s=self.time_step_s,
            planning_problem_id=problem.get("id", ""),
            problem_start_xy_m=(x_m, y_m),
            route_lanelet_ids=tuple(route_ids),
            lane_lanelet_ids=tuple(tuple(id_ for id_, _ in lane) for lane in lanes),
            opposite_lanelet_ids=tuple(dict.fromkeys(id_ for lane in lanes for id_, flipped in lane if flipped)),
            skipped_other=tuple(other),
        )
