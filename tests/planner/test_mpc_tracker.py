"""The path tracker, checked against the prediction model, geometry, and the plant in closed loop.

The references do not come from the tracker's code. They are the prediction model's own RK4
discretisation (:func:`planner.prediction.discrete`), the linear bicycle's steady steering angle
(:meth:`VehicleParams.yaw_rate_gain_1ps`), the analytic geometry of the test paths, and
CommonRoad's plants (:mod:`vehicle.plant`), which close the loop. The single-track plant ("st")
carries most runs; the multi-body plant ("mb") runs the lane change.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import casadi
import numpy as np
import pandas as pd
import pytest

from planner.mpc_tracker import (
    ERROR_STATES,
    INVALID_MEASUREMENT,
    OPTIMAL,
    SOLVER_FAILED,
    PathTracker,
    ReferencePath,
    TrackerOutput,
    error_model,
    steady_state_per_curvature,
)
from planner.prediction import STATES, rk4
from planner.settings import TRACKER_SOLVERS as SOLVERS
from planner.settings import TrackerSettings
from vehicle.params import PRESETS, VehicleParams, vehicle
from vehicle.plant import Plant, PlantSettings, run

KMH = 1 / 3.6
DEFAULTS = TrackerSettings()
DT_S = DEFAULTS.dt_s
CIRCLE_RADIUS_M = 50.0
LEAD_IN_M = 40.0  # straight before the circle, so the tracker meets the bend as a step in curvature
CIRCLE_START_X_M = -20.0  # where the car starts on the lead-in: 2.4 s before the bend at 30 km/h
LANE_WIDTH_M, LANE_CHANGE_LENGTH_M, LANE_CHANGE_START_X_M = 3.5, 40.0, 20.0


# --------------------------------------------------------------------------- paths


def straight_line(length_m: float = 400.0) -> ReferencePath:
    """The x axis, from -20 m on, sampled every 0.5 m."""
    x = np.arange(-20.0, length_m, 0.5)
    zeros = np.zeros_like(x)
    return ReferencePath(x, zeros, zeros, zeros)


def circle_with_lead_in(radius_m: float = CIRCLE_RADIUS_M, lead_in_m: float = LEAD_IN_M, *, left: bool = True) -> ReferencePath:
    """A straight along +x up to the origin, then a full circle centred on (0, +-radius)."""
    step_m = 0.25
    x_lead = np.arange(-lead_in_m, 0.0, step_m)
    angle = np.arange(0.0, 2 * math.pi, step_m / radius_m)
    side = 1.0 if left else -1.0
    return ReferencePath(
        np.concatenate([x_lead, radius_m * np.sin(angle)]),
        side * np.concatenate([0 * x_lead, radius_m * (1 - np.cos(angle))]),
        side * np.concatenate([0 * x_lead, angle]),
        side * np.concatenate([0 * x_lead, np.full_like(angle, 1 / radius_m)]),
    )


def lane_change() -> ReferencePath:
    """A 3.5 m lane change over 40 m of x, from x = 20 m, with a full sine period of curvature.

    ``y = W (xi - sin(2 pi xi) / (2 pi))`` with ``xi = (x - x0) / L``: the curvature starts and ends
    at zero, so a car can follow it with a finite steering rate. The peak ``y''`` is
    ``2 pi W / L^2 = 0.0137 1/m``, 3.9 m/s^2 at 60 km/h.
    """
    x = np.arange(-10.0, 200.0, 0.1)
    xi = np.clip((x - LANE_CHANGE_START_X_M) / LANE_CHANGE_LENGTH_M, 0.0, 1.0)
    y = LANE_WIDTH_M * (xi - np.sin(2 * math.pi * xi) / (2 * math.pi))
    dy = LANE_WIDTH_M / LANE_CHANGE_LENGTH_M * (1 - np.cos(2 * math.pi * xi))
    d2y = LANE_WIDTH_M / LANE_CHANGE_LENGTH_M**2 * 2 * math.pi * np.sin(2 * math.pi * xi)
    return ReferencePath(x, y, np.arctan(dy), d2y / (1 + dy**2) ** 1.5)


# --------------------------------------------------------------------------- closed loop


@dataclasses.dataclass
class ClosedLoop:
    """One closed-loop run: the plant's log with the lateral error added, and the tracker's outputs."""

    frame: pd.DataFrame
    outputs: list[TrackerOutput]
    vehicle: VehicleParams


def closed_loop(model: str, speed_kmh: float, path: ReferencePath, duration_s: float, *, x_m: float = 0.0, y_m: float = 0.0, car: VehicleParams | None = None, settings: TrackerSettings = DEFAULTS) -> ClosedLoop:
    """Run a tracker on ``path`` with the plant ``model``, starting straight along +x at (x_m, y_m)."""
    car = car or vehicle()
    plant = Plant(car, PlantSettings(model=model), speed_mps=speed_kmh * KMH, x_m=x_m, y_m=y_m)
    tracker = PathTracker(car, settings)
    outputs = []

    def policy(measurement):
        outputs.append(tracker.step(measurement, path))
        return outputs[-1].steer_cmd_rad

    frame = run(plant, policy, duration_s, settings.dt_s)
    frame["e_y_m"] = [path.frenet(x, y, psi)[1] for x, y, psi in zip(frame["x_m"], frame["y_m"], frame["psi_rad"])]
    return ClosedLoop(frame, outputs, car)


@functools.cache
def scenario(name: str, model: str, speed_kmh: float) -> ClosedLoop:
    """The closed-loop runs the tests share, each run once."""
    if name == "straight":
        return closed_loop(model, speed_kmh, straight_line(), 6.0, y_m=0.5)
    if name == "circle":
        return closed_loop(model, speed_kmh, circle_with_lead_in(), 10.0, x_m=CIRCLE_START_X_M)
    return closed_loop(model, speed_kmh, lane_change(), 6.0)


def assert_limits_held_and_every_step_optimal(loop: ClosedLoop, settings: TrackerSettings = DEFAULTS):
    """The plant's commanded steer series keeps the vehicle's bounds; every QP solved."""
    # Row 0 carries the command in force before the first step (0), so the first increment counts.
    commands = loop.frame["steer_cmd_rad"].to_numpy()
    assert np.abs(commands).max() <= loop.vehicle.max_steer_rad + 1e-12
    assert np.abs(np.diff(commands)).max() <= loop.vehicle.max_steer_rate_radps * settings.dt_s + 1e-12
    assert [o.status for o in loop.outputs] == [OPTIMAL] * len(loop.outputs)


# --------------------------------------------------------------------------- the error model


@pytest.mark.parametrize("speed_kmh", [10, 60])
def test_error_model_matches_the_prediction_models_rk4_on_the_x_axis(speed_kmh):
    """On a straight path along x the error states are the prediction model's states from y on."""
    car, speed = vehicle(), speed_kmh * KMH
    model = error_model(car, speed, DT_S)
    # RK4 with 100 substeps: h |lambda| <= 0.04 for the stiffest mode (78 1/s at 10 km/h), so its
    # error is far below the comparison's. (With discrete()'s stability-driven substeps it is off
    # the exact exponential by 2e-4 of the peak.)
    step = rk4(car, DT_S, 100)
    # Small amplitudes: the error model is linearised at zero heading while the prediction model
    # keeps sin(psi) and cos(psi); the difference is second order, 1e-9 of the peak here.
    x = casadi.DM([0.0, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5])
    e = np.array(x).ravel()[STATES.index("y_m") :]
    steer_rate = -1e-6  # rad/s, held over 2 s
    peak, worst = 0.0, 0.0
    for _ in range(40):
        x = step(x, steer_rate, speed)
        e = model.a @ e + model.b * steer_rate * DT_S
        reference = np.array(x).ravel()[STATES.index("y_m") :]
        peak, worst = max(peak, np.abs(reference).max()), max(worst, np.abs(reference - e).max())
    assert worst < 1e-8 * peak
    # the steering angle integrates the increments exactly
    assert model.b[ERROR_STATES.index("steer_rad")] == pytest.approx(1.0, abs=1e-12)


