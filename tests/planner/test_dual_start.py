"""The planner's dual start: each inequality row times its multiplier in the last solve, so that
fatrop, which starts every inequality's multiplier at one, starts it there; the same problem."""

from __future__ import annotations

import numpy as np
import pytest

from planner.mpc_planner import PathPlanner
from planner.scenario import load_bundled
from planner.settings import PlannerSettings
from tests.planner.receding import Recording, moved_on, start_state
from vehicle.params import vehicle

CAR = vehicle()


def receding(planner: PathPlanner, solves: int, without_dual_start: bool = False) -> list[int]:
    """The iterations of ``solves`` plans, each from the last plan's state one period on."""
    state, iterations, period = start_state(planner), [], planner.settings.replan_period_s
    for k in range(solves):
        if without_dual_start:
            planner._dual_scale = np.ones(planner._dual_scale.shape)
        plan = planner.plan(state, time_s=k * period)
        assert plan.success, plan.status
        iterations.append(plan.iterations)
        state = np.array([np.interp(period, planner.times_s, column) for column in plan.states.T])
    return iterations


def dual_section(planner: PathPlanner, p: np.ndarray) -> np.ndarray:
    """The rows' scales in the parameter vector ``p`` (its last entries), one column per point."""
    return p[-planner._dual_scale.size :].reshape(planner._dual_scale.shape, order="F")


def test_the_dual_start_is_the_last_solves_multipliers_moved_on_with_its_plan_at_least_the_floor(fixture_champion):
    """Planner B: its epigraph's rows carry the confidence term's pull on the peaks, above the
    floor; planner A's rows all stay below it on this run (multipliers under 1e-2)."""
    planner = PathPlanner(load_bundled("single_obstacle_30kmh"), CAR, fixture_champion)
    recording = Recording(planner._solver)
    planner._solver = recording
    first = planner.plan(start_state(planner), time_s=2.0)
    solved_in = dual_section(planner, np.array(recording.arguments[-1]["p"]).ravel())
    assert first.success and np.all(solved_in == 1.0)  # nothing known yet: fatrop's own start
    own_units = np.abs(planner._multipliers[planner._row_index]) * solved_in
    later = 2.7
    state = np.array([np.interp(later - 2.0, planner.times_s, column) for column in first.states.T])
    assert planner.plan(state, time_s=later).success
    started = dual_section(planner, np.array(recording.arguments[-1]["p"]).ravel())
    floor = planner.settings.dual_start_floor
    np.testing.assert_allclose(started, moved_on(planner, np.clip(own_units, floor, 1.0 / floor), later - 2.0), rtol=1e-12)
    assert started.min() == planner.settings.dual_start_floor and started.max() > 10 * planner.settings.dual_start_floor


def test_a_rows_scale_moves_where_fatrop_starts_not_the_solution(fixture_champion):
    """The same solve, from the same primal start, with the dual start and with every row's
    scale one: the same plan and, in each row's own units, the same multipliers (planner B,
    whose epigraph rows' scales lie well above the floor)."""
    planner = PathPlanner(load_bundled("single_obstacle_30kmh"), CAR, fixture_champion)
    receding(planner, 12)
    recording = Recording(planner._solver)
    planner._solver = recording
    period = planner.settings.replan_period_s
    planner.plan(np.array([np.interp(period, planner.times_s, column) for column in planner.from_frame(planner._solution[0][:6]).T]), time_s=12 * period)
    arguments = recording.arguments[-1]
    p = np.array(arguments["p"]).ravel()
    scales = dual_section(planner, p)
    floor = planner.settings.dual_start_floor
    assert scales.min() == floor and scales.max() > 10 * floor
    ones = p.copy()
    ones[-scales.size :] = 1.0
    started = recording.solver(**arguments)
    plain = recording.solver(**{**arguments, "p": ones})
    z_started, z_plain = np.array(started["x"]).ravel(), np.array(plain["x"]).ravel()
    np.testing.assert_allclose(z_started[planner._x_index[:2]], z_plain[planner._x_index[:2]], atol=5e-3)  # s and d, m
    lam_started = np.abs(np.array(started["lam_g"]).ravel()[planner._row_index]) * scales
    lam_plain = np.abs(np.array(plain["lam_g"]).ravel()[planner._row_index])
    active = lam_plain > 1e-2
    assert active.any()
    np.testing.assert_allclose(lam_started[active], lam_plain[active], rtol=0.1)


def test_the_dual_start_cuts_a_receding_horizon_runs_iterations():
    with_start = receding(PathPlanner(load_bundled("single_obstacle_30kmh"), CAR), 30)
    without = receding(PathPlanner(load_bundled("single_obstacle_30kmh"), CAR), 30, without_dual_start=True)
    assert with_start[0] == without[0]  # the first solve has nothing to start from
    assert sum(with_start) < sum(without)


@pytest.mark.parametrize("floor", [0.0, 2.0])
def test_a_floor_outside_zero_to_one_is_refused(floor):
    """Above one the floor would exceed its own reciprocal, the cap."""
    with pytest.raises(ValueError, match="dual_start_floor"):
        PlannerSettings(dual_start_floor=floor)
