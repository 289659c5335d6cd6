"""Loggers' dialects: what ``[format]`` (and a run's ``format`` table) declares is how a run file is
read; the same signals written in another dialect give the same canonical samples.

Each test writes the closed-form runs of ``fieldsim.closedform`` once as plain CSV (the reference
session) and once in a logger's dialect, and compares the two stores' samples.
"""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from fieldsim import closedform
from pipeline.ingest import ingest

SIGNAL_COLUMNS = ["vx_mps", "ay_mps2", "yaw_rate_radps", "x_m", "y_m", "psi_rad"]


def runs_of(document: dict) -> dict[str, pd.DataFrame]:
    """The closed-form signals of each run, as write_session would write them."""
    return {
        r["run_id"]: closedform.run_signals(r["test"], r["target_speed_kmh"], seed=i) for i, r in enumerate(document["runs"])
    }


def write(root, document: dict, texts: dict[str, bytes]):
    """A session whose run files are ``texts`` (bytes by run id) instead of plain CSV."""
    folder = closedform.write_session(root, document, folder_name="s1")
    for run in document["runs"]:
        if run["run_id"] in texts:
            (folder / run["file"]).write_bytes(texts[run["run_id"]])
    return folder


def ingested(tmp_path, name: str, document: dict, texts: dict[str, bytes] | None = None):
    raw, out = tmp_path / name / "raw", tmp_path / name / "out"
    raw.mkdir(parents=True)
    write(raw, document, texts or {})
    return ingest(raw, out), out


def samples(out) -> pd.DataFrame:
    return pd.read_parquet(out / "samples" / "s1.parquet")


def report(out) -> dict:
    return json.loads((out / "quarantine" / "s1" / "report.json").read_text())


def failures_of(result) -> list[str]:
    return [f.describe() for o in result.outcomes for f in o.failures]


@pytest.fixture
def reference(tmp_path):
    """The closed-form session as plain CSV, ingested: the samples every dialect must reproduce."""
    result, out = ingested(tmp_path, "reference", closedform.session_document())
    assert result.clean, failures_of(result)
    return samples(out)


def assert_same_samples(found: pd.DataFrame, expected: pd.DataFrame, atol: float = 1e-9) -> None:
    assert found["run_id"].tolist() == expected["run_id"].tolist()
    np.testing.assert_allclose(found["t_s"], expected["t_s"], rtol=0, atol=atol)
    for column in SIGNAL_COLUMNS:
        np.testing.assert_allclose(found[column], expected[column], rtol=0, atol=1e-9, err_msg=column)


def german_csv(frame: pd.DataFrame) -> bytes:
    """Semicolons between fields, decimal commas: a spreadsheet export in a German locale."""
    return frame.to_csv(index=False, sep=";", decimal=",", float_format="%.17g").encode()


def test_semicolon_decimal_comma_csv_reads_as_declared(tmp_path, reference):
    document = closedform.session_document()
    document["format"] = {"delimiter": ";", "decimal": ","}
    texts = {run_id: german_csv(frame) for run_id, frame in runs_of(document).items()}
    result, out = ingested(tmp_path, "german", document, texts)
    assert result.clean, failures_of(result)
    assert_same_samples(samples(out), reference)


def test_semicolon_csv_undeclared_gets_one_failure_that_names_the_dialect(tmp_path):
    document = closedform.session_document()
    texts = {run_id: german_csv(frame) for run_id, frame in runs_of(document).items()}
    result, out = ingested(tmp_path, "undeclared", document, texts)
    assert [o.status for o in result.outcomes] == ["quarantined"]
    found = report(out)["failures"]
    assert sorted(f["run_id"] for f in found) == ["r1", "r2", "r3"]  # one failure per run file, no more
    assert {f["rule"] for f in found} == {"csv_dialect"}
    assert "set [format] delimiter = ';' (and decimal = ',')" in found[0]["message"]


def test_a_run_format_table_overrides_the_session_format(tmp_path, reference):
    document = closedform.session_document()
    document["runs"][1]["format"] = {"delimiter": ";", "decimal": ","}
    texts = {"r2": german_csv(runs_of(document)["r2"])}
    result, out = ingested(tmp_path, "override", document, texts)
    assert result.clean, failures_of(result)
    assert_same_samples(samples(out), reference)
    formats = json.loads((out / "manifest.json").read_text())["sessions"]["s1"]["formats"]
    assert formats["runs/r2.csv"]["delimiter"] == ";" and formats["runs/r1.csv"]["delimiter"] == ","


def iso_times(t: np.ndarray, origin: str = "2026-11-20T10:15:00+01:00") -> list[str]:
    stamps = pd.Timestamp(origin) + pd.to_timedelta(np.round(t * 1e6), unit="us")
    return [s.isoformat() for s in stamps]


