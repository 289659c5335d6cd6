"""Table 3 over scenario variations: the draws, and the paired comparison's verdicts."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from drivefeel.experiments import variations
from planner.scenario import load_bundled
from schemas.units import KMH


def test_variations_move_the_obstacles_together_and_the_speed_within_reach():
    double = load_bundled("double_obstacle_30kmh")
    drawn = variations.variations(double, 50, seed=7, obstacle_shift_m=10.0, obstacle_offset_m=0.3, speed_delta_kmh=3.0)
    again = variations.variations(double, 50, seed=7, obstacle_shift_m=10.0, obstacle_offset_m=0.3, speed_delta_kmh=3.0)
    assert drawn == again and drawn != variations.variations(double, 50, seed=8, obstacle_shift_m=10.0, obstacle_offset_m=0.3, speed_delta_kmh=3.0)
    (a0, b0) = double.obstacles
    for v in drawn:
        a, b = v.obstacles
        assert abs(a.x_m - a0.x_m) <= 10.0 and abs(a.y_m - a0.y_m) <= 0.3
        assert b.x_m - a.x_m == pytest.approx(b0.x_m - a0.x_m) and b.y_m - a.y_m == pytest.approx(b0.y_m - a0.y_m)
        assert abs(v.ego.speed_mps - double.ego.speed_mps) <= 3.0 * KMH
        assert (v.name, v.road, v.weights) == (double.name, double.road, double.weights)
    shifts = np.array([v.obstacles[0].x_m - a0.x_m for v in drawn])
    assert shifts.min() < -5 and shifts.max() > 5  # the whole reach is drawn, both ways


def _figures(values: dict[str, list[float]]) -> list[dict]:
    n = len(next(iter(values.values())))
    return [{judge: v[i] for judge, v in values.items()} for i in range(n)]


def test_a_verdict_stands_only_where_the_interval_excludes_zero_in_the_judged_direction():
    rng = np.random.default_rng(0)
    base = rng.normal(2.0, 0.3, 20)
    a = _figures({"rms_ay_last_3s_mps2": base, "min_clearance_m": base, "settling_s": base, "manoeuvre_onset_m": base, "comfortable": np.zeros(20)})
    b = _figures(
        {
            "rms_ay_last_3s_mps2": base - 1.0,  # lower is better: B better
            "min_clearance_m": base - 0.5,  # higher is better: B worse
            "settling_s": base + rng.normal(0.0, 0.5, 20),  # noise: no verdict
            "manoeuvre_onset_m": base + 5.0,  # not judged
            "comfortable": np.array([np.nan] * 5 + [1.0] * 15),  # five unjudged pairs
        }
    )
    table = variations.paired_table("s", a, b, confidence=0.95, bootstrap=2000, seed=1).set_index("judge")
    assert table.loc["rms_ay_last_3s_mps2", "verdict"] == "B better"
    assert table.loc["rms_ay_last_3s_mps2", "mean_diff"] == pytest.approx(-1.0)
    assert table.loc["rms_ay_last_3s_mps2", "diff_low"] <= -1.0 <= table.loc["rms_ay_last_3s_mps2", "diff_high"]
    assert table.loc["min_clearance_m", "verdict"] == "B worse"
    assert table.loc["settling_s", "verdict"] == "no difference shown"
    assert table.loc["settling_s", "diff_low"] < 0 < table.loc["settling_s", "diff_high"]
    assert table.loc["manoeuvre_onset_m", "verdict"] == "-"
    assert table.loc["comfortable", ["n", "missing_b", "verdict"]].tolist() == [15, 5, "B better"]
    assert table.loc["good_share", "n"] == 0 and table.loc["good_share", "verdict"] == "-"  # not given at all


def test_varied_speeds_stay_where_the_last_point_to_steer_is_known():
    for name, low, high in (("single_obstacle_10kmh", 10.0, 13.0), ("single_obstacle_80kmh", 77.0, 80.0)):
        speeds = [v.ego.speed_mps / KMH for v in variations.variations(load_bundled(name), 40, seed=3, obstacle_shift_m=10.0, obstacle_offset_m=0.3, speed_delta_kmh=3.0)]
        assert low - 1e-9 <= min(speeds) and max(speeds) <= high + 1e-9 and max(speeds) - min(speeds) > 1.0


def test_too_few_pairs_give_no_verdict():
    a = _figures({"rms_ay_last_3s_mps2": [1.0, 1.1, 0.9]})
    b = _figures({"rms_ay_last_3s_mps2": [3.0, 3.1, 2.9]})
    row = variations.paired_table("s", a, b, confidence=0.95, bootstrap=500, seed=0).set_index("judge").loc["rms_ay_last_3s_mps2"]
    assert row["n"] == 3 and row["mean_diff"] == pytest.approx(2.0) and row["verdict"].startswith("too few pairs")


@pytest.mark.parametrize("name", ["single_obstacle_10kmh", "single_obstacle_30kmh", "single_obstacle_60kmh", "single_obstacle_80kmh", "double_obstacle_30kmh"])
def test_on_the_straight_scenarios_along_and_across_are_x_and_y_as_before(name):
    """Moving along the road's frame changes nothing on a straight road along x: each obstacle moves
    by the draws in x and y and keeps its heading, as the variations did before they followed bends."""
    scenario = load_bundled(name)
    drawn = variations.variations(scenario, 20, seed=11, obstacle_shift_m=10.0, obstacle_offset_m=0.3, speed_delta_kmh=3.0)
    rng = np.random.default_rng(11)  # the draws, in variations' order
    for varied in drawn:
        along, across, _ = rng.uniform(-1, 1, size=3) * (10.0, 0.3, 3.0 * KMH)
        for o, o0 in zip(varied.obstacles, scenario.obstacles):
            assert (o.x_m, o.y_m, o.psi_rad) == pytest.approx((o0.x_m + along, o0.y_m + across, o0.psi_rad), abs=1e-9)
            assert (o.length_m, o.width_m, o.name) == (o0.length_m, o0.width_m, o0.name)


def _stations(scenario, x, y, psi):
    frame = scenario.frame
    s, d = frame.to_frenet(x, y)
    return s, d, np.asarray(psi) - frame.heading_at(s)


def test_on_a_bend_obstacles_move_round_it_keeping_their_heading_to_the_road():
    curve = load_bundled("curve_30m_41kmh_obstacle")
    (o0,) = curve.obstacles
    s0, d0, rel0 = _stations(curve, o0.x_m, o0.y_m, o0.psi_rad)
    drawn = variations.variations(curve, 30, seed=5, obstacle_shift_m=10.0, obstacle_offset_m=0.3, speed_delta_kmh=3.0)
    shifts = []
    for varied in drawn:
        (o,) = varied.obstacles
        s, d, rel = _stations(curve, o.x_m, o.y_m, o.psi_rad)
        assert abs(s - s0) <= 10.0 + 1e-6 and abs(d - d0) <= 0.3 + 1e-6
        assert rel == pytest.approx(rel0, abs=1e-6)  # turned with the road: 10 m on the 30 m arc turns it by 0.33 rad
        shifts.append(float(s - s0))
    along_x = [varied.obstacles[0].x_m - o0.x_m for varied in drawn]
    assert min(shifts) < -5 and max(shifts) > 5
    assert not np.allclose(along_x, shifts, atol=0.5)  # round the curve, not along x


def test_a_true_outline_moves_and_turns_with_its_obstacle():
    curve = load_bundled("curve_30m_41kmh_obstacle")
    (o0,) = curve.obstacles
    corners = np.asarray(o0.polygon.exterior.coords)[:-1]
    triangle = tuple(map(tuple, corners[:3].tolist()))  # a shape inside the rectangle, off its centre
    with_outline = dataclasses.replace(curve, obstacles=(dataclasses.replace(o0, outline_xy_m=triangle),))
    for varied in variations.variations(with_outline, 10, seed=2, obstacle_shift_m=10.0, obstacle_offset_m=0.3, speed_delta_kmh=3.0):
        (o,) = varied.obstacles
        moved = np.asarray(o.outline_xy_m)
        rectangle = np.asarray(dataclasses.replace(o, outline_xy_m=None).polygon.exterior.coords)[:3]
        assert moved == pytest.approx(rectangle, abs=1e-9)  # the same three corners of the moved rectangle


def test_a_moving_car_moves_along_the_road_on_its_timetable_in_its_lane():
    overtaking = load_bundled("overtaking_curve_50m_53kmh")
    (car0,) = overtaking.moving
    s0, d0, rel0 = _stations(overtaking, car0.trajectory.x_m, car0.trajectory.y_m, car0.trajectory.psi_rad)
    for varied in variations.variations(overtaking, 10, seed=4, obstacle_shift_m=10.0, obstacle_offset_m=0.3, speed_delta_kmh=3.0):
        (car,) = varied.moving
        (o,) = varied.obstacles
        along = float(_stations(overtaking, o.x_m, o.y_m, o.psi_rad)[0] - _stations(overtaking, *(overtaking.obstacles[0].x_m, overtaking.obstacles[0].y_m, 0.0))[0])
        s, d, rel = _stations(overtaking, car.trajectory.x_m, car.trajectory.y_m, car.trajectory.psi_rad)
        assert car.trajectory.t_s == car0.trajectory.t_s
        # moved with the static obstacle; to the frame's chords, whose normals 3.5 m out on the 50 m bend
        # leave 3.5 m x 0.1 m / 50 m = 7 mm between them, where a point's foot is a sample
        assert s == pytest.approx(s0 + along, abs=0.01)
        assert d == pytest.approx(d0, abs=1e-4) and rel == pytest.approx(rel0, abs=1e-3)
        assert (car.length_m, car.width_m, car.name) == (car0.length_m, car0.width_m, car0.name)
