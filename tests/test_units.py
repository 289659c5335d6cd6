"""Units: the table's factors, its aliases, and the conversion a session's channel map asks for.

The constants here are written out independently of ``schemas.units`` (definitions of the mile,
the standard gravity, the degree), so a wrong factor in the table fails a test.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from hypothesis import given
from hypothesis import strategies as st

from pipeline.ingest import ingest
from schemas.signals import SIGNALS
from schemas.units import ALIASES, UNITS, canonical_unit, si_factor
from fieldsim.closedform import session_document, write_session

# --------------------------------------------------------------------------- the table itself

# Measured values in a sane range: zero, or 1e-9 .. 1e9 in magnitude of either sign (no subnormals,
# where relative precision is lost by any multiplication).
_magnitudes = st.floats(min_value=1e-9, max_value=1e9, allow_nan=False, allow_infinity=False)
VALUES = st.one_of(st.just(0.0), _magnitudes, _magnitudes.map(lambda v: -v))


@given(
    unit=st.sampled_from(sorted(UNITS)),
    value=VALUES,
)
def test_every_unit_round_trips_through_si(unit, value):
    factor = si_factor(unit)
    assert factor == UNITS[unit][1]
    assert math.isfinite(factor) and factor > 0
    back = (value * factor) / factor
    assert math.isclose(back, value, rel_tol=1e-12, abs_tol=0.0)


@given(
    alias=st.sampled_from(sorted(ALIASES)),
    value=VALUES,
)
def test_aliases_convert_exactly_like_their_unit(alias, value):
    assert value * si_factor(alias) == value * si_factor(ALIASES[alias])


@pytest.mark.parametrize(
    ("value", "unit", "si", "dimension"),
    [
        (36.0, "km/h", 10.0, "speed"),
        (1.0, "mph", 1609.344 / 3600.0, "speed"),  # international mile, 1609.344 m exactly
        (1.0, "mph", 0.44704, "speed"),
        (1.0, "g", 9.80665, "acceleration"),  # standard gravity (CGPM 1901)
        (180.0, "deg", math.pi, "angle"),
        (90.0, "deg/s", math.pi / 2, "angular_rate"),
        (1500.0, "ms", 1.5, "time"),
        (2.5, "m/s", 2.5, "speed"),
        (2.5, "m/s^2", 2.5, "acceleration"),
        (2.5, "rad/s", 2.5, "angular_rate"),
        (2.5, "rad", 2.5, "angle"),
        (2.5, "m", 2.5, "length"),
        (2.5, "s", 2.5, "time"),
    ],
)
def test_known_conversions(value, unit, si, dimension):
    assert value * si_factor(unit) == pytest.approx(si, rel=1e-12)
    assert UNITS[unit][0] == dimension


def test_every_dimension_in_the_table_is_one_a_signal_uses():
    """A unit no signal can use is dead weight, a signal no unit measures cannot be mapped."""
    table = {dimension for dimension, _ in UNITS.values()}
    signals = {s.dimension for s in SIGNALS.values()}
    assert signals <= table
    assert table <= signals


@pytest.mark.parametrize(("alias", "spelling"), sorted(ALIASES.items()))
def test_alias_maps_to_the_tables_spelling(alias, spelling):
    assert spelling in UNITS
    assert canonical_unit(alias) == spelling
    assert canonical_unit(f"  {alias} ") == spelling


@pytest.mark.parametrize("unit", sorted(UNITS))
def test_table_spelling_is_its_own_canonical_unit(unit):
    assert canonical_unit(unit) == unit


@pytest.mark.parametrize(
    "unit",
    ["kph", "kmh", "m/s2", "m/s**2", "m/s²", "°/s", "°"],
)
def test_the_documented_spellings_are_known(unit):
    assert canonical_unit(unit) is not None


@pytest.mark.parametrize("unit", ["furlong/fortnight", "kmh/s", "", "   ", "KM/H", "m/s/s", "degree", "rpm"])
def test_unknown_unit_is_none_and_has_no_factor(unit):
    assert canonical_unit(unit) is None
    with pytest.raises(KeyError):
        si_factor(unit)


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
    result = ingest(tmp_path / "raw", out)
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
