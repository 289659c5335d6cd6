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
from tests.planner.commonroad_documents import (
    OPPOSITE_ON_THE_RIGHT,
    document,
    dynamic_obstacle,
    lanelet,
    links,
    points,
    problem,
    read,
    rectangle_xml,
    refusal,
    state_xml,
    static_obstacle,
    write,
)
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
    for moving in scenario.moving:
        (at_start,) = moving.polygons_at([0.0])
        assert at_start is None or clearance_m(shape, at_start)[0] > 0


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
    assert over.name == "ZAM_Over-1_1" and over.commonroad_version == "2018b" and over.time_step_s == 0.1
    assert len(over.road.lanes) == 2
    assert all(lane.width_m == pytest.approx(3.25, abs=CM) for lane in over.road.lanes)
    # ~197 m along x, 200 m along the curve, which turns left by about 10 m over the road
    assert road_length_m(over.road) == pytest.approx(200.0, abs=0.1)
    assert over.road.polygon.bounds == pytest.approx((0.0, -3.25, 197.199, 35.707))
    assert over.road.polygon.is_valid and over.road.polygon.area == pytest.approx(2 * 3.25 * 200.0, rel=1e-3)
    # the ego lane's 101st point is the mean of lanelet 1000's bounds' 101st points, (99.6907, 6.5639) and (100.1755, 3.3503)
    assert over.road.lanes[0].centre_xy_m[100] == pytest.approx((99.9331, 4.9571))


@needs_files
def test_zam_over_follows_its_route_of_one_lanelet_and_reads_the_opposite_one_backwards(over):
    # the network is lanelet 1000 and, beside it, 1001 running towards -x; the goal lies on 1000
    assert over.route_lanelet_ids == ("1000",)
    assert over.lane_lanelet_ids == (("1000",), ("1001",)) and over.opposite_lanelet_ids == ("1001",)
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
def test_zam_over_obstacle_ego_and_goal_are_where_the_file_puts_them(over):
    (obstacle,) = over.obstacles
    assert obstacle.name == "obstacle 1402" and obstacle.outline_xy_m is None
    assert (obstacle.x_m, obstacle.y_m, obstacle.psi_rad) == pytest.approx((59.948, 0.48323, 0.07759))
    assert (obstacle.length_m, obstacle.width_m) == (6.0, 3.5)
    # it blocks the ego's lane, centred in it; 3.5 m wide in a 3.25 m lane, it juts off the road by 13 cm
    assert float(over.ego_lane.lateral_offset_m(obstacle.x_m, obstacle.y_m)) == pytest.approx(0.0, abs=CM)
    assert road_margin_m(np.array([obstacle.polygon]), over.road.polygon)[0] == pytest.approx(-0.134, abs=CM)
    ego = over.ego
    assert (ego.x_m, ego.y_m, ego.psi_rad, ego.speed_mps) == pytest.approx((29.9948, -1.1501, 0.03495, 20.0))
    assert float(over.ego_lane.lateral_offset_m(ego.x_m, ego.y_m)) == pytest.approx(0.0, abs=CM)
    assert_ego_starts_on_the_road_in_its_lane_clear_of_obstacles(over)
    assert over.moving == ()
    # the goal: a rectangle 11.7 x 2.925 m at (87.8, 3.3) turned by 0.12648 rad, time steps 0 to 30 of 0.1 s
    goal = over.goal
    (outline,) = goal.outline_xy_m
    expected = footprints([87.8], [3.3], [0.12648], 11.7, 2.925)[0]
    assert shapely.Polygon(outline).symmetric_difference(expected).area < 1e-9
    assert goal.time_s == pytest.approx((0.0, 3.0)) and goal.speed_mps is None
    assert "the goal's orientation interval [-0.5, 0.5] rad (not checked)" in over.skipped_other
    # the run lasts to the goal's latest time; the goal lies in the ego's lane, 58 m ahead
    assert over.duration_s == pytest.approx(3.0)
    assert float(over.ego_lane.lateral_offset_m(87.8, 3.3)) == pytest.approx(0.0, abs=0.02)
    assert bool(goal.reached(87.8, 3.3, 2.9, 20.0)) and not bool(goal.reached(87.8, 3.3, 3.1, 20.0))


