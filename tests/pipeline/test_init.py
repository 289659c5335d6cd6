"""``drivefeel init``: a session.toml skeleton from the run files' own channels and units, and the
worked example of docs/data-format.md on the real comma2k19 log, step by step."""

from __future__ import annotations

import re
import tomllib

import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

from drivefeel.cli import main
from pipeline.init import REVIEW, guess_channels, name_words, skeleton
from tests.support import REAL_LOG, REPO, tree_digest

DATA_FORMAT = REPO / "docs" / "data-format.md"


def drivefeel(*args):
    return CliRunner().invoke(main, [str(a) for a in args])


def doc_block(marker: str) -> str:
    """The fenced block after ``<!-- example: MARKER -->`` in docs/data-format.md."""
    found = re.search(rf"<!-- example: {marker} -->\n```toml\n(.*?)```", DATA_FORMAT.read_text(encoding="utf-8"), re.S)
    assert found, f"docs/data-format.md has no block marked {marker}"
    return found[1]


@pytest.fixture
def real_log():
    if not REAL_LOG.is_file():
        pytest.skip(f"the real MDF log is not available at {REAL_LOG} (../shared/data is absent)")
    return REAL_LOG


def test_the_worked_example_on_the_real_log(tmp_path, real_log):
    before = tree_digest(real_log.parent)
    session = tmp_path / "raw" / "comma"
    done = drivefeel("init", real_log, "--out", session)
    assert done.exit_code == 0, done.output
    written = (session / "session.toml").read_text()
    assert written == doc_block("init"), "docs/data-format.md shows another skeleton than init writes"
    assert (session / "runs" / real_log.name).read_bytes() == real_log.read_bytes()
    assert (session / "questionnaire.csv").read_text() == "run_id,driver_id,q1,q2,q3,q4,q5\n"

    first = drivefeel("check", session)
    assert first.exit_code == 1
    assert first.output.splitlines()[0] == "comma: would be quarantined as a whole"
    assert [re.search(r"column '(\w+)': \[(\w+)\]", line).groups() for line in first.output.splitlines()[1:]] == [("track", "text"), ("vehicle", "text")]

    (session / "session.toml").write_text(doc_block("edited"))
    with open(session / "questionnaire.csv", "a") as handle:
        handle.write("comma2k19_segment40,d01,7,6,8,7,7\n")
    second = drivefeel("check", session)
    assert second.exit_code == 0 and second.output == "comma: would ingest cleanly: 1 runs\n"

    store = tmp_path / "store"
    ingested = drivefeel("ingest", tmp_path / "raw", "--store", store)
    assert ingested.exit_code == 0, ingested.output
    assert ingested.output.splitlines()[0] == "comma: ingested - 1 runs in, 0 quarantined"
    samples = pd.read_parquet(store / "samples" / "comma.parquet")
    report = (store / "reports" / "comma" / "report.md").read_text()
    kinematic = samples["vx_mps"] * samples["yaw_rate_radps"]
    assert f"peak |a_y| {np.abs(samples['ay_mps2']).max():.2f} m/s², peak |v_x·r| {np.abs(kinematic).max():.2f} m/s²" in report
    assert tree_digest(real_log.parent) == before  # the shared file is only read


def test_the_edited_example_differs_from_the_skeleton_only_where_the_doc_says():
    skeleton_lines, edited_lines = doc_block("init").splitlines(), doc_block("edited").splitlines()
    assert len(skeleton_lines) == len(edited_lines)
    changed = {a.split(" = ")[0].lstrip("# ") for a, b in zip(skeleton_lines, edited_lines) if a != b}
    assert changed == {"date", "track", "vehicle", "description", '"time"', '"CAN.speed"', '"CAN.steering_angle"', '"IMU.acc_x"', '"IMU.acc_y"', '"IMU.acc_z"', '"IMU.gyro_z"', "driver_id", "test", "target_speed_kmh", "obstacle_x_m", "obstacle_width_m", "lane_width_m"}
    channels = tomllib.loads(doc_block("edited"))["channels"]
    assert {raw for raw, c in channels.items() if c.get("sign") == -1} == {"IMU.acc_y", "IMU.acc_z", "IMU.gyro_z"}


@pytest.mark.parametrize(
    ("name", "unit", "canonical"),
    [
        ("Time", None, "t_s"),
        ("t_s", None, "t_s"),
        ("VehicleSpeed", "km/h", "vx_mps"),
        ("v_kmh", None, "vx_mps"),
        ("WheelSpeedFL", "km/h", None),
        ("IMU.acc_y", "m/s^2", "ay_mps2"),
        ("AccY", "g", "ay_mps2"),
        ("ay [m/s^2]", None, "ay_mps2"),
        ("LongAccel", "m/s^2", "ax_mps2"),
        ("YawRate", "deg/s", "yaw_rate_radps"),
        ("IMU.gyro_z", "rad/s", "yaw_rate_radps"),
        ("SteeringWheelAngle", "deg", "steering_wheel_rad"),
        ("SteeringRate", "deg/s", None),
        ("Heading", "deg", "psi_rad"),
        ("PosX", "m", "x_m"),
        ("IMU.acc_z", "m/s^2", "az_mps2"),
        ("Speed [deg]", None, None),  # the name says speed, the unit an angle: not guessed
    ],
)
def test_guessing_rules(name, unit, canonical):
    (line,) = guess_channels({name: unit}, master=None)
    assert line.canonical == canonical, (name_words(name), line)
    assert line.comment.startswith(REVIEW) == (canonical is not None)


