"""The planner's goal deadline, and its second solve where comfort held safety back."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from drivefeel.experiments.closedloop import _Safety
from planner.commonroad import read_commonroad
from planner.mpc_planner import (
    HEAVY_INSISTS,
    HEAVY_SLACK_TOLERANCE,
    RESCUED,
    SAFETY_INSISTED,
    SLACK_GROUPS,
    PathPlanner,
)
from planner.scenario import EgoStart, Goal, Road, Scenario, load_bundled
from tests.support import COMMONROAD
from vehicle.params import vehicle

CAR = vehicle()
ROAD = Road.straight(2, 3.5, 200.0, -20.0)
OVER = COMMONROAD / "ZAM_Over-1_1.xml"
needs_over = pytest.mark.skipif(not OVER.is_file(), reason=f"the shared CommonRoad scenario is not at {OVER}")


def boxed_goal(x0_m: float, x1_m: float, y0_m: float, y1_m: float, time_s) -> Goal:
    return Goal((((x0_m, y0_m), (x1_m, y0_m), (x1_m, y1_m), (x0_m, y1_m)),), time_s=time_s)


def on_the_straight(goal: Goal | None) -> PathPlanner:
    return PathPlanner(Scenario("goal", ROAD, EgoStart(0, 0.0, 0.0, 20.0), 10.0, goal=goal), CAR)


def start(scenario: Scenario) -> np.ndarray:
    e = scenario.ego
    return np.array([e.x_m, e.y_m, e.psi_rad, 0.0, 0.0, 0.0])


def test_the_goal_binds_the_last_point_of_its_time_window_beside_its_region():
    planner = on_the_straight(boxed_goal(60.0, 80.0, -1.0, 1.5, (0.0, 3.5)))
    s0, _ = planner.frame.to_frenet(0.0, 0.0)
    s = float(s0) + planner.speed_mps * planner.times_s  # the points along the road at speed from x = 0
    near, _ = planner.frame.to_frenet(60.0, 0.0)
    far, _ = planner.frame.to_frenet(80.0, 0.0)
    rows = planner._goal_rows(s, 0.0)
    beside_in_time = np.flatnonzero((s >= near) & (s <= far) & (planner.times_s <= 3.5))
    assert len(beside_in_time) >= 2  # more than one point is beside the region in time: one is bound
    [k] = np.flatnonzero(rows[0])
    assert k == beside_in_time[-1]
    assert rows[1, k] == pytest.approx(-1.0, abs=1e-6) and rows[2, k] == pytest.approx(1.5, abs=1e-6)
    assert not rows[1:, np.arange(s.size) != k].any()
    # half a second on (10 m further), the window's end is half a second nearer: an earlier point is bound
    [later] = np.flatnonzero(planner._goal_rows(s + 0.5 * planner.speed_mps, 0.5)[0])
    assert later < k
    assert not planner._goal_rows(s, 3.6).any()  # the window has closed


def test_without_a_goal_or_its_time_window_the_planner_has_no_goal_rows():
    for goal in (None, boxed_goal(60.0, 80.0, -1.0, 1.5, None)):
        planner = on_the_straight(goal)
        assert planner._goal_rows(planner.times_s, 0.0).shape == (0, planner.times_s.size)


@needs_over
def test_zam_over_the_first_plan_keeps_the_keep_out_and_meets_the_goal_at_its_deadline():
    """ZAM_Over-1_1: the obstacle blocks the ego's lane 27 m ahead at 20 m/s, the goal is back in
    the lane 55-65 m further within 3 s. The first solve gave up 1.13 m of the keep-out for comfort
    and ran into the obstacle; the second, insisting on the heavy constraints, is safe, and its
    point at the goal's deadline is inside the goal's band, where without the goal it is not.
    fatrop solves the second itself: at the planner's tolerance it hit its iteration limit there
    and IPOPT took over."""
    scenario = read_commonroad(OVER)
    planner = PathPlanner(scenario, CAR)
    plan = planner.plan(start(scenario), time_s=0.0)
    assert plan.success and plan.safety_insisted and SAFETY_INSISTED in plan.status
    assert RESCUED not in plan.status and planner._twin.settings.tolerance == planner.settings.tolerance * HEAVY_INSISTS
    assert _Safety(scenario, CAR).unsafe(plan.states, planner.times_s) == ""
    slacks = planner._solution[2] / planner._slack_scale[:, None]
    assert np.delete(slacks, SLACK_GROUPS.index("comfort"), axis=0).max() <= HEAVY_SLACK_TOLERANCE
    assert plan.comfort_excess_mps2 > 0.0  # the safe plan costs comfort
    rows = planner._goal_rows(planner._solution[0][0], 0.0)
    [k] = np.flatnonzero(rows[0])
    offset = planner._solution[0][1, k]
    assert rows[1, k] - 0.01 <= offset <= rows[2, k] + 0.01

    goalless = PathPlanner(dataclasses.replace(scenario, goal=None), CAR)
    unbound = goalless.plan(start(scenario), time_s=0.0)
    assert unbound.success and goalless._solution[0][1, k] > rows[2, k] + 0.1


def test_a_plan_that_needs_no_more_than_comfort_is_solved_once():
    scenario = load_bundled("single_obstacle_30kmh")
    planner = PathPlanner(scenario, CAR)
    plan = planner.plan(start(scenario), time_s=0.0)
    assert plan.success and not plan.safety_insisted and SAFETY_INSISTED not in plan.status
    assert not planner._insisting and planner._twin is None  # the next plan starts with the planner's own solve


@needs_over
def test_zam_over_a_plan_after_one_whose_constraints_pulled_harder_than_the_weight_starts_with_the_twin():
    """The first plan insisted, its heavy constraints pulling with more than the planner's own
    weight, so the second starts with the twin: the same plan as solving first and then insisting
    (the twin's solve is the same), for fewer iterations."""
    scenario = read_commonroad(OVER)
    plans = {}
    for twin_first in (True, False):
        planner = PathPlanner(scenario, CAR)
        first = planner.plan(start(scenario), time_s=0.0)
        assert first.safety_insisted and planner._insisting
        planner._insisting = twin_first
        plans[twin_first] = planner.plan(first.states[1], time_s=planner.times_s[1])
    assert all(p.success and p.safety_insisted for p in plans.values())
    assert np.abs(plans[True].states - plans[False].states).max() < 1e-9
    assert plans[True].iterations < plans[False].iterations
