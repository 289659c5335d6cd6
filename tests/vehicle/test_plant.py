"""The plant: CommonRoad's models behind an actuator and a speed holder, checked against physics.

The reference numbers are independent of the plant's code: the linear bicycle's steady-state yaw
gain, CommonRoad's own rule for axle stiffness (``C = -p_ky1 * F_z,axle``), the exact response of a
first-order lag, and ``a_y = dv_y/dt + r v_x`` from the logged velocities. The single-track plant
("st") is cheap and carries most checks; the multi-body plant ("mb") runs only a few seconds at a
time.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from vehiclemodels.init_mb import init_mb
from vehiclemodels.vehicle_dynamics_mb import vehicle_dynamics_mb

from vehicle.params import COMMONROAD_GRAVITY_MPS2, VehicleParams, vehicle
from vehicle.plant import (
    LOGGED_SIGNALS,
    RK4_STABILITY_BOUND,
    TRUTH_SIGNALS,
    Plant,
    PlantSettings,
    run,
)

PERIOD_S = 0.01
SPEED_60_KMH_MPS = 60 / 3.6
SPEED_10_KMH_MPS = 10 / 3.6


def plant(model: str, speed_mps: float, vehicle_params: VehicleParams | None = None) -> Plant:
    """A plant with default settings on ``vehicle_params`` (default preset), driving straight."""
    return Plant(vehicle_params or vehicle(), PlantSettings(model=model), speed_mps=speed_mps)


def steer_for_lateral_acceleration(ay_mps2: float, speed_mps: float) -> float:
    """The road-wheel angle that gives ``ay_mps2`` in steady state on a neutral-steer car."""
    return ay_mps2 * vehicle().wheelbase_m / speed_mps**2


def constant(steer_rad: float):
    """A policy holding one steer command: a step steer when the plant starts straight."""
    return lambda measurement: steer_rad


def sine_steer(amplitude_rad: float, frequency_hz: float):
    """A policy weaving with a sine steer from the first sample on."""
    return lambda measurement: amplitude_rad * math.sin(2 * math.pi * frequency_hz * measurement["t_s"])


# A gentle weave at 60 km/h: two periods of a 0.5 Hz sine whose amplitude would give 1 m/s^2 in
# steady state (the peaks reach about 0.9 m/s^2). Shared by the mb-versus-st and speed-holder tests.
GENTLE_WEAVE = sine_steer(steer_for_lateral_acceleration(1.0, SPEED_60_KMH_MPS), 0.5)
GENTLE_WEAVE_S = 4.0


@pytest.fixture(scope="module")
def gentle_weave() -> dict[str, pd.DataFrame]:
    """The gentle weave on both models, run once for the module."""
    return {model: run(plant(model, SPEED_60_KMH_MPS), GENTLE_WEAVE, GENTLE_WEAVE_S, PERIOD_S) for model in ("st", "mb")}


def relative_peak_difference(reference: pd.Series, other: pd.Series) -> float:
    """Largest absolute difference between two traces, as a fraction of the reference's peak."""
    return float(np.abs(reference - other).max() / np.abs(reference).max())


# --------------------------------------------------------------------------- vehicle parameters


def test_bmw_320i_is_neutral_steer_with_axle_stiffness_from_static_loads():
    car = vehicle("bmw_320i")
    p = car.commonroad()
    total = -p.tire.p_ky1 * p.m * COMMONROAD_GRAVITY_MPS2
    wheelbase = p.a + p.b
    assert car.cornering_stiffness_front_npr == pytest.approx(total * p.b / wheelbase, rel=1e-12)
    assert car.cornering_stiffness_rear_npr == pytest.approx(total * p.a / wheelbase, rel=1e-12)
    # One tyre coefficient for both axles, loads split by lever arms: lr/Cf = lf/Cr, so K = 0 exactly
    # up to rounding (a gradient of 1e-4 rad per m/s^2 would be a mildly understeering car).
    assert abs(car.understeer_gradient_rad_per_mps2) < 1e-12
    assert car.yaw_rate_gain_1ps(20.0) == pytest.approx(20.0 / car.wheelbase_m, rel=1e-12)


def test_c_class_hatchback_carries_the_papers_numbers_and_their_total_stiffness():
    car = vehicle("c_class_hatchback")
    assert (car.mass_kg, car.yaw_inertia_kgm2) == (1412.0, 1536.7)
    assert (car.cog_to_front_axle_m, car.cog_to_rear_axle_m) == (1.06, 1.85)
    assert (car.cornering_stiffness_front_npr, car.cornering_stiffness_rear_npr) == (128916.0, 85944.0)
    p = car.commonroad()
    assert (p.m, p.I_z, p.a, p.b) == (1412.0, 1536.7, 1.06, 1.85)
    assert -p.tire.p_ky1 * p.m * COMMONROAD_GRAVITY_MPS2 == pytest.approx(128916.0 + 85944.0, rel=1e-12)


