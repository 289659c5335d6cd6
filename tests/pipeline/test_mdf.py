"""MDF4 run files: resampling of multi-rate channel groups, unreadable files, and a real drive.

The synthetic files hold known functions of time, so the resampled values can be checked exactly
(linear functions) or within the error bound of linear interpolation (a slow sine).
"""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from asammdf import MDF, Signal

from fieldsim.closedform import questionnaire, session_document, write_session
from pipeline.ingest import ingest
from tests.support import REAL_LOG, REAL_LOG_CHANNELS, as_logged

# --------------------------------------------------------------------------- synthetic files

# Group A: speed (km/h) and steering wheel (deg) at 50 Hz over [0.25, 4.25] s.
# Group B: lateral acceleration and yaw rate at 200 Hz over [0.013, 3.513] s.
# The common span is therefore [0.25 (A starts), 3.513 (B ends)].
A_RATE, A_START, A_N = 50.0, 0.25, 201
B_RATE, B_START, B_N = 200.0, 0.013, 701
SPAN = (A_START, B_START + (B_N - 1) / B_RATE)


def speed_kmh(t):
    return 36.0 + 7.2 * t  # 10 + 2 t m/s


def ay_mps2(t):
    return 0.5 - 0.3 * t


def yaw_deg_s(t):
    return -4.0 + 3.0 * t


WHEEL_AMP_DEG, WHEEL_W = 30.0, 2 * math.pi * 0.2


def wheel_deg(t):
    return WHEEL_AMP_DEG * np.sin(WHEEL_W * t)


def group_a_times():
    return A_START + np.arange(A_N) / A_RATE


def group_b_times():
    return B_START + np.arange(B_N) / B_RATE


def write_mdf(path: Path, groups: list[list[Signal]]) -> None:
    mdf = MDF(version="4.10")
    for signals in groups:
        mdf.append(signals)
    mdf.save(path, overwrite=True)
    mdf.close()


def multirate_groups(speed_dtype=float) -> list[list[Signal]]:
    ta, tb = group_a_times(), group_b_times()
    return [
        [
            Signal(speed_kmh(ta).astype(speed_dtype), ta, name="Speed", unit="km/h"),
            Signal(wheel_deg(ta), ta, name="SteeringWheel", unit="deg"),
        ],
        [
            Signal(ay_mps2(tb), tb, name="AccY", unit="m/s^2"),
            Signal(yaw_deg_s(tb), tb, name="YawRate", unit="deg/s"),
        ],
    ]


MDF_CHANNELS = {
    "time": {"canonical": "t_s", "unit": "s"},
    "Speed": {"canonical": "vx_mps", "unit": "km/h"},
    "AccY": {"canonical": "ay_mps2", "unit": "m/s^2"},
    "YawRate": {"canonical": "yaw_rate_radps", "unit": "deg/s"},
    "SteeringWheel": {"canonical": "steering_wheel_rad", "unit": "deg"},
}


def mdf_document(session_id: str = "m1", n_runs: int = 1, channels: dict | None = None, resample_hz=None) -> dict:
    document = session_document(session_id, n_runs=n_runs)
    document["channels"] = {k: dict(v) for k, v in (channels or MDF_CHANNELS).items()}
    document["runs"] = [
        {
            "run_id": f"r{i}",
            "driver_id": f"d{i}",
            "file": f"runs/r{i}.mf4",
            "test": "obstacle_avoidance",
            "target_speed_kmh": 40.0,
            "obstacle_x_m": 50.0,
            "obstacle_width_m": 1.8,
            "lane_width_m": 3.5,
        }
        for i in range(1, n_runs + 1)
    ]
    if resample_hz is not None:
        document["logger"] = {"resample_hz": resample_hz}
    return document


def write_mdf_session(root: Path, document: dict, files: dict[str, list[list[Signal]] | bytes]) -> Path:
    """write_session writes CSV at the .mf4 paths; each run file is then overwritten."""
    folder = write_session(root, document, answers=questionnaire(document))
    for run in document["runs"]:
        content = files[run["run_id"]]
        path = folder / run["file"]
        if isinstance(content, bytes):
            path.write_bytes(content)
        else:
            write_mdf(path, content)
    return folder


