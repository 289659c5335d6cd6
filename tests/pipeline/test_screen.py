"""Index screening on hand-made stores: the correlations, their intervals and the candidates' values.

The store's runs are sine-steer manoeuvres whose score falls with the peak lateral acceleration and
has nothing to do with the longitudinal acceleration (random noise of a random size per run).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from pipeline.screen import (
    CANDIDATES,
    as_json,
    candidates,
    format_table,
    screen,
    screen_store,
)
from schemas.signals import INDEX_COLUMNS
from vehicle.indices import (
    Aggregates,
    DerivativeFilter,
    run_indices,
    with_sample_indices,
)

RATE_HZ = 100.0
SESSIONS = ("s1", "s2", "s3")
RUNS_PER_SESSION = 12
SPEED_MPS = {"turning": 8.0, "obstacle_avoidance": 16.0}  # exact in binary: a constant mean stays constant
FILTER = DerivativeFilter()
AGGREGATES = Aggregates()


def as_samples(runs: list[pd.DataFrame]) -> pd.DataFrame:
    """Runs as a session's samples file holds them: categorical ids and the per-sample indices."""
    frame = pd.concat(runs, ignore_index=True).astype({"session_id": "category", "run_id": "category"})
    frame["interpolated"] = False
    return with_sample_indices(frame, FILTER)


def sine_steer(session_id: str, run_id: str, test: str, rng: np.random.Generator, ay_peak_mps2: float, positions: bool) -> pd.DataFrame:
    """A sine-steer run: lateral acceleration ``ay_peak_mps2 * sin(2 pi f t)`` at constant speed."""
    duration_s, frequency_hz = rng.uniform(4.0, 8.0), rng.uniform(0.3, 0.6)
    t = np.arange(int(duration_s * RATE_HZ)) / RATE_HZ
    vx = SPEED_MPS[test]
    ay = ay_peak_mps2 * np.sin(2 * np.pi * frequency_hz * t)
    run = {
        "session_id": session_id,
        "run_id": run_id,
        "t_s": t,
        "vx_mps": np.full_like(t, vx),
        "ay_mps2": ay,
        "yaw_rate_radps": ay / vx,
        "ax_mps2": rng.normal(0.0, rng.uniform(0.05, 0.5), t.size),
        "steer_rad": 0.02 * ay,
    }
    if positions:
        psi = np.cumsum(ay / vx) / RATE_HZ
        run |= {"x_m": np.cumsum(vx * np.cos(psi)) / RATE_HZ, "y_m": np.cumsum(vx * np.sin(psi)) / RATE_HZ, "psi_rad": psi}
    return pd.DataFrame(run)


@pytest.fixture(scope="module")
def built(tmp_path_factory) -> tuple[Path, pd.DataFrame]:
    """A store of 3 sessions x 12 runs (s3 logs no positions, s2/r4 lost its steering angle) and
    the candidate table it should give, joined with the runs' test and score."""
    store = tmp_path_factory.mktemp("store")
    (store / "samples").mkdir()
    rng = np.random.default_rng(7)
    ay_peaks = rng.permutation(np.linspace(1.0, 8.0, len(SESSIONS) * RUNS_PER_SESSION))
    rows, tables, indices = [], [], []
    for s, session_id in enumerate(SESSIONS):
        runs = []
        for i in range(RUNS_PER_SESSION):
            test = "turning" if i % 2 else "obstacle_avoidance"
            ay_peak = ay_peaks[s * RUNS_PER_SESSION + i]
            runs.append(sine_steer(session_id, f"r{i}", test, rng, ay_peak, positions=session_id != "s3"))
            rows.append({"session_id": session_id, "run_id": f"r{i}", "driver_id": f"d{i % 3}", "test": test, "score": 10.0 - ay_peak})
        samples = as_samples(runs)
        if session_id == "s2":
            samples.loc[samples["run_id"] == "r4", "steer_rad"] = np.nan
        samples.to_parquet(store / "samples" / f"{session_id}.parquet", index=False)
        tables.append(candidates(samples, FILTER, AGGREGATES).astype({"session_id": str, "run_id": str}))
        indices.append(run_indices(samples, AGGREGATES).astype({"session_id": str, "run_id": str}))
    # runs.parquet as ingest writes it, the five indices included (the screen must not take them from here)
    runs = pd.DataFrame(rows).merge(pd.concat(indices), on=["session_id", "run_id"])
    runs.to_parquet(store / "runs.parquet", index=False)
    table = pd.concat(tables, ignore_index=True).merge(runs[["session_id", "run_id", "test", "score"]], on=["session_id", "run_id"])
    return store, table


