"""Scenarios: the bundled files hold what they say, bad files fail naming file, key and rule, the
geometry helpers give the values worked out by hand on straight and bent lanes, and roads of
sections (straights, arcs, clothoids) put their lanes, obstacles and moving cars where the file says.

What a bundled file states (its lane numbers, its speed) is read back from the TOML itself, not from
the loader, so that a loader that misplaces lanes cannot agree with itself.
"""

from __future__ import annotations

import dataclasses
import math
import statistics
import tomllib
from pathlib import Path

import numpy as np
import pytest
import shapely
import tomli_w

from fieldsim import settings as fieldsim_settings
from planner.layouts import passing_gap
from planner.scenario import (
    SCENARIO_DIR,
    EgoStart,
    Lane,
    Road,
    Scenario,
    ScenarioError,
    StaticObstacle,
    Weights,
    bundled,
    load_bundled,
    load_scenario,
    trajectory_along,
)
from tests.support import DEMO_RAW
from vehicle import curves
from vehicle.footprint import clearance_m, footprints, road_margin_m
from vehicle.params import PRESETS, vehicle

SINGLE_SPEEDS_KMH = (10, 30, 60, 80)
STRAIGHT_NAMES = {f"single_obstacle_{v}kmh" for v in SINGLE_SPEEDS_KMH} | {"double_obstacle_30kmh"}
CURVE_NAMES = {"curve_30m_41kmh", "curve_50m_53kmh"}
CURVED_NAMES = CURVE_NAMES | {f"{name}_obstacle" for name in CURVE_NAMES} | {"overtaking_curve_50m_53kmh"}
BUNDLED_NAMES = STRAIGHT_NAMES | CURVED_NAMES


def stated(path: Path) -> dict:
    return tomllib.loads(path.read_text(encoding="utf-8"))


def ego_footprint(scenario, preset: str = "bmw_320i"):
    car = vehicle(preset)
    ego = scenario.ego
    return footprints([ego.x_m], [ego.y_m], [ego.psi_rad], car.length_m, car.width_m)


def test_the_bundled_scenarios_are_there_and_load_by_name():
    assert {path.stem for path in bundled()} == BUNDLED_NAMES
    for path in bundled():
        scenario = load_scenario(path)
        assert scenario.name == path.stem and scenario.origin and scenario.description
        assert load_bundled(path.stem) == scenario
        assert (scenario.road.reference is None) == (path.stem in STRAIGHT_NAMES)


def as_before(document: dict) -> Scenario:
    """A straight-road file read as the reader did before roads of sections (commit 88e57e3):
    Road.straight, the ego at x_m (default 0) and its lane's y, obstacles at x_m and their lane's y
    or y_m, headings 0 unless given."""
    road_table = document["road"]
    width = road_table["lane_width_m"]
    road = Road.straight(road_table["lanes"], width, road_table["length_m"], road_table.get("start_x_m", 0.0))
    e = document["ego"]
    ego = EgoStart(e["lane"], e.get("x_m", 0.0), e.get("y_m", e["lane"] * width), e["speed_kmh"] / 3.6, e.get("psi_rad", 0.0))
    obstacles = tuple(
        StaticObstacle(o["x_m"], o["lane"] * width if "lane" in o else o["y_m"], o["length_m"], o["width_m"], o.get("psi_rad", 0.0), o.get("name", f"obstacle {i}"))
        for i, o in enumerate(document.get("obstacles", []), start=1)
    )
    return Scenario(document["name"], road, ego, document["duration_s"], obstacles, Weights(**document.get("weights", {})), document.get("description", ""), document.get("origin", ""))


@pytest.mark.parametrize("name", sorted(STRAIGHT_NAMES))
def test_a_straight_file_gives_the_scenario_it_gave_before_roads_of_sections(name: str):
    path = SCENARIO_DIR / f"{name}.toml"
    assert load_scenario(path) == as_before(stated(path))


def test_an_unknown_bundled_name_lists_the_known_ones():
    with pytest.raises(ScenarioError, match="single_obstacle_60kmh") as caught:
        load_bundled("single_obstacle_70kmh")
    assert caught.value.rule == "known_scenario"