def failures_of(result) -> list[str]:
    return [f.describe() for o in result.outcomes for f in o.failures]


def read_report(out: Path, session_id: str) -> dict:
    return json.loads((out / "quarantine" / session_id / "report.json").read_text(encoding="utf-8"))


# --------------------------------------------------------------------------- resampling


@pytest.mark.parametrize(("resample_hz", "expected_hz"), [(None, B_RATE), (100.0, 100.0), (320.0, 320.0), (75, 75.0)])
def test_multirate_mdf_is_resampled_onto_one_uniform_grid(tmp_path, resample_hz, expected_hz):
    document = mdf_document(resample_hz=resample_hz)
    write_mdf_session(tmp_path / "raw", document, {"r1": multirate_groups()})
    out = tmp_path / "out"

    result = ingest(tmp_path / "raw", out, as_logged())

    assert result.clean, failures_of(result)
    assert [o.status for o in result.outcomes] == ["ingested"]
    samples = pd.read_parquet(out / "samples" / "m1.parquet")
    t = samples["t_s"].to_numpy()

    # Uniform at the expected rate.
    np.testing.assert_allclose(np.diff(t), 1.0 / expected_hz, rtol=0, atol=1e-9)
    # Only the span every channel covers: starts where the late group starts, ends no later than
    # the early group ends, and misses less than one interval of it.
    start, end = SPAN
    assert t[0] == pytest.approx(start, abs=1e-12)
    assert t[-1] <= end + 1e-9
    assert t[-1] > end - 1.0 / expected_hz
    assert len(t) == math.floor((end - start) * expected_hz + 1e-9) + 1

    # Linear functions are interpolated exactly.
    np.testing.assert_allclose(samples["vx_mps"], speed_kmh(t) / 3.6, rtol=0, atol=1e-9)
    np.testing.assert_allclose(samples["vx_mps"], 10.0 + 2.0 * t, rtol=0, atol=1e-9)
    np.testing.assert_allclose(samples["ay_mps2"], ay_mps2(t), rtol=0, atol=1e-9)
    np.testing.assert_allclose(samples["yaw_rate_radps"], np.radians(yaw_deg_s(t)), rtol=0, atol=1e-9)
    # The sine within the bound of linear interpolation, |f''| h^2 / 8, at the 50 Hz source.
    bound = np.radians(WHEEL_AMP_DEG) * WHEEL_W**2 / A_RATE**2 / 8
    error = np.abs(samples["steering_wheel_rad"].to_numpy() - np.radians(wheel_deg(t)))
    assert error.max() <= bound * 1.001 + 1e-12
    assert bound < 1e-4  # "tight": well below a tenth of a milliradian

    assert not samples["interpolated"].any()
    assert set(samples["run_id"]) == {"r1"}
    runs = pd.read_parquet(out / "sessions.parquet")
    assert runs["n_samples"].tolist() == [len(t)]
    assert runs["sample_rate_hz"].iloc[0] == pytest.approx(expected_hz, rel=1e-9)
    assert runs["duration_s"].iloc[0] == pytest.approx(t[-1] - t[0], abs=1e-12)


def test_master_time_in_ms_is_converted_like_any_channel(tmp_path):
    """The master is seconds in the file; a map declaring ms must still give t_s in seconds."""
    channels = {**MDF_CHANNELS, "time": {"canonical": "t_s", "unit": "ms"}}
    write_mdf_session(tmp_path / "raw", mdf_document(channels=channels), {"r1": multirate_groups()})
    out = tmp_path / "out"
    result = ingest(tmp_path / "raw", out, as_logged())
    assert result.clean, failures_of(result)
    t = pd.read_parquet(out / "samples" / "m1.parquet")["t_s"].to_numpy()
    assert t[0] == pytest.approx(SPAN[0], abs=1e-12)
    np.testing.assert_allclose(np.diff(t), 1.0 / B_RATE, rtol=0, atol=1e-9)


