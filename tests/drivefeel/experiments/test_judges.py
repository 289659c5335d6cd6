"""The independent judges on logs whose answers are known in closed form, and in closed loop."""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd
import pytest

from drivefeel.experiments import judges
from drivefeel.experiments.closedloop import (
    TIME_LIMIT,
    Outcome,
    run_closed_loop,
    summarise,
)
from drivefeel.experiments.settings import LoopSettings
from planner.mpc_planner import PathPlanner
from planner.mpc_tracker import steady_state_per_curvature
from planner.reference import ReferencePath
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


def test_on_a_straight_road_the_judges_read_the_log_as_it_is():
    """Road-relative a_y and steering beyond the bend's change nothing where the road is straight:
    the figures are those of the log's own a_y and steering, to the last bit."""
    scenario = load_bundled("single_obstacle_30kmh")
    result = run_closed_loop(scenario, vehicle(), None, LoopSettings(plant=PlantSettings(model="st")))
    log, lane, obstacle = result.log, scenario.ego_lane, scenario.obstacles[0]
    offset = lane.lateral_offset_m(log["x_m"].to_numpy(), log["y_m"].to_numpy())
    as_logged = judges.settling(log["t_s"].to_numpy(), offset, log["ay_mps2"].to_numpy())
    assert {k: result.summary["judges"][k] for k in as_logged} == as_logged
    side = 1.0 if obstacle.y_m <= lane.centre_xy_m[0][1] else -1.0
    first = np.argmax(side * log["steer_rad"].to_numpy() >= LoopSettings().planner.onset_steer_rad)
    start_x = lane.centre_xy_m[0][0]  # the planner's frame starts at the lane's start
    near_face = obstacle.x_m - start_x - obstacle.length_m / 2
    assert result.summary["steering_onset_m"] == pytest.approx(near_face - (log["x_m"].iloc[first] - start_x + vehicle().length_m / 2), abs=1e-9)


def test_on_a_bend_settling_and_steering_onset_are_judged_beyond_what_the_road_calls_for():
    """A car driving the 30 m curve's lane centre exactly, with the bend's steady steering, then
    steering 0.01 rad more to the passing side from a known station: it is settled throughout
    (its a_y is the road's v^2 kappa, 4.3 m/s^2 on the arc), its steering onset is that station,
    and nuPlan's lateral acceleration, what a passenger feels, stays absolute."""
    scenario = load_bundled("curve_30m_41kmh_obstacle")
    car, settings = vehicle(), LoopSettings(plant=PlantSettings(model="st"))
    planner = PathPlanner(scenario, car, None, dataclasses.replace(settings.planner, replan_period_s=settings.planner_period_s))
    frame, v = planner.frame, scenario.ego.speed_mps
    s0, _ = frame.to_frenet(scenario.ego.x_m, scenario.ego.y_m)
    t = np.arange(0.0, 12.0 + 1e-9, DT_S)
    s = float(s0) + v * t
    kappa = frame.curvature_at(s)
    x, y = frame.to_cartesian(s, np.zeros_like(s))
    obstacle = planner.obstacles[0]
    near_face = obstacle.x_m - obstacle.length_m / 2
    steer_from_s = near_face - 30.0 - car.length_m / 2  # the car's front 30 m before the near face
    assert abs(frame.curvature_at(steer_from_s)) > 0.9 / 30.0  # on the arc, where the bend's own steering is 0.086 rad
    steer = steady_state_per_curvature(car, v)[4] * kappa + 0.01 * (s >= steer_from_s)
    zero = np.zeros_like(t)
    log = pd.DataFrame(
        {"t_s": t, "x_m": x, "y_m": y, "psi_rad": frame.heading_at(s), "vx_mps": v, "vy_mps": zero, "ax_mps2": zero, "ay_mps2": v**2 * kappa, "yaw_rate_radps": v * kappa,
         "steer_rad": steer, "lateral_jerk_mps3": zero, "mode": "plan", "plan_status": None, "plan_solve_s": np.nan, "plan_stitched": np.nan, "plan_comfort_excess_mps2": np.nan, "tracker_solve_s": zero}
    )  # fmt: skip
    fallbacks = pd.DataFrame(columns=["t_s", "fallback", "status", "reason"])
    summary = summarise(scenario, car, log, fallbacks, planner, settings, Outcome(TIME_LIMIT, float(t[-1])))
    judged = summary["judges"]
    assert judged["settling_s"] == 0.0 and judged["rms_ay_last_3s_mps2"] < 1e-3
    assert judges.settling(t, zero, log["ay_mps2"].to_numpy())["settling_s"] is None  # the log's a_y is never settled on the arc
    assert summary["steering_onset_m"] == pytest.approx(30.0, abs=v * DT_S)
    assert judged["nuplan"]["checks"]["lat_acceleration"]["peak"] == pytest.approx(v**2 / 30.0, rel=0.03)


def test_the_road_calls_for_v_squared_kappa():
    arc = np.arange(0.0, 30.0 * np.pi / 2, 2.0)  # a 30 m arc given every 2 m, as planner.reference states its accuracy for
    frame = ReferencePath.road_line(np.column_stack([30.0 * np.sin(arc / 30.0), 30.0 - 30.0 * np.cos(arc / 30.0)]))
    middle = np.linspace(10.0, frame.length_m - 10.0, 20)
    # to the road line's curvature, which its 1 mm smoothing ripples by up to 1.5 % here (0.05 m/s^2 at 10 m/s)
    assert judges.road_lateral_acceleration_mps2(frame, middle, np.full(20, 10.0)) == pytest.approx(100.0 / 30.0, rel=0.02)
    straight = ReferencePath.road_line([(0.0, 2.0), (100.0, 2.0)])
    assert np.abs(judges.road_lateral_acceleration_mps2(straight, middle, np.full(20, 10.0))).max() < 1e-12  # 0 to rounding
