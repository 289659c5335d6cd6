"""Signal conditioning on analytic signals: what the low-pass keeps and removes, the mounting
rotation against known sensor frames, gravity on a tilted body at rest."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from vehicle.conditioning import (
    GRAVITY_MPS2,
    Conditioning,
    conditioned,
    gravity_removed,
    imu_to_vehicle,
    low_passed,
    mounting_problem,
    mounting_rotation,
    zero_phase_low_pass,
)

RATE_HZ = 100.0


def run(t, **signals) -> pd.DataFrame:
    return pd.DataFrame({"run_id": pd.Categorical(["r1"] * len(t)), "t_s": t, "vx_mps": np.full(len(t), 10.0), **signals, "interpolated": False})


def test_the_low_pass_keeps_a_manoeuvre_and_removes_vibration():
    t = np.arange(0, 10, 1 / RATE_HZ)
    manoeuvre = 3.0 * np.exp(-(((t - 5.0) / 0.6) ** 2))  # one swerve: its content lies below 1 Hz
    vibration = 1.0 * np.sin(2 * math.pi * 15.0 * t)  # a wheel's 15 Hz
    out = zero_phase_low_pass(manoeuvre + vibration, 1 / RATE_HZ, 2.0, 4)
    inner = (t > 1) & (t < 9)
    # the manoeuvre within 0.5 % at every inner sample (so its peak, and no lag), the vibration gone
    assert np.abs(out - manoeuvre)[inner].max() < 0.005 * 3.0
    assert np.argmax(out[inner]) == np.argmax(manoeuvre[inner])


@pytest.mark.parametrize("frequency_hz, rel", [(1.0, 0.01), (2.0, 0.01), (4.0, 0.05)])
def test_the_forward_backward_butterworth_has_the_documented_magnitude(frequency_hz, rel):
    # 1 / (1 + (f / cutoff)^8), the analogue prototype's; the digital filter's bilinear warping
    # takes a few per cent more in the stop band
    t = np.arange(0, 20, 1 / RATE_HZ)
    out = zero_phase_low_pass(np.sin(2 * math.pi * frequency_hz * t), 1 / RATE_HZ, 2.0, 4)
    inner = (t > 5) & (t < 15)
    assert np.abs(out[inner]).max() == pytest.approx(1 / (1 + (frequency_hz / 2.0) ** 8), rel=rel)


def test_a_cutoff_at_or_above_nyquist_leaves_the_signal_as_it_is():
    values = np.random.default_rng(0).normal(size=200)
    np.testing.assert_array_equal(zero_phase_low_pass(values, 1 / RATE_HZ, 50.0, 4), values)


def test_low_passed_works_run_by_run_on_a_jittered_time_base_and_leaves_a_missing_signal_missing():
    rng = np.random.default_rng(1)
    t = np.arange(0, 6, 1 / RATE_HZ) + rng.uniform(-0.2, 0.2, 600) / RATE_HZ
    t[0] = 0.0
    ay = np.sin(2 * math.pi * 0.5 * t) + 0.3 * rng.normal(size=600)
    two = pd.concat([run(t, ay_mps2=ay, yaw_rate_radps=ay / 10, ax_mps2=np.nan), run(t, ay_mps2=-ay, yaw_rate_radps=-ay / 10, ax_mps2=0.0).assign(run_id="r2")], ignore_index=True)
    out = low_passed(two, Conditioning())
    first, second = out.iloc[:600], out.iloc[600:]
    inner = (t > 1) & (t < 5)
    # white noise of 0.3 sd keeps about √(3 Hz / 50 Hz) ≈ 0.25 of its sd through the 3 Hz low-pass
    residual = (first["ay_mps2"].to_numpy() - np.sin(2 * math.pi * 0.5 * t))[inner]
    assert np.sqrt(np.mean(residual**2)) < 0.35 * 0.3
    np.testing.assert_allclose(second["ay_mps2"].to_numpy(), -first["ay_mps2"].to_numpy(), atol=1e-12)  # no run leaks into the other
    assert first["ax_mps2"].isna().all() and (second["ax_mps2"] == 0).all()
    np.testing.assert_array_equal(out["vx_mps"], two["vx_mps"])  # the speed stays as logged
    assert out["t_s"].equals(two["t_s"])


def test_the_low_pass_switched_off_changes_nothing():
    t = np.arange(0, 2, 1 / RATE_HZ)
    frame = run(t, ay_mps2=np.random.default_rng(2).normal(size=len(t)), yaw_rate_radps=0.0)
    assert conditioned(frame, Conditioning(low_pass=False)).equals(frame)


def test_a_sensor_with_y_right_and_z_down_is_a_mounting_roll_of_180_degrees():
    t = np.arange(0, 1, 1 / RATE_HZ)
    frame = run(t, ax_mps2=0.5 + 0 * t, ay_mps2=-2.0 + 0 * t, yaw_rate_radps=-0.2 + 0 * t, az_mps2=-GRAVITY_MPS2 + 0 * t)
    out = imu_to_vehicle(frame, mounting_rotation(roll_deg=180))
    np.testing.assert_allclose(out[["ax_mps2", "ay_mps2", "yaw_rate_radps", "az_mps2"]].iloc[0], [0.5, 2.0, 0.2, GRAVITY_MPS2], atol=1e-12)


def test_a_yawed_sensor_is_turned_back_into_vehicle_axes():
    # the sensor's x axis points 30° to the left of the car's: a car accelerating forward at
    # 1 m/s² is read as (cos 30°, -sin 30°) in the sensor's axes
    t = np.arange(0, 1, 1 / RATE_HZ)
    frame = run(t, ax_mps2=math.cos(math.radians(30)) + 0 * t, ay_mps2=-math.sin(math.radians(30)) + 0 * t, yaw_rate_radps=0.1 + 0 * t)
    out = imu_to_vehicle(frame, mounting_rotation(yaw_deg=30))
    np.testing.assert_allclose(out[["ax_mps2", "ay_mps2", "yaw_rate_radps"]].iloc[0], [1.0, 0.0, 0.1], atol=1e-12)


def test_a_pitched_sensor_without_a_vertical_channel_reads_the_car_level():
    # pitched 10° nose down on a level car at rest: the sensor's x reads -g sin 10°, its z is not logged
    pitch = math.radians(10)
    t = np.arange(0, 1, 1 / RATE_HZ)
    frame = run(t, ax_mps2=-GRAVITY_MPS2 * math.sin(pitch) + 0 * t, ay_mps2=0.0 * t, yaw_rate_radps=0.3 * math.cos(pitch) + 0 * t)
    out = imu_to_vehicle(frame, mounting_rotation(pitch_deg=10))
    np.testing.assert_allclose(out[["ax_mps2", "ay_mps2", "yaw_rate_radps"]].iloc[0], [0.0, 0.0, 0.3], atol=1e-12)


def test_a_mounting_that_mixes_in_an_axis_not_logged_is_named():
    assert mounting_problem(mounting_rotation(yaw_deg=30), {"ay_mps2", "yaw_rate_radps"}) is not None
    assert "ax_mps2" in mounting_problem(mounting_rotation(yaw_deg=30), {"ay_mps2", "yaw_rate_radps"})
    assert "z axis" in mounting_problem(mounting_rotation(roll_deg=90), {"ax_mps2", "ay_mps2", "az_mps2", "yaw_rate_radps"})
    assert mounting_problem(mounting_rotation(roll_deg=180), {"ay_mps2", "yaw_rate_radps"}) is None
    assert mounting_problem(mounting_rotation(), {"ay_mps2", "yaw_rate_radps"}) is None


def test_gravity_is_taken_out_of_a_tilted_body_at_rest():
    roll, pitch = math.radians(4), math.radians(-3)  # right side down, nose up
    t = np.arange(0, 1, 1 / RATE_HZ)
    at_rest = run(
        t,
        ax_mps2=-GRAVITY_MPS2 * math.sin(pitch) + 0 * t,
        ay_mps2=GRAVITY_MPS2 * math.sin(roll) * math.cos(pitch) + 0 * t,
        yaw_rate_radps=0.0 * t,
        roll_rad=roll + 0 * t,
        pitch_rad=pitch + 0 * t,
    )
    out = gravity_removed(at_rest)
    np.testing.assert_allclose(out[["ax_mps2", "ay_mps2"]].to_numpy(), 0.0, atol=1e-12)
    assert gravity_removed(at_rest.drop(columns=["roll_rad", "pitch_rad"])).equals(at_rest.drop(columns=["roll_rad", "pitch_rad"]))


@pytest.mark.parametrize("change", [{"cutoff_hz": 0.0}, {"order": 0}])
def test_conditioning_settings_are_checked(change):
    with pytest.raises(ValueError, match="cutoff_hz must be > 0"):
        Conditioning(**change)