@pytest.mark.parametrize("preset", list(PRESETS))
@pytest.mark.parametrize("speed_kmh", [10, 60, 120])
def test_steady_state_on_a_bend_is_the_linear_bicycles(preset, speed_kmh):
    car, speed = vehicle(preset), speed_kmh * KMH
    e_y, e_psi, vy, yaw_rate, steer = steady_state_per_curvature(car, speed)
    # per unit curvature: delta = v / (yaw rate gain) = L + K v^2 and r = v
    assert steer == pytest.approx(speed / car.yaw_rate_gain_1ps(speed), rel=1e-9)
    assert yaw_rate == pytest.approx(speed, rel=1e-9)
    # on the path (e_y' = v e_psi + vy = 0) the heading error cancels the sideslip
    assert e_y == 0.0
    assert e_psi == pytest.approx(-vy / speed, rel=1e-9)


def test_frenet_errors_on_a_circle_are_the_radial_offset_and_the_heading_to_the_tangent():
    path = circle_with_lead_in()
    rng = np.random.default_rng(0)
    for _ in range(50):
        angle, offset, heading_error = rng.uniform(0.1, 6.0), rng.uniform(-2.0, 2.0), rng.uniform(-0.3, 0.3)
        radius = CIRCLE_RADIUS_M - offset  # left of a left-hand bend is towards its centre
        x, y = radius * math.sin(angle), CIRCLE_RADIUS_M - radius * math.cos(angle)
        s, e_y, e_psi = path.frenet(x, y, angle + heading_error + 2 * math.pi)
        # Chords of 0.25 m sit within 0.25^2 / (8 R) = 0.16 mm of the circle.
        assert e_y == pytest.approx(offset, abs=2e-4)
        assert e_psi == pytest.approx(heading_error, abs=1e-4)
        assert s == pytest.approx(LEAD_IN_M + CIRCLE_RADIUS_M * angle, abs=1e-2)