def test_each_signal_is_guessed_once_and_the_rest_are_listed_commented_out():
    lines = guess_channels({"time": "s", "CAN.speed": "m/s", "GPS.speed": "m/s", "Gierrate": "deg/s"}, master="time")
    assert [(line.raw_name, line.canonical) for line in lines] == [("time", "t_s"), ("CAN.speed", "vx_mps"), ("GPS.speed", None), ("Gierrate", None)]
    assert "already mapped from 'CAN.speed'" in lines[2].comment


def test_a_csv_with_a_units_row_and_semicolons(tmp_path):
    log = tmp_path / "logs" / "run 1.csv"
    log.parent.mkdir()
    log.write_text("Zeit;v_kmh;ay [m/s^2];Yaw Rate;Bremsdruck\ns;km/h;m/s^2;deg/s;bar\n0,00;10,5;0,1;2,0;3\n", encoding="utf-8")
    made = skeleton(tmp_path / "raw" / "track-day", [log])
    document = tomllib.loads(made.session_toml)
    assert document["channels"] == {
        "Zeit": {"canonical": "t_s", "unit": "s"},
        "v_kmh": {"canonical": "vx_mps", "unit": "km/h"},
        "ay [m/s^2]": {"canonical": "ay_mps2", "unit": "m/s^2"},
        "Yaw Rate": {"canonical": "yaw_rate_radps", "unit": "deg/s"},
    }
    assert made.session_toml.count(REVIEW) == 4
    assert '# "Bremsdruck" = { canonical = "", unit = "bar" }  # not guessed' in made.session_toml
    assert "# the columns are separated by ';', not ','" in made.session_toml and "# the row under the header holds units" in made.session_toml
    (run,) = document["runs"]
    assert run == {"run_id": "run-1", "driver_id": "", "test": "", "file": "runs/run 1.csv", "target_speed_kmh": 0}
    assert document["session_id"] == "track-day" and made.questionnaire_csv == "run_id,driver_id,q1,q2,q3,q4,q5\n"


def test_a_file_inside_the_session_is_named_in_place_and_not_copied(tmp_path):
    session = tmp_path / "s1"
    (session / "logs").mkdir(parents=True)
    (session / "logs" / "a.csv").write_text("Time,Speed [km/h]\n0,1\n")
    done = drivefeel("init", session / "logs" / "a.csv", "--out", session)
    assert done.exit_code == 0, done.output
    assert tomllib.loads((session / "session.toml").read_text())["runs"][0]["file"] == "logs/a.csv"
    assert not (session / "runs").exists() and "copied" not in done.output


def test_init_never_writes_over_a_session(tmp_path):
    log = tmp_path / "a.csv"
    log.write_text("Time,Speed\n0,1\n")
    session = tmp_path / "s1"
    assert drivefeel("init", log, "--out", session).exit_code == 0
    (session / "session.toml").write_text("# edited by hand\n")
    before = tree_digest(session)
    again = drivefeel("init", log, "--out", session)
    assert again.exit_code == 2 and "[session_exists]" in again.output and "never writes over a session" in again.output
    assert tree_digest(session) == before


def test_an_unreadable_log_is_one_line_and_nothing_is_written(tmp_path):
    broken = tmp_path / "broken.mf4"
    broken.write_bytes(b"not an MDF file at all")
    done = drivefeel("init", broken, "--out", tmp_path / "s1")
    assert done.exit_code == 2 and len(done.output.splitlines()) == 1
    assert done.output.startswith(f"error: {broken}: cannot be read as MF4") and not (tmp_path / "s1").exists()
    other = tmp_path / "notes.txt"
    other.write_text("x")
    done = drivefeel("init", other, "--out", tmp_path / "s1")
    assert done.exit_code == 2 and "must end in one of .csv, .parquet, .mf4, .mdf" in done.output


def test_two_logs_of_one_name_are_refused(tmp_path):
    for folder in ("a", "b"):
        (tmp_path / folder).mkdir()
        (tmp_path / folder / "run.csv").write_text("Time\n0\n")
    done = drivefeel("init", tmp_path / "a" / "run.csv", tmp_path / "b" / "run.csv", "--out", tmp_path / "s1")
    assert done.exit_code == 2 and "a second file named 'run.csv'" in done.output and not (tmp_path / "s1").exists()
