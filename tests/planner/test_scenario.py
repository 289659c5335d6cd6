"""Scenarios: the bundled files hold what they say, bad files fail naming file, key and rule, and the
geometry helpers give the values worked out by hand on straight and bent lanes.

What a bundled file states (its lane numbers, its speed) is read back from the TOML itself, not from
the loader, so that a loader that misplaces lanes cannot agree with itself.
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import numpy as np
import pytest
import shapely
import tomli_w

from planner.scenario import (
    SCENARIO_DIR,
    Lane,
    Road,
    ScenarioError,
    StaticObstacle,
    Weights,
    bundled,
    load_bundled,
    load_scenario,
)
from vehicle.footprint import clearance_m, footprints, road_margin_m
from vehicle.params import PRESETS, vehicle

SINGLE_SPEEDS_KMH = (10, 30, 60, 80)
BUNDLED_NAMES = {f"single_obstacle_{v}kmh" for v in SINGLE_SPEEDS_KMH} | {"double_obstacle_30kmh"}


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


def test_an_unknown_bundled_name_lists_the_known_ones():
    with pytest.raises(ScenarioError, match="single_obstacle_60kmh") as caught:
        load_bundled("single_obstacle_70kmh")
    assert caught.value.rule == "known_scenario"


@pytest.mark.parametrize("path", bundled(), ids=lambda p: p.stem)
def test_every_obstacle_lies_in_the_lane_its_file_states(path: Path):
    scenario = load_scenario(path)
    entries = stated(path)["obstacles"]
    assert len(scenario.obstacles) == len(entries) >= 1
    for entry, obstacle in zip(entries, scenario.obstacles):
        lane = scenario.road.lanes[entry["lane"]]
        assert lane.polygon.contains(obstacle.polygon)
        assert lane.lateral_offset_m(obstacle.x_m, obstacle.y_m) == pytest.approx(0.0)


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
    assert scenario.ego.x_m + scenario.ego.speed_mps * scenario.duration_s < scenario.road.right_edge_xy_m[-1][0]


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