@pytest.fixture(scope="module")
def result(built) -> pd.DataFrame:
    return screen_store(built[0], FILTER, AGGREGATES, bootstrap=1000, seed=0)


def row(result: pd.DataFrame, scope: str, candidate: str) -> pd.Series:
    found = result[(result["scope"] == scope) & (result["candidate"] == candidate)]
    assert len(found) == 1
    return found.iloc[0]


def test_store_screen_is_the_screen_of_its_candidates(built, result):
    _, table = built
    pd.testing.assert_frame_equal(result, screen(table, list(CANDIDATES), bootstrap=1000, seed=0))
    assert set(result["scope"]) == {"all", "turning", "obstacle_avoidance"}
    assert set(result.loc[result["in_model"], "candidate"]) == set(INDEX_COLUMNS)


def test_monotone_candidate_has_rho_one_and_rank_one(result):
    peak = row(result, "all", "ay_mps2")
    assert peak["n"] == 36
    assert peak["rho"] == pytest.approx(-1.0)
    assert peak["rank"] == 1
    assert peak["ci_high"] - peak["ci_low"] < 0.01 and peak["ci_high"] < -0.99
    assert result.loc[result["scope"] == "all", "rank"].iloc[0] == 1


def test_unrelated_candidate_has_small_rho_and_an_interval_around_zero(result):
    noise = row(result, "all", "ax_mps2_peak_abs")
    assert noise["n"] == 36
    assert abs(noise["rho"]) < 0.3
    assert noise["ci_low"] < 0 < noise["ci_high"]
    assert noise["rank"] > 1


def test_per_test_scopes_hold_only_their_runs(built, result):
    _, table = built
    for test in ("turning", "obstacle_avoidance"):
        own = table[table["test"] == test]
        assert row(result, test, "ay_mps2")["n"] == len(own) == 18
        alone = screen(own, list(CANDIDATES), bootstrap=1000, seed=0)
        scoped = result[result["scope"] == test].drop(columns="scope").reset_index(drop=True)
        pd.testing.assert_frame_equal(scoped, alone[alone["scope"] == "all"].drop(columns="scope").reset_index(drop=True))


def test_missing_signals_are_dropped_pairs(result):
    assert row(result, "all", "lateral_offset_m_peak_abs")["n"] == 24  # s3 logs no positions
    assert row(result, "all", "steer_rate_radps_peak_abs")["n"] == 35  # s2/r4 lost its steering angle


def test_constant_or_short_candidate_has_no_rho_and_no_rank(result):
    constant = row(result, "turning", "vx_mps")  # every turning run at 8 m/s
    assert np.isnan(constant["rho"]) and pd.isna(constant["rank"])
    assert not np.isnan(row(result, "all", "vx_mps")["rho"])
    short = pd.DataFrame({"test": ["turning"] * 5, "score": [1.0, 2.0, 3.0, 4.0, 5.0], "c": [1.0, 2.0, np.nan, np.nan, np.nan]})
    found = screen(short, ["c"], bootstrap=50).iloc[0]
    assert found["n"] == 2 and np.isnan(found["rho"]) and np.isnan(found["ci_low"]) and pd.isna(found["rank"])


