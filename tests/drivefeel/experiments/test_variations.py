"""Table 3 over scenario variations: the draws, and the paired comparison's verdicts."""

from __future__ import annotations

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
