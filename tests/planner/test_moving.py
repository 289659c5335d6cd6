"""Moving obstacles' trajectories and the goal region (planner.scenario's data model)."""

import math

import numpy as np
import pytest

from planner.scenario import Goal, MovingObstacle, StaticObstacle, Trajectory


def test_constant_velocity_trajectory_moves_along_its_heading_and_exists_only_over_its_interval():
    trajectory = Trajectory.constant_velocity(10.0, 3.5, math.pi / 2, 4.0, t0_s=1.0, t1_s=3.0)
    x, y, psi = trajectory.pose_at([1.0, 2.0, 3.0])
    np.testing.assert_allclose(x, 10.0, atol=1e-12)
    np.testing.assert_allclose(y, [3.5, 7.5, 11.5])
    np.testing.assert_allclose(psi, math.pi / 2)
    assert trajectory.present([0.5, 1.0, 3.0, 3.5]).tolist() == [False, True, True, False]


def test_heading_interpolates_along_the_shortest_turn():
    trajectory = Trajectory((0.0, 1.0), (0.0, 1.0), (0.0, 0.0), (math.pi - 0.1, -math.pi + 0.1))
    _, _, psi = trajectory.pose_at([0.5])
    assert abs(abs(psi[0]) - math.pi) < 1e-9


def test_a_trajectory_with_times_out_of_order_is_refused():
    with pytest.raises(ValueError, match="increase"):
        Trajectory((0.0, 0.0), (0.0, 1.0), (0.0, 0.0), (0.0, 0.0))


def test_moving_obstacle_polygons_follow_the_trajectory_and_vanish_after_it():
    car = MovingObstacle(Trajectory.constant_velocity(0.0, 0.0, 0.0, 10.0, 0.0, 2.0), 4.0, 2.0)
    now, later, gone = car.polygons_at([0.0, 1.0, 2.5])
    assert now.centroid.x == pytest.approx(0.0) and later.centroid.x == pytest.approx(10.0)
    assert later.area == pytest.approx(8.0) and gone is None


def test_goal_needs_region_time_and_speed_together():
    goal = Goal((((10.0, -2.0), (20.0, -2.0), (20.0, 2.0), (10.0, 2.0)),), time_s=(0.0, 5.0), speed_mps=(5.0, 10.0))
    reached = goal.reached([15.0, 15.0, 15.0, 30.0], [0.0, 0.0, 0.0, 0.0], [1.0, 6.0, 1.0, 1.0], [6.0, 6.0, 11.0, 6.0])
    assert reached.tolist() == [True, False, False, False]


def test_a_static_obstacle_with_an_outline_is_measured_to_it():
    triangle = ((0.0, 0.0), (2.0, 0.0), (0.0, 2.0))
    obstacle = StaticObstacle(0.75, 0.75, 2.0, 2.0, outline_xy_m=triangle)
    assert obstacle.polygon.area == pytest.approx(2.0)