@needs_files
def test_zam_tutorial_has_three_straight_lanes_a_parked_car_and_a_lanelet_goal(tutorial):
    assert tutorial.name == "ZAM_Tutorial-1_2_T-1" and tutorial.commonroad_version == "2020a"
    assert tutorial.benchmark_id == "ZAM_Tutorial-1_1_T-1"  # the file says 1_1 inside; its name says 1_2
    assert tutorial.route_lanelet_ids == ("1",) and tutorial.lane_lanelet_ids == (("1",), ("2",), ("3",)) and tutorial.opposite_lanelet_ids == ()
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
    # the goal: lanelet 1 (0 to 199 m, y -1.75 to 1.75), time steps 35 to 40 of 0.1 s
    (outline,) = tutorial.goal.outline_xy_m
    assert shapely.Polygon(outline).symmetric_difference(shapely.box(0.0, -1.75, 199.0, 1.75)).area < 1e-6
    assert tutorial.goal.time_s == pytest.approx((3.5, 4.0)) and tutorial.goal.speed_mps is None
    assert tutorial.duration_s == pytest.approx(4.0)


@needs_files
def test_zam_tutorial_moving_cars_follow_their_trajectories_in_seconds(tutorial):
    cut_in, ahead = tutorial.moving
    assert (cut_in.name, cut_in.length_m, cut_in.width_m, cut_in.predicted) == ("obstacle 42", 4.5, 2.0, False)
    assert (ahead.name, ahead.length_m, ahead.width_m, ahead.predicted) == ("obstacle 44", 4.3, 1.8, False)
    for car in (cut_in, ahead):  # the initial state at step 0 and the trajectory's steps 1 to 40
        assert car.trajectory.t_s == pytest.approx(tuple(0.1 * i for i in range(41)))
    # values as the file writes them: obstacle 42 at steps 0, 1 and 40
    t = cut_in.trajectory
    assert (t.x_m[0], t.y_m[0], t.psi_rad[0]) == (2.25, 3.5, 0.0)
    assert (t.x_m[1], t.y_m[1], t.psi_rad[1]) == (4.5499419, 3.4939953, -0.010443472)
    assert (t.x_m[40], t.y_m[40]) == (94.250233, 0.34999995)
    # obstacle 44 at steps 0, 1 and 40: straight on at 22 m/s, heading 0.02
    t = ahead.trajectory
    assert (t.x_m[0], t.y_m[0], t.psi_rad[0]) == (50.0, 0.0, 0.02) and (t.x_m[1], t.x_m[40]) == (52.2, 138.0)
    x, y, psi = ahead.trajectory.pose_at([0.05])
    assert (x[0], y[0], psi[0]) == pytest.approx((51.1, 0.0, 0.02))
    # each exists over its trajectory's interval only
    assert list(cut_in.trajectory.present([0.0, 4.0, 4.1])) == [True, True, False]


@needs_files
def test_the_default_run_ends_at_the_goals_latest_time_and_an_explicit_one_is_checked(over, tutorial):
    for scenario in (over, tutorial):
        ahead_m = distance_ahead_m(scenario.ego_lane, scenario.ego.x_m, scenario.ego.y_m)
        assert scenario.duration_s == pytest.approx(scenario.goal.time_s[1]) and scenario.duration_s < ahead_m / scenario.ego.speed_mps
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
    for part in ("ZAM_Over-1_1", "2 lane(s)", "route: lanelets 1000", "3.250 m wide", "lanelet 1001, read backwards", "(29.995, -1.150)", "20.00 m/s", "obstacle 1402", "6 x 3.5 m", "from 0.00 to 3.00 s", "run: 3.00 s"):
        assert part in text
    text = summary(tutorial)
    for part in ("3 lane(s)", "3.500 m wide", "199.0 m", "obstacle 43", "moving obstacles: 2", "obstacle 42: 4.5 x 2 m, from (2.25, 3.50) m at 0.00 s to (94.25, 0.35) m at 4.00 s, 41 states", "22.00 m/s", "from 3.50 to 4.00 s"):
        assert part in text


