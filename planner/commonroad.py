"""CommonRoad scenario files (XML, 2018b and 2020a) read into a :class:`~planner.scenario.Scenario`.

drivefeel reads the XML itself with :mod:`xml.etree.ElementTree`: ``commonroad-io`` pins
``protobuf==3.20.2`` and mlflow needs ``protobuf>=5``, so the two cannot share an environment.
Only what a closed-loop run needs is read:

Lanelets -> :class:`~planner.scenario.Road`
    The road is the row of lanelets side by side with the ego's: the lanelet under the ego and
    those reached from it through ``adjacentLeft`` / ``adjacentRight``. Each lanelet is one lane;
    predecessors and successors are not joined, so a lane is as long as its lanelet. Lanelets not
    in the row are skipped (and listed in :attr:`CommonRoadScenario.skipped_other`).

    Directions are the ego's: the ego's lanelet runs the way the ego heads, and a neighbour with
    ``drivingDir="opposite"`` is read backwards. Its bound points are reversed and its left and
    right bounds swap (its left bound lies on the ego's right), and the walk to the ego's right
    continues through its ``adjacentLeft``. Lanes are ordered from the ego's right (index 0) to its
    left. A lane's centre line is the mean of its two bounds, point by point (bounds with different
    numbers of points are first resampled to the same fractions of their lengths), run in the ego's
    direction; its width is the mean distance between the bounds' points. The road's right edge is
    the rightmost lane's right bound and its left edge the leftmost lane's left bound, both run in
    the ego's direction.

Static obstacles -> :class:`~planner.scenario.StaticObstacle`
    2018b ``<obstacle>`` with ``<role>static</role>`` and 2020a ``<staticObstacle>``. The shape
    must be one ``<rectangle>``; its optional ``<center>`` and ``<orientation>`` are in the
    obstacle's own frame, so the rectangle's centre is the initial state's position plus its
    ``center`` turned by the state's orientation, and its heading the state's orientation plus the
    rectangle's. The name is ``"obstacle <id>"``. Dynamic obstacles (2018b ``<role>dynamic</role>``,
    2020a ``<dynamicObstacle>``) are not read: :attr:`CommonRoadScenario.skipped_dynamic_obstacles`
    lists their ids. Environment and phantom obstacles are skipped likewise
    (:attr:`CommonRoadScenario.skipped_other`).

Planning problem -> :class:`~planner.scenario.EgoStart`
    The first ``<planningProblem>``'s ``initialState``: ``position/point``, ``orientation/exact``
    and ``velocity/exact``. The position is taken as the centre of gravity, where
    :mod:`vehicle.params` centres the footprint (CommonRoad places a vehicle's shape at its
    reference point). The ego's lane is the lane whose polygon contains its position.

Duration
    By default the time to drive, at the initial speed, the ego lane's centre line from the ego's
    start to its end (the road ahead of the ego, so that the run stays on the road, as
    :func:`planner.scenario.load_scenario` demands with its ``road_length`` rule). An explicit
    ``duration_s`` must be positive and must not take the ego past that end either.

Frame: the geometry stays in the file's global frame (ISO 8855 seen from above, x east, y north,
headings counter-clockwise from global +x). :mod:`planner.scenario`'s bundled roads are straight
along +x, so there "x along the road, y to the left" holds; here it does not: x is not the distance
along the road and a heading of 0 is not "along the road" but along global +x. Everything built
on polylines works unchanged (:meth:`Lane.lateral_offset_m` is measured square to the centre
line, positive to the ego's left; :attr:`Road.polygon` is the area between the edges); code that
reads the distance along the road from x (such as ``right_edge_xy_m[-1][0]`` as the road's end)
must measure along the lane's centre line instead, as :func:`distance_ahead_m` does.

Anything that does not fit is a :class:`~planner.scenario.ScenarioError` naming the file, the
element (XPath-like: ``obstacle[@id='1402']/shape/rectangle/length``) and the rule it breaks.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path
from typing import NoReturn

import numpy as np
import shapely

from planner.scenario import (
    EgoStart,
    Lane,
    Points,
    Road,
    Scenario,
    ScenarioError,
    StaticObstacle,
    Weights,
)

_NAME_CHARACTER = re.compile(r"[^A-Za-z0-9_-]")

#: The weights a CommonRoad scenario gets unless told otherwise (CommonRoad has none): Weights()'s.
DEFAULT_WEIGHTS = Weights()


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
    lanelet_ids : tuple of str
        The lanelet behind each lane, from the right (lane 0) to the left.
    opposite_lanelet_ids : tuple of str
        The lanelets that run against the ego's direction and were read backwards.
    skipped_dynamic_obstacles : tuple of str
        Ids of the dynamic obstacles, which are not read.
    skipped_other : tuple of str
        Other elements not read, e.g. ``"lanelet 7"`` (not beside the ego's lanelet),
        ``"environmentObstacle 3"``, ``"planningProblem 2"`` (only the first is read).
    """

    source: str = ""
    benchmark_id: str = ""
    commonroad_version: str = ""
    lanelet_ids: tuple[str, ...] = ()
    opposite_lanelet_ids: tuple[str, ...] = ()
    skipped_dynamic_obstacles: tuple[str, ...] = ()
    skipped_other: tuple[str, ...] = ()


