"""The closed loop's judges of moving traffic and how a run ends: collisions with moving
footprints, per-obstacle clearances, nuPlan's time to collision, the goal region and the time limit.

Real closed loops (planner, tracker, single-track plant) on a straight two-lane road built in code.
The planner does not avoid moving obstacles yet, so no test relies on it doing so: the cars'
trajectories are chosen so that what happens follows from the geometry alone.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely

from drivefeel.experiments.closedloop import (
    COLLISION,
    GOAL_REACHED,
    LANE_KEEPING_BRAKE,
    MOVING,
    STATIC,
    TIME_LIMIT,
    TTC_STEP_S,
    format_summary,
    run_closed_loop,
    time_to_collision_s,
)
from drivefeel.experiments.settings import LoopSettings
from planner.scenario import (
    EgoStart,
    Goal,
    MovingObstacle,
    Road,
    Scenario,
    StaticObstacle,
    Trajectory,
)
from vehicle.footprint import footprints
from vehicle.params import vehicle
from vehicle.plant import PlantSettings

CAR = vehicle()
FAST = LoopSettings(plant=PlantSettings(model="st"))
LANE_WIDTH_M = 3.5
SPEED_MPS = 10.0
ROAD = Road.straight(2, LANE_WIDTH_M, 300.0, start_x_m=-20.0)
EGO = EgoStart(lane=0, x_m=0.0, y_m=0.0, speed_mps=SPEED_MPS)
OTHER_LENGTH_M, OTHER_WIDTH_M = 4.5, 1.8


def _box(x0_m: float, x1_m: float, y0_m: float, y1_m: float) -> tuple:
    return ((x0_m, y0_m), (x1_m, y0_m), (x1_m, y1_m), (x0_m, y1_m))


def _clearances_m(log, obstacle: MovingObstacle) -> np.ndarray:
    """The ego's distance to the car at each logged time, from the log and the car's trajectory."""
    ego = footprints(log["x_m"], log["y_m"], log["psi_rad"], CAR.length_m, CAR.width_m)
    return shapely.distance(ego, obstacle.polygons_at(log["t_s"].to_numpy()))


@pytest.fixture(scope="module")
def crossing():
    """A car that comes across the road from the left at 10 m/s and reaches the ego's lane when
    the ego gets there, braking or not: it appears 0.5 s in, 10 m left of the ego's lane."""
    car = MovingObstacle(Trajectory.constant_velocity(12.0, 10.0, -math.pi / 2, 10.0, 0.5, 3.0), OTHER_LENGTH_M, OTHER_WIDTH_M, "crossing car")
    parked = StaticObstacle(x_m=150.0, y_m=LANE_WIDTH_M, length_m=4.0, width_m=1.8, name="parked car")
    scenario = Scenario("crossing", ROAD, EGO, 8.0, obstacles=(parked,), moving=(car,))
    return scenario, car, run_closed_loop(scenario, CAR, settings=FAST)


def test_a_car_driving_into_the_ego_is_a_collision_named_and_timed_and_the_run_stops_there(crossing):
    scenario, car, result = crossing
    s, log = result.summary, result.log
    print(format_summary(s))
    assert s["outcome"] == COLLISION and s["collision"] and s["collided_with"] == ["crossing car"]
    assert s["outcome_s"] == s["duration_s"] == log["t_s"].iloc[-1] < scenario.duration_s
    clearance = _clearances_m(log, car)
    assert clearance[-1] <= 0.0 and (clearance[:-1][~np.isnan(clearance[:-1])] > 0.0).all()  # stopped at the first contact
    assert np.isnan(clearance[log["t_s"] < 0.5 - 1e-9]).all()  # not there before its trajectory starts
    rows = {row["name"]: row for row in s["obstacles"]}
    assert rows["crossing car"]["kind"] == MOVING and rows["crossing car"]["min_clearance_m"] == 0.0
    assert rows["crossing car"]["min_clearance_at_s"] == s["outcome_s"]
    assert rows["crossing car"]["min_time_to_collision_s"] == 0.0  # nuPlan: 0 while in a collision
    assert s["min_time_to_collision_s"] == 0.0 and not s["time_to_collision_within_bound"]
    assert rows["parked car"]["kind"] == STATIC and rows["parked car"]["min_clearance_m"] > 100.0
    assert "crossing car" in format_summary(s).splitlines()[0]


def test_the_plan_check_and_the_brake_see_the_moving_car(crossing):
    """The first plan is refused for the car's position at its predicted times (at 0 s the car
    is not even there yet), and the brake hardens once the car is in the lane ahead."""
    scenario, car, result = crossing
    first = result.fallbacks.iloc[0]
    assert first["t_s"] == 0.0 and first["reason"] == "the plan runs into crossing car"
    braking = result.log[result.log["mode"] == LANE_KEEPING_BRAKE]
    assert braking["brake_mps2"].iloc[0] == FAST.comfortable_brake_mps2  # nothing in the lane ahead yet
    assert braking["brake_mps2"].max() == FAST.max_brake_mps2