def test_c_class_hatchback_plant_is_neutral_steer_unlike_the_presets_linear_model():
    """The plant splits the paper's total stiffness by static load, so it loses the understeer."""
    car = vehicle("c_class_hatchback")
    speed = 80 / 3.6
    frame = run(plant("st", speed, car), constant(0.003), 4.0, PERIOD_S)
    last = frame.iloc[-1]
    gain = last["yaw_rate_radps"] / last["steer_rad"]
    path_speed = math.hypot(last["vx_mps"], last["vy_mps"])
    assert car.understeer_gradient_rad_per_mps2 > 5e-4
    assert gain == pytest.approx(path_speed / car.wheelbase_m, rel=1e-4)
    assert gain > 1.1 * car.yaw_rate_gain_1ps(path_speed)


def test_unknown_vehicle_preset_is_a_value_error():
    with pytest.raises(ValueError, match="unknown vehicle preset 'tesla'"):
        vehicle("tesla")


# --------------------------------------------------------------------------- steady state


@pytest.mark.parametrize("speed_kmh", [10, 30, 60, 80])
def test_st_steady_yaw_rate_gain_is_the_linear_bicycles(speed_kmh):
    speed = speed_kmh / 3.6
    # |ay| = 0.5 m/s^2, or less at 10 km/h where that would take 0.17 rad of steer.
    steer = min(0.05, steer_for_lateral_acceleration(0.5, speed))
    frame = run(plant("st", speed), constant(steer), 4.0, PERIOD_S)
    last = frame.iloc[-1]
    assert abs(last["ay_mps2"]) < 1.0
    gain = last["yaw_rate_radps"] / last["steer_rad"]
    # The formula is evaluated at the path speed, the speed CommonRoad's single-track model works
    # with; the speed holder holds vx = v cos(beta), which alone would differ by beta^2 / 2 (4e-4 at
    # 10 km/h). Tolerance 1e-4 relative: in steady state RK4 has no error (all four stages vanish at
    # an equilibrium), the slowest lateral mode (|lambda| > 25 1/s) has decayed for 4 s, and the
    # load-transfer terms of CommonRoad's model scale with the acceleration input, which the speed
    # holder has brought to zero. Measured: below 1e-7 at every speed.
    path_speed = math.hypot(last["vx_mps"], last["vy_mps"])
    assert gain == pytest.approx(vehicle().yaw_rate_gain_1ps(path_speed), rel=1e-4)


@pytest.mark.parametrize("model", ["st", "mb"])
def test_lateral_acceleration_is_the_body_acceleration_not_v_times_r(model):
    frame = run(plant(model, SPEED_60_KMH_MPS), constant(steer_for_lateral_acceleration(1.0, SPEED_60_KMH_MPS)), 3.0, PERIOD_S)
    ay = frame["ay_mps2"].to_numpy()
    v_r = (frame["vx_mps"] * frame["yaw_rate_radps"]).to_numpy()
    body = np.gradient(frame["vy_mps"].to_numpy(), PERIOD_S) + v_r
    transient = frame["t_s"].to_numpy() < 0.5
    steady = frame["t_s"].to_numpy() > 2.5
    # Central differences of vy at 100 Hz are good to about 0.02 m/s^2 when the steer starts;
    # v*r lags ay by up to 0.35 (st) and 0.24 m/s^2 (mb) while the sideslip builds up.
    assert np.abs(ay - body)[1:-1].max() < 0.05
    assert np.abs(ay - v_r)[transient].max() > 0.15
    assert np.abs(ay - v_r)[steady].max() < 1e-3 * np.abs(ay[steady]).min()


# --------------------------------------------------------------------------- multi-body against single-track


def test_mb_yaw_rate_and_path_agree_with_st_in_a_gentle_weave(gentle_weave):
    st, mb = gentle_weave["st"], gentle_weave["mb"]
    # Measured: yaw rate 3.1 % of its peak, path 4.3 cm over 67 m. The models differ physically
    # (Pacejka tyres with load sensitivity, roll and compliance; mb's steady yaw gain is 1.1 % above
    # st's at 60 km/h) and mb's straight-line limit cycle (see below) adds +-0.0015 rad/s, 2.6 % of
    # the peak. Tolerances with about 3x margin: 10 % of the peak, 15 cm.
    assert relative_peak_difference(st["yaw_rate_radps"], mb["yaw_rate_radps"]) < 0.10
    assert np.abs(st["y_m"] - mb["y_m"]).max() < 0.15
    assert np.abs(st["y_m"]).max() > 1.0


