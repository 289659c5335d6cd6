"""The plausibility rules: each one tripped by the mistake it is for, at its severity, and the
simulated demo sessions passing all of them with the defaults."""

from __future__ import annotations

import dataclasses
import re

import numpy as np
import pandas as pd
import pytest

from fieldsim import closedform
from pipeline.plausibility import Plausibility, ScaleUse
from pipeline.settings import IngestSettings


def ingest_with(store, document=None, answers=None, signals=None, settings=IngestSettings()):
    document = document or closedform.session_document()
    closedform.write_session(store.raw, document, answers, signals, folder_name="s1")
    return store.ingest(settings=settings)


def only(found: list[dict]) -> dict:
    assert len(found) == 1, found
    return found[0]


def answers_between(document: dict, low: int, high: int) -> pd.DataFrame:
    """Every run's five answers cycling through low..high."""
    span = high - low + 1
    rows = [{"run_id": r["run_id"], "driver_id": r["driver_id"], **{f"q{k}": low + (i + k) % span for k in range(1, 6)}} for i, r in enumerate(document["runs"])]
    return pd.DataFrame(rows)


# --------------------------------------------------------------------------- scale_use


def test_answers_on_1_to_7_declared_1_to_10_are_a_warning_in_the_report(store):
    document = closedform.session_document(n_runs=6)
    result = ingest_with(store, document, answers_between(document, 1, 7))
    outcome = result.outcomes[0]
    assert outcome.status == "ingested" and outcome.runs_ingested == 6  # a warning keeps the runs
    assert result.clean
    warning = only(store.report()["warnings"])
    assert warning["rule"] == "scale_use" and warning["file"].endswith("s1/questionnaire.csv")
    assert warning["value"] == 7
    assert "upper part of the declared scale 1–10" in warning["message"] and "[questionnaire] scale" in warning["message"]
    assert [w.rule for w in outcome.warnings] == ["scale_use"]
    assert store.report()["failures"] == []


def test_answers_that_never_reach_the_lower_part_are_named_too(store):
    document = closedform.session_document(n_runs=6)
    ingest_with(store, document, answers_between(document, 5, 10))
    warning = only(store.report()["warnings"])
    assert "lower part" in warning["message"] and warning["value"] == 5


def test_scale_use_as_a_quarantine_keeps_the_session_out(store):
    document = closedform.session_document(n_runs=6)
    settings = IngestSettings(plausibility=Plausibility(scale_use=ScaleUse(severity="quarantine")))
    result = ingest_with(store, document, answers_between(document, 1, 7), settings=settings)
    assert result.outcomes[0].status == "quarantined" and result.outcomes[0].runs_quarantined == 6
    assert only(store.failures(rule="scale_use"))["value"] == 7
    assert not (store.out / "samples" / "s1.parquet").exists()


def test_answers_that_use_the_scale_and_small_sessions_pass(store):
    document = closedform.session_document(n_runs=6)
    result = ingest_with(store, document, answers_between(document, 2, 9))
    assert result.outcomes[0].warnings == [] and not (store.out / "quarantine" / "s1").exists()


def test_a_session_of_fewer_runs_than_min_runs_is_not_checked(store):
    document = closedform.session_document(n_runs=4)
    result = ingest_with(store, document, answers_between(document, 1, 7))
    assert result.outcomes[0].warnings == []


# --------------------------------------------------------------------------- ay_matches_vx_r


def test_a_flipped_lateral_acceleration_is_quarantined(store):
    document = closedform.session_document()
    document["channels"]["AccY"]["sign"] = -1
    result = ingest_with(store, document)
    outcome = result.outcomes[0]
    assert outcome.status == "quarantined" and outcome.runs_ingested == 0  # every run has cornering
    found = store.failures(rule="ay_matches_vx_r")
    assert sorted(f["run_id"] for f in found) == ["r1", "r2", "r3"]
    for failure in found:
        assert failure["column"] == "AccY" and failure["file"].endswith(f"runs/{failure['run_id']}.csv")
        assert failure["value"] == pytest.approx(-1.0, abs=0.1)
        assert "sign is flipped" in failure["message"]