@pytest.mark.parametrize("path", [p for p in bundled() if "obstacles" in stated(p)], ids=lambda p: p.stem)
def test_every_obstacle_lies_in_the_lane_its_file_states(path: Path):
    scenario = load_scenario(path)
    entries = stated(path)["obstacles"]
    assert len(scenario.obstacles) == len(entries) >= 1
    for entry, obstacle in zip(entries, scenario.obstacles):
        lane = scenario.road.lanes[entry["lane"]]
        assert lane.polygon.contains(obstacle.polygon)
        assert lane.lateral_offset_m(obstacle.x_m, obstacle.y_m) == pytest.approx(0.0, abs=1e-3)


@pytest.mark.parametrize("preset", list(PRESETS))
@pytest.mark.parametrize("path", bundled(), ids=lambda p: p.stem)
def test_the_ego_starts_on_the_road_in_its_lane_and_clear_of_every_obstacle(path: Path, preset: str):
    scenario = load_scenario(path)
    shape = ego_footprint(scenario, preset)
    assert road_margin_m(shape, scenario.road.polygon)[0] > 0
    assert scenario.ego_lane.polygon.contains(shape[0])
    for obstacle in scenario.obstacles:
        assert clearance_m(shape, obstacle.polygon)[0] > 0
    # it stays on the road for the whole run at its speed
    lane = scenario.ego_lane.centre_line
    ahead_m = lane.length - lane.project(shapely.Point(scenario.ego.x_m, scenario.ego.y_m))
    assert scenario.ego.speed_mps * scenario.duration_s < ahead_m


@pytest.mark.parametrize("speed_kmh", SINGLE_SPEEDS_KMH)
def test_single_obstacle_scenarios_set_up_a_normal_approach(speed_kmh: int):
    scenario = load_bundled(f"single_obstacle_{speed_kmh}kmh")
    speed_mps = speed_kmh / 3.6
    assert scenario.ego.speed_mps == pytest.approx(speed_mps, rel=1e-12)
    assert scenario.ego.lane == 0 and len(scenario.road.lanes) == 2
    assert all(lane.width_m == 3.5 for lane in scenario.road.lanes)
    (obstacle,) = scenario.obstacles
    assert (obstacle.length_m, obstacle.width_m) == (4.0, 1.8)
    assert obstacle.x_m - scenario.ego.x_m >= 3.0 * speed_mps + 30.0
    assert scenario.weights == Weights()


def test_the_double_obstacle_scenario_blocks_each_lane_and_leaves_a_way_through():
    path = SCENARIO_DIR / "double_obstacle_30kmh.toml"
    scenario = load_scenario(path)
    assert scenario.weights == Weights(S=20.0) and scenario.ego.speed_mps == pytest.approx(30 / 3.6, rel=1e-12)
    assert sorted(entry["lane"] for entry in stated(path)["obstacles"]) == [0, 1]
    first, second = sorted(scenario.obstacles, key=lambda o: o.x_m)
    assert first.polygon.bounds[2] < second.polygon.bounds[0]  # staggered: no overlap along x
    # driving straight on in the ego's lane hits the first obstacle
    assert shapely.intersects(scenario.ego_lane.centre_line, first.polygon)

    # A disc as wide as the ego must get from its start to past the last obstacle: the road shrunk
    # by half the width, less the obstacles grown by it, is one piece from start to end.
    half_width_m = vehicle().width_m / 2
    free = scenario.road.polygon.buffer(-half_width_m).difference(shapely.union_all([o.polygon.buffer(half_width_m) for o in scenario.obstacles]))
    start = shapely.Point(scenario.ego.x_m, scenario.ego.y_m)
    past = shapely.Point(second.x_m + second.length_m, scenario.ego.y_m)
    pieces = [piece for piece in getattr(free, "geoms", [free]) if piece.covers(start)]
    assert len(pieces) == 1 and pieces[0].covers(past)
    # and the gap beside each obstacle, to the far road edge, is wider than the ego
    road_y = scenario.road.polygon.bounds[1::2]
    assert road_y[1] - first.polygon.bounds[3] > 2 * half_width_m
    assert second.polygon.bounds[1] - road_y[0] > 2 * half_width_m


def test_weights_default_to_the_documented_values():
    assert Weights() == Weights(Q=1.0, S=50.0, L=10.0, R=10.0)


# --- bad files -------------------------------------------------------------------------------


def edited(tmp_path: Path, edit) -> Path:
    """The 60 km/h scenario with ``edit`` applied to its document, written to a new file."""
    document = stated(SCENARIO_DIR / "single_obstacle_60kmh.toml")
    edit(document)
    path = tmp_path / "edited.toml"
    path.write_text(tomli_w.dumps(document), encoding="utf-8")
    return path