def lane_change(heading_rad: float, offset_m: float = 3.5, speed_mps: float = 15.0) -> pd.DataFrame:
    """A cosine lane change of ``offset_m`` along a road pointing ``heading_rad`` off the x axis, from (100, -50)."""
    t = np.arange(600) / RATE_HZ
    s = speed_mps * t
    phase = np.clip((s - 0.3 * s[-1]) / (0.4 * s[-1]), 0.0, 1.0)
    d = offset_m / 2 * (1 - np.cos(np.pi * phase))
    local_psi = np.arctan(np.gradient(d, s))
    psi = heading_rad + local_psi
    yaw = np.gradient(psi, t)
    return pd.DataFrame(
        {
            "session_id": "s1",
            "run_id": "r1",
            "t_s": t,
            "vx_mps": speed_mps,
            "ay_mps2": speed_mps * yaw,
            "yaw_rate_radps": yaw,
            "x_m": 100 + s * np.cos(heading_rad) - d * np.sin(heading_rad),
            "y_m": -50 + s * np.sin(heading_rad) + d * np.cos(heading_rad),
            "psi_rad": psi,
            "ax_mps2": 0.0,
            "steer_rad": 0.2 * np.sin(2 * np.pi * 0.4 * t),
        }
    )


def test_lateral_offset_is_measured_across_the_initial_heading():
    run = lane_change(np.radians(30.0))
    found = candidates(as_samples([run]), FILTER, AGGREGATES).iloc[0]
    assert found["lateral_offset_m_peak_abs"] == pytest.approx(3.5, abs=1e-9)
    assert found["duration_s"] == pytest.approx(5.99)


def test_steer_rate_is_the_derivative_of_the_steering_angle():
    found = candidates(as_samples([lane_change(0.0)]), FILTER, AGGREGATES).iloc[0]
    assert found["steer_rate_radps_peak_abs"] == pytest.approx(0.2 * 2 * np.pi * 0.4, rel=1e-3)


def test_a_run_without_positions_has_no_lateral_offset():
    lost = lane_change(0.0).assign(run_id="r2", x_m=np.nan, y_m=np.nan)
    found = candidates(as_samples([lane_change(0.0), lost]), FILTER, AGGREGATES).set_index("run_id")
    assert found.loc["r1", "lateral_offset_m_peak_abs"] == pytest.approx(3.5)
    assert np.isnan(found.loc["r2", "lateral_offset_m_peak_abs"])
    unlogged = candidates(as_samples([lane_change(0.0).drop(columns=["x_m", "y_m", "psi_rad", "steer_rad"])]), FILTER, AGGREGATES).iloc[0]
    assert np.isnan(unlogged["lateral_offset_m_peak_abs"]) and np.isnan(unlogged["steer_rate_radps_peak_abs"])
    assert unlogged["ay_mps2"] > 0


def test_same_seed_same_intervals_other_seed_other_intervals(built, result):
    _, table = built
    pd.testing.assert_frame_equal(screen(table, list(CANDIDATES), seed=0), result)
    other = screen(table, list(CANDIDATES), seed=1)
    assert row(other, "all", "ax_mps2_peak_abs")["ci_low"] != row(result, "all", "ax_mps2_peak_abs")["ci_low"]
    assert row(other, "all", "ax_mps2_peak_abs")["rho"] == row(result, "all", "ax_mps2_peak_abs")["rho"]


def test_a_store_without_runs_asks_for_an_ingest(tmp_path):
    with pytest.raises(FileNotFoundError, match="drivefeel ingest"):
        screen_store(tmp_path, FILTER, AGGREGATES)


def test_format_table_lists_every_candidate_per_scope(result):
    text = format_table(result)
    blocks = text.split("\n\n")
    for scope in ("all", "turning", "obstacle_avoidance"):
        (block,) = [b for b in blocks if b.startswith(f"{scope}:")]
        assert all(candidate in block for candidate in CANDIDATES)
        assert block.count(" * ") == len(INDEX_COLUMNS)
    assert "[-1.000, -1.000]" in text


def test_as_json_is_plain_json(result):
    records = json.loads(json.dumps(as_json(result), allow_nan=False))
    assert len(records) == len(result)
    constant = next(r for r in records if r["scope"] == "turning" and r["candidate"] == "vx_mps")
    assert constant["rho"] is None and constant["rank"] is None and constant["in_model"] is True