def test_channel_absent_from_the_mdf_quarantines_the_run(tmp_path):
    channels = {k: v for k, v in MDF_CHANNELS.items() if k != "YawRate"}
    channels["GyroZ"] = {"canonical": "yaw_rate_radps", "unit": "rad/s"}
    folder = write_mdf_session(tmp_path / "raw", mdf_document(channels=channels), {"r1": multirate_groups()})
    out = tmp_path / "out"
    result = ingest(tmp_path / "raw", out, as_logged())
    assert [o.status for o in result.outcomes] == ["quarantined"]
    failures = read_report(out, "m1")["failures"]
    assert {(f["rule"], f["column"], f["file"], f["run_id"]) for f in failures} == {
        ("required_column", "GyroZ", (folder / "runs/r1.mf4").as_posix(), "r1")
    }
    assert not (out / "samples" / "m1.parquet").exists()


def test_integer_channel_is_interpolated_linearly(tmp_path):
    ta = group_a_times()
    groups = multirate_groups()
    # Speed in whole km/h, one step per sample: 36, 37, 38 ... a linear function of time.
    groups[0][0] = Signal(np.arange(36, 36 + A_N, dtype=np.int16), ta, name="Speed", unit="km/h")
    write_mdf_session(tmp_path / "raw", mdf_document(), {"r1": groups})
    out = tmp_path / "out"
    result = ingest(tmp_path / "raw", out, as_logged())
    assert result.clean, failures_of(result)
    samples = pd.read_parquet(out / "samples" / "m1.parquet")
    t = samples["t_s"].to_numpy()
    expected_kmh = 36.0 + (t - A_START) * A_RATE
    np.testing.assert_allclose(samples["vx_mps"] * 3.6, expected_kmh, rtol=0, atol=1e-6)


def with_group_a_lost(start_s: float, end_s: float) -> list[list[Signal]]:
    """The multi-rate groups with group A's samples strictly between the two times lost."""
    groups = multirate_groups()
    ta = group_a_times()
    keep = (ta <= start_s) | (ta >= end_s)
    groups[0] = [
        Signal(speed_kmh(ta[keep]), ta[keep], name="Speed", unit="km/h"),
        Signal(wheel_deg(ta[keep]), ta[keep], name="SteeringWheel", unit="deg"),
    ]
    return groups


def test_dropout_in_an_mdf_channel_is_not_bridged_silently(tmp_path):
    groups = with_group_a_lost(1.49, 2.51)  # one second of speed lost
    write_mdf_session(tmp_path / "raw", mdf_document(), {"r1": groups})
    out = tmp_path / "out"
    result = ingest(tmp_path / "raw", out, as_logged())
    assert not result.clean
    assert "max_gap" in {f.rule for o in result.outcomes for f in o.failures}


# --------------------------------------------------------------------------- unreadable files


def _not_mdf(kind: str, tmp_path: Path) -> bytes:
    if kind == "random":
        return np.random.default_rng(7).bytes(8192)
    if kind == "empty":
        return b""
    valid = tmp_path / "valid.mf4"
    write_mdf(valid, multirate_groups())
    return valid.read_bytes()[:3000]  # a truncated MDF: a valid header, then nothing


