"""The MPC planner, replanning on its own prediction model (the closed loop with the tracker and
the plant is :mod:`drivefeel.experiments.closedloop`'s): it avoids, returns, and steers in time."""

from __future__ import annotations

import numpy as np
import pytest

from planner import prediction
from planner.mpc_planner import PathPlanner
from planner.scenario import bundled, load_scenario
from vehicle import footprint
from vehicle.params import vehicle
from vehicle.steering_point import lateral_offset_needed_m, required_onset_m

CAR = vehicle()


def receding_horizon(scenario):
    """Replan every step from the predicted state, applying each plan's first input."""
    planner = PathPlanner(scenario, CAR)
    dt = planner.settings.dt_s
    step = prediction.discrete(CAR, dt, scenario.ego.speed_mps)
    x = np.array([scenario.ego.x_m, scenario.ego.y_m, scenario.ego.psi_rad, 0.0, 0.0, 0.0])
    states, plans = [x], []
    for _ in range(int(round(scenario.duration_s / dt))):
        plan = planner.plan(x)
        plans.append(plan)
        x = np.array(step(x, plan.inputs[0])).ravel()
        states.append(x)
    return planner, np.array(states), plans


@pytest.fixture(scope="module", params=[p.stem for p in bundled() if load_scenario(p).obstacles])  # every one with an obstacle to avoid, straight or curved
def run(request):
    scenario = load_scenario(next(p for p in bundled() if p.stem == request.param))
    return scenario, *receding_horizon(scenario)


def test_every_solve_succeeds(run):
    _, _, _, plans = run
    assert all(p.success for p in plans), {p.status for p in plans}


def test_no_collision_no_road_edge_and_back_in_the_original_lane(run):
    scenario, planner, states, _ = run
    shapes = footprint.footprints(states[:, 0], states[:, 1], states[:, 2], CAR.length_m, CAR.width_m)
    for obstacle in scenario.obstacles:
        assert footprint.clearance_m(shapes, obstacle.polygon).min() > 0.3
    assert footprint.road_margin_m(shapes, scenario.road.polygon).min() > 0.0
    assert abs(planner.to_frame(states[-1])[1]) < 0.3  # back near its lane's centre
    lane = scenario.road.lanes[scenario.ego.lane].polygon
    assert footprint.road_margin_m(shapes[-1:], lane)[0] > 0.0  # with the whole footprint inside the lane


def test_steering_starts_no_later_than_the_larger_last_point_to_steer(run):
    scenario, planner, states, _ = run
    ahead = [o for o in planner.obstacles if abs(o.y_m) < (o.width_m + CAR.width_m) / 2]  # in the frame: along, across the lane
    near_face = min(o.x_m - o.length_m / 2 for o in ahead)
    first = min(ahead, key=lambda o: o.x_m)
    offset = lateral_offset_needed_m(first.y_m, first.width_m, 0.0, CAR.width_m, planner.settings.limits.clearance_m)
    required = required_onset_m(scenario.ego.speed_mps, offset, planner.settings.limits)
    steering = planner.side * states[:, 5] >= planner.settings.onset_steer_rad
    onset_front_x = planner.to_frame(states[np.argmax(steering)])[0] + CAR.length_m / 2
    assert steering.any()
    assert near_face - onset_front_x >= required - scenario.ego.speed_mps * planner.settings.dt_s  # within one step


def test_vehicle_limits_hold(run):
    _, planner, states, plans = run
    s = planner.settings
    assert np.abs(states[:, 5]).max() <= CAR.max_steer_rad + 1e-9
    rates = np.array([p.inputs[0] for p in plans])
    assert np.abs(rates).max() <= CAR.max_steer_rate_radps + 1e-6
    out = prediction.outputs(CAR)
    ay = [float(out(x, 0.0, planner.speed_mps)[0][1]) for x in states]
    assert np.abs(ay).max() <= s.max_lateral_acceleration_mps2 + 0.05
