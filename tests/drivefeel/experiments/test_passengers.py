"""The simulated passengers judge closed loops: loading, strains from a loop, scores, the verdict.

Synthetic closed-loop logs (a one-sine lane change of a given peak a_y at 60 km/h) stand in for
the planner's loops, so that the tests are real computations and fast.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pandas as pd
import pytest

from drivefeel.experiments.passengers import (
    PassengerError,
    Passengers,
    expected_scores,
    load_passengers,
    loop_ride,
    passenger_strains,
    passenger_verdict,
    session_passengers,
)
from fieldsim.drivers import PERIOD_S, DriverProfile, SimulatedRun
from fieldsim.rater import strains
from fieldsim.settings import Rater
from tests.support import REPO

DEMO = REPO / "data" / "raw" / "sim2026-obstacle"
SPEED = 60 / 3.6
DRAWS = 40


@pytest.fixture(scope="module")
def passengers() -> Passengers:
    return load_passengers(DEMO / "simulation.json")


def lane_change(peak_ay: float, *, dt: float = 0.02, duration: float = 10.0, change_s: float = 3.0, start_s: float = 3.0) -> pd.DataFrame:
    """A closed-loop-like log: straight, one full sine of lateral acceleration, straight."""
    t = np.arange(0.0, duration + 1e-9, dt)
    phase = np.clip((t - start_s) / change_s, 0.0, 1.0)
    ay = peak_ay * np.sin(2 * np.pi * phase)
    yaw_rate = ay / SPEED
    psi = np.cumsum(yaw_rate) * dt
    return pd.DataFrame(
        {"t_s": t, "x_m": SPEED * t, "y_m": np.cumsum(SPEED * np.sin(psi)) * dt, "psi_rad": psi, "vx_mps": SPEED, "vy_mps": 0.0, "ay_mps2": ay, "yaw_rate_radps": yaw_rate, "ax_mps2": 0.0, "steer_rad": 2.58 * yaw_rate / SPEED}
    )


def summary(onset_m: float | None = 30.0, clearance_m: float | None = 1.5, *, in_lane: bool = True) -> dict:
    """The closed-loop summary's figures the passengers read."""
    return {
        "min_clearance_m": clearance_m,
        "min_road_margin_m": 1.0,
        "physical_last_point_m": 20.0 if in_lane and clearance_m is not None else None,
        "steering_onset_m": None if onset_m is None else onset_m + 1.0,
        "judges": {"manoeuvre_onset_m": onset_m},
    }


# --- the loader ---------------------------------------------------------------------------------


def test_the_demo_sessions_passengers_are_its_simulated_drivers(passengers):
    document = json.loads((DEMO / "simulation.json").read_text(encoding="utf-8"))
    assert len(passengers.drivers) == len(document["drivers"]) == 10
    assert all(isinstance(d, DriverProfile) for d in passengers.drivers)
    assert passengers.drivers[0].driver_id == "d01"
    assert passengers.drivers[3].lateral_acceleration_tolerance_mps2 == document["drivers"][3]["lateral_acceleration_tolerance_mps2"]
    assert isinstance(passengers.rater, Rater) and passengers.rater.sensitivity == tuple(map(tuple, document["settings"]["rater"]["sensitivity"]))
    assert passengers.scale == (1, 10) and passengers.seed == 2026
    assert session_passengers(DEMO) == passengers
    assert load_passengers(DEMO) == passengers  # the folder names its simulation.json


def test_a_json_that_is_not_a_simulation_is_refused_naming_the_file(tmp_path):
    other = tmp_path / "results.json"
    other.write_text(json.dumps({"runs": {}}), encoding="utf-8")
    with pytest.raises(PassengerError, match=r"results\.json: simulated: .*not a drivefeel simulation"):
        load_passengers(other)
    with pytest.raises(PassengerError, match=r"missing\.json: no such file"):
        load_passengers(tmp_path / "missing.json")
    other.write_text("{not json", encoding="utf-8")
    with pytest.raises(PassengerError, match=r"results\.json: is not readable JSON"):
        load_passengers(other)


def test_a_simulation_with_a_broken_driver_or_rater_names_the_key(tmp_path):
    document = json.loads((DEMO / "simulation.json").read_text(encoding="utf-8"))
    broken = tmp_path / "simulation.json"
    del document["drivers"][2]["boldness"]
    broken.write_text(json.dumps(document), encoding="utf-8")
    with pytest.raises(PassengerError, match=r"simulation\.json: drivers\[2\]\.boldness: missing"):
        load_passengers(broken)
    document["drivers"][2]["boldness"] = 0.5
    del document["settings"]["rater"]
    broken.write_text(json.dumps(document), encoding="utf-8")
    with pytest.raises(PassengerError, match=r"simulation\.json: settings\.rater: missing"):
        load_passengers(broken)


def test_a_real_session_has_no_passengers_and_a_simulated_one_without_its_truth_is_an_error(tmp_path):
    real = tmp_path / "track-day"
    real.mkdir()
    (real / "session.toml").write_text('session_id = "track-day"\n', encoding="utf-8")
    assert session_passengers(real) is None
    lost = tmp_path / "sim-lost"
    lost.mkdir()
    (lost / "session.toml").write_text("simulated = true\n", encoding="utf-8")
    with pytest.raises(PassengerError, match=r"sim-lost/simulation\.json: no such file"):
        session_passengers(lost)


# --- from a closed loop to strains ---------------------------------------------------------------


