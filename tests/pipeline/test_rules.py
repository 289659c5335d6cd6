"""One failing input per rule of the raw session format, and the exact failure it reports."""

from __future__ import annotations

import os

import numpy as np
import pandas as pd
import pytest

from fieldsim import closedform


def only(failures: list[dict]) -> dict:
    assert len(failures) == 1, failures
    return failures[0]


def ingest_with(store, document=None, answers=None, signals=None):
    document = document or closedform.session_document()
    folder = closedform.write_session(store.raw, document, answers, signals, folder_name="s1")
    return store.ingest(), folder


# --- session.toml: a session whose metadata is unusable is quarantined whole -------------------


def assert_session_quarantined(store, result):
    outcome = result.outcomes[0]
    assert outcome.status == "quarantined" and outcome.runs_ingested == 0
    assert not (store.out / "samples" / "s1.parquet").exists()
    assert store.report()["session_quarantined"] is True
    assert not result.clean


@pytest.mark.parametrize(
    "change, rule, column, value",
    [
        ({"track": None}, "required_column", "track", None),
        ({"trak": "x"}, "known_column", "trak", None),
        ({"session_id": "other"}, "matches_folder", "session_id", "other"),
        ({"date": "2026-13-01"}, "iso_date", "date", "2026-13-01"),
        ({"simulated": "yes"}, "boolean", "simulated", "yes"),
        ({"track": " "}, "text", "track", " "),
        ({"questionnaire": {"scale": [10, 1]}}, "scale", "questionnaire.scale", "[10, 1]"),
        ({"logger": {"resample_hz": -5}}, "positive", "logger.resample_hz", -5),
    ],
)
def test_session_fields(store, change, rule, column, value):
    document = closedform.session_document()
    for key, new in change.items():
        if new is None:
            del document[key]
        else:
            document[key] = new
    result, _ = ingest_with(store, document)
    assert_session_quarantined(store, result)
    failure = only(store.failures(rule=rule))
    assert failure["file"].endswith("s1/session.toml")
    assert failure["column"] == column
    assert failure.get("value") == value


def test_session_id_pattern(store):
    document = closedform.session_document("-s1")
    closedform.write_session(store.raw, document)
    store.ingest()
    failure = only(store.failures("-s1", "id_pattern"))
    assert failure["column"] == "session_id" and failure["value"] == "-s1"


def test_toml_syntax(store):
    folder = closedform.write_session(store.raw)
    (folder / "session.toml").write_text("session_id = 's1'\ndate = \n")
    result = store.ingest()
    assert_session_quarantined(store, result)
    failure = only(store.failures(rule="toml_syntax"))
    assert "line 2" in failure["message"]


def test_missing_session_toml(store):
    folder = closedform.write_session(store.raw)
    (folder / "session.toml").unlink()
    result = store.ingest()
    assert_session_quarantined(store, result)
    assert only(store.failures(rule="file_exists"))["file"].endswith("s1/session.toml")


@pytest.mark.parametrize(
    "change, rule, column, value",
    [
        ({"VehicleSpeed": {"canonical": "speed_mps", "unit": "m/s"}}, "known_signal", 'channels."VehicleSpeed".canonical', "speed_mps"),
        ({"PosX": {"canonical": "x_m", "unit": "m", "sign": 2}}, "sign", 'channels."PosX".sign', 2),
        ({"PosX": {"canonical": "x_m", "unit": "m", "scale": 0}}, "positive", 'channels."PosX".scale', 0),
        ({"PosX": {"canonical": "x_m", "unit": "m", "offset": 1}}, "known_column", 'channels."PosX".offset', None),
    ],
)
def test_channel_map(store, change, rule, column, value):
    document = closedform.session_document()
    document["channels"].update(change)
    result, _ = ingest_with(store, document)
    assert_session_quarantined(store, result)
    failure = only(store.failures(rule=rule))
    assert failure["column"] == column and failure.get("value") == value


