"""The prediction model, checked against physics, against the plant and against its own derivatives.

The references do not come from the model's code. They are the linear bicycle's steady-state yaw
gain (:meth:`VehicleParams.yaw_rate_gain_1ps`), CommonRoad's single-track and multi-body plants
driven with the same steering, finite differences along simulated trajectories, and RK4's
amplification factor ``1 + z + z^2/2 + z^3/6 + z^4/24``.
"""

from __future__ import annotations

import math

import casadi
import numpy as np
import pandas as pd
import pytest

from planner.prediction import (
    RK4_STABILITY_BOUND,
    STATES,
    continuous,
    discrete,
    discrete_parametric,
    outputs,
    rk4,
    road_discrete,
    stiffest_mode_1ps,
    substeps,
)
from planner.settings import PredictionSettings
from schemas.signals import INDEX_COLUMNS
from vehicle.params import PRESETS, vehicle
from vehicle.plant import Plant, PlantSettings, run

KMH = 1 / 3.6
SPEEDS_KMH = (10, 30, 60, 80)
DT_S = 0.1
PERIOD_S = 0.01
SPEED_60_KMH_MPS = 60 * KMH
AY = INDEX_COLUMNS.index("ay_mps2")
JERK = INDEX_COLUMNS.index("lateral_jerk_mps3")
YAW_ACC = INDEX_COLUMNS.index("yaw_acc_radps2")
YAW_RATE_INDEX = INDEX_COLUMNS.index("yaw_rate_radps")
YAW_RATE = STATES.index("yaw_rate_radps")
STEER = STATES.index("steer_rad")


def state(**values: float) -> casadi.DM:
    """A state vector, with zeros for every state not named."""
    return casadi.DM([values.get(name, 0.0) for name in STATES])


def simulate(step: casadi.Function, x0: casadi.DM, steer_rates_radps: np.ndarray, *parameters: float) -> np.ndarray:
    """States (len(STATES) x N+1) from ``x0``, one steering rate per step; ``parameters``: a parametric step's speed."""
    trajectory = step.mapaccum(len(steer_rates_radps))(x0, casadi.DM(steer_rates_radps).T, *parameters)
    return np.hstack([np.array(x0), np.array(trajectory)])


def rk4_amplification(z: np.ndarray) -> np.ndarray:
    """|R(h lambda)| of classic RK4: the growth of a linear mode per step."""
    return np.abs(1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24)


def eigenvalues(car, speed_mps: float) -> np.ndarray:
    """Eigenvalues of the model's A matrix, from CasADi's Jacobian of the continuous function."""
    x = casadi.SX.sym("x", len(STATES))
    a = casadi.evalf(casadi.substitute(casadi.jacobian(continuous(car)(x, 0.0, speed_mps), x), x, casadi.DM.zeros(len(STATES))))
    return np.linalg.eigvals(np.array(a))


# --------------------------------------------------------------------------- steady state


@pytest.mark.parametrize("preset", list(PRESETS))
@pytest.mark.parametrize("speed_kmh", SPEEDS_KMH)
def test_steady_yaw_rate_gain_is_the_linear_bicycles(preset, speed_kmh):
    car, speed = vehicle(preset), speed_kmh * KMH
    steer = 0.01
    trajectory = simulate(discrete(car, DT_S, speed), state(steer_rad=steer), np.zeros(100))
    # An equilibrium of the model is a fixed point of its exact linear step, so a converged state
    # carries no discretisation error. In 10 s the slowest mode (|lambda| > 9.7 1/s at 80 km/h)
    # has decayed by e^-97; 1e-9 allowed.
    assert trajectory[YAW_RATE, -1] / trajectory[STEER, -1] == pytest.approx(car.yaw_rate_gain_1ps(speed), rel=1e-9)
    assert trajectory[STEER, -1] == pytest.approx(steer, abs=1e-15)


# --------------------------------------------------------------------------- against the plant


def gentle_weave(t_s: float) -> float:
    """A 0.5 Hz sine steer at 60 km/h, of an amplitude that gives 1 m/s^2 in steady state."""
    return 1.0 * vehicle().wheelbase_m / SPEED_60_KMH_MPS**2 * math.sin(2 * math.pi * 0.5 * t_s)