def test_reference_path_rejects_wrapped_headings():
    x = np.arange(10.0)
    with pytest.raises(ValueError, match="continuous"):
        ReferencePath(x, 0 * x, np.where(x < 5, 3.1, -3.1), 0 * x)


# --------------------------------------------------------------------------- closed loop on the plant


@pytest.mark.parametrize("speed_kmh", [30, 60])
def test_straight_line_from_half_a_metre_off_converges_within_3_s(speed_kmh):
    loop = scenario("straight", "st", speed_kmh)
    t, e_y = loop.frame["t_s"].to_numpy(), loop.frame["e_y_m"].to_numpy()
    # Measured after 3 s: 4.1 mm (30 km/h) and 0.3 mm (60 km/h); the overshoot is 0 and 1.1 cm.
    assert np.abs(e_y[t >= 3.0]).max() < 0.05
    assert e_y[0] == pytest.approx(0.5)
    assert_limits_held_and_every_step_optimal(loop)


def test_circle_of_50_m_at_30_kmh_is_held_within_10_cm_and_entered_with_feedforward():
    loop = scenario("circle", "st", 30)
    t, e_y = loop.frame["t_s"].to_numpy(), loop.frame["e_y_m"].to_numpy()
    bend_s = -CIRCLE_START_X_M / (30 * KMH)  # 2.4 s
    # Steady state from 2 s after the bend's start: measured 0.5 mm (the entry peaks at 2.6 cm).
    # Without the steady heading error and angle as targets it would be 4.4 cm, so a 5 mm bound
    # guards them as well as the 10 cm of the specification.
    steady = np.abs(e_y[t >= bend_s + 2.0]).max()
    assert steady < 0.1
    assert steady < 5e-3
    # The tracker previews the curvature step and is already steering into the bend when it gets
    # there: measured 41 % of the steady angle. A tracker without the feedforward would not steer
    # before an error built up.
    steady_steer = steady_state_per_curvature(loop.vehicle, 30 * KMH)[ERROR_STATES.index("steer_rad")] / CIRCLE_RADIUS_M
    # the first sample at the bend shows the command issued one step before it
    at_bend = loop.frame[loop.frame["x_m"] >= 0.0].iloc[0]
    assert at_bend["steer_cmd_rad"] > 0.25 * steady_steer
    assert_limits_held_and_every_step_optimal(loop)