def test_the_summary_works_for_a_bundled_scenario_too():
    text = summary(load_bundled("single_obstacle_60kmh"))
    assert "scenario single_obstacle_60kmh" in text and "2 lane(s)" in text and "skipped" not in text and "goal" not in text


# --- hand-written files: the geometry rules --------------------------------------------------


def test_an_opposite_lanelet_on_the_right_becomes_lane_0(tmp_path: Path):
    scenario = read(tmp_path, *OPPOSITE_ON_THE_RIGHT, problem())
    assert scenario.lane_lanelet_ids == (("20",), ("10",)) and scenario.opposite_lanelet_ids == ("20",) and scenario.ego.lane == 1
    assert scenario.road.lanes[0].centre_xy_m == ((0.0, -1.75), (50.0, -1.75), (100.0, -1.75))
    assert scenario.road.right_edge_xy_m == ((0.0, -3.5), (50.0, -3.5), (100.0, -3.5))
    assert scenario.road.left_edge_xy_m == ((0.0, 3.5), (50.0, 3.5), (100.0, 3.5))
    assert scenario.road.polygon.equals(shapely.box(0.0, -3.5, 100.0, 3.5))
    assert scenario.duration_s == pytest.approx(90.0 / 10.0) and scenario.goal is None


def test_an_ego_in_the_opposite_lanelet_reads_the_road_its_own_way(tmp_path: Path):
    # the ego in lanelet 20 heading -x: lanelet 20 runs its way, lanelet 10 is on its right, backwards
    scenario = read(tmp_path, *OPPOSITE_ON_THE_RIGHT, problem(x=90.0, y=-1.75, psi=math.pi))
    assert scenario.lane_lanelet_ids == (("10",), ("20",)) and scenario.opposite_lanelet_ids == ("10",) and scenario.ego.lane == 1
    assert scenario.road.lanes[0].centre_xy_m == ((100.0, 1.75), (50.0, 1.75), (0.0, 1.75))
    assert scenario.road.right_edge_xy_m[0] == (100.0, 3.5) and scenario.road.left_edge_xy_m[0] == (100.0, -3.5)
    assert float(scenario.road.lanes[1].lateral_offset_m(50.0, -1.0)) == pytest.approx(-0.75)  # +y is the ego's right
    assert scenario.duration_s == pytest.approx(90.0 / 10.0)


def test_an_ego_heading_against_its_lanelet_reads_that_lanelet_backwards(tmp_path: Path):
    # the ego in lanelet 10 (which runs +x) heading -x: lanelet 10 is read backwards and is now the
    # right lane, lanelet 20 runs the ego's way on its left
    scenario = read(tmp_path, *OPPOSITE_ON_THE_RIGHT, problem(x=90.0, y=1.75, psi=math.pi))
    assert scenario.lane_lanelet_ids == (("10",), ("20",)) and scenario.opposite_lanelet_ids == ("10",) and scenario.ego.lane == 0
    assert scenario.road.lanes[0].centre_xy_m == ((100.0, 1.75), (50.0, 1.75), (0.0, 1.75))
    assert scenario.road.lanes[1].centre_xy_m == ((100.0, -1.75), (50.0, -1.75), (0.0, -1.75))
    assert scenario.duration_s == pytest.approx(90.0 / 10.0)