def test_mb_lateral_acceleration_agrees_with_st_in_a_gentle_weave(gentle_weave):
    st, mb = gentle_weave["st"], gentle_weave["mb"]
    # With the camber-sign offsets of CommonRoad's tyre model zeroed (p_hy1 = p_vy1 = 0) the two
    # models differ by 4.4 % of the peak; 10 % leaves room for the physical differences. With CommonRoad's shipped
    # values, mb's limit cycle adds +-0.3 m/s^2 at every zero crossing: 33 % of the peak.
    assert relative_peak_difference(st["ay_mps2"], mb["ay_mps2"]) < 0.10


def test_mb_drives_straight_without_lateral_oscillation():
    frame = run(plant("mb", SPEED_60_KMH_MPS), constant(0.0), 4.0, PERIOD_S)
    # A symmetric car on a flat road with the wheels straight has no lateral acceleration; 0.05 m/s^2
    # is far below what occupants notice. Measured with CommonRoad's shipped values: +-0.32 m/s^2 at 1.6 Hz, from about 1.6 s
    # on; with p_hy1 = p_vy1 = 0: 7e-4 m/s^2.
    assert np.abs(frame["ay_mps2"]).max() < 0.05


# --------------------------------------------------------------------------- actuator and speed holder


def test_steering_is_rate_limited_then_follows_a_first_order_lag():
    car = vehicle()
    lag_s = PlantSettings().steer_lag_s
    limit = car.max_steer_rate_radps
    step = 0.1  # large enough that the lag alone would ask for 2 rad/s
    frame = run(plant("st", SPEED_60_KMH_MPS), constant(step), 1.0, PERIOD_S)
    t, steer = frame["t_s"].to_numpy(), frame["steer_rad"].to_numpy()
    rate = np.diff(steer) / PERIOD_S
    assert rate.max() <= limit * (1 + 1e-9)
    assert rate.max() >= limit * (1 - 1e-9)
    # The lag asks for more than the limit until the error falls to limit * lag; from then on the
    # error decays as exp(-t / lag). The plant holds the steering rate over each RK4 step, which
    # integrates the lag by explicit Euler: at h / lag = 0.04 that is off the exact exponential by
    # h / (2 lag) / e = 0.74 % of the remaining error's start at most (measured 0.75 %); 2 % allowed.
    ramp_end_s = (step - limit * lag_s) / limit
    ramp = t <= ramp_end_s
    assert steer[ramp] == pytest.approx(limit * t[ramp], abs=1e-12)
    tail = ~ramp
    expected_error = limit * lag_s * np.exp(-(t[tail] - ramp_end_s) / lag_s)
    assert np.abs((step - steer[tail]) - expected_error).max() < 0.02 * limit * lag_s


def test_steering_rate_limit_holds_both_ways_under_a_fast_weave():
    limit = vehicle().max_steer_rate_radps
    frame = run(plant("st", SPEED_60_KMH_MPS), sine_steer(0.1, 2.0), 2.0, PERIOD_S)
    rate = np.diff(frame["steer_rad"].to_numpy()) / PERIOD_S
    # The command moves at up to 1.26 rad/s, three times the limit, in both directions.
    assert np.abs(rate).max() <= limit * (1 + 1e-9)
    assert rate.min() <= -limit * (1 - 1e-9) and rate.max() >= limit * (1 - 1e-9)


@pytest.mark.parametrize("model", ["st", "mb"])
def test_speed_holder_keeps_vx_on_target_in_a_gentle_weave(gentle_weave, model):
    vx = gentle_weave[model]["vx_mps"]
    # Spec 0.5 %; measured 5e-7 (st) and 8e-5 (mb).
    assert np.abs(vx / SPEED_60_KMH_MPS - 1).max() < 0.005


# --------------------------------------------------------------------------- step size


def test_mb_step_shrinks_with_speed_and_follows_the_lowest_speed_of_the_run():
    car = vehicle()
    fast, slow, slower = (plant("mb", v).step_s for v in (SPEED_60_KMH_MPS, SPEED_10_KMH_MPS, SPEED_10_KMH_MPS / 2))
    assert fast == PlantSettings().max_step_s
    assert slow < fast
    # Below the cap the wheel-spin mode's |lambda| goes as 1 / v, so the step goes as v.
    assert slower / slow == pytest.approx(0.5, rel=1e-12)
    starts_fast = Plant(car, PlantSettings(model="mb"), speed_mps=SPEED_60_KMH_MPS, min_speed_mps=SPEED_10_KMH_MPS)
    assert starts_fast.step_s == slow