@pytest.mark.parametrize("model", ["st", "mb"])
def test_lane_change_at_60_kmh_is_tracked_within_5_cm(model):
    loop = scenario("lane_change", model, 60)
    e_y = loop.frame["e_y_m"].to_numpy()
    # Measured: 1.3 cm (st), 1.8 cm (mb, whose Pacejka tyres, roll and compliance the prediction
    # model does not have). On st, whose linear tyres match the model, the error is what the cost
    # accepts during the transient for smoother steering (the increment weight), together with the
    # actuator, which lags the command by 50 ms where the model ramps over the step. The bound,
    # 5 cm, is a quarter of the smallest margin the planner keeps (FieldSettings.edge_margin_m,
    # 0.2 m), so a path the planner keeps clear of the road's edge stays clear once tracked.
    assert np.abs(e_y).max() < 0.05
    # the car did change lanes: the run ends 3.5 m to the left, on the new lane's centre
    assert loop.frame["y_m"].iloc[-1] == pytest.approx(LANE_WIDTH_M, abs=0.01)
    assert_limits_held_and_every_step_optimal(loop)


@pytest.mark.parametrize("model", ["st", "mb"])
def test_one_step_prediction_of_the_lateral_error_agrees_with_the_plant(model):
    loop = scenario("lane_change", model, 60)
    predicted = np.array([o.predicted_errors[1, 0] for o in loop.outputs])
    measured = loop.frame["e_y_m"].to_numpy()[1:]
    # Measured: 0.19 mm (st), 0.54 mm (mb), on lateral errors up to 1.8 cm.
    assert np.abs(predicted - measured).max() < 1.5e-3
    assert np.all(np.array([o.predicted_errors[0, 0] for o in loop.outputs]) == loop.frame["e_y_m"].to_numpy()[:-1])


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("left", [True, False])
def test_steering_limits_hold_when_they_bind(solver, left):
    """With a 0.04 rad, 0.1 rad/s actuator, less than the 50 m bend needs, the bounds become active."""
    car = dataclasses.replace(vehicle(), max_steer_rad=0.04, max_steer_rate_radps=0.1)
    settings = TrackerSettings(solver=solver)
    loop = closed_loop("st", 30, circle_with_lead_in(left=left), 6.0, x_m=CIRCLE_START_X_M, car=car, settings=settings)
    commands = loop.frame["steer_cmd_rad"].to_numpy() * (1 if left else -1)
    assert_limits_held_and_every_step_optimal(loop, settings)
    assert commands.max() == pytest.approx(car.max_steer_rad, abs=1e-9)
    assert np.diff(commands).max() == pytest.approx(car.max_steer_rate_radps * DT_S, abs=1e-9)
    # the bend needs 0.052 rad, so the car runs wide rather than the tracker breaking its limits
    assert loop.frame["e_y_m"].iloc[-1] * (1 if left else -1) < -0.5


def test_qpoases_and_daqp_give_the_same_commands_where_the_bounds_bind():
    car = dataclasses.replace(vehicle(), max_steer_rad=0.04, max_steer_rate_radps=0.1)
    loop = closed_loop("st", 30, circle_with_lead_in(left=True), 6.0, x_m=CIRCLE_START_X_M, car=car, settings=TrackerSettings(solver="daqp"))
    tracker = PathTracker(car, TrackerSettings(solver="qpoases"))
    outputs = [tracker.step(row, circle_with_lead_in(left=True)) for row in loop.frame.iloc[:-1].to_dict("records")]
    assert [o.status for o in outputs] == [OPTIMAL] * len(outputs)
    assert all(isinstance(o.iterations, int) for o in outputs)
    # the active-set solvers ran where a bound bound (DAQP reports no iterations, None)
    assert sum(o.iterations is None for o in loop.outputs) > 50
    # measured 2e-16: both solve the same strictly convex QP to its unique solution
    np.testing.assert_allclose([o.steer_cmd_rad for o in outputs], [o.steer_cmd_rad for o in loop.outputs], rtol=0, atol=1e-9)