def read_commonroad(path: Path | str, duration_s: float | None = None, weights: Weights = DEFAULT_WEIGHTS) -> CommonRoadScenario:
    """Read a CommonRoad XML file (see the module docstring for what is read and how).

    Parameters
    ----------
    path : path
        The ``.xml`` file.
    duration_s : float, optional
        How long the closed loop runs; by default the time to reach the end of the ego's lane.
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
    """A plain-text account of any scenario (bundled TOML or CommonRoad): road, ego, obstacles, run.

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
    lanelet_ids = getattr(scenario, "lanelet_ids", ())
    opposite = set(getattr(scenario, "opposite_lanelet_ids", ()))
    for index, lane in enumerate(road.lanes):
        start, end = lane.centre_xy_m[0], lane.centre_xy_m[-1]
        notes = []
        if index < len(lanelet_ids):
            notes.append(f"lanelet {lanelet_ids[index]}" + (", read backwards" if lanelet_ids[index] in opposite else ""))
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
    for obstacle in scenario.obstacles:
        where = "on the road" if road.polygon.covers(obstacle.polygon) else "partly or wholly off the road"
        lines.append(
            f"    {obstacle.name}: {obstacle.length_m:g} x {obstacle.width_m:g} m at ({obstacle.x_m:.3f}, {obstacle.y_m:.3f}) m, "
            f"heading {obstacle.psi_rad:.5f} rad, {where}, {shapely.distance(obstacle.polygon, shapely.Point(ego.x_m, ego.y_m)):.1f} m from the ego's start"
        )
    skipped_dynamic = getattr(scenario, "skipped_dynamic_obstacles", ())
    if skipped_dynamic:
        lines.append(f"  skipped: {len(skipped_dynamic)} dynamic obstacle(s) ({', '.join(skipped_dynamic)})")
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

    def centre(self) -> np.ndarray:
        return (self.left + self.right) / 2

    def polygon(self) -> shapely.Polygon:
        return shapely.Polygon(np.vstack([self.left, self.right[::-1]]))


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


