"""CommonRoad obstacles: circles, polygons and shape groups as covering rectangles with their true
outlines; dynamic obstacles as trajectories in seconds or constant-velocity predictions; and the
obstacles that cannot be read, each refused by its rule."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import shapely

from planner.commonroad import summary
from tests.planner.commonroad_documents import (
    OPPOSITE_ON_THE_RIGHT,
    dynamic_obstacle,
    goal_state,
    polygon_xml,
    problem,
    read,
    rectangle_xml,
    refusal,
    state_xml,
    static_obstacle,
)
from vehicle.footprint import footprints


def rectangle_of(obstacle) -> shapely.Polygon:
    return footprints([obstacle.x_m], [obstacle.y_m], [obstacle.psi_rad], obstacle.length_m, obstacle.width_m)[0]


def only_obstacle(tmp_path: Path, shape: str, x=50.0, y=1.75, psi=0.0):
    (obstacle,) = read(tmp_path, *OPPOSITE_ON_THE_RIGHT, static_obstacle(x=x, y=y, psi=psi, shape=shape), problem()).obstacles
    return obstacle


def test_a_circle_gets_its_square_and_keeps_its_round_outline(tmp_path: Path):
    obstacle = only_obstacle(tmp_path, "<circle><radius>1.2</radius><center><x>2</x><y>0</y></center></circle>", psi=math.pi / 2)
    # the centre (2, 0) in a frame turned by 90 degrees is (0, 2) from (50, 1.75)
    assert (obstacle.x_m, obstacle.y_m, obstacle.psi_rad, obstacle.length_m, obstacle.width_m) == pytest.approx((50.0, 3.75, math.pi / 2, 2.4, 2.4))
    outline = shapely.Polygon(obstacle.outline_xy_m)
    assert len(obstacle.outline_xy_m) == 64 and outline.area == pytest.approx(math.pi * 1.2**2, rel=2e-3)
    np.testing.assert_allclose(np.hypot(*(np.asarray(obstacle.outline_xy_m) - (50.0, 3.75)).T), 1.2)
    assert obstacle.polygon.equals(outline) and rectangle_of(obstacle).buffer(1e-9).covers(outline)
    scenario = read(tmp_path, *OPPOSITE_ON_THE_RIGHT, static_obstacle(shape="<circle><radius>1.2</radius></circle>"), problem())
    assert "obstacle 5: 2.4 x 2.4 m at (50.000, 1.750) m, heading 0.00000 rad, true outline of 64 points inside it" in summary(scenario)


def test_a_polygon_gets_its_minimum_rotated_rectangle_turned_nearest_its_heading(tmp_path: Path):
    # a right triangle with legs 4 (along its x) and 2: its tightest rectangle is 4 x 2, along its x
    obstacle = only_obstacle(tmp_path, polygon_xml([(-2, -1), (2, -1), (-2, 1)]), psi=0.3)
    assert (obstacle.length_m, obstacle.width_m) == pytest.approx((4.0, 2.0))
    assert obstacle.psi_rad == pytest.approx(0.3) and (obstacle.x_m, obstacle.y_m) == pytest.approx((50.0, 1.75))
    outline = shapely.Polygon(obstacle.outline_xy_m)
    assert outline.area == pytest.approx(4.0) and rectangle_of(obstacle).buffer(1e-9).covers(outline)
    # the outline is the triangle turned by 0.3 rad about (50, 1.75)
    c, s = math.cos(0.3), math.sin(0.3)
    assert obstacle.outline_xy_m[1] == pytest.approx((50.0 + 2 * c + s, 1.75 + 2 * s - c))


def test_a_shape_group_is_its_union_or_where_the_parts_do_not_touch_their_hull(tmp_path: Path):
    touching = only_obstacle(tmp_path, rectangle_xml(2, 2, -1, 0) + rectangle_xml(2, 1, 1, 0))  # a 4 m long step shape
    assert shapely.Polygon(touching.outline_xy_m).area == pytest.approx(4.0 + 2.0)
    assert (touching.length_m, touching.width_m, touching.psi_rad) == pytest.approx((4.0, 2.0, 0.0))
    apart = only_obstacle(tmp_path, rectangle_xml(1, 1, -2, 0) + "<circle><radius>0.5</radius><center><x>2</x><y>0</y></center></circle>")
    hull = shapely.Polygon(apart.outline_xy_m)
    assert hull.area > 1.0 + math.pi * 0.25 and hull.covers(shapely.box(48.0, 1.25, 51.5, 2.25))
    assert (apart.length_m, apart.width_m) == pytest.approx((5.0, 1.0), abs=1e-6)
    assert rectangle_of(apart).buffer(1e-9).covers(hull)


@pytest.mark.parametrize(
    ("shape", "key"),
    [
        ("", "staticObstacle[@id='5']/shape"),
        ("<ellipse><a>1</a></ellipse>", "staticObstacle[@id='5']/shape/ellipse"),
        (polygon_xml([(0, 0), (1, 0)]), "staticObstacle[@id='5']/shape/polygon[1]"),
        (polygon_xml([(0, 0), (1, 1), (1, 0), (0, 1)]), "staticObstacle[@id='5']/shape/polygon[1]"),  # crosses itself
        (polygon_xml([(0, 0), (1, 0), (2, 0)]), "staticObstacle[@id='5']/shape/polygon[1]"),  # no area
    ],
)
def test_an_empty_or_unreadable_shape_is_refused(tmp_path: Path, shape, key):
    error = refusal(tmp_path, *OPPOSITE_ON_THE_RIGHT, static_obstacle(shape=shape), problem())
    assert (error.key, error.rule) == (key, "obstacle_shape")


def test_a_circle_of_no_radius_is_refused(tmp_path: Path):
    error = refusal(tmp_path, *OPPOSITE_ON_THE_RIGHT, static_obstacle(shape="<circle><radius>0</radius></circle>"), problem())
    assert (error.key, error.rule) == ("staticObstacle[@id='5']/shape/circle/radius", "positive")


# --- dynamic obstacles -----------------------------------------------------------------------


def test_a_trajectory_is_read_in_seconds_of_the_files_time_step(tmp_path: Path):
    # steps of 0.25 s; the rectangle's own centre lies 1 m ahead of the obstacle's reference point
    states = [(32.0, -1.75, 0.0, 2), (34.0, -1.5, 0.1, 4)]
    car = dynamic_obstacle(initial=(30.0, -1.75, 0.0, 0, 4.0), states=states, shape=rectangle_xml(4, 2, 1.0, 0.0))
    (moving,) = read(tmp_path, *OPPOSITE_ON_THE_RIGHT, car, problem(), time_step="0.25").moving
    t = moving.trajectory
    assert t.t_s == (0.0, 0.5, 1.0) and not moving.predicted and (moving.length_m, moving.width_m, moving.name) == (4.0, 2.0, "obstacle 8")
    assert t.x_m == pytest.approx((31.0, 33.0, 34.0 + math.cos(0.1))) and t.y_m == pytest.approx((-1.75, -1.75, -1.5 + math.sin(0.1)))
    assert t.psi_rad == (0.0, 0.0, 0.1)


def test_an_initial_state_alone_is_predicted_at_constant_velocity_to_the_end_of_the_run(tmp_path: Path):
    car = dynamic_obstacle(initial=(30.0, -1.75, math.pi, 0, 5.0), shape="<circle><radius>1</radius></circle>")
    scenario = read(tmp_path, *OPPOSITE_ON_THE_RIGHT, car, problem(), time_step="0.2")
    (moving,) = scenario.moving
    assert moving.predicted and (moving.length_m, moving.width_m) == (2.0, 2.0)  # a circle's square
    t = moving.trajectory
    assert scenario.duration_s == pytest.approx(9.0) and t.t_s[0] == 0.0 and t.t_s[-1] == pytest.approx(9.0)
    assert np.diff(t.t_s) == pytest.approx(0.2)
    # heading -x at 5 m/s for 9 s: from x = 30 to x = -15
    assert (t.x_m[-1], t.y_m[-1]) == pytest.approx((-15.0, -1.75))
    assert "obstacle 8: 2 x 2 m, from (30.00, -1.75) m at 0.00 s to (-15.00, -1.75) m at 9.00 s, predicted at constant velocity" in summary(scenario)


def test_a_predicted_obstacle_moves_along_its_own_heading_not_its_shapes(tmp_path: Path):
    # the rectangle is turned by 0.5 rad in the obstacle's frame; the obstacle heads along +x at 4 m/s
    car = dynamic_obstacle(initial=(30.0, -1.75, 0.0, 0, 4.0), shape=rectangle_xml(4, 2, orientation=0.5))
    (moving,) = read(tmp_path, *OPPOSITE_ON_THE_RIGHT, car, problem()).moving
    t = moving.trajectory
    assert set(t.psi_rad) == {0.5} and set(t.y_m) == {-1.75} and t.x_m[-1] == pytest.approx(30.0 + 4.0 * 9.0)


def test_a_state_given_by_intervals_takes_their_midpoints(tmp_path: Path):
    interval = "<time><intervalStart>1</intervalStart><intervalEnd>3</intervalEnd></time>"
    state = state_xml("state", 34.0, -1.75, 0.0, 2).replace("<time><exact>2</exact></time>", interval)
    state = state.replace("<orientation><exact>0.0</exact></orientation>", "<orientation><intervalStart>0.1</intervalStart><intervalEnd>0.3</intervalEnd></orientation>")
    car = dynamic_obstacle(initial=(30.0, -1.75, 0.0, 0, 5.0)).replace("</initialState>", f"</initialState><trajectory>{state}</trajectory>")
    (moving,) = read(tmp_path, *OPPOSITE_ON_THE_RIGHT, car, problem()).moving
    assert moving.trajectory.t_s == pytest.approx((0.0, 0.2)) and moving.trajectory.psi_rad == pytest.approx((0.0, 0.2))


def test_an_uncertain_position_is_taken_at_its_regions_centroid(tmp_path: Path):
    region = "<position>" + rectangle_xml(0.6, 0.4, 34.0, -1.5, -1.96) + "</position>"
    state = state_xml("state", 0.0, 0.0, 0.0, 2).replace("<position><point><x>0.0</x><y>0.0</y></point></position>", region)
    car = dynamic_obstacle(initial=(30.0, -1.75, 0.0, 0, 5.0)).replace("</initialState>", f"</initialState><trajectory>{state}</trajectory>")
    (moving,) = read(tmp_path, *OPPOSITE_ON_THE_RIGHT, car, problem()).moving
    assert (moving.trajectory.x_m[1], moving.trajectory.y_m[1]) == pytest.approx((34.0, -1.5))


@pytest.mark.parametrize(
    ("car", "key", "rule"),
    [
        (dynamic_obstacle(initial=(30.0, -1.75, 0.0, 200, 5.0)), "dynamicObstacle[@id='8']/initialState/time", "trajectory_in_time"),
        (dynamic_obstacle(states=[(32.0, -1.75, 0.0, 2), (34.0, -1.75, 0.0, 2)]), "dynamicObstacle[@id='8']/trajectory/state[2]/time", "trajectory_times"),
        (dynamic_obstacle(initial=(30.0, -1.75, 0.0, 0, None)), "dynamicObstacle[@id='8']/initialState/velocity", "required_element"),
        (
            dynamic_obstacle().replace("</dynamicObstacle>", "<occupancySet><occupancy><shape>" + rectangle_xml(4, 2) + "</shape><time><exact>1</exact></time></occupancy></occupancySet></dynamicObstacle>"),
            "dynamicObstacle[@id='8']/occupancySet",
            "obstacle_prediction",
        ),
    ],
)
def test_a_dynamic_obstacle_that_cannot_be_read_is_refused(tmp_path: Path, car, key, rule):
    # the run lasts 9 s (90 m ahead at 10 m/s): step 200 of 0.1 s is 20 s, after its end
    error = refusal(tmp_path, *OPPOSITE_ON_THE_RIGHT, car, problem())
    assert (error.key, error.rule) == (key, rule)


def test_a_dynamic_obstacle_needs_the_files_time_step(tmp_path: Path):
    error = refusal(tmp_path, *OPPOSITE_ON_THE_RIGHT, dynamic_obstacle(states=[(32.0, -1.75, 0.0, 2)]), problem(), time_step=None)
    assert (error.key, error.rule) == ("commonRoad/@timeStepSize", "time_step_size") and "dynamicObstacle[@id='8']/initialState/time" in str(error)


def test_a_trajectory_starting_before_the_goals_end_is_kept(tmp_path: Path):
    # the run lasts to the goal's latest time, step 30 = 3 s; the car appears at step 25
    car = dynamic_obstacle(initial=(60.0, -1.75, math.pi, 25, 5.0))
    scenario = read(tmp_path, *OPPOSITE_ON_THE_RIGHT, car, problem(goals=goal_state('<lanelet ref="10"/>', time=(20, 30))))
    (moving,) = scenario.moving
    assert scenario.duration_s == pytest.approx(3.0) and moving.trajectory.t_s[0] == pytest.approx(2.5)
    assert list(moving.trajectory.present([2.0, 2.5, 3.0])) == [False, True, True]