def test_lateral_acceleration_in_the_wrong_unit_is_a_ratio_off_one(store):
    document = closedform.session_document(n_runs=1)
    document["channels"]["AccY"]["unit"] = "m/s^2"  # logged in g
    ingest_with(store, document)
    failure = only(store.failures(rule="ay_matches_vx_r"))
    assert failure["value"] == pytest.approx(1 / 9.80665, rel=0.05)
    assert "unit or `scale`" in failure["message"]


def test_another_signal_mapped_as_lateral_acceleration_does_not_correlate(store):
    document = closedform.session_document(n_runs=1)
    frame = closedform.run_signals("turning", 30.0)
    frame["AccY"] = 0.2 * np.sin(2 * np.pi * 0.7 * frame["Time"])  # no relation to the turn
    ingest_with(store, document, signals={"r1": frame})
    assert "does not follow" in only(store.failures(rule="ay_matches_vx_r"))["message"]


def test_a_run_without_steady_cornering_is_not_checked(store):
    document = closedform.session_document(n_runs=1)
    frame = closedform.run_signals("turning", 30.0)
    frame[["AccY", "YawRate"]] = 0.0  # driving straight
    result = ingest_with(store, document, signals={"r1": frame})
    assert result.outcomes[0].status == "ingested", [f.describe() for f in result.outcomes[0].failures]


# --------------------------------------------------------------------------- speed and radius


def test_a_60_kmh_drive_declared_at_30_is_quarantined(store):
    document = closedform.session_document(n_runs=2)
    signals = {"r2": closedform.run_signals("obstacle_avoidance", 60.0, seed=1)}
    document["runs"][1]["target_speed_kmh"] = 30.0
    result = ingest_with(store, document, signals=signals)
    assert result.outcomes[0].status == "partial" and result.outcomes[0].runs_ingested == 1
    failure = only(store.failures(rule="speed_matches_target"))
    assert failure["run_id"] == "r2" and failure["column"] == "target_speed_kmh" and failure["value"] == 30.0
    assert failure["value_si"] == pytest.approx(30 / 3.6)  # the declared value in SI units; the measured one in the message
    assert "mean speed is 60.0 km/h" in failure["message"]


def test_a_turning_run_on_another_radius_than_declared_is_quarantined(store):
    document = closedform.session_document(n_runs=1)
    document["runs"][0]["curve_radius_m"] = 50.0  # the closed-form circle has 30 m
    ingest_with(store, document)
    failure = only(store.failures(rule="radius_matches_curve"))
    assert failure["value"] == 50.0
    driven = float(re.search(r"radius v_x/\|r\| of ([0-9.]+) m", failure["message"]).group(1))
    assert driven == pytest.approx(30.0, rel=0.02)
    assert failure["file"].endswith("s1/session.toml") and failure["column"] == "curve_radius_m"


def test_a_rule_as_a_warning_keeps_the_run_and_off_checks_nothing(store):
    document = closedform.session_document(n_runs=1)
    document["runs"][0]["curve_radius_m"] = 50.0
    plausibility = Plausibility()
    warn = dataclasses.replace(plausibility, radius_matches_curve=dataclasses.replace(plausibility.radius_matches_curve, severity="warning"))
    result = ingest_with(store, document, settings=IngestSettings(plausibility=warn))
    assert result.outcomes[0].status == "ingested" and only(store.report()["warnings"])["rule"] == "radius_matches_curve"
    result = store.ingest(settings=IngestSettings(plausibility=Plausibility.off()))
    assert result.outcomes[0].warnings == [] and result.outcomes[0].status == "ingested"  # a changed setting re-processes


# --------------------------------------------------------------------------- the IMU's mounting


