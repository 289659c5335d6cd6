"""Runs cut from one continuous log: by ``start_s``/``end_s`` or by an event channel's value.

A cut run keeps the log's own time base (t_s is not restarted at 0), and its failures name the
log's rows, so a sample can be found in the log by its time or its row. The log is read once,
however many runs share it.
"""

from __future__ import annotations

import json
import shutil

import numpy as np
import pandas as pd
import pytest
from asammdf import MDF, Signal

import pipeline.ingest
from fieldsim import closedform
from pipeline.ingest import ingest
from tests.support import REAL_LOG

RATE_HZ = 100.0
#: Three runs of one 18 s log, 6 s each: where each lies in the log.
WINDOWS = {"r1": (0.0, 6.0), "r2": (6.0, 12.0), "r3": (12.0, 18.0)}


def continuous_log() -> pd.DataFrame:
    """The closed-form session's three runs logged one after the other, with a Marker channel
    that holds the run's number while it lasts (1, 2, 3)."""
    document = closedform.session_document()
    pieces = []
    for i, run in enumerate(document["runs"]):
        piece = closedform.run_signals(run["test"], run["target_speed_kmh"], rate_hz=RATE_HZ, seed=i)
        piece["Time"] = piece["Time"] + WINDOWS[run["run_id"]][0]
        piece["Marker"] = i + 1
        pieces.append(piece)
    return pd.concat(pieces, ignore_index=True)


def cut_document(**keys_by_run) -> dict:
    """The closed-form session document with every run in runs/log.csv and the given window keys."""
    document = closedform.session_document()
    for run in document["runs"]:
        run["file"] = "runs/log.csv"
        run.update(keys_by_run.get(run["run_id"], {}))
    return document


def ingest_log(tmp_path, document: dict, log: pd.DataFrame | None = None):
    raw, out = tmp_path / "raw", tmp_path / "out"
    raw.mkdir(exist_ok=True)
    folder = closedform.write_session(raw, document, folder_name="s1")
    (continuous_log() if log is None else log).to_csv(folder / "runs" / "log.csv", index=False)
    return ingest(raw, out), out


def report(out) -> dict:
    return json.loads((out / "quarantine" / "s1" / "report.json").read_text())


def failures_of(result) -> list[str]:
    return [f.describe() for o in result.outcomes for f in o.failures]


by_time = {r: {"start_s": a, "end_s": b} for r, (a, b) in WINDOWS.items()}
by_event = {r: {"event_channel": "Marker", "event_value": k} for k, r in enumerate(WINDOWS, 1)}