@pytest.mark.parametrize("model", ["mb", "st"])
def test_a_commanded_deceleration_brakes_at_that_rate_and_the_step_shrinks_as_the_car_slows(model):
    p = plant(model, SPEED_60_KMH_MPS)
    sized_for_60 = p.step_s
    speeds = []
    for _ in range(30):  # 3 s at 4 m/s^2: from 16.7 down to 4.7 m/s
        p.advance(0.0, 0.1, acceleration_mps2=-4.0)
        speeds.append(p.measure()["vx_mps"])
    assert np.diff(speeds) == pytest.approx(-0.4, rel=0.1)  # the multi-body wheels lose 5 %
    assert p.step_s < sized_for_60 or p.step_s == PlantSettings().max_step_s
    assert p.step_s == pytest.approx(plant(model, speeds[-2]).step_s, rel=1e-9)
    p.advance(0.0, 1.0, target_speed_mps=speeds[-1])  # a target speed hands back to the speed holder
    assert p.acceleration_cmd_mps2 is None and abs(p.measure()["vx_mps"] - speeds[-1]) < 0.1


def test_mb_step_at_10_kmh_keeps_every_linearised_mode_inside_rk4s_stability_region():
    """The step rule's premise: the wheel-spin estimate is the model's stiffest mode."""
    p = vehicle().commonroad()
    state = np.array(init_mb([0.0, 0.0, 0.0, SPEED_10_KMH_MPS, 0.0, 0.0, 0.0], p))
    jacobian = np.empty((state.size, state.size))
    for i in range(state.size):
        perturbation = 1e-7 * max(1.0, abs(state[i]))
        up, down = state.copy(), state.copy()
        up[i] += perturbation
        down[i] -= perturbation
        rise = np.array(vehicle_dynamics_mb(list(up), [0.0, 0.0], p)) - np.array(vehicle_dynamics_mb(list(down), [0.0, 0.0], p))
        jacobian[:, i] = rise / (2 * perturbation)
    eigenvalues = np.linalg.eigvals(jacobian)
    settings = PlantSettings(model="mb")
    z = plant("mb", SPEED_10_KMH_MPS).step_s * eigenvalues
    rk4_growth = np.abs(1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24)
    assert rk4_growth.max() <= 1 + 1e-6
    # The step sits at stability_fraction of the bound for the stiffest mode: measured 1.03 of it
    # (the estimate's wheel load is a little under the Jacobian's); 20 % either way allowed.
    assert np.abs(z).max() / (settings.stability_fraction * RK4_STABILITY_BOUND) == pytest.approx(1.0, rel=0.2)


def test_mb_at_10_kmh_runs_a_step_steer_without_diverging():
    steer = 0.05
    frame = run(plant("mb", SPEED_10_KMH_MPS), constant(steer), 2.0, PERIOD_S)
    assert np.isfinite(frame.to_numpy()).all()
    last = frame.iloc[-1]
    # At 10 km/h the car is nearly kinematic: r = v delta / L (measured 0.06 % off) and
    # ay = v^2 delta / L = 0.15 m/s^2; the transient peaks at 0.7 m/s^2 while the sideslip builds.
    assert last["yaw_rate_radps"] == pytest.approx(SPEED_10_KMH_MPS * steer / vehicle().wheelbase_m, rel=0.02)
    assert np.abs(frame["ay_mps2"]).max() < 1.5
    assert np.abs(frame["vx_mps"] / SPEED_10_KMH_MPS - 1).max() < 0.005


# --------------------------------------------------------------------------- arguments and signals


def test_unknown_plant_model_is_a_value_error():
    with pytest.raises(ValueError, match="unknown plant model 'ks'"):
        Plant(vehicle(), PlantSettings(model="ks"), speed_mps=10.0)


@pytest.mark.parametrize("speed_mps", [0.5, 0.0, -3.0])
def test_speed_at_or_below_half_a_metre_per_second_is_a_value_error(speed_mps):
    with pytest.raises(ValueError, match="speed above 0.5 m/s"):
        plant("st", speed_mps)


def test_run_returns_every_signal_on_a_uniform_time_base():
    frame = run(plant("st", SPEED_60_KMH_MPS), sine_steer(0.01, 1.0), 1.0, 0.02)
    assert list(frame.columns) == [*LOGGED_SIGNALS, *TRUTH_SIGNALS]
    assert len(frame) == 51
    assert frame["t_s"].iloc[0] == 0.0
    assert np.diff(frame["t_s"].to_numpy()) == pytest.approx(np.full(50, 0.02), rel=1e-12)
    assert np.isfinite(frame.to_numpy()).all()
    assert frame["steer_cmd_rad"].abs().max() > 0.009
