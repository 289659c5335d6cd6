"""The loop's speed: a start from rest, the goal's speed interval, and braking while swerving."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from drivefeel.experiments.closedloop import (
    LANE_FOLLOWING,
    SWERVE_AND_BRAKE,
    resolve_scenario,
    run_closed_loop,
    target_speed_mps,
)
from drivefeel.experiments.settings import LoopSettings
from planner.scenario import EgoStart, Goal, Road, Scenario, StaticObstacle
from tests.support import COMMONROAD
from vehicle.params import vehicle
from vehicle.plant import PlantSettings

CAR = vehicle()
FAST = LoopSettings(plant=PlantSettings(model="st"))
ROAD = Road.straight(2, 3.5, 200.0, -20.0)


def box(x0_m: float, x1_m: float) -> tuple:
    return (((x0_m, -1.75), (x1_m, -1.75), (x1_m, 1.75), (x0_m, 1.75)),)


@pytest.mark.parametrize(
    "start_mps, interval, expected",
    [(10.0, None, 10.0), (10.0, (12.0, 14.0), 12.0), (10.0, (4.0, 8.0), 8.0), (0.0, (4.0, 8.0), 6.0), (0.0, None, LoopSettings().cruise_speed_mps)],
)
def test_the_target_speed_holds_the_start_speed_within_the_goals_interval(start_mps, interval, expected):
    goal = Goal(box(50.0, 60.0), speed_mps=interval) if interval else None
    scenario = Scenario("s", ROAD, EgoStart(0, 0.0, 0.0, start_mps), 10.0, goal=goal)
    assert target_speed_mps(scenario, LoopSettings()) == pytest.approx(expected)


def test_from_rest_the_car_speeds_up_comfortably_avoids_and_reaches_the_goal_in_its_speed_interval():
    goal = Goal(box(90.0, 100.0), speed_mps=(4.0, 8.0))
    obstacle = StaticObstacle(55.0, 0.0, 4.0, 1.8, name="obstacle")
    scenario = Scenario("from_rest", ROAD, EgoStart(0, 0.0, 0.0, 0.0), 40.0, (obstacle,), goal=goal)
    result = run_closed_loop(scenario, CAR, settings=FAST)
    s, log = result.summary, result.log
    assert s["outcome"] == "goal_reached" and not s["collision"] and not s["left_road"] and s["fallbacks"] == 0, s
    assert 4.0 <= log["vx_mps"].iloc[-1] <= 8.0
    assert log["mode"].iloc[0] == LANE_FOLLOWING and (log["mode"] == "plan").any()
    # the speed reference rises at the comfortable acceleration, and the car with it
    rise = np.diff(log["speed_reference_mps"].to_numpy()) / FAST.tracker.dt_s
    assert rise.max() <= FAST.comfortable_acceleration_mps2 + 1e-9
    assert s["judges"]["nuplan"]["checks"]["lon_acceleration"]["passed"], s["judges"]["nuplan"]
    assert s["min_clearance_m"] > 0.5 and abs(s["final_lateral_offset_m"]) < 0.3


def test_where_no_swerve_clears_at_speed_the_car_brakes_while_it_swerves_and_passes():
    """A 4 m x 1.8 m obstacle 18 m ahead of the car's front at 20 m/s blocks its lane: no plan
    keeps the planner's margins there within the vehicle's limits (the first plans run into it),
    and stopping needs more than the tyres give. Braking at the most while following the best
    plan, the loop replans at the lower speed until a plan is safe."""
    obstacle = StaticObstacle(22.0, 0.0, 4.0, 1.8, name="obstacle")
    result = run_closed_loop(Scenario("late", ROAD, EgoStart(0, 0.0, 0.0, 20.0), 6.0, (obstacle,)), CAR, settings=FAST)
    s, log = result.summary, result.log
    assert not s["collision"] and not s["left_road"], s
    assert log["mode"].iloc[0] == SWERVE_AND_BRAKE and (result.fallbacks["fallback"] == SWERVE_AND_BRAKE).all()
    braked = log["vx_mps"].min()
    assert braked < 19.0  # it did brake
    assert log["mode"].iloc[-1] == "plan" and log["vx_mps"].iloc[-1] > braked  # and sped up again after a safe plan


@pytest.mark.skipif(not COMMONROAD.is_dir(), reason=f"the shared CommonRoad scenarios are not at {COMMONROAD}")
def test_zam_over_reaches_its_goal_at_speed_without_a_fallback():
    """ZAM_Over-1_1: a 6 m x 3.5 m obstacle 27 m ahead at 20 m/s blocks the ego's lane and the goal
    is back in the lane within 3 s. The planner's first solves gave up the keep-out for comfort
    and the loop braked, to 17 m/s, and ran out of time 2.4 m off the lane; with the second solve
    that insists on the heavy constraints, and the goal's deadline, it keeps its speed and arrives.
    Not comfortably: no path reaches the goal within nuPlan's lateral jerk (docs/planner.md)."""
    result = run_closed_loop(resolve_scenario(str(COMMONROAD / "ZAM_Over-1_1.xml")), CAR, settings=FAST)
    s, log = result.summary, result.log
    assert s["outcome"] == "goal_reached" and not s["collision"] and not s["left_road"] and s["fallbacks"] == 0, s
    assert log["vx_mps"].min() > 19.0
    assert s["plans_safety_insisted"] > 0 and s["plans_beyond_comfort"] > 0