# asammdf's MDF4.__del__ trips over a half-built object after a truncated file; that noise is its own.
@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")
@pytest.mark.parametrize("kind", ["random", "empty", "truncated"])
def test_file_that_is_not_mdf_is_quarantined_as_unreadable(tmp_path, kind):
    document = mdf_document(n_runs=2)
    folder = write_mdf_session(tmp_path / "raw", document, {"r1": multirate_groups(), "r2": _not_mdf(kind, tmp_path)})
    out = tmp_path / "out"

    result = ingest(tmp_path / "raw", out, as_logged())

    (outcome,) = result.outcomes
    assert outcome.status == "partial"
    assert (outcome.runs_ingested, outcome.runs_quarantined) == (1, 1)
    assert result.quarantined_sessions == ["m1"]
    report = read_report(out, "m1")
    assert report["quarantined_runs"] == ["r2"]
    assert [(f["rule"], f["file"], f.get("run_id")) for f in report["failures"]] == [
        ("readable", (folder / "runs/r2.mf4").as_posix(), "r2")
    ]
    assert report["failures"][0]["message"].startswith("cannot be read")
    held = report["quarantined_questionnaire_rows"]
    assert [row["run_id"] for row in held] == ["r2"]
    samples = pd.read_parquet(out / "samples" / "m1.parquet")
    assert set(samples["run_id"]) == {"r1"}
    assert pd.read_parquet(out / "questionnaire.parquet")["run_id"].tolist() == ["r1"]


def test_session_of_only_unreadable_mdf_is_quarantined(tmp_path):
    raw_root = tmp_path / "raw"
    write_mdf_session(raw_root, mdf_document("m1"), {"r1": np.random.default_rng(3).bytes(1000)})
    write_mdf_session(raw_root, mdf_document("m2"), {"r1": multirate_groups()})  # processed after m1
    out = tmp_path / "out"
    result = ingest(raw_root, out, as_logged())
    assert [(o.session_id, o.status) for o in result.outcomes] == [("m1", "quarantined"), ("m2", "ingested")]
    assert [f["rule"] for f in read_report(out, "m1")["failures"]] == ["readable"]
    assert not (out / "samples" / "m1.parquet").exists()
    assert (out / "samples" / "m2.parquet").exists()


# --------------------------------------------------------------------------- a real drive

REAL_CHANNELS = {**REAL_LOG_CHANNELS, "CAN.steering_angle": {"canonical": "steering_wheel_rad", "unit": "deg"}}


def moving_average(x: np.ndarray, n: int) -> np.ndarray:
    return np.convolve(x, np.ones(n) / n, mode="valid")


@pytest.fixture
def real_log() -> Path:
    if not REAL_LOG.is_file():
        pytest.skip(f"the real MDF log is not available at {REAL_LOG} (../shared/data is absent)")
    return REAL_LOG


