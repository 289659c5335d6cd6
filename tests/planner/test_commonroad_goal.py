"""CommonRoad goals and starts: the goal region from each kind of position, its time (steps to
seconds) and speed intervals, the run's default length from it, an ego at rest, and the goals
that cannot be read, each refused by its rule."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import shapely

from tests.planner.commonroad_documents import (
    OPPOSITE_ON_THE_RIGHT,
    goal_state,
    polygon_xml,
    problem,
    read,
    rectangle_xml,
    refusal,
)
from vehicle.footprint import footprints

GOAL_KEY = "planningProblem[@id='7']/goalState[1]"


def goal_of(tmp_path: Path, goal: str, **ego):
    return read(tmp_path, *OPPOSITE_ON_THE_RIGHT, problem(goals=goal, **ego))


def test_a_rectangle_goal_with_time_and_speed_intervals(tmp_path: Path):
    scenario = goal_of(tmp_path, goal_state(rectangle_xml(10, 3, 70.0, 1.75, 0.1), time=(40, 60), velocity=(8.0, 12.0), orientation=(-0.2, 0.2)))
    goal = scenario.goal
    (outline,) = goal.outline_xy_m
    assert shapely.Polygon(outline).symmetric_difference(footprints([70.0], [1.75], [0.1], 10.0, 3.0)[0]).area < 1e-9
    assert goal.time_s == pytest.approx((4.0, 6.0)) and goal.speed_mps == (8.0, 12.0)
    assert "the goal's orientation interval [-0.2, 0.2] rad (not checked)" in scenario.skipped_other
    # the run ends at the goal's latest time, inside the 9 s the road ahead allows at 10 m/s
    assert scenario.duration_s == pytest.approx(6.0)
    assert list(goal.reached([70.0, 70.0, 70.0, 50.0], 1.75, [5.0, 5.0, 7.0, 5.0], [10.0, 13.0, 10.0, 10.0])) == [True, False, False, False]


def test_circle_and_polygon_goals_and_several_shapes(tmp_path: Path):
    circle = goal_of(tmp_path, goal_state("<circle><radius>2</radius><center><x>60</x><y>1.75</y></center></circle>")).goal
    assert circle.region.area == pytest.approx(math.pi * 4, rel=2e-3) and circle.region.centroid.coords[0] == pytest.approx((60.0, 1.75))
    triangle = [(60.0, 0.5), (70.0, 0.5), (65.0, 3.0)]
    polygon = goal_of(tmp_path, goal_state(polygon_xml(triangle))).goal
    assert polygon.outline_xy_m == (tuple(triangle),)
    two = goal_of(tmp_path, goal_state(rectangle_xml(4, 2, 60.0, 1.75) + rectangle_xml(4, 2, 80.0, 1.75))).goal
    assert len(two.outline_xy_m) == 2 and two.region.area == pytest.approx(16.0)


def test_missing_parts_of_a_goal_are_none_and_a_goal_without_position_is_the_whole_road(tmp_path: Path):
    scenario = goal_of(tmp_path, goal_state(time=None))
    goal = scenario.goal
    assert goal.time_s is None and goal.speed_mps is None
    assert goal.region.equals(scenario.road.polygon)
    # no goal time: the run lasts to the road's end at the start speed
    assert scenario.duration_s == pytest.approx(9.0)


def test_a_goal_time_past_the_roads_end_is_capped_by_the_road_ahead(tmp_path: Path):
    scenario = goal_of(tmp_path, goal_state('<lanelet ref="10"/>', time=(0, 200)))
    assert scenario.goal.time_s == pytest.approx((0.0, 20.0)) and scenario.duration_s == pytest.approx(9.0)


def test_an_ego_at_rest_is_accepted_and_runs_to_the_goals_latest_time(tmp_path: Path):
    scenario = goal_of(tmp_path, goal_state('<lanelet ref="10"/>', time=(50, 120)), speed=0.0)
    assert scenario.ego.speed_mps == 0.0 and scenario.duration_s == pytest.approx(12.0)
    error = refusal(tmp_path, *OPPOSITE_ON_THE_RIGHT, problem(speed=0.0, goals=goal_state('<lanelet ref="10"/>', time=None)))
    assert (error.key, error.rule) == ("planningProblem[@id='7']/initialState/velocity/exact", "duration_known")


def test_only_the_first_goal_state_is_read(tmp_path: Path):
    scenario = goal_of(tmp_path, goal_state('<lanelet ref="10"/>', time=(10, 20)) + goal_state('<lanelet ref="10"/>', time=(30, 40)))
    assert scenario.goal.time_s == pytest.approx((1.0, 2.0))
    assert "goalState 2 of planningProblem[@id='7'] (only the first is read)" in scenario.skipped_other


@pytest.mark.parametrize(
    ("goal", "key", "rule"),
    [
        (goal_state("<point><x>60</x><y>1.75</y></point>"), f"{GOAL_KEY}/position/point", "goal_shape"),
        (goal_state(polygon_xml([(60, 0), (70, 0)])), f"{GOAL_KEY}/position/polygon[1]", "goal_shape"),
        (goal_state("<square/>"), f"{GOAL_KEY}/position/square", "goal_shape"),
        (goal_state('<lanelet ref="77"/>'), f"{GOAL_KEY}/position/lanelet[1]", "lanelet_ref"),
        (goal_state('<lanelet ref="10"/>', time=(30, 20)), f"{GOAL_KEY}/time", "interval_order"),
    ],
)
def test_a_goal_that_cannot_be_read_is_refused(tmp_path: Path, goal, key, rule):
    error = refusal(tmp_path, *OPPOSITE_ON_THE_RIGHT, problem(goals=goal))
    assert (error.key, error.rule) == (key, rule)


def test_a_goal_time_needs_the_files_time_step(tmp_path: Path):
    error = refusal(tmp_path, *OPPOSITE_ON_THE_RIGHT, problem(goals=goal_state('<lanelet ref="10"/>')), time_step=None)
    assert (error.key, error.rule) == ("commonRoad/@timeStepSize", "time_step_size")