def test_iso8601_time_column_counts_from_the_first_sample(tmp_path, reference):
    document = closedform.session_document()
    document["format"] = {"time": "iso8601"}
    texts = {}
    for run_id, frame in runs_of(document).items():
        frame["Time"] = iso_times(frame["Time"].to_numpy(), origin=f"2026-11-20T1{run_id[1]}:00:00+01:00")
        texts[run_id] = frame.to_csv(index=False).encode()
    result, out = ingested(tmp_path, "iso", document, texts)
    assert result.clean, failures_of(result)
    assert_same_samples(samples(out), reference, atol=1e-6)  # microseconds, as written
    assert samples(out).groupby("run_id", observed=True)["t_s"].first().tolist() == [0.0, 0.0, 0.0]


def test_decimal_comma_needs_another_delimiter(tmp_path):
    document = closedform.session_document()
    document["format"] = {"decimal": ","}
    result, out = ingested(tmp_path, "comma-comma", document)
    found = report(out)["failures"]
    assert {(f["rule"], f["run_id"]) for f in found} == {("csv_dialect", r) for r in ("r1", "r2", "r3")}
    assert "is also the delimiter" in found[0]["message"]


def test_parquet_timestamp_column(tmp_path, reference):
    document = closedform.session_document()
    document["format"] = {"time": "iso8601"}
    signals = {}
    for run in document["runs"]:
        run["file"] = run["file"].replace(".csv", ".parquet")
    for run_id, frame in runs_of(document).items():
        frame["Time"] = pd.Timestamp("2026-11-20T10:15:00", tz="Europe/Berlin") + pd.to_timedelta(np.round(frame["Time"] * 1e6), unit="us")
        signals[run_id] = frame
    raw = tmp_path / "raw"
    raw.mkdir()
    closedform.write_session(raw, document, signals=signals, folder_name="s1")
    result = ingest(raw, tmp_path / "out")
    assert result.clean, failures_of(result)
    assert_same_samples(samples(tmp_path / "out"), reference, atol=1e-6)
    formats = json.loads((tmp_path / "out" / "manifest.json").read_text())["sessions"]["s1"]["formats"]
    assert formats["runs/r1.parquet"] == {"format": "parquet", "time": "iso8601"}


def test_unreadable_iso_time_is_one_failure_naming_the_cell(tmp_path):
    document = closedform.session_document()
    document["format"] = {"time": "iso8601"}
    frames = runs_of(document)
    for frame in frames.values():
        frame["Time"] = iso_times(frame["Time"].to_numpy())
    frames["r1"].loc[41, "Time"] = "2026-11-20T10:15:61"
    result, out = ingested(tmp_path, "iso-bad", document, {r: f.to_csv(index=False).encode() for r, f in frames.items()})
    (failure,) = report(out)["failures"]
    assert (failure["rule"], failure["column"], failure["row"], failure["value"]) == ("time_readable", "Time", 42, "2026-11-20T10:15:61")
    assert failure["run_id"] == "r1" and "ISO-8601" in failure["message"]
    assert result.outcomes[0].runs_ingested == 2


@pytest.mark.parametrize("offsets", [False, True], ids=["inferred_timestamps", "text"])
def test_iso8601_time_undeclared_says_how_to_declare_it(tmp_path, offsets):
    document = closedform.session_document(n_runs=1)
    frame = runs_of(document)["r1"]
    frame["Time"] = iso_times(frame["Time"].to_numpy())
    if offsets:  # with and without an offset in one column: pyarrow leaves it text
        frame.loc[300:, "Time"] = frame.loc[300:, "Time"].str.replace("+01:00", "")
    result, out = ingested(tmp_path, "iso-undeclared", document, {"r1": frame.to_csv(index=False).encode()})
    (failure,) = report(out)["failures"]
    assert (failure["rule"], failure["column"], failure["run_id"]) == ("time_readable", "Time", "r1")
    assert failure["value"].startswith("2026-11-20") and 'set [format] time = "iso8601"' in failure["message"]


def test_unix_epoch_in_milliseconds(tmp_path, reference):
    document = closedform.session_document()
    document["format"] = {"time": "unix"}
    document["channels"]["Time"]["unit"] = "ms"
    texts = {}
    for run_id, frame in runs_of(document).items():
        frame["Time"] = 1_763_630_100_000 + np.round(frame["Time"] * 1000).astype("int64")
        texts[run_id] = frame.to_csv(index=False).encode()
    result, out = ingested(tmp_path, "unix", document, texts)
    assert result.clean, failures_of(result)
    assert_same_samples(samples(out), reference, atol=1e-9)


UNITS = {"Time": "[s]", "VehicleSpeed": "[km/h]", "AccY": "[g]", "YawRate": "[deg/s]", "PosX": "[m]", "PosY": "[m]", "Heading": "[deg]"}