class _Reader:
    """Reading of one file; each failure names the file, the element and the rule."""

    def __init__(self, path: Path):
        self.path = path

    def fail(self, key: str, rule: str, message: str) -> NoReturn:
        raise ScenarioError(self.path, key, rule, message)

    # -- values --

    def child(self, element: ET.Element, tag: str, key: str) -> ET.Element:
        found = element.find(tag)
        if found is None:
            self.fail(f"{key}/{tag}", "required_element", f"missing <{tag.split('/')[-1]}>")
        return found

    def number(self, element: ET.Element, tag: str, key: str, rule: str | None = None) -> float:
        """The finite number in ``element/tag``; ``rule`` ``positive`` bounds it."""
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
        return value

    def optional_number(self, element: ET.Element, tag: str, key: str, default: float) -> float:
        return default if element.find(tag) is None else self.number(element, tag, key)

    def exact(self, state: ET.Element, tag: str, key: str, rule: str | None = None) -> float:
        """A state's ``<tag><exact>``; intervals are not a start state."""
        value = self.child(state, tag, key)
        if value.find("exact") is None:
            self.fail(f"{key}/{tag}/exact", "exact_value", f"<{tag}> must hold an exact value, not an interval or a set")
        return self.number(state, f"{tag}/exact", key, rule)

    def point(self, state: ET.Element, key: str) -> tuple[float, float]:
        position = self.child(state, "position", key)
        if position.find("point") is None:
            self.fail(f"{key}/position/point", "position_point", "the position must be a <point>, not a shape")
        return self.number(position, "point/x", f"{key}/position"), self.number(position, "point/y", f"{key}/position")

    def bound(self, lanelet: ET.Element, tag: str, key: str) -> np.ndarray:
        bound = self.child(lanelet, tag, key)
        points = bound.findall("point")
        if len(points) < 2:
            self.fail(f"{key}/{tag}", "bound_points", f"needs at least 2 points, has {len(points)}")
        return np.array([(self.number(p, "x", f"{key}/{tag}/point[{i}]"), self.number(p, "y", f"{key}/{tag}/point[{i}]")) for i, p in enumerate(points, 1)])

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
            lanelets[id_] = _Lanelet(id_, key, left, right, adjacent)
        for lanelet in lanelets.values():
            for side, (ref, _) in lanelet.adjacent.items():
                if ref not in lanelets:
                    self.fail(f"{lanelet.key}/adjacent{side.title()}", "adjacent_ref", f"refers to lanelet {ref}, which the file does not have")
        return lanelets

    def planning_problem(self, root: ET.Element) -> tuple[ET.Element, str, list[str]]:
        problems = root.findall("planningProblem")
        if not problems:
            self.fail("planningProblem", "has_planning_problem", "the file has no <planningProblem>, so no ego start")
        first = problems[0]
        key = f"planningProblem[@id='{first.get('id', '')}']"
        return self.child(first, "initialState", key), f"{key}/initialState", [f"planningProblem {p.get('id', '?')}" for p in problems[1:]]

    def ego_lanelet(self, lanelets: dict[str, _Lanelet], x_m: float, y_m: float, psi_rad: float, key: str) -> tuple[_Lanelet, bool]:
        """The lanelet under the ego (the one heading most nearly its way) and whether it runs backwards."""
        point = shapely.Point(x_m, y_m)
        under = [lanelet for lanelet in lanelets.values() if lanelet.polygon().buffer(1e-9).covers(point)]
        if not under:
            self.fail(f"{key}/position", "ego_on_lanelet", f"the ego at ({x_m:g}, {y_m:g}) m is on no lanelet")
        turns = [_angle_between(_heading_of(lanelet.centre(), x_m, y_m), psi_rad) for lanelet in under]
        best = int(np.argmin([min(turn, math.pi - turn) for turn in turns]))
        return under[best], turns[best] > math.pi / 2

    def row(self, lanelets: dict[str, _Lanelet], start: _Lanelet, backwards: bool) -> list[tuple[_Lanelet, bool]]:
        """The lanelets beside ``start``, from the ego's right to its left, each with whether it runs backwards."""
        row, seen = [(start, backwards)], {start.id}
        for towards in ("right", "left"):
            lanelet, flipped = start, backwards
            while True:
                side = towards if not flipped else {"left": "right", "right": "left"}[towards]
                if side not in lanelet.adjacent:
                    break
                ref, direction = lanelet.adjacent[side]
                if ref in seen:
                    break
                lanelet, flipped = lanelets[ref], flipped != (direction == "opposite")
                seen.add(ref)
                if towards == "right":
                    row.insert(0, (lanelet, flipped))
                else:
                    row.append((lanelet, flipped))
        return row

    def road(self, row: list[tuple[_Lanelet, bool]]) -> Road:
        lanes = []
        for lanelet, flipped in row:
            width = float(np.mean(np.hypot(*(lanelet.left - lanelet.right).T)))
            if not width > 0:
                self.fail(lanelet.key, "positive_width", "its bounds coincide")
            centre = lanelet.centre()[::-1] if flipped else lanelet.centre()
            centre_xy = _without_repeats(centre)
            if len(centre_xy) < 2:
                self.fail(lanelet.key, "bound_points", "its centre line has no length")
            lanes.append(Lane(centre_xy, width))

        def edge(lanelet: _Lanelet, flipped: bool, side: str) -> Points:
            # in the ego's direction, the lanelet's own side, or the other one when read backwards
            own = {"left": lanelet.left, "right": lanelet.right}[side if not flipped else {"left": "right", "right": "left"}[side]]
            return _without_repeats(own[::-1] if flipped else own)

        road = Road(lanes=tuple(lanes), right_edge_xy_m=edge(*row[0], "right"), left_edge_xy_m=edge(*row[-1], "left"))
        if not road.polygon.is_valid:
            ids = ", ".join(lanelet.id for lanelet, _ in row)
            self.fail("lanelet", "road_polygon", f"the area between the road's edges (lanelets {ids}) is not a simple polygon: {shapely.is_valid_reason(road.polygon)}")
        return road

    def ego(self, road: Road, x_m: float, y_m: float, speed_mps: float, psi_rad: float, key: str) -> EgoStart:
        point = shapely.Point(x_m, y_m)
        containing = [i for i, lane in enumerate(road.lanes) if lane.polygon.covers(point)]
        if not containing:
            self.fail(f"{key}/position", "in_lane", f"the ego at ({x_m:g}, {y_m:g}) m is in no lane's polygon")
        lane = min(containing, key=lambda i: abs(float(road.lanes[i].lateral_offset_m(x_m, y_m))))
        return EgoStart(lane=lane, x_m=x_m, y_m=y_m, speed_mps=speed_mps, psi_rad=psi_rad)

    def obstacles(self, root: ET.Element) -> tuple[list[StaticObstacle], list[str], list[str]]:
        static, dynamic, other = [], [], []
        for element in root:
            id_ = element.get("id", "?")
            if element.tag == "obstacle":  # 2018b
                role = (element.findtext("role") or "").strip()
                if role == "static":
                    static.append(self.obstacle(element, f"obstacle[@id='{id_}']"))
                elif role == "dynamic":
                    dynamic.append(id_)
                else:
                    self.fail(f"obstacle[@id='{id_}']/role", "obstacle_role", f'must be "static" or "dynamic", got {role!r}')
            elif element.tag == "staticObstacle":  # 2020a
                static.append(self.obstacle(element, f"staticObstacle[@id='{id_}']"))
            elif element.tag == "dynamicObstacle":
                dynamic.append(id_)
            elif element.tag in ("environmentObstacle", "phantomObstacle"):
                other.append(f"{element.tag} {id_}")
        return static, dynamic, other

    def obstacle(self, element: ET.Element, key: str) -> StaticObstacle:
        shape = self.child(element, "shape", key)
        shapes = list(shape)
        if len(shapes) != 1 or shapes[0].tag != "rectangle":
            found = ", ".join(f"<{s.tag}>" for s in shapes) or "nothing"
            self.fail(f"{key}/shape", "rectangle_shape", f"the shape must be one <rectangle>, got {found}")
        rectangle, rkey = shapes[0], f"{key}/shape"
        length_m = self.number(rectangle, "length", f"{rkey}/rectangle", "positive")
        width_m = self.number(rectangle, "width", f"{rkey}/rectangle", "positive")
        local_psi = self.optional_number(rectangle, "orientation", f"{rkey}/rectangle", 0.0)
        local_x = self.optional_number(rectangle, "center/x", f"{rkey}/rectangle", 0.0)
        local_y = self.optional_number(rectangle, "center/y", f"{rkey}/rectangle", 0.0)
        state_key = f"{key}/initialState"
        state = self.child(element, "initialState", key)
        x_m, y_m = self.point(state, state_key)
        psi_rad = self.exact(state, "orientation", state_key)
        cos, sin = math.cos(psi_rad), math.sin(psi_rad)
        return StaticObstacle(
            x_m=x_m + cos * local_x - sin * local_y,
            y_m=y_m + sin * local_x + cos * local_y,
            length_m=length_m,
            width_m=width_m,
            psi_rad=psi_rad + local_psi,
            name=f"obstacle {element.get('id', '?')}",
        )

    def scenario(self, root: ET.Element, duration_s: float | None, weights: Weights) -> CommonRoadScenario:
        if root.tag != "commonRoad":
            self.fail(root.tag, "commonroad_root", f"the root element must be <commonRoad>, got <{root.tag}>")
        lanelets = self.lanelets(root)
        state, key, other_problems = self.planning_problem(root)
        x_m, y_m = self.point(state, key)
        psi_rad = self.exact(state, "orientation", key)
        speed_mps = self.exact(state, "velocity", key, "positive")

        start, backwards = self.ego_lanelet(lanelets, x_m, y_m, psi_rad, key)
        row = self.row(lanelets, start, backwards)
        road = self.road(row)
        ego = self.ego(road, x_m, y_m, speed_mps, psi_rad, key)

        static, dynamic, other = self.obstacles(root)
        point = shapely.Point(x_m, y_m)
        for obstacle in static:
            if obstacle.polygon.covers(point):
                self.fail(f"{key}/position", "ego_clear", f"the ego starts inside {obstacle.name}")

        ahead_m = distance_ahead_m(road.lanes[ego.lane], x_m, y_m)
        if duration_s is None:
            duration_s = ahead_m / speed_mps
        elif not (isinstance(duration_s, (int, float)) and not isinstance(duration_s, bool) and math.isfinite(duration_s) and duration_s > 0):
            self.fail("duration_s", "positive", f"must be a finite number > 0, got {duration_s!r}")
        elif speed_mps * duration_s > ahead_m * (1 + 1e-12):
            self.fail("duration_s", "road_length", f"at {speed_mps:g} m/s for {duration_s:g} s the ego drives {speed_mps * duration_s:.1f} m, past its lane's end {ahead_m:.1f} m ahead")

        in_row = {lanelet.id for lanelet, _ in row}
        other = [f"lanelet {id_}" for id_ in lanelets if id_ not in in_row] + other + other_problems
        version, benchmark = root.get("commonRoadVersion", "?"), root.get("benchmarkID", "")
        name = _NAME_CHARACTER.sub("_", self.path.stem).lstrip("_-") or "commonroad"
        origin = f"CommonRoad {version} file {self.path.name}" + (f" (benchmarkID {benchmark})" if benchmark else "")
        origin += "; road, static obstacles and ego start as in the file, in its global frame; dynamic obstacles left out"
        description = (
            f"{len(road.lanes)} lane(s) from lanelets {', '.join(l.id for l, _ in row)}, {len(static)} static obstacle(s); "
            f"the ego starts in lane {ego.lane} at {speed_mps:g} m/s; {len(dynamic)} dynamic obstacle(s) not read"
        )
        return CommonRoadScenario(
            name=name,
            road=road,
            ego=ego,
            duration_s=float(duration_s),
            obstacles=tuple(static),
            weights=weights,
            description=description,
            origin=origin,
            source=str(self.path),
            benchmark_id=benchmark,
            commonroad_version=version,
            lanelet_ids=tuple(lanelet.id for lanelet, _ in row),
            opposite_lanelet_ids=tuple(lanelet.id for lanelet, flipped in row if flipped),
            skipped_dynamic_obstacles=tuple(dynamic),
            skipped_other=tuple(other),
        )