def test_a_rectangle_with_its_own_centre_and_orientation_is_placed_in_the_obstacles_frame(tmp_path: Path):
    rectangle = "<length>4</length><width>2</width><orientation>0.1</orientation><center><x>1.0</x><y>0.5</y></center>"
    (obstacle,) = read(tmp_path, *OPPOSITE_ON_THE_RIGHT, static_obstacle(x=50.0, y=1.75, psi=math.pi / 2, rectangle=rectangle), problem()).obstacles
    # (1, 0.5) in a frame turned by 90 degrees is (-0.5, 1) in the global one
    assert (obstacle.x_m, obstacle.y_m, obstacle.psi_rad) == pytest.approx((49.5, 2.75, math.pi / 2 + 0.1))
    assert (obstacle.length_m, obstacle.width_m, obstacle.name, obstacle.outline_xy_m) == (4.0, 2.0, "obstacle 5", None)


def test_a_2018b_file_with_static_and_dynamic_obstacles(tmp_path: Path):
    # 2018b: <obstacle> with a role; the dynamic one has no initialState, its trajectory starts at step 0
    obstacles = (
        '<obstacle id="1"><role>static</role><type>unknown</type><shape><rectangle><length>5</length><width>2</width></rectangle></shape>'
        "<initialState><position><point><x>60</x><y>1.75</y></point></position><orientation><exact>0.05</exact></orientation></initialState></obstacle>"
        f'<obstacle id="2"><role>dynamic</role><type>car</type><shape>{rectangle_xml(4.2, 1.9)}</shape><trajectory>'
        + state_xml("state", 20.0, 1.75, 0.0, 0)
        + state_xml("state", 21.5, 1.8, 0.01, 1)
        + state_xml("state", 23.0, 1.85, 0.02, 2)
        + "</trajectory></obstacle>"
    )
    text = document(*OPPOSITE_ON_THE_RIGHT, obstacles, problem(), time_step="0.5").replace('commonRoadVersion="2020a"', 'commonRoadVersion="2018b"')
    scenario = read_commonroad(write(tmp_path, text))
    (obstacle,) = scenario.obstacles
    assert (obstacle.x_m, obstacle.y_m, obstacle.psi_rad, obstacle.length_m, obstacle.width_m) == (60.0, 1.75, 0.05, 5.0, 2.0)
    (car,) = scenario.moving
    assert (car.name, car.length_m, car.width_m, car.predicted) == ("obstacle 2", 4.2, 1.9, False)
    assert car.trajectory.t_s == (0.0, 0.5, 1.0) and car.trajectory.x_m == (20.0, 21.5, 23.0) and car.trajectory.psi_rad == (0.0, 0.01, 0.02)
    assert scenario.commonroad_version == "2018b" and scenario.time_step_s == 0.5


# --- bad files -------------------------------------------------------------------------------


GOOD = (*OPPOSITE_ON_THE_RIGHT, static_obstacle(), problem())