def test_a_sensor_mounted_upside_down_is_declared_instead_of_sign_flips(store):
    document = closedform.session_document(n_runs=1)
    document["logger"] = {"imu_mounting_deg": {"roll": 180}}
    frame = closedform.run_signals("turning", 30.0)
    upright = frame.copy()
    frame[["AccY", "YawRate"]] *= -1  # y right, z down
    result = ingest_with(store, document, signals={"r1": frame})
    assert result.clean, [f.describe() for f in result.outcomes[0].failures]
    mounted = pd.read_parquet(store.out / "samples" / "s1.parquet")
    reference = closedform.session_document("s2", n_runs=1)
    closedform.write_session(store.raw, reference, signals={"r1": upright})
    store.ingest()
    expected = pd.read_parquet(store.out / "samples" / "s2.parquet")
    for column in ("ay_mps2", "yaw_rate_radps", "lateral_jerk_mps3", "yaw_acc_radps2"):
        np.testing.assert_allclose(mounted[column], expected[column], atol=1e-12, err_msg=column)


def test_a_mounting_that_needs_an_axis_not_mapped_quarantines_the_session(store):
    document = closedform.session_document(n_runs=1)
    document["logger"] = {"imu_mounting_deg": {"yaw": 30}}
    result = ingest_with(store, document)
    assert result.outcomes[0].status == "quarantined"
    failure = only(store.failures(rule="imu_mounting"))
    assert failure["column"] == "logger.imu_mounting_deg" and "ax_mps2" in failure["message"]


def test_a_run_whose_file_lacks_an_axis_the_mounting_needs_is_kept_out(store):
    document = closedform.session_document(n_runs=2)
    document["channels"]["AccX"] = {"canonical": "ax_mps2", "unit": "g"}
    document["logger"] = {"imu_mounting_deg": {"yaw": 2.0}}  # mixes the sensor's x into the car's y
    with_x = closedform.run_signals("turning", 30.0)
    with_x["AccX"] = 0.0
    result = ingest_with(store, document, signals={"r1": with_x})  # r2's file has no AccX
    assert result.outcomes[0].status == "partial" and result.outcomes[0].runs_ingested == 1
    failure = only(store.failures(rule="imu_mounting"))
    assert failure["run_id"] == "r2" and failure["file"].endswith("runs/r2.csv")


def test_a_mounting_that_is_no_table_of_angles_is_refused(store):
    document = closedform.session_document(n_runs=1)
    document["logger"] = {"imu_mounting_deg": {"roll": "upside down"}}
    result = ingest_with(store, document)
    assert result.outcomes[0].status == "quarantined" and store.report()["session_quarantined"]
    assert only(store.failures(rule="imu_mounting"))["column"] == "logger.imu_mounting_deg"


# --------------------------------------------------------------------------- the demo sessions


def test_the_simulated_demo_sessions_pass_every_rule(demo_store):
    for outcome in demo_store.result.outcomes:
        assert outcome.warnings == [], [w.describe() for w in outcome.warnings]
        assert outcome.failures == [], [f.describe() for f in outcome.failures]
    assert len(pd.read_parquet(demo_store.runs)) == 60


@pytest.mark.parametrize("severity", ["loud", None])
def test_a_severity_must_be_known(severity):
    with pytest.raises(ValueError, match="severity must be one of warning, quarantine, off"):
        ScaleUse(severity=severity)


def test_the_ingest_summary_counts_and_prints_warnings(store):
    from click.testing import CliRunner

    from drivefeel.cli import main

    document = closedform.session_document(n_runs=6)
    closedform.write_session(store.raw, document, answers_between(document, 1, 7), folder_name="s1")
    result = CliRunner().invoke(main, ["ingest", str(store.raw), "--store", str(store.out)])
    assert result.exit_code == 0, result.output  # a warning quarantines nothing
    assert "s1: ingested - 6 runs in, 0 quarantined, 1 warning(s)" in result.output
    warning = next(line for line in result.output.splitlines() if line.strip().startswith("warning:"))
    assert "questionnaire.csv" in warning and "[scale_use]" in warning