def set_key(section: str, key: str, value):
    def edit(document):
        table = document[section][0] if section == "obstacles" else document[section] if section else document
        table[key] = value

    return edit


def drop_key(section: str, key: str):
    return lambda document: document[section].pop(key)


BAD = {
    "unknown top-level key": (set_key("", "speed_kmh", 60.0), "speed_kmh", "known_key"),
    "unknown ego key": (set_key("ego", "speed_kph", 60.0), "ego.speed_kph", "known_key"),
    "unknown obstacle key": (set_key("obstacles", "heigth_m", 1.5), "obstacles[1].heigth_m", "known_key"),
    "unknown weight": (set_key("weights", "T", 1.0), "weights.T", "known_key"),
    "negative width": (set_key("obstacles", "width_m", -1.8), "obstacles[1].width_m", "positive"),
    "zero lane width": (set_key("road", "lane_width_m", 0.0), "road.lane_width_m", "positive"),
    "obstacle off the road": (lambda d: (d["obstacles"][0].pop("lane"), d["obstacles"][0].update(y_m=6.0)), "obstacles[1]", "on_road"),
    "obstacle half off the road": (lambda d: (d["obstacles"][0].pop("lane"), d["obstacles"][0].update(y_m=-1.5)), "obstacles[1]", "on_road"),
    "speed as text": (set_key("ego", "speed_kmh", "60"), "ego.speed_kmh", "number"),
    "speed as a boolean": (set_key("ego", "speed_kmh", True), "ego.speed_kmh", "number"),
    "missing speed": (drop_key("ego", "speed_kmh"), "ego.speed_kmh", "required_key"),
    "ego lane off the road": (set_key("ego", "lane", 2), "ego.lane", "lane_index"),
    "ego lane as float": (set_key("ego", "lane", 0.0), "ego.lane", "lane_index"),
    "ego outside its lane": (set_key("ego", "y_m", 2.0), "ego.y_m", "in_lane"),
    "obstacle lane and y_m": (set_key("obstacles", "y_m", 0.0), "obstacles[1]", "lane_or_y"),
    "ego inside the obstacle": (set_key("obstacles", "x_m", 1.0), "obstacles[1]", "ego_clear"),
    "road too short for the run": (set_key("", "duration_s", 20.0), "duration_s", "road_length"),
    "negative weight": (set_key("weights", "S", -1.0), "weights.S", "non_negative"),
    "bad name": (set_key("", "name", "two words"), "name", "id_pattern"),
    "road as a value": (set_key("", "road", 2), "road", "table"),
    "obstacles as a table": (set_key("", "obstacles", {"x_m": 1.0}), "obstacles", "table_array"),
    "no lanes": (set_key("road", "lanes", 0), "road.lanes", "lane_count"),
    "obstacle by y without x": (lambda d: (d["obstacles"][0].pop("lane"), d["obstacles"][0].pop("x_m"), d["obstacles"][0].update(y_m=0.0)), "obstacles[1].x_m", "required_key"),
    "start pose on a straight road": (set_key("road", "start_y_m", 1.0), "road.start_y_m", "sections_only"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_a_bad_file_fails_naming_the_file_the_key_and_the_rule(tmp_path: Path, case: str):
    edit, key, rule = BAD[case]
    path = edited(tmp_path, lambda d: (d.setdefault("weights", {}), edit(d)))
    with pytest.raises(ScenarioError) as caught:
        load_scenario(path)
    error = caught.value
    assert (error.key, error.rule) == (key, rule)
    assert str(path) in str(error) and key in str(error) and rule in str(error)


def test_the_edited_file_itself_is_good(tmp_path: Path):
    """The bad-file cases differ from a good file only by their edit."""
    scenario = load_scenario(edited(tmp_path, lambda d: d.setdefault("weights", {})))
    assert scenario == load_bundled("single_obstacle_60kmh")


def test_a_file_that_is_not_toml_or_not_there_says_so(tmp_path: Path):
    broken = tmp_path / "broken.toml"
    broken.write_text('name = "x"\n[road\n', encoding="utf-8")
    for path, rule in ((broken, "toml_syntax"), (tmp_path / "missing.toml", "file_exists")):
        with pytest.raises(ScenarioError) as caught:
            load_scenario(path)
        assert caught.value.rule == rule and str(path) in str(caught.value)


def test_a_file_with_y_m_and_weights_reads_them(tmp_path: Path):
    def edit(document):
        document["ego"]["y_m"] = 0.3
        document["obstacles"][0].pop("lane")
        document["obstacles"][0].update(y_m=1.0, psi_rad=0.1)
        document["weights"] = {"R": 2}

    scenario = load_scenario(edited(tmp_path, edit))
    assert scenario.ego.y_m == 0.3 and scenario.ego.lane == 0
    assert (scenario.obstacles[0].y_m, scenario.obstacles[0].psi_rad) == (1.0, 0.1)
    assert scenario.weights == Weights(R=2.0) and isinstance(scenario.weights.R, float)


# --- geometry --------------------------------------------------------------------------------


def test_a_straight_road_has_its_lanes_and_edges_where_worked_out():
    road = Road.straight(lanes=2, lane_width_m=3.5, length_m=200.0, start_x_m=-20.0)
    assert road.polygon.bounds == (-20.0, -1.75, 180.0, 5.25)
    assert road.polygon.area == pytest.approx(7.0 * 200.0)
    assert road.lanes[0].polygon.bounds == (-20.0, -1.75, 180.0, 1.75)
    assert road.lanes[1].polygon.bounds == (-20.0, 1.75, 180.0, 5.25)
    assert road.lanes[0].polygon.union(road.lanes[1].polygon).symmetric_difference(road.polygon).area == pytest.approx(0.0)


def test_lateral_offset_on_a_straight_lane_is_y_minus_its_centre():
    lane = Road.straight(lanes=2, lane_width_m=3.5, length_m=200.0).lanes[1]
    x = np.array([0.0, 50.0, 150.0, 250.0, -10.0])
    y = np.array([3.5, 4.5, 1.0, 2.0, 5.0])
    np.testing.assert_allclose(lane.lateral_offset_m(x, y), y - 3.5, atol=1e-12)
    assert float(lane.lateral_offset_m(10.0, 0.0)) == pytest.approx(-3.5)


def test_lateral_offset_on_a_bent_lane_is_left_positive_square_to_each_segment():
    # along +x for 10 m, then a left turn to +y
    lane = Lane(((0.0, 0.0), (10.0, 0.0), (10.0, 10.0)), width_m=3.5)
    points_x = np.array([5.0, 5.0, 12.0, 8.0, 10.0])
    points_y = np.array([1.0, -0.5, 5.0, 6.0, 14.0])
    np.testing.assert_allclose(lane.lateral_offset_m(points_x, points_y), [1.0, -0.5, -2.0, 2.0, 0.0], atol=1e-12)


def test_an_obstacle_polygon_is_its_rectangle_about_its_centre():
    box = StaticObstacle(x_m=50.0, y_m=1.0, length_m=4.0, width_m=1.8)
    assert box.polygon.bounds == pytest.approx((48.0, 0.1, 52.0, 1.9))
    turned = StaticObstacle(x_m=50.0, y_m=1.0, length_m=4.0, width_m=1.8, psi_rad=math.pi / 2)
    assert turned.polygon.bounds == pytest.approx((49.1, -1.0, 50.9, 3.0))
    assert turned.polygon.area == pytest.approx(4.0 * 1.8)


# --- roads of sections -----------------------------------------------------------------------

DESIGN = fieldsim_settings.TestDesign()
MM = 1e-3


def drivers_mean_speed_kmh(radius_m: float) -> float:
    """The demo drivers' chosen speed on a curve, the mean over its turning runs (the session file
    runs.parquet's target_speed_mps is ingested from)."""
    path = DEMO_RAW / "sim2026-turning" / "session.toml"
    if not path.exists():
        pytest.skip(f"the demo's turning session {path} is not there")
    runs = [run for run in stated(path)["runs"] if run["curve_radius_m"] == radius_m]
    assert len(runs) >= 5
    return statistics.mean(run["target_speed_kmh"] for run in runs)


def section_radii(path: Path) -> list[float]:
    return [section["radius_m"] for section in stated(path)["road"]["sections"] if "radius_m" in section]


@pytest.mark.parametrize("name", sorted(CURVED_NAMES))
def test_a_curved_scenario_is_the_field_tests_curve_at_the_drivers_speed(name: str):
    path = SCENARIO_DIR / f"{name}.toml"
    scenario = load_scenario(path)
    (radius_m,) = section_radii(path)
    assert radius_m in DESIGN.curve_radii_m
    speed_kmh = round(drivers_mean_speed_kmh(radius_m))
    assert scenario.ego.speed_mps == pytest.approx(speed_kmh / 3.6, rel=1e-12)
    assert f"{speed_kmh}kmh" in name and f"{speed_kmh} km/h rounded" in scenario.origin
    speed = scenario.ego.speed_mps
    reference = scenario.road.reference
    s_knots, kappa_knots = curves.knots(reference.pieces)
    # straight, clothoid of 1.5 s at speed, arc, clothoid, straight: curvature continuous
    np.testing.assert_allclose(kappa_knots, [0, 0, 1 / radius_m, 1 / radius_m, 0, 0], atol=1e-12)
    lengths = np.diff(s_knots)
    assert lengths[1] == pytest.approx(DESIGN.curve_transition_s * speed, abs=MM) and lengths[3] == pytest.approx(lengths[1])
    assert lengths[0] - 20.0 == pytest.approx(DESIGN.lead_in_s * speed, abs=MM)
    assert reference.pose_at(s_knots[4])[2] == pytest.approx(math.radians(DESIGN.curve_angle_deg), abs=1e-4)
    assert len(scenario.road.lanes) * scenario.road.lanes[0].width_m == DESIGN.curve_road_width_m
    # the ego starts on the lead-in in lane 0, whose centre is the curve: on the arc it is R from the centre
    assert scenario.ego.lane == 0
    s = np.linspace(s_knots[2], s_knots[3], 200)
    x, y, psi = reference.pose_at(s)
    centre = np.array([x[0] - radius_m * math.sin(psi[0]), y[0] + radius_m * math.cos(psi[0])])
    lane0 = np.asarray(scenario.ego_lane.centre_xy_m)
    s_vertices, _ = reference.stations(lane0[:, 0], lane0[:, 1])
    arc_vertices = (s_vertices >= s_knots[2]) & (s_vertices <= s_knots[3])
    assert arc_vertices.sum() > 100
    np.testing.assert_allclose(np.hypot(*(lane0[arc_vertices] - centre).T), radius_m, atol=MM)
    # the run ends after the run-out, and the road runs on for the planner's horizon
    assert scenario.duration_s * speed == pytest.approx(s_knots[4] + DESIGN.run_out_s * speed - 20.0, abs=0.1 * speed)


@pytest.mark.parametrize("name", sorted(CURVED_NAMES))
def test_the_lanes_and_edges_of_a_curved_road_are_its_reference_offset_to_a_millimetre(name: str):
    road = load_bundled(name).road
    reference, width = road.reference, road.lanes[0].width_m
    s = np.linspace(0.0, reference.length_m, 5001)
    lines = {i * width: lane.centre_xy_m for i, lane in enumerate(road.lanes)} | {-width / 2: road.right_edge_xy_m, 1.5 * width: road.left_edge_xy_m}
    for d_m, line in lines.items():
        exact = shapely.points(*reference.offset_at(s, d_m))
        assert shapely.distance(exact, shapely.LineString(line)).max() < MM
    # and, independently of the reference, lane 1 lies one lane width left of lane 0 everywhere
    lane0, lane1 = road.lanes
    vertices = np.asarray(lane1.centre_xy_m)
    assert np.abs(shapely.distance(shapely.points(vertices), lane0.centre_line) - width).max() < MM
    np.testing.assert_allclose(lane0.lateral_offset_m(vertices[5:-5, 0], vertices[5:-5, 1]), width, atol=MM)


@pytest.mark.parametrize("name", sorted(n for n in CURVED_NAMES if "obstacle" in n or "overtaking" in n))
def test_the_obstacle_in_the_curve_stands_in_the_ego_lane_on_the_arc_along_the_road(name: str):
    path = SCENARIO_DIR / f"{name}.toml"
    scenario = load_scenario(path)
    (obstacle,) = scenario.obstacles
    reference = scenario.road.reference
    s_knots, _ = curves.knots(reference.pieces)
    s_m, d_m = reference.stations(obstacle.x_m, obstacle.y_m)
    assert float(s_m) == pytest.approx(stated(path)["obstacles"][0]["s_m"], abs=MM) and abs(float(d_m)) < MM
    assert obstacle.psi_rad == pytest.approx(float(reference.pose_at(s_m)[2]), abs=1e-9)
    assert (obstacle.length_m, obstacle.width_m) == (DESIGN.obstacle_length_m, DESIGN.obstacle_width_m)
    assert scenario.ego_lane.polygon.contains(obstacle.polygon)
    # halfway round the arc, with more than the shortest lane change's room on the arc before and after it
    assert float(s_m) == pytest.approx((s_knots[2] + s_knots[3]) / 2, abs=0.1)
    speed = scenario.ego.speed_mps
    assert float(s_m) - s_knots[2] > 2.0 * speed and s_knots[3] - float(s_m) > 2.0 * speed


def test_the_overtaking_cars_trajectory_follows_its_lanes_curve_at_its_speed():
    path = SCENARIO_DIR / "overtaking_curve_50m_53kmh.toml"
    entry = stated(path)["moving"][0]
    scenario = load_scenario(path)
    (car,) = scenario.moving
    trajectory = car.trajectory
    lane = scenario.road.lanes[entry["lane"]]
    x, y = np.asarray(trajectory.x_m), np.asarray(trajectory.y_m)
    # on the lane's centre line to a millimetre, not on a chord of it
    assert np.abs(lane.lateral_offset_m(x, y)).max() < MM
    assert trajectory.t_s[0] == 0.0 and (car.length_m, car.width_m) == (entry["length_m"], entry["width_m"])
    # the stated speed along the lane, against its direction (the lane's length shrinks as it drives)
    t = np.asarray(trajectory.t_s)
    along = np.array([lane.centre_line.project(shapely.Point(p)) for p in zip(x, y)])
    np.testing.assert_allclose(np.diff(along) / np.diff(t), -entry["speed_kmh"] / 3.6, rtol=1e-3)
    # heading the lane's way turned round, turning with it as it leaves the curve's entry (a
    # constant-velocity line would hold one heading)
    lane_heading = np.array([math.atan2(b[1] - a[1], b[0] - a[0]) for a, b in zip(lane.centre_xy_m, lane.centre_xy_m[1:])])
    i = np.clip(np.searchsorted(np.cumsum(np.hypot(*np.diff(np.asarray(lane.centre_xy_m), axis=0).T)), along), 0, len(lane_heading) - 1)
    turned = np.angle(np.exp(1j * (np.asarray(trajectory.psi_rad) - lane_heading[i] - math.pi)))
    assert np.abs(turned).max() < 0.01
    assert np.ptp(np.unwrap(trajectory.psi_rad)) > 0.5
    # it is gone once it reaches the road's start, before the run ends
    assert along[-1] == pytest.approx(0.0, abs=MM) and trajectory.t_s[-1] < scenario.duration_s


def test_the_overtaking_case_leaves_a_gap_that_a_later_car_would_close():
    scenario = load_bundled("overtaking_curve_50m_53kmh")
    (obstacle,), (car,) = scenario.obstacles, scenario.moving
    gap = passing_gap(scenario, obstacle)
    assert gap.exists and gap.side == "left"
    later = trajectory_along(scenario.road.reference, 120.0, 3.5, 50 / 3.6, scenario.duration_s, oncoming=True)
    closed = passing_gap(dataclasses.replace(scenario, moving=(dataclasses.replace(car, trajectory=later),)), obstacle)
    assert not closed.exists and closed.blocked_by == car.name


def sections_document(**road) -> dict:
    document = stated(SCENARIO_DIR / "curve_50m_53kmh_obstacle.toml")
    document["road"].update(road)
    return document


def written(tmp_path: Path, document: dict) -> Path:
    path = tmp_path / "curved.toml"
    path.write_text(tomli_w.dumps(document), encoding="utf-8")
    return path


def test_a_road_of_one_straight_section_is_the_straight_road(tmp_path: Path):
    straight = stated(SCENARIO_DIR / "single_obstacle_60kmh.toml")
    document = stated(SCENARIO_DIR / "single_obstacle_60kmh.toml")
    document["road"] = {"lanes": 2, "lane_width_m": 3.5, "start_x_m": -20.0, "sections": [{"length_m": straight["road"]["length_m"]}]}
    document["ego"] = {"lane": 0, "s_m": 20.0, "speed_kmh": 60.0}
    document["obstacles"][0] = {"s_m": 100.0, "lane": 0, "length_m": 4.0, "width_m": 1.8}
    sections, before = load_scenario(written(tmp_path, document)), load_bundled("single_obstacle_60kmh")
    for a, b in zip([*sections.road.lanes, sections.road], [*before.road.lanes, before.road]):
        np.testing.assert_allclose(np.asarray(a.polygon.exterior.coords), np.asarray(b.polygon.exterior.coords), atol=1e-9)
    assert len(sections.ego_lane.centre_xy_m) == 2
    for a, b in ((sections.ego, before.ego), (sections.obstacles[0], before.obstacles[0])):
        assert (a.x_m, a.y_m, a.psi_rad) == pytest.approx((b.x_m, b.y_m, b.psi_rad), abs=1e-9)


def test_a_right_curve_from_a_start_pose_and_obstacles_by_offset_or_by_x_and_y(tmp_path: Path):
    document = sections_document(start_x_m=10.0, start_y_m=5.0, start_psi_rad=math.pi / 2, sections=[{"length_m": 30.0}, {"length_m": 40.0, "radius_m": -40.0, "transition_m": 20.0}, {"length_m": 60.0, "transition_m": 20.0}])
    document["ego"] = {"lane": 1, "s_m": 10.0, "speed_kmh": 30.0}
    document["duration_s"] = 10.0
    document["obstacles"] = [
        {"s_m": 60.0, "d_m": 0.5, "length_m": 4.0, "width_m": 1.8},
        {"x_m": 10.5, "y_m": 40.0, "length_m": 4.0, "width_m": 1.8},
    ]
    scenario = load_scenario(written(tmp_path, document))
    reference = scenario.road.reference
    # starts at (10, 5) heading +y; the ego in lane 1 is 3.5 m to the left of it, at x = 6.5
    assert (scenario.ego.x_m, scenario.ego.y_m, scenario.ego.psi_rad) == pytest.approx((10.0 - 3.5, 15.0, math.pi / 2), abs=1e-9)
    # a right curve: the heading falls by 40/40 + 2 * 20/(2*40) = 1.5 rad
    assert reference.pose_at(reference.length_m)[2] == pytest.approx(math.pi / 2 - 1.5, abs=1e-9)
    by_offset, by_xy = scenario.obstacles
    s_m, d_m = reference.stations(by_offset.x_m, by_offset.y_m)
    assert (float(s_m), float(d_m)) == pytest.approx((60.0, 0.5), abs=MM)
    assert by_offset.psi_rad == pytest.approx(float(reference.pose_at(60.0)[2]))
    assert (by_xy.x_m, by_xy.y_m) == (10.5, 40.0)
    s_m, _ = reference.stations(10.5, 40.0)
    assert by_xy.psi_rad == pytest.approx(float(reference.pose_at(s_m)[2])) and by_xy.psi_rad < math.pi / 2


def test_a_car_driving_with_its_lane_is_gone_at_the_roads_end(tmp_path: Path):
    document = sections_document()
    length_m = sum(section["length_m"] + section.get("transition_m", 0.0) for section in document["road"]["sections"])
    document["moving"] = [{"s_m": length_m - 20.0, "lane": 1, "speed_kmh": 36.0, "length_m": 4.0, "width_m": 1.8}]
    (car,) = load_scenario(written(tmp_path, document)).moving
    lane_end = load_scenario(written(tmp_path, document)).road.lanes[1].centre_xy_m[-1]
    assert car.trajectory.t_s[-1] < 2.1 and car.trajectory.present(1.0) and not car.trajectory.present(2.5)
    assert (car.trajectory.x_m[-1], car.trajectory.y_m[-1]) == pytest.approx(lane_end, abs=MM)
    assert car.polygons_at([2.5])[0] is None


def section(i: int, **values):
    return lambda document: document["road"]["sections"][i].update(values)


BAD_CURVED = {
    "radius inside the left edge": (section(1, radius_m=5.0), "road.sections[2].radius_m", "radius_too_tight"),
    "right radius inside the right edge": (section(1, radius_m=-1.75), "road.sections[2].radius_m", "radius_too_tight"),
    "zero radius": (section(1, radius_m=0.0), "road.sections[2].radius_m", "radius_nonzero"),
    "a jump in curvature": (section(1, transition_m=0.0), "road.sections[2]", "clothoid_transition"),
    "a transition before the first section": (section(0, transition_m=5.0), "road.sections[1].transition_m", "first_transition"),
    "negative transition": (section(2, transition_m=-1.0), "road.sections[3].transition_m", "non_negative"),
    "section without length": (lambda d: d["road"]["sections"][0].pop("length_m"), "road.sections[1].length_m", "required_key"),
    "unknown section key": (section(0, angle_deg=90.0), "road.sections[1].angle_deg", "known_key"),
    "a road that crosses itself": (section(1, radius_m=20.0, length_m=150.0), "road.sections", "self_crossing"),
    "sections and length": (lambda d: d["road"].update(length_m=100.0), "road", "length_or_sections"),
    "neither sections nor length": (lambda d: d["road"].pop("sections"), "road", "length_or_sections"),
    "sections as a table": (lambda d: d["road"].update(sections={"length_m": 10.0}), "road.sections", "table_array"),
    "no sections": (lambda d: d["road"].update(sections=[]), "road.sections", "table_array"),
    "obstacle past the road's end": (lambda d: d["obstacles"][0].update(s_m=1000.0), "obstacles[1].s_m", "along_road"),
    "obstacle by s and y": (lambda d: d["obstacles"][0].update(y_m=1.0), "obstacles[1]", "s_or_x"),
    "obstacle by s without lane or d": (lambda d: d["obstacles"][0].pop("lane"), "obstacles[1]", "lane_or_d"),
    "obstacle by s with lane and d": (lambda d: d["obstacles"][0].update(d_m=0.0), "obstacles[1]", "lane_or_d"),
    "obstacle by x and lane on a curved road": (lambda d: d["obstacles"].__setitem__(0, {"x_m": 5.0, "lane": 0, "length_m": 4.0, "width_m": 1.8}), "obstacles[1]", "y_required"),
    "obstacle off the curved road": (lambda d: (d["obstacles"][0].pop("lane"), d["obstacles"][0].update(d_m=5.0)), "obstacles[1]", "on_road"),
    "ego without a position": (lambda d: d["ego"].pop("s_m"), "ego", "s_or_x"),
    "ego off its lane": (lambda d: d["ego"].update(d_m=2.0), "ego.d_m", "in_lane"),
    "ego by s and x": (lambda d: d["ego"].update(x_m=0.0), "ego", "s_or_x"),
    "ego before the road": (lambda d: d["ego"].update(s_m=-1.0), "ego.s_m", "along_road"),
    "ego by d without s": (lambda d: (d["ego"].pop("s_m"), d["ego"].update(d_m=0.0)), "ego.s_m", "required_key"),
    "ego by y without x": (lambda d: (d["ego"].pop("s_m"), d["ego"].update(y_m=0.0)), "ego.x_m", "required_key"),
    "moving without s": (lambda d: d["moving"][0].pop("s_m"), "moving[1].s_m", "required_key"),
    "moving unknown key": (lambda d: d["moving"][0].update(x_m=1.0), "moving[1].x_m", "known_key"),
    "moving oncoming as text": (lambda d: d["moving"][0].update(oncoming="yes"), "moving[1].oncoming", "boolean"),
    "moving backwards": (lambda d: d["moving"][0].update(speed_kmh=-5.0), "moving[1].speed_kmh", "non_negative"),
    "moving off the road": (lambda d: (d["moving"][0].pop("lane"), d["moving"][0].update(d_m=9.0)), "moving[1]", "on_road"),
    "moving on the ego": (lambda d: (d["moving"][0].update(s_m=20.0, lane=0)), "moving[1]", "ego_clear"),
    "moving as a table": (lambda d: d.update(moving={"s_m": 1.0}), "moving", "table_array"),
    "start heading on a straight road": (lambda d: (d["road"].update(start_psi_rad=0.5, length_m=300.0), d["road"].pop("sections")), "road.start_psi_rad", "sections_only"),
}


@pytest.mark.parametrize("case", list(BAD_CURVED))
def test_a_bad_curved_file_fails_naming_the_file_the_key_and_the_rule(tmp_path: Path, case: str):
    edit, key, rule = BAD_CURVED[case]
    document = stated(SCENARIO_DIR / "overtaking_curve_50m_53kmh.toml")
    edit(document)
    path = written(tmp_path, document)
    with pytest.raises(ScenarioError) as caught:
        load_scenario(path)
    error = caught.value
    assert (error.key, error.rule) == (key, rule), str(error)
    assert str(path) in str(error) and key in str(error) and rule in str(error)


def test_the_edited_curved_file_itself_is_good(tmp_path: Path):
    document = stated(SCENARIO_DIR / "overtaking_curve_50m_53kmh.toml")
    assert load_scenario(written(tmp_path, document)) == load_bundled("overtaking_curve_50m_53kmh")
