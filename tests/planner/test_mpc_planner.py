"""The MPC planner, replanning on its own prediction model (the closed loop with the tracker and
the plant is :mod:`drivefeel.experiments.closedloop`'s): it avoids, returns, and steers in time."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from planner import prediction
from planner.mpc_planner import PathPlanner
from planner.scenario import (
    EgoStart,
    Road,
    Scenario,
    StaticObstacle,
    Weights,
    bundled,
    load_scenario,
)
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


def test_the_keep_out_holds_for_the_footprint_with_its_heading():
    """Without the obstacle's field (S = 0) the keep-out alone holds the plan off the obstacle, so
    the plan runs along it. Every predicted footprint beside the obstacle keeps out of the
    obstacle grown by the margins, its corners included: judged on the centre, the corners of a
    car heading out or back at 0.1 rad reach 0.2 m further, into the margin."""
    road = Road.straight(2, 3.5, 200.0, -20.0)
    box = StaticObstacle(45.0, 0.0, 6.0, 2.0)
    scenario = Scenario("keep-out", road, EgoStart(0, 0.0, 0.0, 20.0), 5.0, (box,), Weights(S=0.0))
    planner = PathPlanner(scenario, CAR)
    plan = planner.plan(np.zeros(6))
    assert plan.success
    margins = planner.settings.fields
    grown = StaticObstacle(box.x_m, box.y_m, box.length_m + 2 * margins.longitudinal_margin_m, box.width_m + 2 * margins.lateral_margin_m).polygon
    X = plan.states
    shapes = footprint.footprints(X[:, 0], X[:, 1], X[:, 2], CAR.length_m, CAR.width_m)
    beside = planner._beside(np.array([planner.to_frame(x)[0] for x in X]))[0] > 0
    headings = np.abs(X[beside, 2])
    assert beside.sum() >= 3 and headings.max() > 0.05  # beside the obstacle, heading out or back
    overlap = shapely.area(shapely.intersection(shapes[beside], grown))
    assert overlap.max() <= 1e-3, overlap.max()  # m^2: none but the solver's tolerance
    assert footprint.clearance_m(shapes[beside], grown).min() < 0.05  # the keep-out binds