@pytest.fixture(scope="module")
def overtaken():
    """A car 20 m ahead in the ego's lane at 5 m/s moves over to the next lane from 1.5 s to 3 s
    (heading atan(3.5 / 7.5)), and the ego, at 10 m/s, passes it there."""
    heading = math.atan2(LANE_WIDTH_M, 7.5)

    def centre(t_s: float) -> tuple[float, float]:
        if t_s <= 1.5:
            return 20.0 + 5.0 * t_s, 0.0
        if t_s <= 3.0:
            return 27.5 + 5.0 * (t_s - 1.5), LANE_WIDTH_M * (t_s - 1.5) / 1.5
        return 35.0 + 5.0 * (t_s - 3.0), LANE_WIDTH_M

    times = (0.0, 1.5, 1.6, 2.9, 3.0, 10.0)
    points = [centre(t) for t in times]
    trajectory = Trajectory(times, tuple(p[0] for p in points), tuple(p[1] for p in points), (0.0, 0.0, heading, heading, 0.0, 0.0))
    car = MovingObstacle(trajectory, OTHER_LENGTH_M, OTHER_WIDTH_M, "slow car")
    scenario = Scenario("overtaken", ROAD, EGO, 8.0, moving=(car,))
    return scenario, car, run_closed_loop(scenario, CAR, settings=FAST)


def test_a_car_passed_in_the_next_lane_has_its_clearance_and_the_time_to_collision_of_the_projection(overtaken):
    scenario, car, result = overtaken
    s, log = result.summary, result.log
    print(format_summary(s))
    assert s["outcome"] == TIME_LIMIT and not s["collision"] and s["fallbacks"] == 0
    # side by side, both straight in their lanes: the gap between the long sides
    t = log["t_s"].to_numpy()
    x_car = 35.0 + 5.0 * (t - 3.0)
    beside = (t >= 3.0) & (np.abs(x_car - log["x_m"]) < (OTHER_LENGTH_M + CAR.length_m) / 2 - 0.5)
    assert beside.sum() > 10
    side_gap = LANE_WIDTH_M - OTHER_WIDTH_M / 2 - CAR.width_m / 2 - log["y_m"][beside]
    assert np.allclose(_clearances_m(log, car)[beside], side_gap, atol=2e-3)
    (row,) = s["obstacles"]
    clearance = _clearances_m(log, car)
    assert row["min_clearance_m"] == pytest.approx(np.nanmin(clearance)) == pytest.approx(s["min_clearance_m"])
    assert row["min_clearance_m"] <= side_gap.min()  # its turned rear corner, in its lane change, comes closer
    assert row["min_clearance_at_s"] == pytest.approx(t[np.nanargmin(clearance)])
    # nuPlan's projection while the car is straight ahead in the ego's lane (t < 1.5 s): both go
    # straight on, so the boxes meet at the first step tau with
    # x_car + 5 tau - 4.5 / 2 <= x_ego + v_ego tau + length / 2 (tau = 0.1 ... 2.9 s)
    ttc, which = time_to_collision_s(scenario, CAR, log)
    straight = t < 1.5 - 1e-9
    gap = (20.0 + 5.0 * t - OTHER_LENGTH_M / 2) - (log["x_m"].to_numpy() + CAR.length_m / 2)
    closing = log["vx_mps"].to_numpy() - 5.0
    steps = np.ceil(gap / closing / TTC_STEP_S - 1e-9)
    by_hand = np.where((steps >= 1) & (steps <= 29), steps * TTC_STEP_S, np.nan)
    # the planner sees the car and edges away from it by a few centimetres, which the hand
    # computation's straight-on ego leaves out: at most one step apart, and mostly none
    assert np.isnan(ttc[straight]).tolist() == np.isnan(by_hand[straight]).tolist()
    apart = np.abs(ttc[straight] - by_hand[straight])[np.isfinite(by_hand[straight])]
    assert apart.max() <= TTC_STEP_S + 1e-9 and (apart < 1e-9).mean() > 0.9
    assert np.isfinite(by_hand[straight]).sum() > 50 and np.isnan(by_hand[straight][:5]).all()  # over 3 s away at first
    assert {which[i] for i in np.flatnonzero(straight & np.isfinite(ttc))} == {"slow car"}
    assert s["min_time_to_collision_s"] == pytest.approx(np.nanmin(by_hand[straight])) == pytest.approx(1.7)
    assert s["min_time_to_collision_with"] == "slow car" and s["min_time_to_collision_at_s"] == pytest.approx(1.4)
    assert row["min_time_to_collision_s"] == s["min_time_to_collision_s"]
    assert s["time_to_collision_within_bound"]  # 1.7 s > nuPlan's 0.95 s
    assert np.isnan(ttc[t >= 3.0]).all()  # beside or behind it in the other lane: no projection meets