def test_a_loop_becomes_a_100_hz_ride_with_fieldsims_strains(passengers):
    log = lane_change(4.0)
    ride = loop_ride(log, summary(onset_m=30.0, clearance_m=0.6))
    assert np.allclose(np.diff(ride.truth["t_s"]), PERIOD_S) and ride.truth["t_s"].iloc[-1] == pytest.approx(10.0)
    assert ride.truth["ay_mps2"].abs().max() == pytest.approx(log["ay_mps2"].abs().max())  # interpolation keeps the peaks
    assert ride.onset_distance_m == 30.0 and ride.onset_source == "manoeuvre_onset_m" and ride.speed_mps == SPEED
    driver = passengers.drivers[0]
    run = ride.run_for(driver)
    assert isinstance(run, SimulatedRun) and run.own_last_point_to_steer_m == driver.own_last_point_to_steer_m(SPEED)
    felt = passenger_strains(ride, passengers)[0]
    assert felt == strains(run, driver, passengers.rater)
    assert felt["lateral_acceleration"] == pytest.approx(log["ay_mps2"].abs().max() / driver.lateral_acceleration_tolerance_mps2)
    assert felt["near_miss"] == pytest.approx(0.4) and felt["late_onset"] == 0.0
    # steering onset instead, its fallback, and obstacles that need no avoidance
    assert loop_ride(log, summary(onset_m=30.0), onset="steering").onset_distance_m == 31.0
    assert loop_ride(log, summary(onset_m=None) | {"steering_onset_m": None}).onset_source == "never moved aside"
    aside = loop_ride(log, summary(clearance_m=0.6, in_lane=False))
    assert aside.onset_distance_m is None and passenger_strains(aside, passengers)[0]["late_onset"] == 0.0
    assert passenger_strains(aside, passengers)[0]["near_miss"] == pytest.approx(0.4)
    assert loop_ride(log, summary(clearance_m=None)).run_for(driver).onset_distance_m is None


def test_equal_strains_score_equally_whatever_the_runs_around_them(passengers):
    gentle = passenger_strains(loop_ride(lane_change(2.0), summary()), passengers)
    harsh = passenger_strains(loop_ride(lane_change(6.0), summary()), passengers)
    alone = expected_scores([gentle], passengers, draws=DRAWS, seed=3)
    both = expected_scores([harsh, gentle, gentle], passengers, draws=DRAWS, seed=3)
    assert both.shape == (10, 3)
    assert np.array_equal(both[:, 1], alone[:, 0]) and np.array_equal(both[:, 2], alone[:, 0])
    assert np.all(both[:, 0] < both[:, 1])
    assert np.all((1.0 <= both) & (both <= 10.0))


# --- the verdict ---------------------------------------------------------------------------------


def test_the_passengers_prefer_the_gentler_lane_change(passengers):
    verdict = passenger_verdict([(lane_change(6.0), summary())], [(lane_change(2.0), summary())], passengers, draws=DRAWS, bootstrap=300)
    assert verdict["simulated"] is True and "simulated drivers" in verdict["note"] and "not people" in verdict["note"]
    assert verdict["mean_a"]["mean"] < verdict["mean_b"]["mean"]
    assert verdict["mean_difference"]["low"] > 0
    assert verdict["prefer_b_share"]["share"] == 1.0 and verdict["prefer_a_share"] == 0.0
    assert verdict["prefer_b_share"]["exact_low"] < 1.0 == verdict["prefer_b_share"]["exact_high"]
    assert all(p["expected_b"] > p["expected_a"] and p["prefers"] == "B" for p in verdict["per_passenger"])
    for figure in ("mean_a", "mean_b", "mean_difference"):
        assert verdict[figure]["low"] <= verdict[figure]["mean"] <= verdict[figure]["high"]


def test_the_passengers_prefer_an_onset_before_their_last_point_to_steer(passengers):
    late, early = (lane_change(3.0), summary(onset_m=3.0)), (lane_change(3.0), summary(onset_m=30.0))
    verdict = passenger_verdict([late, late], [early, early], passengers, draws=DRAWS, bootstrap=300)
    assert all(p["strains_a"]["late_onset"] > 2.0 and p["strains_b"]["late_onset"] == 0.0 for p in verdict["per_passenger"])
    assert verdict["mean_difference"]["low"] > 0 and verdict["prefer_b_share"]["share"] == 1.0
    assert verdict["variations"] == 2 and [v["onset_a_m"] for v in verdict["per_variation"]] == [3.0, 3.0]


def test_identical_loops_differ_by_exactly_nothing(passengers):
    same = [(lane_change(4.0), summary()), (lane_change(5.0), summary(onset_m=10.0))]
    verdict = passenger_verdict(same, same, passengers, draws=DRAWS, bootstrap=300)
    assert verdict["mean_difference"] == {"mean": 0.0, "low": 0.0, "high": 0.0}
    assert verdict["mean_a"] == verdict["mean_b"]
    assert verdict["prefer_b_share"]["share"] == verdict["prefer_a_share"] == 0.0 and verdict["tie_share"] == 1.0
    assert all(p["difference"] == 0.0 and p["prefers"] == "tie" for p in verdict["per_passenger"])


def test_the_verdict_is_determined_by_its_seed(passengers):
    pair = ([(lane_change(5.0), summary())], [(lane_change(3.0), summary())])
    first = passenger_verdict(*pair, passengers, draws=DRAWS, bootstrap=200, seed=7)
    assert passenger_verdict(*pair, passengers, draws=DRAWS, bootstrap=200, seed=7) == first
    other = passenger_verdict(*pair, passengers, draws=DRAWS, bootstrap=200, seed=8)
    assert other["mean_a"]["mean"] != first["mean_a"]["mean"]
    assert math.isclose(other["mean_a"]["mean"], first["mean_a"]["mean"], abs_tol=0.5)  # draws differ, expectations agree


def test_unpaired_runs_are_refused(passengers):
    with pytest.raises(ValueError, match="same variations"):
        passenger_verdict([(lane_change(2.0), summary())], [], passengers)