def test_the_planner_sees_a_faster_car_coming_up_in_the_next_lane():
    """At 60 km/h a car 30 m behind in the passing lane, 5 m/s faster, reaches the ego while it
    passes the obstacle. A planner blind to it (the same run with the car left out of the
    planner's scenario but judged by the loop) drives into its path; the planner that sees it
    does not."""
    from drivefeel.experiments.closedloop import _Safety
    from planner.scenario import MovingObstacle, Trajectory, load_bundled

    base = load_bundled("single_obstacle_60kmh")
    car = MovingObstacle(Trajectory.constant_velocity(-30.0, 3.5, 0.0, base.ego.speed_mps + 5.0, 0.0, base.duration_s + 1.0), 4.5, 1.8, "car from behind")
    seen = run_closed_loop(dataclasses.replace(base, moving=(car,)), CAR, settings=FAST)
    blind = run_closed_loop(base, CAR, settings=FAST)
    judge = _Safety(dataclasses.replace(base, moving=(car,)), CAR)

    def clearance_to_car(log) -> float:
        shapes = judge.shapes(log["x_m"], log["y_m"], log["psi_rad"])
        return float(np.nanmin(judge.clearances_m(shapes, log["t_s"].to_numpy())[-1]))

    clearance = {"seen": clearance_to_car(seen.log), "blind": clearance_to_car(blind.log)}
    assert not seen.summary["collision"] and clearance["seen"] > 0.5, clearance
    assert clearance["blind"] <= 0.0


def test_one_planner_per_speed_band_and_none_below_the_planning_speed():
    """At 10 km/h, the lowest planning speed, the multi-body plant's speed dips a few mm/s below
    the start speed: the loop keeps the planner it has (a new one would start cold; once, a new
    band at the same speed and lane following below it ended that run in eight fallbacks)."""
    from drivefeel.experiments.closedloop import _Planners
    from planner.scenario import load_bundled

    scenario = load_bundled("single_obstacle_10kmh")
    planners = _Planners(scenario, CAR, None, FAST)
    start = planners.at(scenario.ego.speed_mps)
    assert planners.at(scenario.ego.speed_mps - 0.004) is start and planners.at(0.5) is start
    assert start.speed_mps == scenario.ego.speed_mps
    faster = planners.at(scenario.ego.speed_mps + 1.2)
    assert faster is not start and faster.speed_mps == pytest.approx(scenario.ego.speed_mps + FAST.speed_band_mps)


def test_a_band_taken_up_after_another_starts_from_its_last_plan():
    """The loop's planners hand their last plan on when the speed changes band: the new band's
    first solve starts from it, not cold (on ZAM_Over-1_1 the bands' first solves had taken 140 of
    the run's 471 iterations)."""
    from drivefeel.experiments.closedloop import _Planners
    from planner.scenario import load_bundled

    scenario = load_bundled("single_obstacle_30kmh")
    planners = _Planners(scenario, CAR, None, FAST)
    start = planners.at(scenario.ego.speed_mps)
    state = np.array([scenario.ego.x_m, scenario.ego.y_m, 0.0, 0.0, 0.0, 0.0])
    assert start.plan(state, time_s=0.0).success
    faster = planners.at(scenario.ego.speed_mps + 1.2)
    assert faster is not start and faster._warm_start(0.1) is not None  # before its own first solve
    cold = _Planners(scenario, CAR, None, FAST).at(scenario.ego.speed_mps + 1.2)
    assert cold._warm_start(0.1) is None