def test_a_goal_region_ahead_ends_the_run_there():
    goal = Goal((_box(50.0, 60.0, -LANE_WIDTH_M / 2, LANE_WIDTH_M / 2),))
    result = run_closed_loop(Scenario("goal_ahead", ROAD, EGO, 10.0, goal=goal), CAR, settings=FAST)
    s, log = result.summary, result.log
    print(format_summary(s))
    assert s["outcome"] == GOAL_REACHED and s["status"] == "completed" and not s["collision"]
    speed = np.hypot(log["vx_mps"], log["vy_mps"])
    reached = goal.reached(log["x_m"], log["y_m"], log["t_s"], speed)
    assert reached[-1] and not reached[:-1].any()  # ended at the first sample inside
    assert s["outcome_s"] == pytest.approx(50.0 / SPEED_MPS, abs=0.03)  # the centre at x = 50 m


def test_a_goal_time_the_ego_cannot_meet_runs_to_the_time_limit():
    goal = Goal((_box(50.0, 60.0, -LANE_WIDTH_M / 2, LANE_WIDTH_M / 2),), time_s=(20.0, 30.0))
    result = run_closed_loop(Scenario("goal_too_late", ROAD, EGO, 8.0, goal=goal), CAR, settings=FAST)
    s, log = result.summary, result.log
    assert s["outcome"] == TIME_LIMIT and s["outcome_s"] == s["duration_s"] == pytest.approx(8.0)
    assert (log["x_m"] > 60.0).any()  # it drove through the region, too early
    assert s["obstacles"] == [] and s["min_clearance_m"] is None and s["min_time_to_collision_s"] is None


def test_leaving_the_road_stops_the_run_where_the_footprint_crosses_the_edge():
    """The road narrows from 4 m ahead to 1 m wide by 8 m, narrower than the car: no plan and no
    brake keeps it on (it cannot stop in 1.7 m from 10 m/s), so the run stops where the
    front-right corner first crosses the right edge."""
    lanes = ROAD.lanes
    right = ((-20.0, -LANE_WIDTH_M / 2), (4.0, -LANE_WIDTH_M / 2), (8.0, -0.5), (280.0, -0.5))
    left = ((-20.0, 1.5 * LANE_WIDTH_M), (4.0, 1.5 * LANE_WIDTH_M), (8.0, 0.5), (280.0, 0.5))
    result = run_closed_loop(Scenario("narrowing", Road(lanes, right, left), EGO, 5.0), CAR, settings=FAST)
    s, log = result.summary, result.log
    print(format_summary(s))
    assert s["outcome"] == "left_road" and s["left_road"] and s["outcome_s"] == log["t_s"].iloc[-1] < 1.0
    # the front-right corner against the right edge, by hand (the heading stays within 1e-3 rad)
    assert log["psi_rad"].abs().max() < 1e-3
    corner_x = log["x_m"] + CAR.length_m / 2
    corner_y = log["y_m"] - CAR.width_m / 2
    edge_y = np.interp(corner_x, [p[0] for p in right], [p[1] for p in right])
    outside = (corner_y < edge_y - 2e-3).to_numpy()
    inside = (corner_y > edge_y + 2e-3).to_numpy()
    assert outside[-1] and inside[:-2].all()  # stopped at the first sample past the edge (one to spare for rounding)


def test_a_static_obstacles_clearance_is_to_its_outline_not_to_the_rectangle_that_covers_it():
    """An outline (a CommonRoad polygon) 2 m to 5 m left of the ego's lane's centre, inside a
    rectangle reaching down to 1.2 m: the ego, driving straight at y = 0, keeps 2.0 - 0.805 m from
    the outline, 0.4 m from the rectangle."""
    outline = _box(28.0, 32.0, 2.0, 5.0)
    shape = StaticObstacle(x_m=30.0, y_m=3.5, length_m=4.0, width_m=4.6, name="kiosk", outline_xy_m=outline)
    result = run_closed_loop(Scenario("outline", ROAD, EGO, 4.0, obstacles=(shape,)), CAR, settings=FAST)
    s, log = result.summary, result.log
    assert s["outcome"] == TIME_LIMIT and not s["collision"]
    beside = (log["x_m"] - CAR.length_m / 2 < 32.0) & (log["x_m"] + CAR.length_m / 2 > 28.0)
    by_hand = 2.0 - CAR.width_m / 2 - log["y_m"][beside]
    assert s["min_clearance_m"] == pytest.approx(by_hand.min(), abs=2e-3)
    assert s["min_clearance_m"] > 1.1  # the rectangle's edge is at 1.2 m, 0.4 m away