def test_signal_mapped_twice(store):
    document = closedform.session_document()
    document["channels"]["Speed2"] = {"canonical": "vx_mps", "unit": "m/s"}
    result, _ = ingest_with(store, document)
    assert_session_quarantined(store, result)
    columns = {f["column"] for f in store.failures(rule="unique_signal")}
    assert columns == {'channels."VehicleSpeed".canonical', 'channels."Speed2".canonical'}


def test_required_signal_unmapped(store):
    document = closedform.session_document()
    del document["channels"]["YawRate"]
    result, _ = ingest_with(store, document)
    assert_session_quarantined(store, result)
    failure = only(store.failures(rule="required_signal"))
    assert "yaw_rate_radps" in failure["message"] and "value" not in failure  # the signal is what is missing, not found


def test_no_runs(store):
    document = closedform.session_document()
    document["runs"] = []
    result, _ = ingest_with(store, document, answers=closedform.questionnaire(closedform.session_document()).iloc[:0])
    assert_session_quarantined(store, result)
    assert only(store.failures(rule="structure"))["column"] == "runs"


# --- questionnaire.csv: file-level problems quarantine the session -------------------------------


def test_missing_questionnaire(store):
    folder = closedform.write_session(store.raw)
    (folder / "questionnaire.csv").unlink()
    result = store.ingest()
    assert_session_quarantined(store, result)
    assert only(store.failures(rule="file_exists"))["file"].endswith("s1/questionnaire.csv")


def test_questionnaire_columns(store):
    answers = closedform.questionnaire(closedform.session_document()).drop(columns="q5").assign(q6=1)
    result, _ = ingest_with(store, answers=answers)
    assert_session_quarantined(store, result)
    assert only(store.failures(rule="required_column"))["column"] == "q5"
    assert only(store.failures(rule="known_column"))["column"] == "q6"


# --- one run entry or one questionnaire row: that run is kept out, the rest goes in --------------


def assert_run_kept_out(store, result, run_id, ingested=2):
    outcome = result.outcomes[0]
    assert outcome.status == "partial"
    assert outcome.runs_ingested == ingested
    runs = pd.read_parquet(store.out / "sessions.parquet")
    assert run_id not in set(runs["run_id"]) and len(runs) == ingested
    answers = pd.read_parquet(store.out / "questionnaire.parquet")
    assert run_id not in set(answers["run_id"])
    samples = pd.read_parquet(store.out / "samples" / "s1.parquet")
    assert run_id not in set(samples["run_id"]) and samples["run_id"].nunique() == ingested
    report = store.report()
    assert run_id in report["quarantined_runs"]
    assert run_id in [row["run_id"] for row in report["quarantined_questionnaire_rows"]]


@pytest.mark.parametrize(
    "key, new, rule, value",
    [
        ("test", "slalom", "known_test", "slalom"),
        ("target_speed_kmh", 0, "positive", 0),
        ("target_speed_kmh", "fast", "positive", "fast"),
        ("driver_id", "d 2", "id_pattern", "d 2"),
        ("file", "runs/r2.txt", "file_format", "runs/r2.txt"),
        ("lane_width_m", -1.0, "test_geometry", -1.0),
        ("lane_width_m", None, "test_geometry", None),
        ("lanes", 2, "known_column", None),
    ],
)
def test_run_entry(store, key, new, rule, value):
    document = closedform.session_document()
    run = document["runs"][1]  # r2, an obstacle-avoidance run
    if new is None:
        del run[key]
    else:
        run[key] = new
    answers = closedform.questionnaire(document)
    if key == "driver_id":
        answers.loc[1, "driver_id"] = new
    result, _ = ingest_with(store, document, answers)
    assert_run_kept_out(store, result, "r2")
    failure = only([f for f in store.failures(rule=rule) if f["file"].endswith("s1/session.toml")])
    assert failure["row"] == 2
    assert failure["column"] == (key if rule != "known_column" else "lanes")
    assert failure.get("value") == value