@pytest.fixture(scope="module")
def weave() -> dict[str, tuple[pd.DataFrame, np.ndarray, np.ndarray]]:
    """Per plant model: the plant's log, and the prediction model fed the plant's measured steer.

    The steering rate for each period is the plant's change of road-wheel angle over that period
    divided by its length. RK4 integrates ``delta' = u`` exactly, so the prediction's steer hits
    the plant's at every sample.
    """
    car = vehicle()
    step = discrete(car, PERIOD_S, SPEED_60_KMH_MPS)
    found = {}
    for model in ("st", "mb"):
        log = run(Plant(car, PlantSettings(model=model), speed_mps=SPEED_60_KMH_MPS), lambda m: gentle_weave(m["t_s"]), 4.0, PERIOD_S)
        steer_rates = np.diff(log["steer_rad"].to_numpy()) / PERIOD_S
        trajectory = simulate(step, state(), steer_rates)
        indices = np.array(outputs(car).map(trajectory.shape[1])(trajectory, casadi.DM(np.append(steer_rates, 0.0)).T, SPEED_60_KMH_MPS)[0])
        found[model] = (log, trajectory, indices)
    return found


def relative_peak_difference(reference: np.ndarray, other: np.ndarray) -> float:
    """Largest absolute difference between two traces, as a fraction of the reference's peak."""
    return float(np.abs(reference - other).max() / np.abs(reference).max())


def test_prediction_is_fed_the_plants_own_steering(weave):
    log, trajectory, _ = weave["st"]
    assert trajectory[STEER] == pytest.approx(log["steer_rad"].to_numpy(), abs=1e-15)
    assert np.abs(log["y_m"]).max() > 1.0  # the weave moves the car sideways by more than a metre


def test_prediction_matches_the_single_track_plant_in_a_gentle_weave(weave):
    log, trajectory, indices = weave["st"]
    # For bmw_320i, CommonRoad's single-track model (linear tyres, one tyre coefficient and static
    # axle loads) is neutral steer. The preset's axle stiffnesses are the plant's own, so the two
    # models differ only in what the linear model leaves out: the sideslip is handled with
    # small-angle slip and without sin/cos, the load transfer goes with a_x (held near zero), and
    # the steering moves linearly within each period instead of along the actuator's lag. Measured
    # (fraction of the plant's peak): yaw rate 5.1e-4, a_y 2.0e-4, y 0.1 mm over a 1.27 m weave.
    # Allowed: 0.5 % of the peak and 1 mm.
    assert relative_peak_difference(log["yaw_rate_radps"].to_numpy(), trajectory[YAW_RATE]) < 0.005
    assert relative_peak_difference(log["ay_mps2"].to_numpy(), indices[AY]) < 0.005
    assert np.abs(log["y_m"].to_numpy() - trajectory[STATES.index("y_m")]).max() < 1e-3


def test_prediction_matches_the_multi_body_plant_in_a_gentle_weave(weave):
    log, trajectory, indices = weave["mb"]
    # The multi-body plant differs physically: Pacejka tyres with load sensitivity, roll and
    # compliance (its steady yaw gain is 1.1 % above st's at 60 km/h), and a small limit cycle when
    # driving straight. Measured (fraction of the plant's peak): yaw rate 1.8 %, a_y 4.3 %,
    # y 1.9 cm. Allowed: 10 % of the peak and 10 cm, the same bounds the plant's tests set
    # between its two models.
    assert relative_peak_difference(log["yaw_rate_radps"].to_numpy(), trajectory[YAW_RATE]) < 0.10
    assert relative_peak_difference(log["ay_mps2"].to_numpy(), indices[AY]) < 0.10
    assert np.abs(log["y_m"].to_numpy() - trajectory[STATES.index("y_m")]).max() < 0.10


# --------------------------------------------------------------------------- substeps and stability


@pytest.mark.parametrize("preset", list(PRESETS))
def test_substeps_grow_as_speed_falls_and_are_the_fewest_within_the_bound(preset):
    car = vehicle(preset)
    counts = [substeps(car, DT_S, kmh * KMH) for kmh in SPEEDS_KMH]
    assert counts == sorted(counts, reverse=True)
    assert counts[0] > counts[-1]
    limit = PredictionSettings().stability_fraction * RK4_STABILITY_BOUND
    for kmh, n in zip(SPEEDS_KMH, counts):
        stiffest = stiffest_mode_1ps(car, kmh * KMH)
        assert DT_S / n * stiffest <= limit
        assert n == 1 or DT_S / (n - 1) * stiffest > limit


