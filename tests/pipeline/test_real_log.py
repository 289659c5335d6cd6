"""The real comma2k19 highway log with conditioning on: the measured table of
``docs/data-format.md`` ("Signal conditioning"), the flipped-sign copy caught, the mounting
declared instead of sign flips. The log stays in ../shared/data; each test copies it into its
own temporary session folder."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from fieldsim.closedform import questionnaire, session_document, write_session
from pipeline.ingest import ingest
from tests.support import REAL_LOG, REAL_LOG_CHANNELS, REPO, as_logged

CHANNELS = REAL_LOG_CHANNELS


@pytest.fixture
def real_log() -> Path:
    if not REAL_LOG.is_file():
        pytest.skip(f"the real MDF log is not available at {REAL_LOG} (../shared/data is absent)")
    return REAL_LOG


def ingest_real(root: Path, real_log: Path, channels=CHANNELS, logger=None, settings=None):
    document = session_document("comma", n_runs=1)
    document["simulated"] = False
    document["track"] = "public highway"
    document["channels"] = {k: dict(v) for k, v in channels.items()}
    document["runs"] = [{"run_id": "r1", "driver_id": "d1", "test": "obstacle_avoidance", "file": "runs/segment40.mf4", "target_speed_kmh": 60.0, "obstacle_x_m": 50.0, "obstacle_width_m": 1.8, "lane_width_m": 3.5}]
    if logger is not None:
        document["logger"] = logger
    folder = write_session(root / "raw", document, answers=questionnaire(document))
    shutil.copyfile(real_log, folder / "runs" / "segment40.mf4")  # inside the session: links out are refused
    result = ingest(root / "raw", root / "out", *([settings] if settings is not None else []))
    samples = root / "out" / "samples" / "comma.parquet"
    return result, (pd.read_parquet(samples) if samples.exists() else None)


def peaks(samples: pd.DataFrame) -> dict[str, float]:
    return {
        "ay": float(samples["ay_mps2"].abs().max()),
        "vx_r": float((samples["vx_mps"] * samples["yaw_rate_radps"]).abs().max()),
        "jerk": float(samples["lateral_jerk_mps3"].abs().max()),
        "yaw_acc": float(samples["yaw_acc_radps2"].abs().max()),
    }


def documented_table() -> dict[str, tuple[float, float]]:
    """The "Signal conditioning" table of docs/data-format.md: each row's raw and conditioned value."""
    text = (REPO / "docs" / "data-format.md").read_text(encoding="utf-8")
    section = text[text.index("## Signal conditioning") :]
    rows = re.findall(r"^\| peak ([^|]+?) \| ([0-9.]+) \| ([0-9.]+) \|", section, flags=re.M)
    return {name.strip(): (float(raw), float(done)) for name, raw, done in rows}


def test_conditioning_brings_the_real_logs_peak_lateral_acceleration_to_that_of_its_path(tmp_path, real_log):
    raw_result, raw = ingest_real(tmp_path / "raw", real_log, settings=as_logged())
    result, conditioned = ingest_real(tmp_path / "conditioned", real_log)
    assert raw_result.clean and result.clean, [f.describe() for o in result.outcomes for f in o.failures]
    assert result.outcomes[0].warnings == []
    before, after = peaks(raw), peaks(conditioned)

    # Raw, the IMU's vibration is the peak: five times v_x·r's. Conditioned, within 20 % of it.
    assert before["ay"] > 4 * before["vx_r"]
    assert abs(after["ay"] - before["vx_r"]) < 0.2 * before["vx_r"]
    assert after["jerk"] < before["jerk"] / 5  # the raw jerk is the vibration's, differentiated
    # the speed stays as logged, the mean lateral acceleration (a path's, not noise) too
    np.testing.assert_array_equal(conditioned["vx_mps"], raw["vx_mps"])
    assert conditioned["ay_mps2"].mean() == pytest.approx(raw["ay_mps2"].mean(), abs=0.005)

    # the documented table is this measurement
    table = documented_table()
    assert table == {
        "lateral acceleration a_y (m/s²)": (round(before["ay"], 2), round(after["ay"], 2)),
        "v_x·r (m/s²)": (round(before["vx_r"], 2), round(after["vx_r"], 2)),
        "lateral jerk (m/s³)": (round(before["jerk"], 1), round(after["jerk"], 1)),
        "yaw acceleration (rad/s²)": (round(before["yaw_acc"], 2), round(after["yaw_acc"], 2)),
    }


def test_the_real_log_with_a_flipped_lateral_acceleration_is_caught(tmp_path, real_log):
    flipped = {k: dict(v) for k, v in CHANNELS.items()}
    del flipped["IMU.acc_y"]["sign"]  # the sensor's y points right: now a_y is positive to the right
    result, samples = ingest_real(tmp_path, real_log, flipped)
    assert result.outcomes[0].status == "quarantined" and samples is None
    failure = next(f for f in result.outcomes[0].failures if f.rule == "ay_matches_vx_r")
    assert failure.column == "IMU.acc_y" and failure.value < -0.5
    assert "sign is flipped" in failure.message


def test_the_real_logs_sensor_frame_declared_as_a_mounting_gives_the_same_samples(tmp_path, real_log):
    _, with_signs = ingest_real(tmp_path / "signs", real_log)
    unsigned = {k: {key: value for key, value in v.items() if key != "sign"} for k, v in CHANNELS.items()}
    result, mounted = ingest_real(tmp_path / "mounted", real_log, unsigned, logger={"imu_mounting_deg": {"roll": 180.0}})
    assert result.clean, [f.describe() for o in result.outcomes for f in o.failures]
    for column in ("ax_mps2", "ay_mps2", "yaw_rate_radps", "lateral_jerk_mps3", "yaw_acc_radps2"):
        np.testing.assert_allclose(mounted[column], with_signs[column], rtol=0, atol=1e-9, err_msg=column)