def test_turning_run_needs_radius(store):
    document = closedform.session_document()
    del document["runs"][0]["curve_radius_m"]
    result, _ = ingest_with(store, document)
    assert_run_kept_out(store, result, "r1")
    failure = only(store.failures(rule="test_geometry"))
    assert failure["column"] == "curve_radius_m" and failure["row"] == 1


def test_run_id_pattern(store):
    document = closedform.session_document()
    document["runs"][2]["run_id"] = "r 3"
    answers = closedform.questionnaire(document)
    result, _ = ingest_with(store, document, answers)
    assert result.outcomes[0].runs_ingested == 2
    failures = {f["file"].rsplit("/", 1)[1]: f for f in store.failures(rule="id_pattern")}
    assert failures["session.toml"]["row"] == 3 and failures["session.toml"]["value"] == "r 3"
    assert failures["questionnaire.csv"]["row"] == 3 and failures["questionnaire.csv"]["column"] == "run_id"


def test_unique_run_ids(store):
    document = closedform.session_document(n_runs=4)
    document["runs"][3]["run_id"] = "r2"
    answers = closedform.questionnaire(document).drop_duplicates("run_id")
    result, _ = ingest_with(store, document, answers)
    assert result.outcomes[0].runs_ingested == 2
    assert sorted(f["row"] for f in store.failures(rule="unique_run_id")) == [2, 4]
    assert "r2" in store.report()["quarantined_runs"]


def test_run_without_questionnaire_row(store):
    document = closedform.session_document()
    answers = closedform.questionnaire(document).iloc[[0, 2]]
    result, _ = ingest_with(store, document, answers)
    assert result.outcomes[0].runs_ingested == 2
    failure = only(store.failures(rule="has_questionnaire_row"))
    assert failure["row"] == 2 and failure["value"] == "r2"


def test_missing_run_file(store):
    document = closedform.session_document()
    folder = closedform.write_session(store.raw, document)
    (folder / "runs" / "r2.csv").unlink()
    result = store.ingest()
    assert_run_kept_out(store, result, "r2")
    failure = only(store.failures(rule="file_exists"))
    assert failure["row"] == 2 and failure["value"] == "runs/r2.csv"


@pytest.mark.parametrize(
    "answer, rule",
    [("7.5", "answer_integer"), ("x", "answer_integer"), ("", "answer_integer"), ("11", "answer_on_scale"), ("0", "answer_on_scale")],
)
def test_answers(store, answer, rule):
    answers = closedform.questionnaire(closedform.session_document()).astype(object)
    answers.loc[1, "q3"] = answer
    result, _ = ingest_with(store, answers=answers)
    assert_run_kept_out(store, result, "r2")
    failure = only(store.failures(rule=rule))
    assert failure["file"].endswith("s1/questionnaire.csv")
    assert failure["column"] == "q3" and failure["row"] == 2 and failure["value"] == answer


def test_declared_scale(store):
    document = closedform.session_document()
    document["questionnaire"] = {"scale": [1, 5]}
    answers = closedform.questionnaire(document)
    answers[["q1", "q2", "q3", "q4", "q5"]] = 3
    answers.loc[0, "q1"] = 6
    result, _ = ingest_with(store, document, answers)
    assert_run_kept_out(store, result, "r1")
    assert only(store.failures(rule="answer_on_scale"))["value"] == "6"
    assert set(pd.read_parquet(store.out / "sessions.parquet")["scale_max"]) == {5}


def test_questionnaire_row_without_run(store):
    answers = closedform.questionnaire(closedform.session_document())
    answers = pd.concat([answers, answers.iloc[[0]].assign(run_id="r9")], ignore_index=True)
    result, _ = ingest_with(store, answers=answers)
    assert result.outcomes[0].runs_ingested == 3
    failure = only(store.failures(rule="has_run"))
    assert failure["row"] == 4 and failure["value"] == "r9"
    assert [row["run_id"] for row in store.report()["quarantined_questionnaire_rows"]] == ["r9"]


