"""CommonRoad files: the two shared reference files read back to their documented values, small
hand-written files for the geometry rules (opposite lanelets, a rectangle's own centre), and bad
files failing with the file, the element and the rule.

The documented values are written out here, as the files' own text states them, rather than taken
from the reader, so that a reader that misreads cannot agree with itself.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import shapely

from planner.commonroad import (
    CommonRoadScenario,
    distance_ahead_m,
    read_commonroad,
    road_length_m,
    summary,
)
from planner.scenario import ScenarioError, Weights, load_bundled
from tests.support import COMMONROAD
from vehicle.footprint import clearance_m, footprints, road_margin_m
from vehicle.params import vehicle

COMMONROAD_DIR = COMMONROAD
OVER = COMMONROAD_DIR / "ZAM_Over-1_1.xml"
TUTORIAL = COMMONROAD_DIR / "ZAM_Tutorial-1_2_T-1.xml"

needs_files = pytest.mark.skipif(
    not COMMONROAD_DIR.is_dir(), reason=f"the shared CommonRoad reference files are not there ({COMMONROAD_DIR} is absent)"
)

CM = 0.01


def ego_footprint(scenario):
    car = vehicle()
    ego = scenario.ego
    return footprints([ego.x_m], [ego.y_m], [ego.psi_rad], car.length_m, car.width_m)


def assert_ego_starts_on_the_road_in_its_lane_clear_of_obstacles(scenario):
    shape = ego_footprint(scenario)
    assert road_margin_m(shape, scenario.road.polygon)[0] > 0
    assert scenario.ego_lane.polygon.contains(shape[0])
    for obstacle in scenario.obstacles:
        assert clearance_m(shape, obstacle.polygon)[0] > 0


# --- the shared reference files --------------------------------------------------------------


@pytest.fixture(scope="module")
def over() -> CommonRoadScenario:
    if not COMMONROAD_DIR.is_dir():
        pytest.skip(f"the shared CommonRoad reference files are not there ({COMMONROAD_DIR} is absent)")
    return read_commonroad(OVER)


@pytest.fixture(scope="module")
def tutorial() -> CommonRoadScenario:
    if not COMMONROAD_DIR.is_dir():
        pytest.skip(f"the shared CommonRoad reference files are not there ({COMMONROAD_DIR} is absent)")
    return read_commonroad(TUTORIAL)


@needs_files
def test_zam_over_has_two_lanes_of_3_25_m_on_a_200_m_curve(over):
    assert over.name == "ZAM_Over-1_1" and over.commonroad_version == "2018b"
    assert len(over.road.lanes) == 2
    assert all(lane.width_m == pytest.approx(3.25, abs=CM) for lane in over.road.lanes)
    # ~197 m along x, 200 m along the curve, which turns left by about 10 m over the road
    assert road_length_m(over.road) == pytest.approx(200.0, abs=0.1)
    assert over.road.polygon.bounds == pytest.approx((0.0, -3.25, 197.199, 35.707))
    assert over.road.polygon.is_valid and over.road.polygon.area == pytest.approx(2 * 3.25 * 200.0, rel=1e-3)


@needs_files
def test_zam_over_reads_the_opposite_lanelet_backwards_on_the_egos_left(over):
    # lanelet 1001 runs towards -x with its left and right swapped; seen from the ego it is the left lane
    assert over.lanelet_ids == ("1000", "1001") and over.opposite_lanelet_ids == ("1001",)
    assert over.ego.lane == 0
    right, left = over.road.lanes
    for lane in over.road.lanes:  # both run the ego's way, from x = 0
        assert lane.centre_xy_m[0][0] == pytest.approx(0.0) and lane.centre_xy_m[-1][0] > 195.0
    assert right.centre_xy_m[0] == pytest.approx((0.0, -1.625)) and left.centre_xy_m[0] == pytest.approx((0.0, 1.625))
    # the road's edges: lanelet 1000's right bound, and lanelet 1001's right bound reversed
    assert over.road.right_edge_xy_m[0] == (0.0, -3.25) and over.road.right_edge_xy_m[-1] == (197.199, 29.7125)
    assert over.road.left_edge_xy_m[0] == (0.0, 3.25) and over.road.left_edge_xy_m[-1] == (194.6857, 35.707)
    # offsets are the ego's: the left lane's centre is 3.25 m to the left of the right lane's, all along
    samples = np.asarray(left.centre_xy_m)[::20]
    np.testing.assert_allclose(right.lateral_offset_m(samples[:, 0], samples[:, 1]), 3.25, atol=CM)
    np.testing.assert_allclose(left.lateral_offset_m(*np.asarray(right.centre_xy_m)[::20].T), -3.25, atol=CM)
    # the lanes tile the road
    union = shapely.union_all([lane.polygon for lane in over.road.lanes])
    assert union.symmetric_difference(over.road.polygon).area < 1e-4 * over.road.polygon.area


@needs_files
def test_zam_over_obstacle_and_ego_are_where_the_file_puts_them(over):
    (obstacle,) = over.obstacles
    assert obstacle.name == "obstacle 1402"
    assert (obstacle.x_m, obstacle.y_m, obstacle.psi_rad) == pytest.approx((59.948, 0.48323, 0.07759))
    assert (obstacle.length_m, obstacle.width_m) == (6.0, 3.5)
    # it blocks the ego's lane, centred in it; 3.5 m wide in a 3.25 m lane, it juts off the road by 13 cm
    assert float(over.ego_lane.lateral_offset_m(obstacle.x_m, obstacle.y_m)) == pytest.approx(0.0, abs=CM)
    assert road_margin_m(np.array([obstacle.polygon]), over.road.polygon)[0] == pytest.approx(-0.134, abs=CM)
    ego = over.ego
    assert (ego.x_m, ego.y_m, ego.psi_rad, ego.speed_mps) == pytest.approx((29.9948, -1.1501, 0.03495, 20.0))
    assert float(over.ego_lane.lateral_offset_m(ego.x_m, ego.y_m)) == pytest.approx(0.0, abs=CM)
    assert_ego_starts_on_the_road_in_its_lane_clear_of_obstacles(over)
    assert over.skipped_dynamic_obstacles == () and over.skipped_other == ()


@needs_files
def test_zam_tutorial_has_three_straight_lanes_a_parked_car_and_two_skipped_dynamic_obstacles(tutorial):
    assert tutorial.name == "ZAM_Tutorial-1_2_T-1" and tutorial.commonroad_version == "2020a"
    assert tutorial.benchmark_id == "ZAM_Tutorial-1_1_T-1"  # the file says 1_1 inside; its name says 1_2
    assert len(tutorial.road.lanes) == 3 and tutorial.lanelet_ids == ("1", "2", "3") and tutorial.opposite_lanelet_ids == ()
    assert all(lane.width_m == pytest.approx(3.5, abs=CM) for lane in tutorial.road.lanes)
    assert road_length_m(tutorial.road) == pytest.approx(199.0, abs=CM)
    assert tutorial.road.polygon.bounds == pytest.approx((0.0, -1.75, 199.0, 8.75))
    (parked,) = tutorial.obstacles
    assert parked.name == "obstacle 43"
    assert (parked.x_m, parked.y_m, parked.psi_rad) == pytest.approx((30.0, 3.5, 0.02))
    assert (parked.length_m, parked.width_m) == (4.5, 2.0)
    assert tutorial.road.lanes[1].polygon.contains(parked.polygon)
    ego = tutorial.ego
    assert (ego.x_m, ego.y_m, ego.psi_rad, ego.speed_mps) == pytest.approx((15.0, 0.0, 0.0, 22.0))
    assert ego.lane == 0
    assert_ego_starts_on_the_road_in_its_lane_clear_of_obstacles(tutorial)
    assert len(tutorial.skipped_dynamic_obstacles) == 2 and set(tutorial.skipped_dynamic_obstacles) == {"42", "44"}


@needs_files
def test_the_default_run_ends_at_the_end_of_the_egos_lane_and_an_explicit_one_is_checked(over, tutorial):
    for scenario in (over, tutorial):
        ahead_m = distance_ahead_m(scenario.ego_lane, scenario.ego.x_m, scenario.ego.y_m)
        assert scenario.ego.speed_mps * scenario.duration_s == pytest.approx(ahead_m)
    assert tutorial.duration_s == pytest.approx((199.0 - 15.0) / 22.0)
    shorter = read_commonroad(TUTORIAL, duration_s=5.0, weights=Weights(S=20.0))
    assert shorter.duration_s == 5.0 and shorter.weights == Weights(S=20.0)
    assert shorter.road == tutorial.road and shorter.obstacles == tutorial.obstacles and shorter.ego == tutorial.ego
    for duration_s, rule in ((9.0, "road_length"), (0.0, "positive"), (math.nan, "positive")):
        with pytest.raises(ScenarioError) as caught:
            read_commonroad(TUTORIAL, duration_s=duration_s)
        assert caught.value.rule == rule and caught.value.key == "duration_s" and str(TUTORIAL) in str(caught.value)


@needs_files
def test_the_summary_states_the_values_read(over, tutorial):
    text = summary(over)
    for part in ("ZAM_Over-1_1", "2 lane(s)", "3.250 m wide", "lanelet 1001, read backwards", "(29.995, -1.150)", "20.00 m/s", "obstacle 1402", "6 x 3.5 m"):
        assert part in text
    text = summary(tutorial)
    for part in ("3 lane(s)", "3.500 m wide", "199.0 m", "obstacle 43", "2 dynamic obstacle(s) (42, 44)", "22.00 m/s"):
        assert part in text


def test_the_summary_works_for_a_bundled_scenario_too():
    text = summary(load_bundled("single_obstacle_60kmh"))
    assert "scenario single_obstacle_60kmh" in text and "2 lane(s)" in text and "skipped" not in text


# --- hand-written files: the geometry rules --------------------------------------------------


def points(xs, ys) -> str:
    return "".join(f"<point><x>{x}</x><y>{y}</y></point>" for x, y in zip(xs, ys))


def lanelet(id_, left_y, right_y, forward=True, adjacent="") -> str:
    """A straight lanelet from x = 0 to 100 (or back), its bounds at ``left_y`` and ``right_y``."""
    xs = [0.0, 50.0, 100.0] if forward else [100.0, 50.0, 0.0]
    return (
        f'<lanelet id="{id_}"><leftBound>{points(xs, [left_y] * 3)}</leftBound>'
        f"<rightBound>{points(xs, [right_y] * 3)}</rightBound>{adjacent}</lanelet>"
    )


def problem(x=10.0, y=1.75, psi=0.0, speed=10.0) -> str:
    return (
        f'<planningProblem id="7"><initialState><position><point><x>{x}</x><y>{y}</y></point></position>'
        f"<orientation><exact>{psi}</exact></orientation><velocity><exact>{speed}</exact></velocity>"
        f"<time><exact>0</exact></time></initialState></planningProblem>"
    )


def static_obstacle(id_="5", x=50.0, y=1.75, psi=0.0, rectangle="<length>4</length><width>2</width>") -> str:
    return (
        f'<staticObstacle id="{id_}"><type>parkedVehicle</type><shape><rectangle>{rectangle}</rectangle></shape>'
        f"<initialState><position><point><x>{x}</x><y>{y}</y></point></position>"
        f"<orientation><exact>{psi}</exact></orientation><time><exact>0</exact></time></initialState></staticObstacle>"
    )


def document(*parts: str) -> str:
    return f'<?xml version="1.0" encoding="utf-8"?><commonRoad commonRoadVersion="2020a" benchmarkID="ZAM_Test-1_1_T-1">{"".join(parts)}</commonRoad>'


# two lanes: "10" along +x (y 0 to 3.5) and "20" along -x (y -3.5 to 0) to its right
OPPOSITE_ON_THE_RIGHT = (
    lanelet("10", 3.5, 0.0, adjacent='<adjacentRight ref="20" drivingDir="opposite"/>'),
    lanelet("20", -3.5, 0.0, forward=False, adjacent='<adjacentRight ref="10" drivingDir="opposite"/>'),
)


def write(tmp_path: Path, text: str, name: str = "scenario.xml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_an_opposite_lanelet_on_the_right_becomes_lane_0(tmp_path: Path):
    scenario = read_commonroad(write(tmp_path, document(*OPPOSITE_ON_THE_RIGHT, problem())))
    assert scenario.lanelet_ids == ("20", "10") and scenario.opposite_lanelet_ids == ("20",) and scenario.ego.lane == 1
    assert scenario.road.lanes[0].centre_xy_m == ((0.0, -1.75), (50.0, -1.75), (100.0, -1.75))
    assert scenario.road.right_edge_xy_m == ((0.0, -3.5), (50.0, -3.5), (100.0, -3.5))
    assert scenario.road.left_edge_xy_m == ((0.0, 3.5), (50.0, 3.5), (100.0, 3.5))
    assert scenario.road.polygon.equals(shapely.box(0.0, -3.5, 100.0, 3.5))
    assert scenario.duration_s == pytest.approx(90.0 / 10.0)


def test_an_ego_in_the_opposite_lanelet_reads_the_road_its_own_way(tmp_path: Path):
    # the ego in lanelet 20 heading -x: lanelet 20 runs its way, lanelet 10 is on its right, backwards
    scenario = read_commonroad(write(tmp_path, document(*OPPOSITE_ON_THE_RIGHT, problem(x=90.0, y=-1.75, psi=math.pi))))
    assert scenario.lanelet_ids == ("10", "20") and scenario.opposite_lanelet_ids == ("10",) and scenario.ego.lane == 1
    assert scenario.road.lanes[0].centre_xy_m == ((100.0, 1.75), (50.0, 1.75), (0.0, 1.75))
    assert scenario.road.right_edge_xy_m[0] == (100.0, 3.5) and scenario.road.left_edge_xy_m[0] == (100.0, -3.5)
    assert float(scenario.road.lanes[1].lateral_offset_m(50.0, -1.0)) == pytest.approx(-0.75)  # +y is the ego's right
    assert scenario.duration_s == pytest.approx(90.0 / 10.0)


def test_an_ego_heading_against_its_lanelet_reads_that_lanelet_backwards(tmp_path: Path):
    # the ego in lanelet 10 (which runs +x) heading -x: lanelet 10 is read backwards and is now the
    # right lane, lanelet 20 runs the ego's way on its left
    scenario = read_commonroad(write(tmp_path, document(*OPPOSITE_ON_THE_RIGHT, problem(x=90.0, y=1.75, psi=math.pi))))
    assert scenario.lanelet_ids == ("10", "20") and scenario.opposite_lanelet_ids == ("10",) and scenario.ego.lane == 0
    assert scenario.road.lanes[0].centre_xy_m == ((100.0, 1.75), (50.0, 1.75), (0.0, 1.75))
    assert scenario.road.lanes[1].centre_xy_m == ((100.0, -1.75), (50.0, -1.75), (0.0, -1.75))
    assert scenario.duration_s == pytest.approx(90.0 / 10.0)


def test_a_rectangle_with_its_own_centre_and_orientation_is_placed_in_the_obstacles_frame(tmp_path: Path):
    rectangle = "<length>4</length><width>2</width><orientation>0.1</orientation><center><x>1.0</x><y>0.5</y></center>"
    text = document(*OPPOSITE_ON_THE_RIGHT, static_obstacle(x=50.0, y=1.75, psi=math.pi / 2, rectangle=rectangle), problem())
    (obstacle,) = read_commonroad(write(tmp_path, text)).obstacles
    # (1, 0.5) in a frame turned by 90 degrees is (-0.5, 1) in the global one
    assert (obstacle.x_m, obstacle.y_m, obstacle.psi_rad) == pytest.approx((49.5, 2.75, math.pi / 2 + 0.1))
    assert (obstacle.length_m, obstacle.width_m, obstacle.name) == (4.0, 2.0, "obstacle 5")


def test_a_2018b_file_with_static_and_dynamic_obstacles(tmp_path: Path):
    obstacles = (
        '<obstacle id="1"><role>static</role><type>unknown</type><shape><rectangle><length>5</length><width>2</width></rectangle></shape>'
        "<initialState><position><point><x>60</x><y>1.75</y></point></position><orientation><exact>0.05</exact></orientation></initialState></obstacle>"
        '<obstacle id="2"><role>dynamic</role><type>car</type></obstacle>'
    )
    scenario = read_commonroad(write(tmp_path, document(*OPPOSITE_ON_THE_RIGHT, obstacles, problem())))
    (obstacle,) = scenario.obstacles
    assert (obstacle.x_m, obstacle.y_m, obstacle.psi_rad, obstacle.length_m, obstacle.width_m) == (60.0, 1.75, 0.05, 5.0, 2.0)
    assert scenario.skipped_dynamic_obstacles == ("2",)


# --- bad files -------------------------------------------------------------------------------


GOOD = (*OPPOSITE_ON_THE_RIGHT, static_obstacle(), problem())

BAD = {
    "no lanelets": (document(static_obstacle(), problem()), "lanelet", "has_lanelet"),
    "no planning problem": (document(*OPPOSITE_ON_THE_RIGHT, static_obstacle()), "planningProblem", "has_planning_problem"),
    "a rectangle without length": (
        document(*OPPOSITE_ON_THE_RIGHT, static_obstacle(rectangle="<width>2</width>"), problem()),
        "staticObstacle[@id='5']/shape/rectangle/length",
        "required_element",
    ),
    "a zero-length rectangle": (
        document(*OPPOSITE_ON_THE_RIGHT, static_obstacle(rectangle="<length>0</length><width>2</width>"), problem()),
        "staticObstacle[@id='5']/shape/rectangle/length",
        "positive",
    ),
    "a circle": (
        document(*OPPOSITE_ON_THE_RIGHT, static_obstacle().replace("<rectangle><length>4</length><width>2</width></rectangle>", "<circle><radius>1</radius></circle>"), problem()),
        "staticObstacle[@id='5']/shape",
        "rectangle_shape",
    ),
    "a length as text": (
        document(*OPPOSITE_ON_THE_RIGHT, static_obstacle(rectangle="<length>four</length><width>2</width>"), problem()),
        "staticObstacle[@id='5']/shape/rectangle/length",
        "number",
    ),
    "another root": ('<?xml version="1.0"?><scenario/>', "scenario", "commonroad_root"),
    "an adjacent lanelet that is not there": (
        document(lanelet("10", 3.5, 0.0, adjacent='<adjacentLeft ref="99" drivingDir="same"/>'), problem()),
        "lanelet[@id='10']/adjacentLeft",
        "adjacent_ref",
    ),
    "a bound of one point": (
        document(f'<lanelet id="10"><leftBound>{points([0], [3.5])}</leftBound><rightBound>{points([0, 100], [0, 0])}</rightBound></lanelet>', problem()),
        "lanelet[@id='10']/leftBound",
        "bound_points",
    ),
    "the ego off every lanelet": (document(*GOOD[:3], problem(y=10.0)), "planningProblem[@id='7']/initialState/position", "ego_on_lanelet"),
    "the ego inside the obstacle": (document(*GOOD[:2], static_obstacle(x=10.0), problem()), "planningProblem[@id='7']/initialState/position", "ego_clear"),
    "no speed": (document(*GOOD[:3], problem().replace("<velocity><exact>10.0</exact></velocity>", "")), "planningProblem[@id='7']/initialState/velocity", "required_element"),
    "a standing ego": (document(*GOOD[:3], problem(speed=0.0)), "planningProblem[@id='7']/initialState/velocity/exact", "positive"),
    "an orientation interval": (
        document(*GOOD[:3], problem().replace("<exact>0.0</exact></orientation>", "<intervalStart>0</intervalStart><intervalEnd>0.1</intervalEnd></orientation>")),
        "planningProblem[@id='7']/initialState/orientation/exact",
        "exact_value",
    ),
}


@pytest.mark.parametrize("case", list(BAD))
def test_a_bad_file_fails_naming_the_file_the_element_and_the_rule(tmp_path: Path, case: str):
    text, key, rule = BAD[case]
    path = write(tmp_path, text)
    with pytest.raises(ScenarioError) as caught:
        read_commonroad(path)
    error = caught.value
    assert (error.key, error.rule) == (key, rule)
    assert str(path) in str(error) and key in str(error) and rule in str(error)


def test_the_good_file_the_bad_ones_are_made_from_reads(tmp_path: Path):
    scenario = read_commonroad(write(tmp_path, document(*GOOD)))
    assert scenario.name == "scenario" and len(scenario.obstacles) == 1 and scenario.ego.lane == 1
    assert_ego_starts_on_the_road_in_its_lane_clear_of_obstacles(scenario)


def test_a_file_that_is_not_xml_or_not_there_says_so(tmp_path: Path):
    toml = write(tmp_path, 'name = "x"\n[road]\nlanes = 2\n', name="not_xml.xml")
    for path, rule in ((toml, "xml_syntax"), (tmp_path / "missing.xml", "file_exists")):
        with pytest.raises(ScenarioError) as caught:
            read_commonroad(path)
        assert caught.value.rule == rule and str(path) in str(caught.value) and rule in str(caught.value)