BAD = {
    "no lanelets": ((static_obstacle(), problem()), "lanelet", "has_lanelet"),
    "no planning problem": ((*OPPOSITE_ON_THE_RIGHT, static_obstacle()), "planningProblem", "has_planning_problem"),
    "a rectangle without length": (
        (*OPPOSITE_ON_THE_RIGHT, static_obstacle(rectangle="<width>2</width>"), problem()),
        "staticObstacle[@id='5']/shape/rectangle/length",
        "required_element",
    ),
    "a zero-length rectangle": (
        (*OPPOSITE_ON_THE_RIGHT, static_obstacle(rectangle="<length>0</length><width>2</width>"), problem()),
        "staticObstacle[@id='5']/shape/rectangle/length",
        "positive",
    ),
    "a length as text": (
        (*OPPOSITE_ON_THE_RIGHT, static_obstacle(rectangle="<length>four</length><width>2</width>"), problem()),
        "staticObstacle[@id='5']/shape/rectangle/length",
        "number",
    ),
    "an adjacent lanelet that is not there": (
        (lanelet("10", 3.5, 0.0, adjacent='<adjacentLeft ref="99" drivingDir="same"/>'), problem()),
        "lanelet[@id='10']/adjacentLeft",
        "adjacent_ref",
    ),
    "a successor that is not there": ((lanelet("10", 3.5, 0.0, adjacent=links(successors=["98"])), problem()), "lanelet[@id='10']/successor[@ref='98']", "lanelet_ref"),
    "a bound of one point": (
        (f'<lanelet id="10"><leftBound>{points([0], [3.5])}</leftBound><rightBound>{points([0, 100], [0, 0])}</rightBound></lanelet>', problem()),
        "lanelet[@id='10']/leftBound",
        "bound_points",
    ),
    "the ego off every lanelet": ((*GOOD[:3], problem(y=10.0)), "planningProblem[@id='7']/initialState/position", "ego_on_lanelet"),
    "the ego inside the obstacle": ((*GOOD[:2], static_obstacle(x=10.0), problem()), "planningProblem[@id='7']/initialState/position", "ego_clear"),
    "the ego inside a moving obstacle": ((*GOOD[:3], dynamic_obstacle(initial=(11.0, 1.75, 0.0, 0, 5.0)), problem()), "planningProblem[@id='7']/initialState/position", "ego_clear"),
    "no speed": ((*GOOD[:3], problem().replace("<velocity><exact>10.0</exact></velocity>", "")), "planningProblem[@id='7']/initialState/velocity", "required_element"),
    "a negative speed": ((*GOOD[:3], problem(speed=-1.0)), "planningProblem[@id='7']/initialState/velocity/exact", "non_negative"),
    "an orientation interval": (
        (*GOOD[:3], problem().replace("<exact>0.0</exact></orientation>", "<intervalStart>0</intervalStart><intervalEnd>0.1</intervalEnd></orientation>")),
        "planningProblem[@id='7']/initialState/orientation/exact",
        "exact_value",
    ),
    "a time step of none": ((*GOOD,), "commonRoad/@timeStepSize", "time_step_size"),
    "two lanelets of one id": ((*OPPOSITE_ON_THE_RIGHT, lanelet("10", 3.5, 0.0), problem()), "lanelet[@id='10']", "unique_id"),
    "a driving direction of both": ((lanelet("10", 3.5, 0.0, adjacent='<adjacentLeft ref="10" drivingDir="both"/>'), problem()), "lanelet[@id='10']/adjacentLeft", "driving_dir"),
    "an ego position as a shape": (
        (*GOOD[:3], problem().replace("<point><x>10.0</x><y>1.75</y></point>", rectangle_xml(1, 1, 10.0, 1.75))),
        "planningProblem[@id='7']/initialState/position/point",
        "position_point",
    ),
    "a 2018b obstacle of another role": ((*GOOD[:3], '<obstacle id="3"><role>parked</role></obstacle>', problem()), "obstacle[@id='3']/role", "obstacle_role"),
}


@pytest.mark.parametrize("case", list(BAD))
def test_a_bad_file_fails_naming_the_file_the_element_and_the_rule(tmp_path: Path, case: str):
    parts, key, rule = BAD[case]
    error = refusal(tmp_path, *parts, time_step="none" if case == "a time step of none" else "0.1")
    assert (error.key, error.rule) == (key, rule)


def test_another_root_element_is_refused(tmp_path: Path):
    path = write(tmp_path, '<?xml version="1.0"?><scenario/>')
    with pytest.raises(ScenarioError) as caught:
        read_commonroad(path)
    assert (caught.value.key, caught.value.rule) == ("scenario", "commonroad_root")


def test_the_good_file_the_bad_ones_are_made_from_reads(tmp_path: Path):
    scenario = read(tmp_path, *GOOD)
    assert scenario.name == "scenario" and len(scenario.obstacles) == 1 and scenario.ego.lane == 1
    assert_ego_starts_on_the_road_in_its_lane_clear_of_obstacles(scenario)


def test_a_file_that_is_not_xml_or_not_there_says_so(tmp_path: Path):
    toml = write(tmp_path, 'name = "x"\n[road]\nlanes = 2\n', name="not_xml.xml")
    for path, rule in ((toml, "xml_syntax"), (tmp_path / "missing.xml", "file_exists")):
        with pytest.raises(ScenarioError) as caught:
            read_commonroad(path)
        assert caught.value.rule == rule and str(path) in str(caught.value) and rule in str(caught.value)