def test_two_questionnaire_rows_for_a_run(store):
    answers = closedform.questionnaire(closedform.session_document())
    answers = pd.concat([answers, answers.iloc[[1]]], ignore_index=True)
    result, _ = ingest_with(store, answers=answers)
    assert_run_kept_out(store, result, "r2")
    assert sorted(f["row"] for f in store.failures(rule="one_row_per_run")) == [2, 4]


def test_driver_matches_run(store):
    answers = closedform.questionnaire(closedform.session_document())
    answers.loc[1, "driver_id"] = "d7"
    result, _ = ingest_with(store, answers=answers)
    assert_run_kept_out(store, result, "r2")
    failure = only(store.failures(rule="driver_matches_run"))
    assert failure["row"] == 2 and failure["value"] == "d7"


# --- run files -----------------------------------------------------------------------------------


def broken_run(store, edit, run_id="r3"):
    """Ingest a session whose run ``run_id`` went through ``edit`` (a function of its frame)."""
    frame = closedform.run_signals("turning", 30.0)
    frame = edit(frame) if edit else frame
    result, _ = ingest_with(store, signals={run_id: frame})
    return result


def test_required_column_missing_from_file(store):
    result = broken_run(store, lambda f: f.drop(columns="YawRate"))
    assert_run_kept_out(store, result, "r3")
    failure = only(store.failures(rule="required_column"))
    assert failure["file"].endswith("s1/runs/r3.csv") and failure["column"] == "YawRate" and "row" not in failure


def test_optional_column_missing_from_file(store):
    result = broken_run(store, lambda f: f.drop(columns="PosX"))
    assert result.clean
    samples = pd.read_parquet(store.out / "samples" / "s1.parquet")
    assert samples.loc[samples["run_id"] == "r3", "x_m"].isna().all()
    assert samples.loc[samples["run_id"] == "r1", "x_m"].notna().all()


def test_numeric(store):
    def edit(f):
        f = f.astype({"AccY": object})
        f.loc[41, "AccY"] = "0.1g"
        return f

    result = broken_run(store, edit)
    assert_run_kept_out(store, result, "r3")
    failure = only(store.failures(rule="numeric"))
    assert failure["column"] == "AccY" and failure["row"] == 42 and failure["value"] == "0.1g"


def test_missing_time(store):
    def edit(f):
        f["Time"] = f["Time"].astype(object)
        f.loc[9, "Time"] = None
        return f

    result = broken_run(store, edit)
    assert_run_kept_out(store, result, "r3")
    failure = only(store.failures(rule="not_null"))
    assert failure["column"] == "Time" and failure["row"] == 10


def test_finite(store):
    def edit(f):
        f.loc[99, "YawRate"] = np.inf
        return f

    result = broken_run(store, edit)
    failure = only(store.failures(rule="finite"))
    assert failure["column"] == "YawRate" and failure["row"] == 100 and failure["value"] == "inf"
    assert failure["time_s"] == pytest.approx(0.99)
    assert not store.failures(rule="yaw_rate_range")
    assert_run_kept_out(store, result, "r3")


@pytest.mark.parametrize(
    "column, raw, rule, si",
    [
        ("VehicleSpeed", 260.0, "speed_range", 260 / 3.6),
        ("VehicleSpeed", -3.6, "speed_range", -1.0),
        ("AccY", 1.6, "lateral_acceleration_range", 1.6 * 9.80665),
        ("YawRate", -150.0, "yaw_rate_range", np.radians(-150.0)),
    ],
)
def test_physical_plausibility(store, column, raw, rule, si):
    def edit(f):
        f.loc[299, column] = raw
        return f

    result = broken_run(store, edit)
    assert_run_kept_out(store, result, "r3")
    failure = only(store.failures(rule=rule))
    assert failure["column"] == column and failure["row"] == 300
    assert failure["value"] == pytest.approx(raw) and failure["value_si"] == pytest.approx(si)
    assert failure["time_s"] == pytest.approx(2.99)