@pytest.mark.parametrize("preset", list(PRESETS))
@pytest.mark.parametrize("speed_kmh", SPEEDS_KMH)
def test_every_mode_decays_per_substep_both_at_its_speed_and_with_the_parametric_substeps(preset, speed_kmh):
    car, speed = vehicle(preset), speed_kmh * KMH
    modes = eigenvalues(car, speed)
    # The stiffest mode as computed for the substeps is the Jacobian's, and it is the lateral pair.
    assert np.abs(modes).max() == pytest.approx(stiffest_mode_1ps(car, speed), rel=1e-12)
    assert np.count_nonzero(np.abs(modes) > 1e-9) == 2
    lateral = modes[np.abs(modes) > 1e-9]
    assert rk4_amplification(DT_S / substeps(car, DT_S, speed) * lateral).max() < 1.0
    # The parametric model keeps the substeps of its lowest speed (10 km/h), and they suffice above.
    assert rk4_amplification(DT_S / substeps(car, DT_S, 10 * KMH) * lateral).max() < 1.0


@pytest.mark.parametrize("preset", list(PRESETS))
def test_step_steer_at_10_kmh_converges_with_substeps_and_diverges_with_one_rk4_step(preset):
    car, speed = vehicle(preset), 10 * KMH
    steer = 0.05
    steady = car.yaw_rate_gain_1ps(speed) * steer
    assert substeps(car, DT_S, speed) > 1
    settled = simulate(discrete(car, DT_S, speed), state(steer_rad=steer), np.zeros(30))
    assert np.abs(settled[YAW_RATE]).max() < 1.5 * abs(steady)
    assert settled[YAW_RATE, -1] == pytest.approx(steady, rel=1e-9)
    # One step of 0.1 s puts h |lambda| at 7.8 (bmw_320i) or 10.3 (c_class_hatchback), far outside
    # RK4's bound of 2.78. The fast lateral mode then grows 97-fold or 333-fold per step: measured
    # |r| of 4e59 and 4e75 times the steady state after 3 s. With the substeps there is no overshoot
    # (measured peak = steady state) and the state settles to the steady gain.
    single = simulate(rk4(car, DT_S, 1), state(steer_rad=steer), np.zeros(30), speed)
    assert np.abs(single[YAW_RATE, -1]) > 1e6 * abs(steady)


def test_parametric_model_at_its_lowest_speed_is_rk4_with_that_speed_s_substeps():
    car, speed = vehicle(), 10 * KMH
    x, u = state(vy_mps=0.1, yaw_rate_radps=0.2, steer_rad=0.03, psi_rad=0.4), casadi.DM(0.1)
    fixed = rk4(car, DT_S, substeps(car, DT_S, speed))(x, u, speed)
    parametric = discrete_parametric(car, DT_S, speed)(x, u, speed)
    assert np.array(parametric) == pytest.approx(np.array(fixed), rel=1e-12, abs=1e-15)


@pytest.mark.parametrize("speed_kmh", [10, 30, 60, 80])
@pytest.mark.parametrize("dt_s", [0.1, 0.25, 0.55])
def test_the_exact_linear_step_agrees_with_fine_rk4_and_needs_no_substeps(speed_kmh, dt_s):
    # the planner's coarse steps (0.25 s at 60 km/h, 0.4-0.55 s below): RK4 needed up to 31
    # substeps there; the matrix exponential is exact for the lateral states and Simpson's rule
    # with nodes 0.05 s apart integrates the position. Measured against RK4 with 400 substeps:
    # 3.4e-4 m at 10 km/h (the fast lateral transient of these inconsistent states), 2e-5 m at
    # 30 km/h, 6e-6 m above; the lateral states agree to 1e-9.
    car, speed = vehicle(), speed_kmh * KMH
    exact, reference = discrete(car, dt_s, speed), rk4(car, dt_s, 400)
    rng = np.random.default_rng(speed_kmh)
    for _ in range(10):
        x = np.array([0.0, 0.0, rng.normal(0, 0.1), rng.normal(0, 0.3), rng.normal(0, 0.2), rng.normal(0, 0.03)])
        u = rng.normal(0, 0.1)
        ours, theirs = np.array(exact(x, u)).ravel(), np.array(reference(x, u, speed)).ravel()
        assert np.abs(ours[:2] - theirs[:2]).max() < 1e-3
        assert np.abs(ours[2:] - theirs[2:]).max() < 1e-9


