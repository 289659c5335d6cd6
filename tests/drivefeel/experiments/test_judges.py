"""The independent judges on logs whose answers are known in closed form, and in closed loop."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from drivefeel.experiments import judges
from drivefeel.experiments.closedloop import run_closed_loop
from drivefeel.experiments.settings import LoopSettings
from planner.scenario import load_bundled
from vehicle.params import vehicle
from vehicle.plant import PlantSettings

DT_S = 0.02


def _log(duration_s: float = 10.0, ax=0.0, ay=0.0, psi=0.0) -> pd.DataFrame:
    t = np.arange(0.0, duration_s + 1e-9, DT_S)
    value = lambda v: v(t) if callable(v) else np.full_like(t, v)  # noqa: E731
    return pd.DataFrame({"t_s": t, "ax_mps2": value(ax), "ay_mps2": value(ay), "psi_rad": value(psi)})


def test_the_thresholds_are_nuplans_published_ones():
    bounds = {c.name: (c.low, c.high) for c in judges.NUPLAN_COMFORT}
    assert bounds == {
        "lon_acceleration": (-4.05, 2.40),
        "lat_acceleration": (-4.89, 4.89),
        "jerk": (-8.37, 8.37),
        "lon_jerk": (-4.13, 4.13),
        "yaw_acceleration": (-1.93, 1.93),
        "yaw_rate": (-0.95, 0.95),
    }


def test_steady_cornering_is_judged_on_the_right_signals():
    """a_y = 3 m/s² at r = 0.5 rad/s: both signals come out as they are, nothing else moves."""
    signals = judges.nuplan_signals(_log(ay=3.0, psi=lambda t: 0.5 * t))
    assert np.diff(signals["t_s"]) == pytest.approx(judges.NUPLAN_PERIOD_S)
    assert signals["lat_acceleration"].to_numpy() == pytest.approx(3.0)
    assert signals["yaw_rate"].to_numpy() == pytest.approx(0.5, abs=1e-6)
    assert np.abs(signals[["yaw_acceleration", "lon_jerk", "jerk"]].to_numpy()).max() < 1e-6
    verdict = judges.nuplan_comfort(_log(ay=3.0, psi=lambda t: 0.5 * t))
    assert verdict["comfortable"] and all(c["time_over_s"] == 0 for c in verdict["checks"].values())


@pytest.mark.parametrize(
    ("log", "failing"),
    [
        (dict(ay=-5.0), {"lat_acceleration"}),
        (dict(ax=-4.5), {"lon_acceleration"}),
        (dict(ax=2.5), {"lon_acceleration"}),
        (dict(psi=lambda t: 1.0 * t), {"yaw_rate"}),
        (dict(psi=lambda t: 0.25 * np.sin(2 * np.pi * 0.5 * t)), {"yaw_acceleration"}),  # peak 2.47 rad/s², 0.79 rad/s
        (dict(ay=lambda t: 4.5 * np.sin(2 * np.pi * 0.4 * t)), {"jerk"}),  # d|a|/dt 11.2 m/s³ after the filters, a_y 4.5 m/s²
        (dict(ax=lambda t: 2.0 * np.sin(2 * np.pi * 0.4 * t)), {"lon_jerk"}),  # j_x 6.0 m/s³ > 4.13 after the filters; d|a|/dt 5.0 < 8.37
    ],
)
def test_each_check_fails_on_what_breaks_its_bound_and_only_that(log, failing):
    verdict = judges.nuplan_comfort(_log(**log))
    assert {name for name, check in verdict["checks"].items() if not check["passed"]} == failing
    assert not verdict["comfortable"]
    assert all(verdict["checks"][name]["time_over_s"] > 0 for name in failing)


def test_time_over_counts_the_seconds_outside_the_bound():
    verdict = judges.nuplan_comfort(_log(duration_s=10.0, ay=lambda t: np.where((t > 4.0) & (t < 6.0), 6.0, 0.0)))
    check = verdict["checks"]["lat_acceleration"]
    assert 6.0 <= check["peak"] <= 7.0  # a Savitzky-Golay filter overshoots a step
    assert 1.5 <= check["time_over_s"] <= 2.3  # 2 s, less the filter's ramps, plus its overshoot


def test_settling_the_tail_and_the_weave():
    t = np.arange(0.0, 20.0 + 1e-9, DT_S)
    out_and_back = np.where(t < 5.0, 3.5 * np.sin(np.pi * t / 10.0), 3.5 * np.exp(-(t - 5.0) * 3.0))
    calm = judges.settling(t, out_and_back, np.zeros_like(t))
    assert calm["settling_s"] == pytest.approx(5.0 + np.log(3.5 / judges.SETTLED_OFFSET_M) / 3.0, abs=DT_S)
    assert calm["offset_crossings_after_return"] == 0 and calm["returned"]
    weave = out_and_back + np.where(t > 8.0, 0.6 * np.sin(2 * np.pi * 0.5 * (t - 8.0)), 0.0)
    judged = judges.settling(t, weave, -0.6 * (np.pi) ** 2 * np.sin(2 * np.pi * 0.5 * (t - 8.0)) * (t > 8.0))
    assert judged["offset_crossings_after_return"] == 11  # 12 s at 0.5 Hz: 12 half-waves, 11 changes of sign after the first
    assert judged["settling_s"] is None
    assert judged["rms_ay_last_3s_mps2"] == pytest.approx(0.6 * np.pi**2 / np.sqrt(2), rel=0.05)
    jitter = out_and_back + 0.01 * np.sin(2 * np.pi * 3.0 * t)
    assert judges.settling(t, jitter, np.zeros_like(t))["offset_crossings_after_return"] == 0


def test_the_manoeuvre_onset_is_not_set_by_an_earlier_wiggle():
    x = np.arange(0.0, 150.0, 0.2)
    wiggle = 0.3 * np.exp(-(((x - 20.0) / 3.0) ** 2))  # towards the passing side and back, far ahead
    lane_change = 3.5 / (1 + np.exp(-(x - 85.0) / 4.0))  # centred on 85 m, under 5 cm before 65 m
    offset = wiggle + lane_change
    onset = judges.manoeuvre_onset_m(x, offset, side=1.0, near_face_x_m=110.0, front_overhang_m=2.0)
    start_x = 85.0 - 4.0 * np.log(3.5 / judges.MANOEUVRE_START_M - 1)  # where the lane change reaches 5 cm: 68.06 m
    assert onset == pytest.approx(110.0 - (start_x + 2.0), abs=0.2)  # to the sample (0.2 m); the wiggle would say 88 m
    assert judges.manoeuvre_onset_m(x, -offset, side=1.0, near_face_x_m=110.0, front_overhang_m=2.0) is None  # moved the other way


def test_a_closed_loop_carries_its_judges_and_they_agree_with_its_log():
    result = run_closed_loop(load_bundled("single_obstacle_30kmh"), vehicle(), None, LoopSettings(plant=PlantSettings(model="st")))
    judged = result.summary["judges"]
    peak = judged["nuplan"]["checks"]["lat_acceleration"]["peak"]
    assert abs(peak) <= result.log["ay_mps2"].abs().max() + 0.05  # smoothing lowers a peak, never raises it much
    assert abs(peak) >= 0.8 * result.log["ay_mps2"].abs().max()
    assert judged["returned"] and judged["settling_s"] is not None
    assert 0 < judged["manoeuvre_onset_m"] <= result.summary["steering_onset_m"] + 1e-9  # moving aside follows steering
    assert set(judges.judge_metrics(result.summary)) == set(judges.JUDGE_COLUMNS)
