"""The five indices on analytic signals: a sine steer with known peaks and derivatives, plus noise."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from schemas.signals import INDEX_COLUMNS
from vehicle.indices import (
    Aggregates,
    DerivativeFilter,
    derivative,
    run_indices,
    with_sample_indices,
)

RATE_HZ = 100.0
# A sine steer at 0.5 Hz: lateral acceleration 3 m/s^2 peak, so lateral jerk 3 * 2 pi 0.5 = 9.42 m/s^3;
# yaw rate 0.3 rad/s peak, so yaw acceleration 0.94 rad/s^2. The noise is a logger's: 0.002 g on
# the acceleration, 0.05 deg/s on the yaw rate.
FREQUENCY_HZ, AY_PEAK, YAW_PEAK = 0.5, 3.0, 0.3
AY_NOISE, YAW_NOISE = 0.002 * 9.80665, 0.05 * math.pi / 180
OMEGA = 2 * math.pi * FREQUENCY_HZ


def sine_steer(duration_s=8.0, seed=0, jitter=0.0):
    rng = np.random.default_rng(seed)
    t = np.arange(0, duration_s, 1 / RATE_HZ)
    if jitter:
        t = t + rng.uniform(-jitter, jitter, len(t)) / RATE_HZ
        t[0] = 0.0
    return t, AY_PEAK * np.sin(OMEGA * t) + rng.normal(0, AY_NOISE, len(t)), YAW_PEAK * np.sin(OMEGA * t) + rng.normal(0, YAW_NOISE, len(t))


def interior(values, t):
    """Leave out the filter's first and last half second, where it has only one side to work with."""
    return values[(t > 0.5) & (t < t[-1] - 0.5)]


@pytest.mark.parametrize("method", ["savgol", "butterworth"])
def test_the_smoothing_differentiator_recovers_a_known_derivative_from_noise(method):
    t, ay, _ = sine_steer()
    true_jerk = AY_PEAK * OMEGA * np.cos(OMEGA * t)
    estimate = derivative(t, ay, DerivativeFilter(method=method))
    error = interior(estimate - true_jerk, t)
    # within 3 % of the jerk's amplitude (RMS) and 8 % at worst
    assert np.sqrt(np.mean(error**2)) < 0.03 * AY_PEAK * OMEGA
    assert np.abs(error).max() < 0.08 * AY_PEAK * OMEGA
    # differencing the noisy signal directly is what the filter is for: noise / dt swamps the jerk
    raw_error = interior(np.gradient(ay, t) - true_jerk, t)
    assert np.sqrt(np.mean(raw_error**2)) > 5 * np.sqrt(np.mean(error**2))


@pytest.mark.parametrize("method", ["savgol", "butterworth"])
def test_the_differentiator_is_zero_phase(method):
    t, ay, _ = sine_steer(seed=1)
    estimate = interior(derivative(t, ay, DerivativeFilter(method=method)), t)
    truth = interior(AY_PEAK * OMEGA * np.cos(OMEGA * t), t)
    # the estimate lines up best with the true jerk unshifted: no lag either way
    lags = range(-10, 11)
    error = [np.mean((np.roll(estimate, lag) - truth)[12:-12] ** 2) for lag in lags]
    assert lags[int(np.argmin(error))] == 0


def test_a_jittered_time_base_is_differentiated_over_its_real_intervals():
    t, ay, _ = sine_steer(seed=2, jitter=0.3)
    error = interior(derivative(t, ay, DerivativeFilter()) - AY_PEAK * OMEGA * np.cos(OMEGA * t), t)
    assert np.sqrt(np.mean(error**2)) < 0.05 * AY_PEAK * OMEGA