# --------------------------------------------------------------------------- outputs


def random_points(count: int, seed: int = 0) -> tuple[casadi.DM, casadi.DM]:
    """States and inputs spread over what a manoeuvre visits (columns)."""
    rng = np.random.default_rng(seed)
    scale = np.array([50.0, 5.0, 1.0, 0.5, 0.3, 0.1])
    return casadi.DM(rng.uniform(-1, 1, (len(STATES), count)) * scale[:, None]), casadi.DM(rng.uniform(-0.4, 0.4, (1, count)))


@pytest.mark.parametrize("preset", list(PRESETS))
def test_indices_are_the_body_accelerations_and_yaw_acceleration_of_the_dynamics(preset):
    car, speed = vehicle(preset), 30 * KMH
    xs, us = random_points(50)
    xdot = np.array(continuous(car).map(50)(xs, us, speed))
    indices, sideslip = (np.array(value) for value in outputs(car).map(50)(xs, us, speed))
    states = np.array(xs)
    assert indices[INDEX_COLUMNS.index("vx_mps")] == pytest.approx(np.full(50, speed), rel=1e-15)
    assert indices[AY] == pytest.approx(xdot[STATES.index("vy_mps")] + speed * states[YAW_RATE], rel=1e-12, abs=1e-12)
    assert indices[YAW_RATE_INDEX] == pytest.approx(states[YAW_RATE], rel=1e-15)
    assert indices[YAW_ACC] == pytest.approx(xdot[YAW_RATE], rel=1e-12, abs=1e-12)
    assert sideslip.ravel() == pytest.approx(np.arctan(states[STATES.index("vy_mps")] / speed), rel=1e-12)


def test_lateral_jerk_and_yaw_acceleration_match_finite_differences_along_a_trajectory():
    car, speed, dt = vehicle(), 30 * KMH, 1e-3
    t = np.arange(2000) * dt
    steer_rates = 0.3 * np.cos(2 * math.pi * 1.0 * t)  # a 1 Hz weave of +-0.048 rad
    trajectory = simulate(discrete(car, dt, speed), state(), steer_rates)
    f = outputs(car).map(len(t))
    # Each period holds one steering rate, and a_y is smooth within it. Its difference over the
    # period is therefore the mean of the analytic jerk over it, which the trapezoid of the jerk at
    # the period's two ends gives to O(dt^2).
    start = np.array(f(trajectory[:, :-1], steer_rates[None, :], speed)[0])
    end = np.array(f(trajectory[:, 1:], steer_rates[None, :], speed)[0])
    differenced = (end - start) / dt
    trapezoid = (start + end) / 2
    peak_jerk = np.abs(trapezoid[JERK]).max()
    # The trapezoid's error, about (dt |lambda|)^2 / 12 of the peak for the fastest lateral mode
    # (26 1/s), sets the agreement. Measured: jerk 6.8e-5 of its peak (35 m/s^3, at the start, where
    # the steering rate jumps to 0.3 rad/s), yaw acceleration 5.7e-5 of its peak. Allowed: 1e-3.
    assert peak_jerk > 30.0
    assert relative_peak_difference(trapezoid[JERK], differenced[AY]) < 1e-3
    assert relative_peak_difference(trapezoid[YAW_ACC], differenced[YAW_RATE_INDEX]) < 1e-3
    # The steering rate enters the jerk (through delta' = u), so leaving it out is visibly wrong.
    without_input = (np.array(f(trajectory[:, :-1], 0.0, speed)[0]) + np.array(f(trajectory[:, 1:], 0.0, speed)[0])) / 2
    assert relative_peak_difference(without_input[JERK], differenced[AY]) > 0.5


def test_lateral_acceleration_does_not_depend_on_the_input():
    """Why the jerk has no du/dt term: a_y is a function of the state alone."""
    x, u = casadi.SX.sym("x", len(STATES)), casadi.SX.sym("u")
    indices, _ = outputs(vehicle())(x, u, SPEED_60_KMH_MPS)
    assert not casadi.depends_on(indices[AY], u)
    assert casadi.depends_on(indices[JERK], u)


# --------------------------------------------------------------------------- numeric and symbolic use


