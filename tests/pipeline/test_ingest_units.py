"""Units on ingest: the conversion, sign and scale a session's channel map asks for, and the
quarantine of a session whose unit is unknown or of the wrong dimension (the unit table itself is
tests/schemas/test_units.py's)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from fieldsim.closedform import session_document, write_session
from pipeline.ingest import ingest
from tests.support import as_logged

# --------------------------------------------------------------------------- end to end

MPH = 1609.344 / 3600.0
G = 9.80665


def _mixed_unit_session(root: Path) -> tuple[Path, pd.DataFrame]:
    document = session_document("units", n_runs=1)
    document["channels"] = {
        "Time": {"canonical": "t_s", "unit": "s"},
        "Speed": {"canonical": "vx_mps", "unit": "mph"},
        "LatAcc": {"canonical": "ay_mps2", "unit": "m/s^2", "sign": -1},
        "Yaw": {"canonical": "yaw_rate_radps", "unit": "deg/s"},
        "LongAcc": {"canonical": "ax_mps2", "unit": "g", "scale": 0.5},
        "Wheel": {"canonical": "steering_wheel_rad", "unit": "°"},
    }
    t = np.arange(300) / 100.0
    raw = pd.DataFrame(
        {
            "Time": t,
            "Speed": 40.0 + 5.0 * np.sin(t),
            "LatAcc": 1.5 * np.sin(2.0 * t) + 0.25,
            "Yaw": 10.0 * np.cos(t),
            "LongAcc": 0.1 * t - 0.05,
            "Wheel": 90.0 * np.sin(0.5 * t),
        }
    )
    folder = write_session(root, document, signals={"r1": raw})
    return folder, raw


def test_declared_units_sign_and_scale_are_applied_on_ingest(tmp_path):
    _, raw = _mixed_unit_session(tmp_path / "raw")
    out = tmp_path / "out"
    result = ingest(tmp_path / "raw", out, as_logged())
    assert result.clean, [f.describe() for o in result.outcomes for f in o.failures]
    assert [o.status for o in result.outcomes] == ["ingested"]

    samples = pd.read_parquet(out / "samples" / "units.parquet")
    assert len(samples) == len(raw)
    np.testing.assert_allclose(samples["t_s"], raw["Time"], rtol=0, atol=1e-12)
    np.testing.assert_allclose(samples["vx_mps"], raw["Speed"] * 0.44704, rtol=1e-12)
    np.testing.assert_allclose(samples["vx_mps"], raw["Speed"] * MPH, rtol=1e-12)
    np.testing.assert_allclose(samples["ay_mps2"], -raw["LatAcc"], rtol=1e-12)
    np.testing.assert_allclose(samples["yaw_rate_radps"], raw["Yaw"] * math.pi / 180.0, rtol=1e-12)
    np.testing.assert_allclose(samples["ax_mps2"], raw["LongAcc"] * G * 0.5, rtol=1e-12)
    np.testing.assert_allclose(samples["steering_wheel_rad"], np.radians(raw["Wheel"]), rtol=1e-12, atol=1e-15)
    assert not samples["interpolated"].any()


def _session_with_speed_unit(root: Path, session_id: str, unit) -> Path:
    document = session_document(session_id, n_runs=2)
    document["channels"]["VehicleSpeed"]["unit"] = unit
    return write_session(root, document)


def _report(out: Path, session_id: str) -> dict:
    path = out / "quarantine" / session_id / "report.json"
    assert path.is_file(), f"no quarantine report for {session_id}"
    return json.loads(path.read_text(encoding="utf-8"))


@pytest.mark.parametrize(
    ("unit", "rule", "other_rule"),
    [
        ("furlong/fortnight", "known_unit", "unit_dimension"),
        ("kmh/s", "known_unit", "unit_dimension"),
        ("", "known_unit", "unit_dimension"),
        ("deg", "unit_dimension", "known_unit"),
        ("rad/s", "unit_dimension", "known_unit"),
        ("m/s^2", "unit_dimension", "known_unit"),
    ],
)
def test_bad_unit_quarantines_the_session(tmp_path, unit, rule, other_rule):
    raw_root = tmp_path / "raw"
    bad = _session_with_speed_unit(raw_root, "bad", unit)
    write_session(raw_root, session_document("good", n_runs=2))  # a valid neighbour is unaffected
    out = tmp_path / "out"

    result = ingest(raw_root, out)

    outcomes = {o.session_id: o for o in result.outcomes}
    assert outcomes["bad"].status == "quarantined"
    assert outcomes["bad"].runs_ingested == 0
    assert outcomes["good"].status == "ingested"
    assert result.quarantined_sessions == ["bad"]

    report = _report(out, "bad")
    assert report["session_quarantined"] is True
    assert report["runs_ingested"] == 0
    expected = {
        "file": (bad / "session.toml").as_posix(),
        "rule": rule,
        "column": 'channels."VehicleSpeed".unit',
        "value": unit,
    }
    matching = [f for f in report["failures"] if all(f.get(k) == v for k, v in expected.items())]
    assert len(matching) == 1, report["failures"]
    assert matching[0]["message"]
    assert not [f for f in report["failures"] if f["rule"] == other_rule]
    # The unit is the only thing wrong with this session.
    assert {f["rule"] for f in report["failures"]} == {rule}

    assert not (out / "samples" / "bad.parquet").exists()
    assert (out / "samples" / "good.parquet").exists()
    sessions = pd.read_parquet(out / "sessions.parquet")
    assert set(sessions["session_id"]) == {"good"}
    questionnaire = pd.read_parquet(out / "questionnaire.parquet")
    assert set(questionnaire["session_id"]) == {"good"}


@pytest.mark.parametrize("unit", [5, ["m/s"]])
def test_non_text_unit_is_one_known_unit_failure(tmp_path, unit):
    _session_with_speed_unit(tmp_path / "raw", "bad", unit)
    out = tmp_path / "out"
    result = ingest(tmp_path / "raw", out)
    assert [o.status for o in result.outcomes] == ["quarantined"]
    failures = _report(out, "bad")["failures"]
    assert [(f["rule"], f["column"]) for f in failures] == [("known_unit", 'channels."VehicleSpeed".unit')]
