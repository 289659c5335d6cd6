"""``drivefeel check SESSION_DIR``: one session validated as ingest would, nothing written, and an
exit status that says whether it would ingest cleanly."""

from __future__ import annotations

import json

from click.testing import CliRunner

from drivefeel.cli import main
from fieldsim import closedform
from pipeline.failures import Failure
from pipeline.ingest import ingest
from tests.support import tree_digest


def check(folder):
    return CliRunner().invoke(main, ["check", str(folder)])


def test_a_valid_session_checks_clean_and_nothing_is_written(tmp_path):
    folder = closedform.write_session(tmp_path / "raw", closedform.session_document("s1"))
    before = tree_digest(tmp_path)
    done = check(folder)
    assert done.exit_code == 0, done.output
    assert done.output.splitlines() == ["s1: would ingest cleanly: 3 runs"]
    assert tree_digest(tmp_path) == before and sorted(p.name for p in tmp_path.iterdir()) == ["raw"]


def test_check_gives_the_failures_ingest_reports(tmp_path):
    answers = closedform.questionnaire(closedform.session_document("s1")).astype(object)
    answers.loc[1, "q3"] = "12"
    bad = closedform.run_signals("turning", 30.0).assign(VehicleSpeed=400.0)
    folder = closedform.write_session(tmp_path / "raw", closedform.session_document("s1"), answers, signals={"r3": bad})
    done = check(folder)
    assert done.exit_code == 1
    lines = done.output.splitlines()
    assert lines[0] == "s1: would ingest 1 runs and quarantine 2"
    ingest(tmp_path / "raw", tmp_path / "out")
    report = json.loads((tmp_path / "out" / "quarantine" / "s1" / "report.json").read_text())
    expected = [Failure(**f).describe() for f in report["failures"]]
    assert {f["rule"] for f in report["failures"]} == {"answer_on_scale", "speed_range"}
    assert [line.removeprefix("    ") for line in lines[1:]] == expected


def test_a_session_unusable_as_a_whole_is_said_so(tmp_path):
    document = closedform.session_document("s1")
    document["channels"]["AccY"]["unit"] = "furlong"
    folder = closedform.write_session(tmp_path / "raw", document)
    done = check(folder)
    assert done.exit_code == 1
    assert done.output.splitlines()[0] == "s1: would be quarantined as a whole"
    assert "column 'channels.\"AccY\".unit': [known_unit]" in done.output


def test_pointing_check_at_the_raw_folder_names_its_sessions(tmp_path):
    for name in ("s1", "s2"):
        closedform.write_session(tmp_path / "raw", closedform.session_document(name))
    done = check(tmp_path / "raw")
    assert done.exit_code == 2
    assert "holds sessions (s1, s2), it is not one" in done.output and f"drivefeel check {tmp_path / 'raw' / 's1'}" in done.output


def test_a_folder_without_a_session_file_is_a_failure_not_a_traceback(tmp_path):
    (tmp_path / "empty").mkdir()
    done = check(tmp_path / "empty")
    assert isinstance(done.exception, SystemExit) and done.exit_code == 1  # an exit, not an exception caught by the runner
    assert done.output.splitlines()[1].endswith("session.toml: [file_exists] the file does not exist")


def test_the_current_folder_is_checked_under_its_own_name(tmp_path, monkeypatch):
    folder = closedform.write_session(tmp_path / "raw", closedform.session_document("s1"))
    monkeypatch.chdir(folder)
    done = check(".")
    assert done.exit_code == 0 and done.output == "s1: would ingest cleanly: 3 runs\n"
