"""The planner's warm start: the last solution, states, inputs and slacks, moved on by the time
that has passed since it; and the cold start on a bend, seeded in steady cornering."""

from __future__ import annotations

import numpy as np

from planner.mpc_planner import PathPlanner
from planner.scenario import load_bundled
from tests.planner.receding import Recording, moved_on, start_state
from vehicle.params import vehicle

CAR = vehicle()


def recorded(scenario_name: str) -> tuple[PathPlanner, Recording]:
    planner = PathPlanner(load_bundled(scenario_name), CAR)
    recording = Recording(planner._solver)
    planner._solver = recording
    return planner, recording


def test_the_warm_start_moves_on_by_the_time_since_the_last_solve():
    planner, recording = recorded("single_obstacle_30kmh")
    first = planner.plan(start_state(planner), time_s=2.0)
    solution = planner._solution
    later = 2.7  # seven replanning periods on, as when the loop used another speed band's planner meanwhile
    state = np.array([np.interp(later - 2.0, planner.times_s, column) for column in first.states.T])
    assert first.success and planner.plan(state, time_s=later).success
    start = recording.starts[-1]
    X, _, S = solution
    expected = moved_on(planner, X, later - 2.0)
    expected[0] += planner.speed_mps * np.maximum(planner.times_s + later - 2.0 - planner.times_s[-1], 0.0)
    np.testing.assert_allclose(start[planner._x_index], expected, atol=1e-12)
    np.testing.assert_allclose(start[planner._slack_index], moved_on(planner, S, later - 2.0), atol=1e-12)
    assert np.abs(expected[1] - moved_on(planner, X, planner.settings.replan_period_s)[1]).max() > 0.1  # a one-period shift would be another start


def test_without_times_the_warm_start_moves_on_by_one_replanning_period():
    planner, recording = recorded("single_obstacle_30kmh")
    first = planner.plan(start_state(planner))
    X, U, _ = planner._solution
    assert first.success and planner.plan(start_state(planner)).success
    expected_X, _ = planner._shifted(X, U)
    np.testing.assert_allclose(recording.starts[-1][planner._x_index], expected_X, atol=1e-12)


def test_a_cold_start_on_a_bend_is_seeded_in_steady_cornering():
    planner, recording = recorded("curve_30m_41kmh")
    assert planner.plan(start_state(planner)).success
    guess = recording.starts[0][planner._x_index]
    curvature = planner.frame.curvature_at(guess[0])
    assert np.abs(curvature).max() > 1 / 40  # the horizon reaches into the 30 m bend
    np.testing.assert_allclose(guess[5], planner._steer_per_curvature * curvature, rtol=1e-12)
    np.testing.assert_allclose(guess[2], planner._heading_per_curvature * curvature, rtol=1e-12)


def test_a_planner_of_another_speed_band_continues_from_the_last_solution():
    import dataclasses

    planner, _ = recorded("single_obstacle_30kmh")
    first = planner.plan(start_state(planner), time_s=1.0)
    faster = PathPlanner(dataclasses.replace(planner.scenario, ego=dataclasses.replace(planner.scenario.ego, speed_mps=planner.speed_mps + 1.0)), CAR)
    recording = Recording(faster._solver)
    faster._solver = recording
    faster.continue_from(planner)
    state = np.array([np.interp(0.1, planner.times_s, column) for column in first.states.T])
    assert first.success and faster.plan(state, time_s=1.1).success
    X, _, _ = planner._solution
    t = faster.times_s + 0.1  # its own steps, one period on
    expected_d = np.interp(t, planner.times_s, X[1])
    np.testing.assert_allclose(recording.starts[-1][faster._x_index][1], expected_d, atol=1e-12)
    planner.continue_from(faster)  # the faster one's solve is the newer: taken
    assert planner._solved_at_s == 1.1
    own = faster._solution
    faster.continue_from(planner)  # now both are as recent: its own kept
    assert faster._solution is own