def test_functions_evaluate_on_numbers_and_on_symbols_with_finite_gradients():
    car, speed = vehicle(), 30 * KMH
    x0, u0 = state(vy_mps=0.2, yaw_rate_radps=0.1, steer_rad=0.02, psi_rad=0.3), casadi.DM(0.05)
    functions = {
        "continuous": (continuous(car), (x0, u0, speed)),
        "outputs": (outputs(car), (x0, u0, speed)),
        "discrete": (discrete(car, DT_S, speed), (x0, u0)),
        "discrete_parametric": (discrete_parametric(car, DT_S, 10 * KMH), (x0, u0, speed)),
    }
    for name, (function, numeric) in functions.items():
        values = function(*numeric)
        values = values if isinstance(values, tuple) else (values,)
        assert all(isinstance(value, casadi.DM) and np.isfinite(np.array(value)).all() for value in values), name
        symbols = [casadi.SX.sym(f"a{i}", *casadi.DM(a).shape) for i, a in enumerate(numeric)]
        results = function(*symbols)
        results = results if isinstance(results, tuple) else (results,)
        assert all(isinstance(result, casadi.SX) for result in results), name
        total = sum(casadi.sum1(result) for result in results)
        gradient = casadi.gradient(total, casadi.vertcat(*symbols))
        evaluated = casadi.Function("g", symbols, [gradient])(*numeric)
        assert np.isfinite(np.array(evaluated)).all() and np.abs(np.array(evaluated)).max() > 0, name


def test_the_model_refuses_a_speed_that_is_not_positive_and_rk4_without_substeps():
    with pytest.raises(ValueError, match="positive speed"):
        discrete(vehicle(), DT_S, 0.0)
    with pytest.raises(ValueError, match="at least one substep"):
        rk4(vehicle(), DT_S, 0)


def circle_frenet(x_m: float, y_m: float, psi_rad: float, radius_m: float) -> tuple[float, float, float]:
    """``(s, d, e)`` on a left circle of ``radius_m`` through the origin heading +x (centre (0, R))."""
    angle = math.atan2(x_m, radius_m - y_m)
    return radius_m * angle, radius_m - math.hypot(x_m, radius_m - y_m), math.remainder(psi_rad - angle, 2 * math.pi)


@pytest.mark.parametrize("speed_kmh, radius_m, dt_s", [(30, 30.0, 0.1), (30, 30.0, 0.4), (60, 50.0, 0.25), (80, 200.0, 0.25)])
def test_road_step_on_a_bend_agrees_with_the_cartesian_model_measured_against_the_circle(speed_kmh, radius_m, dt_s):
    """One step in road coordinates from a pose off the road's line, against the Cartesian model
    (RK4, 400 substeps) whose end pose is measured against the exact circle."""
    car, speed = vehicle(), speed_kmh * KMH
    for d0, e0, vy0, r0, steer0, u in [(0.0, 0.0, 0.0, speed / radius_m, 0.05, 0.0), (1.5, 0.05, -0.1, 0.3, 0.08, 0.2), (-1.0, -0.08, 0.2, 0.1, -0.02, -0.3)]:
        # at s = 0 the circle's frame is the plant's: x = s, y = d, psi = e
        cartesian = np.array(rk4(car, dt_s, 400)(casadi.DM([0.0, d0, e0, vy0, r0, steer0]), u, speed)).ravel()
        s1, d1, e1 = circle_frenet(cartesian[0], cartesian[1], cartesian[2], radius_m)
        road = np.array(road_discrete(car, dt_s, speed)(casadi.DM([0.0, d0, e0, vy0, r0, steer0]), u, 1 / radius_m)).ravel()
        travelled = speed * dt_s
        assert road[0] == pytest.approx(s1, abs=5e-3 * travelled)
        assert road[1] == pytest.approx(d1, abs=1e-3 * travelled)
        assert road[2] == pytest.approx(e1, abs=1e-3)
        np.testing.assert_allclose(road[3:], cartesian[3:], atol=1e-9)


def test_road_step_on_a_straight_road_is_the_cartesian_step():
    car = vehicle()
    x = casadi.DM([3.0, 0.4, 0.05, 0.1, 0.2, 0.03])
    np.testing.assert_array_equal(np.array(road_discrete(car, 0.25, 15.0)(x, 0.1, 0.0)), np.array(discrete(car, 0.25, 15.0)(x, 0.1)))