def test_real_comma2k19_drive_ingests_in_iso_axes(tmp_path, real_log):
    document = mdf_document("comma", channels=REAL_CHANNELS)
    document["simulated"] = False
    document["track"] = "public highway"
    document["runs"][0] |= {"file": "runs/segment40.mf4", "target_speed_kmh": 100.0}
    folder = write_session(tmp_path / "raw", document, answers=questionnaire(document))
    copy = folder / "runs" / "segment40.mf4"
    shutil.copyfile(real_log, copy)  # a copy inside the session: links out of the folder are refused
    out = tmp_path / "out"

    result = ingest(tmp_path / "raw", out, as_logged())

    assert result.clean, failures_of(result)
    assert [o.status for o in result.outcomes] == ["ingested"]
    samples = pd.read_parquet(out / "samples" / "comma.parquet")
    runs = pd.read_parquet(out / "sessions.parquet")
    t = samples["t_s"].to_numpy()

    # ~60 s at the IMU's ~104 Hz, the fastest mapped channel, on a uniform grid.
    assert 59.0 < t[-1] - t[0] <= 60.0
    rate = 1.0 / np.diff(t)
    assert 100.0 < rate.mean() < 110.0
    np.testing.assert_allclose(rate, rate[0], rtol=1e-6)
    assert runs["sample_rate_hz"].iloc[0] == pytest.approx(rate[0], rel=1e-6)
    assert abs(len(t) - 60.0 * rate[0]) < 10
    assert runs["source_file"].tolist() == ["comma/runs/segment40.mf4"]

    vx = samples["vx_mps"].to_numpy()
    ay = samples["ay_mps2"].to_numpy()
    yaw = samples["yaw_rate_radps"].to_numpy()
    wheel = samples["steering_wheel_rad"].to_numpy()
    for column in ("vx_mps", "ay_mps2", "yaw_rate_radps", "ax_mps2", "steering_wheel_rad"):
        assert np.isfinite(samples[column]).all(), column
    # CAN frames arrive with jitter (intervals up to 2.4x the median here); only an interval over
    # RunLogRules.mdf_dropout_factor (3x) is a dropout whose grid points count as filled.
    filled = samples["interpolated"].to_numpy()
    assert not filled.any()

    assert (vx >= 0).all() and (vx <= 70).all()
    assert np.median(vx) > 10.0  # highway
    assert np.abs(ay).max() < 15.0
    assert np.abs(yaw).max() < 2.5
    assert np.abs(wheel).max() < math.radians(90)  # degrees became radians: a highway wheel angle

    # The canonical values are the file's, converted and sign-flipped, at the new timestamps.
    mdf = MDF(copy)
    try:
        for raw, canonical, factor in [
            ("CAN.speed", "vx_mps", 1.0),
            ("IMU.acc_y", "ay_mps2", -1.0),
            ("IMU.gyro_z", "yaw_rate_radps", -1.0),
            ("IMU.acc_x", "ax_mps2", 1.0),
            ("CAN.steering_angle", "steering_wheel_rad", math.pi / 180),
        ]:
            signal = mdf.get(raw)
            assert signal.timestamps[0] <= t[0] and t[-1] <= signal.timestamps[-1], raw
            expected = factor * np.interp(t, signal.timestamps, signal.samples.astype(float))
            np.testing.assert_allclose(samples[canonical], expected, rtol=0, atol=1e-9, err_msg=raw)
    finally:
        mdf.close()

    # ISO 8855 after the flips: a left turn has positive yaw rate and positive (leftward) lateral
    # acceleration, so ay follows vx * yaw_rate (low-passed over one second to calm the IMU).
    n = int(round(rate[0]))
    corr = np.corrcoef(moving_average(ay, n), moving_average(vx * yaw, n))[0, 1]
    assert corr > 0.5, corr
    # The steering wheel (positive left) turns with the ISO yaw rate.
    corr_wheel = np.corrcoef(moving_average(wheel, n), moving_average(yaw, n))[0, 1]
    assert corr_wheel > 0.5, corr_wheel


# --------------------------------------------------------------------------- units and dropouts


def test_unit_stated_in_the_file_must_match_the_declaration(tmp_path):
    channels = {**MDF_CHANNELS, "Speed": {"canonical": "vx_mps", "unit": "m/s"}}  # the file says km/h
    folder = write_mdf_session(tmp_path / "raw", mdf_document(channels=channels), {"r1": multirate_groups()})
    out = tmp_path / "out"
    result = ingest(tmp_path / "raw", out, as_logged())
    assert [o.status for o in result.outcomes] == ["quarantined"]
    (failure,) = read_report(out, "m1")["failures"]
    assert failure["rule"] == "unit_matches_file"
    assert (failure["file"], failure["column"], failure["value"]) == ((folder / "runs/r1.mf4").as_posix(), "Speed", "km/h")


def test_short_mdf_dropout_is_filled_and_flagged(tmp_path):
    groups = with_group_a_lost(1.49, 1.59)  # four 50 Hz samples lost: an interval of 0.1 s, 5x the period
    write_mdf_session(tmp_path / "raw", mdf_document(), {"r1": groups})
    out = tmp_path / "out"
    result = ingest(tmp_path / "raw", out, as_logged())
    assert result.clean, failures_of(result)
    samples = pd.read_parquet(out / "samples" / "m1.parquet")
    filled = samples["interpolated"].to_numpy()
    inside = (samples["t_s"] > 1.48) & (samples["t_s"] < 1.60)
    assert filled[inside.to_numpy()].any() and not filled[~inside.to_numpy()].any()
    # The speed ramp is linear, so filling it linearly across the dropout restores it.
    np.testing.assert_allclose(samples["vx_mps"] * 3.6, speed_kmh(samples["t_s"]), atol=1e-9)