def test_many_failures_are_summarised(store):
    def edit(f):
        f["VehicleSpeed"] = 300.0
        return f

    broken_run(store, edit)
    failures = store.failures(rule="speed_range")
    assert len(failures) == 21
    summary = [f for f in failures if "row" not in f]
    assert len(summary) == 1 and summary[0]["message"].startswith("580 more rows")


def test_time_strictly_increasing(store):
    def edit(f):
        f.loc[200, "Time"] = f.loc[199, "Time"]
        return f

    result = broken_run(store, edit)
    assert_run_kept_out(store, result, "r3")
    failure = only(store.failures(rule="time_strictly_increasing"))
    assert failure["column"] == "Time" and failure["row"] == 201


def test_sample_jitter(store):
    def edit(f):
        f.loc[200, "Time"] = f.loc[199, "Time"] + 0.002
        return f

    result = broken_run(store, edit)
    assert_run_kept_out(store, result, "r3")
    failure = only(store.failures(rule="sample_jitter"))
    assert failure["column"] == "Time" and failure["row"] == 201


def test_min_sample_rate(store):
    slow = closedform.run_signals("turning", 30.0, rate_hz=10.0)
    result, _ = ingest_with(store, signals={"r3": slow})
    assert_run_kept_out(store, result, "r3")
    failure = only(store.failures(rule="min_sample_rate"))
    assert failure["column"] == "Time" and failure["value"] == pytest.approx(10.0)


def test_short_gaps_are_interpolated_and_counted(store):
    frame = closedform.run_signals("turning", 30.0)
    truth = frame.copy()
    frame.loc[100:109, "AccY"] = np.nan  # 10 samples = 0.1 s: the longest gap filled
    frame = frame.drop(index=range(300, 305))  # 5 lost rows: a time gap of 0.05 s
    result, _ = ingest_with(store, signals={"r3": frame})
    assert result.clean
    assert result.outcomes[0].interpolated_samples == 15
    samples = pd.read_parquet(store.out / "samples" / "s1.parquet")
    run = samples[samples["run_id"] == "r3"].reset_index(drop=True)
    assert len(run) == len(truth)
    assert np.allclose(run["t_s"], truth["Time"])
    assert run["interpolated"].sum() == 15
    assert run.loc[100:109, "interpolated"].all() and run.loc[300:304, "interpolated"].all()
    # Linear interpolation of a constant-yaw circle: close to the true values.
    assert np.allclose(run.loc[100:109, "ay_mps2"], truth.loc[100:109, "AccY"] * 9.80665, atol=0.05)
    runs = pd.read_parquet(store.out / "sessions.parquet").set_index("run_id")
    assert runs.loc["r3", "interpolated_samples"] == 15 and runs.loc["r1", "interpolated_samples"] == 0


def test_long_gap_of_missing_values(store):
    def edit(f):
        f.loc[100:110, "AccY"] = np.nan  # 11 samples = 0.11 s
        return f

    result = broken_run(store, edit)
    assert_run_kept_out(store, result, "r3")
    failure = only(store.failures(rule="max_gap"))
    assert failure["column"] == "AccY" and failure["row"] == 101
    assert failure["value"] == pytest.approx(0.11) and failure["time_s"] == pytest.approx(1.0)


def test_long_time_gap(store):
    result = broken_run(store, lambda f: f.drop(index=range(300, 320)))
    assert_run_kept_out(store, result, "r3")
    failure = only(store.failures(rule="max_gap"))
    assert failure["column"] == "Time" and failure["row"] == 301
    assert failure["value"] == pytest.approx(0.2) and failure["time_s"] == pytest.approx(3.2)


def test_unreadable_file(store):
    document = closedform.session_document()
    document["runs"][2]["file"] = "runs/r3.parquet"
    folder = closedform.write_session(store.raw, document)
    (folder / "runs" / "r3.parquet").write_bytes(b"PAR1 this is not parquet")
    result = store.ingest()
    assert_run_kept_out(store, result, "r3")
    assert only(store.failures(rule="readable"))["file"].endswith("s1/runs/r3.parquet")