@pytest.mark.parametrize("windows", [by_time, by_event], ids=["start_end", "event"])
def test_one_log_cut_into_three_runs(tmp_path, windows):
    result, out = ingest_log(tmp_path, cut_document(**windows))
    assert result.clean, failures_of(result)
    samples = pd.read_parquet(out / "samples" / "s1.parquet")
    log = continuous_log()
    for run_id, (start, end) in WINDOWS.items():
        run = samples[samples["run_id"] == run_id]
        expected = log[(log["Time"] >= start) & (log["Time"] < end)]
        # The log's own time base: the second run starts at 6 s, not at 0.
        np.testing.assert_allclose(run["t_s"], expected["Time"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(run["vx_mps"], expected["VehicleSpeed"] / 3.6, rtol=0, atol=1e-12)
    sessions = pd.read_parquet(out / "sessions.parquet")
    assert sessions["n_samples"].tolist() == [600, 600, 600]
    assert sessions["source_file"].tolist() == ["s1/runs/log.csv"] * 3


def test_a_failure_in_a_cut_run_names_the_logs_row(tmp_path):
    log = continuous_log()
    log.loc[700, "AccY"] = 5.0  # 49 m/s^2, in the second run; row 701 of the log
    result, out = ingest_log(tmp_path, cut_document(**by_time), log)
    (failure,) = report(out)["failures"]
    assert (failure["rule"], failure["run_id"], failure["row"], failure["column"]) == ("lateral_acceleration_range", "r2", 701, "AccY")
    assert failure["time_s"] == pytest.approx(7.0)
    assert result.outcomes[0].runs_ingested == 2


def test_a_window_may_leave_out_either_end(tmp_path):
    windows = {"r1": {"end_s": 6.0}, "r2": {"start_s": 6.0, "end_s": 12.0}, "r3": {"start_s": 12.0}}
    result, out = ingest_log(tmp_path, cut_document(**windows))
    assert result.clean, failures_of(result)
    assert pd.read_parquet(out / "sessions.parquet")["n_samples"].tolist() == [600, 600, 600]


def test_a_shared_log_is_read_once(tmp_path, monkeypatch):
    reads = []
    real_read = pipeline.ingest._read_table

    def counting(file, *args):
        reads.append(file)
        return real_read(file, *args)

    monkeypatch.setattr(pipeline.ingest, "_read_table", counting)
    result, _ = ingest_log(tmp_path, cut_document(**by_time))
    assert result.clean, failures_of(result)
    assert reads == ["runs/log.csv"]


def entry_failure(out, rule: str) -> list[tuple]:
    return [(f["run_id"], f["column"], f["row"], f.get("value")) for f in report(out)["failures"] if f["rule"] == rule]


def test_overlapping_windows_keep_both_runs_out(tmp_path):
    windows = {**by_time, "r2": {"start_s": 5.0, "end_s": 12.0}}
    result, out = ingest_log(tmp_path, cut_document(**windows))
    assert entry_failure(out, "windows_disjoint") == [("r1", "start_s", 1, 0.0), ("r2", "start_s", 2, 5.0)]
    message = next(f["message"] for f in report(out)["failures"] if f["run_id"] == "r2")
    assert "runs/log.csv" in message and "run r1 (entry 1, 0-5.99 s)" in message and "5-11.99 s" in message
    assert result.outcomes[0].runs_ingested == 1


def test_a_whole_file_run_overlaps_every_window_of_it(tmp_path):
    windows = {**by_time, "r3": {}}  # r3 is the whole log, r1 and r2 windows of it
    result, out = ingest_log(tmp_path, cut_document(**windows))
    assert sorted(f["run_id"] for f in report(out)["failures"] if f["rule"] == "windows_disjoint") == ["r1", "r2", "r3"]
    assert result.outcomes[0].runs_ingested == 0


@pytest.mark.parametrize(
    "keys, rule, column, value, says",
    [
        ({"start_s": 12.0, "end_s": 25.0}, "window_inside_log", "end_s", 25.0, "spans 0 to 17.99 s"),
        ({"start_s": 30.0, "end_s": 40.0}, "window_inside_log", "start_s", 30.0, "outside the log"),
        ({"start_s": 12.001, "end_s": 12.005}, "window_not_empty", "start_s", 12.001, "no sample"),
        ({"event_channel": "Marker", "event_value": 4}, "window_not_empty", "event_value", 4, "never equals 4"),
        ({"event_channel": "Lap", "event_value": 3}, "required_column", "event_channel", "Lap", "not in"),
    ],
)
def test_a_window_the_log_cannot_give(tmp_path, keys, rule, column, value, says):
    result, out = ingest_log(tmp_path, cut_document(**{**by_time, "r3": keys}))
    (failure,) = report(out)["failures"]
    assert (failure["rule"], failure["column"], failure["row"], failure.get("value"), failure["run_id"]) == (rule, column, 3, value, "r3")
    assert failure["file"].endswith("s1/session.toml") and says in failure["message"]
    assert result.outcomes[0].runs_ingested == 2


def test_an_event_value_in_two_spans(tmp_path):
    log = continuous_log()
    log.loc[1790:1799, "Marker"] = 1  # the first run's marker again, at the end of the third
    result, out = ingest_log(tmp_path, cut_document(**by_event), log)
    failures = report(out)["failures"]
    assert [(f["rule"], f["run_id"]) for f in failures] == [("event_span", "r1")]
    assert "2 separate spans" in failures[0]["message"] and "0-5.99 s, 17.9-17.99 s" in failures[0]["message"]


@pytest.mark.parametrize(
    "keys, rule, column",
    [
        ({"start_s": 6.0, "end_s": 6.0}, "window_order", "end_s"),
        ({"start_s": 6.0, "end_s": 2.0}, "window_order", "end_s"),
        ({"start_s": "6 s"}, "window_number", "start_s"),
        ({"start_s": 6.0, "event_channel": "Marker", "event_value": 2}, "window_keys", "event_channel"),
        ({"event_value": 2}, "window_keys", "event_channel"),
    ],
)
def test_window_keys_in_session_toml(tmp_path, keys, rule, column):
    result, out = ingest_log(tmp_path, cut_document(**{**by_time, "r2": keys}))
    (failure,) = report(out)["failures"]
    assert (failure["rule"], failure["column"], failure["row"], failure["run_id"]) == (rule, column, 2, "r2")
    assert result.outcomes[0].runs_ingested == 2


def write_marked_mdf(path, log: pd.DataFrame) -> None:
    """The continuous log as MDF4: the signals at 100 Hz, the marker logged only when it changes."""
    t = log["Time"].to_numpy()
    changes = np.flatnonzero(np.r_[True, np.diff(log["Marker"].to_numpy()) != 0])
    mdf = MDF(version="4.10")
    mdf.append([Signal(log[c].to_numpy(), t, name=c, unit=u) for c, u in (("VehicleSpeed", "km/h"), ("AccY", "g"), ("YawRate", "deg/s"))])
    mdf.append([Signal(log["Marker"].to_numpy()[changes].astype(np.uint8), t[changes], name="Marker")])
    mdf.save(path, overwrite=True)
    mdf.close()


def test_mdf_log_cut_by_a_marker_logged_on_change(tmp_path):
    document = cut_document(**by_event)
    document["channels"] = {k: v for k, v in document["channels"].items() if k in ("Time", "VehicleSpeed", "AccY", "YawRate")}
    for run in document["runs"]:
        run["file"] = "runs/log.mf4"
    raw = tmp_path / "raw"
    raw.mkdir()
    folder = closedform.write_session(raw, document, folder_name="s1")
    write_marked_mdf(folder / "runs" / "log.mf4", continuous_log())
    result = ingest(raw, tmp_path / "out")
    assert result.clean, failures_of(result)
    samples = pd.read_parquet(tmp_path / "out" / "samples" / "s1.parquet")
    spans = samples.groupby("run_id", observed=True)["t_s"].agg(["min", "max", "size"])
    # The marker holds its value until it changes: each run is its 6 s of the log.
    np.testing.assert_allclose(spans["min"], [0.0, 6.0, 12.0], atol=1e-9)
    np.testing.assert_allclose(spans["max"], [5.99, 11.99, 17.99], atol=1e-9)


def test_real_log_cut_into_three_runs(tmp_path):
    if not REAL_LOG.is_file():
        pytest.skip(f"the real MDF log is not available at {REAL_LOG} (../shared/data is absent)")
    document = closedform.session_document("comma")
    document["channels"] = {
        "time": {"canonical": "t_s", "unit": "s"},
        "CAN.speed": {"canonical": "vx_mps", "unit": "m/s"},
        "IMU.acc_y": {"canonical": "ay_mps2", "unit": "m/s^2", "sign": -1},
        "IMU.gyro_z": {"canonical": "yaw_rate_radps", "unit": "rad/s", "sign": -1},
    }
    for run, (start, end) in zip(document["runs"], [(None, 20.0), (20.0, 40.0), (40.0, None)]):
        # a highway drive is neither test: declared as obstacle runs at its own speed (60 km/h)
        run.pop("curve_radius_m", None)
        run.update({"test": "obstacle_avoidance", "obstacle_x_m": 50.0, "obstacle_width_m": 1.8, "lane_width_m": 3.5})
        run.update({"file": "runs/segment40.mf4", "target_speed_kmh": 60.0} | ({"start_s": start} if start is not None else {}) | ({"end_s": end} if end is not None else {}))
    raw = tmp_path / "raw"
    raw.mkdir()
    folder = closedform.write_session(raw, document)
    shutil.copyfile(REAL_LOG, folder / "runs" / "segment40.mf4")  # a copy in the temporary session, never in the repo
    result = ingest(raw, tmp_path / "out")
    assert result.clean, failures_of(result)
    samples = pd.read_parquet(tmp_path / "out" / "samples" / "comma.parquet")
    spans = samples.groupby("run_id", observed=True)["t_s"].agg(["min", "max"])
    assert spans.loc["r1", "max"] < 20.0 <= spans.loc["r2", "min"] and spans.loc["r2", "max"] < 40.0 <= spans.loc["r3", "min"]
    # Together the three runs are the whole log: no sample lost or taken twice at the cuts.
    step = np.diff(samples["t_s"].to_numpy())
    np.testing.assert_allclose(step, step[0], rtol=1e-6)
