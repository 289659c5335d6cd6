"""The messages a new user met reading a session (issue 17, "Messages that do not help"), each as
it is now: it says what is wrong and how to fix it."""

from __future__ import annotations

import json
import subprocess
import sys

from fieldsim import closedform
from pipeline.ingest import ingest

DRIVEFEEL = [sys.executable, "-m", "drivefeel.cli"]


def drivefeel(*args) -> subprocess.CompletedProcess:
    return subprocess.run([*DRIVEFEEL, *map(str, args)], capture_output=True, text=True, timeout=120)


def report(out) -> dict:
    return json.loads((out / "quarantine" / "s1" / "report.json").read_text())


def test_runs_without_target_speed(tmp_path):
    """Was ``[internal_error] … KeyError('target_speed_kmh'); please report it``."""
    document = closedform.session_document()
    for run in document["runs"]:
        del run["target_speed_kmh"]
    closedform.write_session(tmp_path / "raw", document)
    result = ingest(tmp_path / "raw", tmp_path / "out")
    found = report(tmp_path / "out")["failures"]
    assert [(f["rule"], f["column"], f["row"], f["run_id"]) for f in found] == [
        ("required_column", "target_speed_kmh", k, f"r{k}") for k in (1, 2, 3)
    ]
    assert "has no target_speed_kmh" in found[0]["message"]
    assert result.outcomes[0].runs_quarantined == 3


def test_one_run_without_target_speed(tmp_path):
    document = closedform.session_document()
    del document["runs"][1]["target_speed_kmh"]
    closedform.write_session(tmp_path / "raw", document)
    result = ingest(tmp_path / "raw", tmp_path / "out")
    (failure,) = report(tmp_path / "out")["failures"]
    assert (failure["rule"], failure["column"], failure["row"]) == ("required_column", "target_speed_kmh", 2)
    assert result.outcomes[0].runs_ingested == 2


def test_ingest_pointed_at_a_session_folder(tmp_path):
    """Was ``…/runs/session.toml: [file_exists]``: the session's runs folder read as a session."""
    folder = closedform.write_session(tmp_path / "raw")
    done = drivefeel("ingest", folder, "--store", tmp_path / "out")
    assert done.returncode == 2, done.stderr
    assert "is a session folder (it holds session.toml)" in done.stderr
    assert f"drivefeel ingest {(tmp_path / 'raw').resolve()}" in done.stderr
    assert not (tmp_path / "out").exists()


def test_session_that_fails_as_a_whole_says_so(tmp_path):
    """Was ``quarantined - 0 runs in, 0 quarantined``."""
    document = closedform.session_document()
    del document["channels"]["Time"]
    closedform.write_session(tmp_path / "raw", document)
    done = drivefeel("ingest", tmp_path / "raw", "--store", tmp_path / "out")
    assert done.returncode == 1
    first = done.stdout.splitlines()[0]
    assert first == "s1: quarantined - session metadata failed: 1 failure(s), see report; no run was read", done.stdout
    assert "0 runs in" not in done.stdout


def test_unmapped_time_says_what_is_missing(tmp_path):
    """Was ``[required_signal] every required signal (...) must be mapped (found 't_s')``."""
    document = closedform.session_document()
    del document["channels"]["Time"]
    closedform.write_session(tmp_path / "raw", document)
    result = ingest(tmp_path / "raw", tmp_path / "out")
    (failure,) = result.outcomes[0].failures
    line = failure.describe()
    assert "found" not in line
    assert "no channel is mapped to t_s" in line and 'canonical = "t_s"' in line


def test_semicolon_questionnaire_names_the_delimiter(tmp_path):
    """Was seven ``[required_column]`` failures that never mention the delimiter."""
    document = closedform.session_document()
    folder = closedform.write_session(tmp_path / "raw", document)
    closedform.questionnaire(document).to_csv(folder / "questionnaire.csv", index=False, sep=";")
    result = ingest(tmp_path / "raw", tmp_path / "out")
    (failure,) = result.outcomes[0].failures
    assert failure.rule == "csv_dialect" and "delimiter = ';'" in failure.message


def test_semicolon_run_file_names_the_dialect(tmp_path):
    """Was ``cannot be read: … Expected 1 columns, got 10``."""
    document = closedform.session_document(n_runs=1)
    folder = closedform.write_session(tmp_path / "raw", document)
    frame = closedform.run_signals("turning", 30.0)
    frame.to_csv(folder / "runs" / "r1.csv", index=False, sep=";", decimal=",")
    result = ingest(tmp_path / "raw", tmp_path / "out")
    (failure,) = result.outcomes[0].failures
    assert failure.rule == "csv_dialect"
    assert failure.message.endswith("looks semicolon-separated: set [format] delimiter = ';' (and decimal = ',')")