def test_parquet_run_file(store):
    document = closedform.session_document()
    document["runs"][2]["file"] = "runs/r3.parquet"
    closedform.write_session(store.raw, document)
    assert store.ingest().clean
    samples = pd.read_parquet(store.out / "samples" / "s1.parquet")
    assert (samples["run_id"] == "r3").sum() == 600


def test_every_failure_in_one_pass(store):
    """Lazy validation: one ingest reports the failures of every file at once."""
    document = closedform.session_document(n_runs=4)
    document["runs"][0]["target_speed_kmh"] = -1
    answers = closedform.questionnaire(document).astype(object)
    answers.loc[1, "q1"] = "x"
    bad = closedform.run_signals("turning", 30.0)
    bad.loc[10, "VehicleSpeed"] = 999.0
    bad.loc[20, "YawRate"] = np.inf
    result, _ = ingest_with(store, document, answers, {"r3": bad})
    assert result.outcomes[0].runs_ingested == 1
    rules = {(f["rule"], f.get("run_id")) for f in store.failures()}
    assert rules == {("positive", "r1"), ("answer_integer", "r2"), ("speed_range", "r3"), ("finite", "r3")}


# --- paths: a run file must resolve inside its session folder -------------------------------------


@pytest.mark.parametrize("path", ["../s0/runs/r1.csv", "/etc/hostname", "runs/../../s0/runs/r1.csv"])
def test_path_traversal(store, path):
    closedform.write_session(store.raw, closedform.session_document("s0"))
    document = closedform.session_document()
    document["runs"][1]["file"] = path
    closedform.write_session(store.raw, document)
    result = store.ingest()
    outcome = {o.session_id: o for o in result.outcomes}["s1"]
    assert outcome.runs_ingested == 2
    failure = only(store.failures(rule="file_inside_session"))
    assert failure["row"] == 2 and failure["value"] == path


def test_symlink_leading_out(store, tmp_path):
    outside = tmp_path / "outside.csv"
    closedform.run_signals("obstacle_avoidance", 60.0).to_csv(outside, index=False)
    folder = closedform.write_session(store.raw)
    (folder / "runs" / "r2.csv").unlink()
    os.symlink(outside, folder / "runs" / "r2.csv")
    result = store.ingest()
    assert result.outcomes[0].runs_ingested == 2
    assert only(store.failures(rule="file_inside_session"))["value"] == "runs/r2.csv"


def test_symlink_inside_is_followed(store):
    folder = closedform.write_session(store.raw)
    (folder / "runs" / "r2.csv").rename(folder / "runs" / "take2.csv")
    os.symlink("take2.csv", folder / "runs" / "r2.csv")
    assert store.ingest().clean


def test_metadata_link_leading_out(store, tmp_path):
    outside = tmp_path / "elsewhere.csv"
    closedform.questionnaire(closedform.session_document()).to_csv(outside, index=False)
    folder = closedform.write_session(store.raw)
    (folder / "questionnaire.csv").unlink()
    os.symlink(outside, folder / "questionnaire.csv")
    result = store.ingest()
    assert_session_quarantined(store, result)
    assert only(store.failures(rule="file_inside_session"))["file"].endswith("s1/questionnaire.csv")


def test_questionnaire_that_is_not_csv(store):
    folder = closedform.write_session(store.raw)
    (folder / "questionnaire.csv").write_text('run_id,driver_id,q1,q2,q3,q4,q5\n"r1,d1,1,1,1,1,1\n')
    result = store.ingest()
    assert_session_quarantined(store, result)
    assert only(store.failures(rule="csv_syntax"))["file"].endswith("s1/questionnaire.csv")


def test_every_failing_row_is_kept_out(store):
    """Failures are summarised past twenty per run, never past twenty questionnaire rows."""
    document = closedform.session_document(n_runs=25)
    answers = closedform.questionnaire(document).assign(q1=11)
    result, _ = ingest_with(store, document, answers)
    assert result.outcomes[0].runs_ingested == 0
    assert sorted(f["row"] for f in store.failures(rule="answer_on_scale")) == list(range(1, 26))