@pytest.mark.parametrize("solver", SOLVERS)
def test_the_unconstrained_minimiser_is_the_active_set_solution_where_it_keeps_the_bounds(solver):
    """The shortcut of most steps: a QP whose unconstrained minimiser keeps every bound has it as
    its solution; one that breaks a bound goes to the active-set solver."""
    tracker = PathTracker(vehicle(), TrackerSettings(solver=solver))
    horizon = tracker._horizon(60 * KMH)
    lower, upper = -tracker._steer_max, tracker._steer_max
    rng = np.random.default_rng(0)
    kept = 0
    for scale in np.geomspace(1.0, 1e4, 40):
        gradient = scale * rng.normal(size=DEFAULTS.horizon_steps)
        shortcut = tracker._unconstrained(horizon, gradient, lower, upper)
        solved = np.array(tracker._solver(h=horizon.hessian, g=gradient, a=tracker._a, lbx=-tracker._increment_max, ubx=tracker._increment_max, lba=lower, uba=upper)["x"]).ravel()
        free = -np.linalg.solve(np.array(horizon.hessian), gradient)
        keeps = np.abs(free).max() <= tracker._increment_max and np.abs(np.cumsum(free)).max() <= tracker._steer_max
        assert (shortcut is not None) == keeps
        if keeps:
            kept += 1
            np.testing.assert_allclose(shortcut, solved, rtol=0, atol=1e-12)
    assert 5 < kept < 35  # both kinds were met


# --------------------------------------------------------------------------- failures


def measurement(**values: float) -> dict[str, float]:
    """A measurement at 60 km/h, 0.5 m left of the x axis, heading along it."""
    return {"x_m": 0.0, "y_m": 0.5, "psi_rad": 0.0, "vx_mps": 60 * KMH, "vy_mps": 0.0, "yaw_rate_radps": 0.0} | values


@pytest.mark.parametrize("solver", SOLVERS)
@pytest.mark.parametrize("bad", [{"y_m": math.nan}, {"vx_mps": math.nan}, {"vx_mps": 0.0}, {"yaw_rate_radps": math.inf}])
def test_invalid_measurement_holds_the_previous_command(solver, bad):
    path = straight_line()
    tracker = PathTracker(vehicle(), TrackerSettings(solver=solver))
    previous = [tracker.step(measurement(), path) for _ in range(3)][-1]
    assert previous.status == OPTIMAL and previous.steer_cmd_rad < 0  # steering back to the right
    failed = tracker.step(measurement(**bad), path)
    assert failed.status == INVALID_MEASUREMENT
    assert failed.steer_cmd_rad == previous.steer_cmd_rad
    assert np.isnan(failed.predicted_errors).all()
    recovered = tracker.step(measurement(), path)
    assert recovered.status == OPTIMAL


@pytest.mark.parametrize("solver", SOLVERS)
def test_infeasible_qp_reports_a_solver_failure_and_holds_the_command(solver):
    car = vehicle()
    # a command in force beyond the angle limit by more than one increment: no increment returns
    # the next angle within the limit, so the QP has no feasible point
    beyond = car.max_steer_rad + 2 * car.max_steer_rate_radps * DT_S
    tracker = PathTracker(car, TrackerSettings(solver=solver), initial_steer_rad=beyond)
    failed = tracker.step(measurement(), straight_line())
    assert failed.status == SOLVER_FAILED
    assert failed.steer_cmd_rad == beyond
    assert np.isnan(failed.predicted_errors).all()
    # the solver is not left broken: with a feasible command in force the next step solves
    tracker.steer_cmd_rad = 0.0
    assert tracker.step(measurement(), straight_line()).status == OPTIMAL


def test_settings_reject_an_unknown_solver_and_a_zero_steering_rate_weight():
    with pytest.raises(ValueError, match="unknown tracker solver 'osqp'"):
        TrackerSettings(solver="osqp")
    with pytest.raises(ValueError, match="steering rate"):
        TrackerSettings(steer_rate_weight_s2prad2=0.0)


@pytest.mark.parametrize("solver", SOLVERS)
def test_a_finite_measurement_that_overflows_the_qp_yields_no_non_finite_command(solver):
    tracker = PathTracker(vehicle(), TrackerSettings(solver=solver))
    out = tracker.step(measurement(vy_mps=1e308), straight_line())  # finite, but its square is not
    assert math.isfinite(out.steer_cmd_rad)
    assert abs(out.steer_cmd_rad) <= vehicle().max_steer_rate_radps * DT_S + 1e-12
    # DAQP returns NaN for the overflowed data and calls it a success; the tracker catches that.
    # qpOASES returns the increment bound, which is the right answer to so large a gradient.
    assert out.status == (SOLVER_FAILED if solver == "daqp" else OPTIMAL)