def with_units_row(frame: pd.DataFrame, units: dict[str, str], preamble: str = "", comment: str = "") -> bytes:
    body = frame.to_csv(index=False, float_format="%.17g").splitlines()
    units_line = ",".join(units[c] for c in frame.columns)
    lines = [*preamble.splitlines(), body[0], units_line, *body[1:3], *comment.splitlines(), *body[3:]]
    return ("\n".join(lines) + "\n").encode("latin-1")


def test_preamble_units_row_comments_and_latin1(tmp_path, reference):
    document = closedform.session_document()
    document["format"] = {"skip_rows": 2, "units_row": True, "comment": "#", "encoding": "latin-1"}
    preamble = "Logger XY-9 export, 100 Hz\nOperator: Jürgen\n"
    texts = {
        run_id: with_units_row(frame, UNITS, preamble, comment="# marker: cone 3 passed at 25 °C")
        for run_id, frame in runs_of(document).items()
    }
    result, out = ingested(tmp_path, "units", document, texts)
    assert result.clean, failures_of(result)
    assert_same_samples(samples(out), reference)
    formats = json.loads((out / "manifest.json").read_text())["sessions"]["s1"]["formats"]
    assert formats["runs/r1.csv"] == {
        "format": "csv", "delimiter": ",", "decimal": ".", "encoding": "latin-1", "skip_rows": 2,
        "units_row": True, "comment": "#", "time": "elapsed",
    }  # fmt: skip


def test_units_row_that_disagrees_with_the_declaration(tmp_path):
    document = closedform.session_document()
    document["format"] = {"units_row": True}
    texts = {run_id: with_units_row(frame, UNITS) for run_id, frame in runs_of(document).items()}
    texts["r2"] = with_units_row(runs_of(document)["r2"], {**UNITS, "VehicleSpeed": "[m/s]"})
    result, out = ingested(tmp_path, "units-bad", document, texts)
    (failure,) = report(out)["failures"]
    assert (failure["rule"], failure["column"], failure["value"], failure["run_id"]) == ("unit_matches_file", "VehicleSpeed", "m/s", "r2")
    assert result.outcomes[0].runs_ingested == 2 and report(out)["quarantined_runs"] == ["r2"]


def test_undeclared_units_row_says_how_to_declare_it(tmp_path):
    document = closedform.session_document(n_runs=1)
    result, out = ingested(tmp_path, "units-undeclared", document, {"r1": with_units_row(runs_of(document)["r1"], UNITS)})
    (failure,) = report(out)["failures"]
    assert failure["rule"] == "csv_dialect" and failure["message"].endswith("set [format] units_row = true")
    assert "'[s]', '[km/h]', '[g]'" in failure["message"]


def test_declared_units_row_that_holds_numbers(tmp_path):
    document = closedform.session_document()
    document["format"] = {"units_row": True}
    result, out = ingested(tmp_path, "no-units-row", document)  # plain CSV: no units row
    found = report(out)["failures"]
    assert {(f["rule"], f["run_id"]) for f in found} == {("csv_dialect", r) for r in ("r1", "r2", "r3")}
    assert "units_row" in found[0]["message"] and "numbers" in found[0]["message"]


@pytest.mark.parametrize(
    "table, rule, column, value",
    [
        ({"decimal": ";"}, "decimal", "format.decimal", ";"),
        ({"delimiter": ";;"}, "delimiter", "format.delimiter", ";;"),
        ({"time": "gps"}, "time_format", "format.time", "gps"),
        ({"encoding": "klingon"}, "encoding", "format.encoding", "klingon"),
        ({"skip_rows": -1}, "skip_rows", "format.skip_rows", -1),
        ({"units": True}, "known_column", "format.units", None),
    ],
)
def test_bad_format_table_quarantines_the_session(tmp_path, table, rule, column, value):
    document = closedform.session_document()
    document["format"] = table
    result, out = ingested(tmp_path, "bad-format", document)
    assert [o.status for o in result.outcomes] == ["quarantined"] and report(out)["session_quarantined"]
    (failure,) = report(out)["failures"]
    assert (failure["rule"], failure["column"], failure.get("value")) == (rule, column, value)


def test_bad_run_format_keeps_that_run_out(tmp_path):
    document = closedform.session_document()
    document["runs"][2]["format"] = {"time": "gps"}
    result, out = ingested(tmp_path, "bad-run-format", document)
    (failure,) = report(out)["failures"]
    assert (failure["rule"], failure["column"], failure["row"], failure["value"]) == ("time_format", "format.time", 3, "gps")
    assert result.outcomes[0].runs_ingested == 2 and report(out)["quarantined_runs"] == ["r3"]