def samples_frame(runs: dict[str, tuple]) -> pd.DataFrame:
    pieces = []
    for run_id, (t, ay, yaw, speed) in runs.items():
        pieces.append(pd.DataFrame({"session_id": "s", "run_id": run_id, "t_s": t, "vx_mps": speed, "ay_mps2": ay, "yaw_rate_radps": yaw, "interpolated": False}))
    frame = pd.concat(pieces, ignore_index=True)
    return frame.astype({"session_id": "category", "run_id": "category"})


def test_sine_steer_run_level_indices_have_the_known_peaks():
    t, ay, yaw = sine_steer(seed=3)
    samples = with_sample_indices(samples_frame({"r1": (t, ay, yaw, 16.7 + 0.01 * np.sin(t))}), DerivativeFilter())
    row = run_indices(samples, Aggregates()).iloc[0]
    assert list(run_indices(samples, Aggregates()).columns) == ["session_id", "run_id", *INDEX_COLUMNS]
    assert row["vx_mps"] == pytest.approx(16.7, abs=0.01)
    assert row["ay_mps2"] == pytest.approx(AY_PEAK, abs=4 * AY_NOISE)
    assert row["yaw_rate_radps"] == pytest.approx(YAW_PEAK, abs=4 * YAW_NOISE)
    # peaks of the smoothed derivatives: within 5 % (noise) of the analytic amplitudes
    assert row["lateral_jerk_mps3"] == pytest.approx(AY_PEAK * OMEGA, rel=0.05)
    assert row["yaw_acc_radps2"] == pytest.approx(YAW_PEAK * OMEGA, rel=0.05)


def test_other_aggregates():
    t, ay, yaw = sine_steer(seed=4)
    samples = with_sample_indices(samples_frame({"r1": (t, ay, yaw, 10.0)}), DerivativeFilter())
    row = run_indices(samples, Aggregates(ay_mps2="rms", yaw_rate_radps="p95_abs", vx_mps="median")).iloc[0]
    assert row["ay_mps2"] == pytest.approx(AY_PEAK / math.sqrt(2), rel=0.01)  # RMS of a sine over whole periods
    assert row["yaw_rate_radps"] == pytest.approx(YAW_PEAK * math.sin(math.radians(90 * 0.95)), rel=0.02)
    assert row["vx_mps"] == 10.0
    with pytest.raises(ValueError, match="must be one of"):
        Aggregates(ay_mps2="maximum")


def test_runs_are_differentiated_separately():
    t = np.arange(0, 2, 1 / RATE_HZ)
    samples = with_sample_indices(samples_frame({"a": (t, 1.0 * t, 0 * t, 5.0), "b": (t, 100.0 - 3.0 * t, 0 * t, 5.0)}), DerivativeFilter())
    jerk = samples.groupby("run_id", observed=True)["lateral_jerk_mps3"]
    # each run's ramp gives its own slope everywhere, also at the boundary between the runs
    assert jerk.min()["a"] == pytest.approx(1.0) and jerk.max()["a"] == pytest.approx(1.0)
    assert jerk.min()["b"] == pytest.approx(-3.0) and jerk.max()["b"] == pytest.approx(-3.0)
    assert list(samples.columns)[-1] == "interpolated"


def test_filter_settings_are_validated():
    with pytest.raises(ValueError, match="savgol or butterworth"):
        DerivativeFilter(method="spline")
    with pytest.raises(ValueError, match="must be > 0"):
        DerivativeFilter(window_s=0.0)


def test_the_cached_savitzky_golay_operators_give_scipys_values():
    from scipy import signal

    from vehicle.indices import smooth

    values = np.random.default_rng(5).normal(size=777).cumsum()
    for window_s, polyorder in ((0.2, 3), (0.11, 2), (0.5, 4)):
        settings = DerivativeFilter(window_s=window_s, polyorder=polyorder)
        window = int(round(window_s * RATE_HZ))
        window += 1 - window % 2
        expected = signal.savgol_filter(values, window, polyorder, mode="interp")
        assert np.allclose(smooth(values, 1 / RATE_HZ, settings), expected, rtol=0, atol=1e-9)
