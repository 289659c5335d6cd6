"""Questionnaires as a team brings them: an .xlsx workbook (a named sheet, a title row above the
header), or a CSV in a spreadsheet's dialect; the rules are those of questionnaire.csv."""

from __future__ import annotations

import json

import openpyxl
import pandas as pd
import pytest

from fieldsim import closedform
from pipeline.ingest import ingest


def write_workbook(path, rows: list[list], sheet: str = "Answers", other_sheets: tuple[str, ...] = ("Notes",), title: str | None = None) -> None:
    book = openpyxl.Workbook()
    book.active.title = other_sheets[0] if other_sheets else sheet
    sheet_ = book.create_sheet(sheet) if other_sheets else book.active
    for name in other_sheets[1:]:
        book.create_sheet(name)
    if title is not None:
        sheet_.append([title])
    for row in rows:
        sheet_.append(row)
    book.save(path)


def answer_rows(document: dict) -> list[list]:
    answers = closedform.questionnaire(document)
    return [list(answers.columns)] + answers.astype(object).values.tolist()


def session(tmp_path, questionnaire: dict | None = None, remove_csv: bool = True):
    document = closedform.session_document()
    if questionnaire is not None:
        document["questionnaire"] = questionnaire
    raw = tmp_path / "raw"
    raw.mkdir()
    folder = closedform.write_session(raw, document, folder_name="s1")
    if remove_csv:
        (folder / "questionnaire.csv").unlink()
    return document, raw, folder


def report(out) -> dict:
    return json.loads((out / "quarantine" / "s1" / "report.json").read_text())


def failures_of(result) -> list[str]:
    return [f.describe() for o in result.outcomes for f in o.failures]


def stored_answers(out) -> pd.DataFrame:
    return pd.read_parquet(out / "questionnaire.parquet").drop(columns="session_id")


def test_xlsx_questionnaire_is_found_and_read(tmp_path):
    document, raw, folder = session(tmp_path)
    write_workbook(folder / "questionnaire.xlsx", answer_rows(document), other_sheets=())
    result = ingest(raw, tmp_path / "out")
    assert result.clean, failures_of(result)
    pd.testing.assert_frame_equal(stored_answers(tmp_path / "out"), closedform.questionnaire(document), check_dtype=False)
    formats = json.loads((tmp_path / "out" / "manifest.json").read_text())["sessions"]["s1"]["formats"]
    assert formats["questionnaire.xlsx"] == {"format": "xlsx", "sheet": None, "skip_rows": 0}


def test_named_sheet_below_a_title_row(tmp_path):
    document, raw, folder = session(tmp_path, {"file": "answers/track-day.xlsx", "sheet": "Answers", "skip_rows": 1})
    (folder / "answers").mkdir()
    write_workbook(folder / "answers" / "track-day.xlsx", answer_rows(document), title="Track day 20 Nov, filled in by the drivers")
    result = ingest(raw, tmp_path / "out")
    assert result.clean, failures_of(result)
    pd.testing.assert_frame_equal(stored_answers(tmp_path / "out"), closedform.questionnaire(document), check_dtype=False)


def test_missing_sheet_names_the_sheets_there_are(tmp_path):
    document, raw, folder = session(tmp_path, {"file": "questionnaire.xlsx", "sheet": "Antworten"})
    write_workbook(folder / "questionnaire.xlsx", answer_rows(document))
    result = ingest(raw, tmp_path / "out")
    assert [o.status for o in result.outcomes] == ["quarantined"]
    (failure,) = report(tmp_path / "out")["failures"]
    assert (failure["rule"], failure["column"], failure["value"]) == ("sheet_exists", "questionnaire.sheet", "Antworten")
    assert "Notes, Answers" in failure["message"]


def test_xlsx_answers_keep_the_rules(tmp_path):
    document, raw, folder = session(tmp_path)
    rows = answer_rows(document)
    rows[2][3] = 7.5  # r2's q2, spreadsheet row 3 = data row 2
    rows[3][4] = 12  # r3's q3, off the 1..10 scale
    write_workbook(folder / "questionnaire.xlsx", rows, other_sheets=())
    result = ingest(raw, tmp_path / "out")
    found = {(f["rule"], f["row"], f["column"], f["value"]) for f in report(tmp_path / "out")["failures"]}
    assert found == {("answer_integer", 2, "q2", "7.5"), ("answer_on_scale", 3, "q3", "12")}
    assert result.outcomes[0].runs_ingested == 1


def test_file_that_is_no_workbook(tmp_path):
    document, raw, folder = session(tmp_path)
    (folder / "questionnaire.xlsx").write_bytes(b"run_id,driver_id\n")
    result = ingest(raw, tmp_path / "out")
    (failure,) = report(tmp_path / "out")["failures"]
    assert failure["rule"] == "xlsx_syntax" and failure["file"].endswith("s1/questionnaire.xlsx")
    assert [o.status for o in result.outcomes] == ["quarantined"]


def test_both_questionnaires_need_a_choice(tmp_path):
    document, raw, folder = session(tmp_path, remove_csv=False)
    write_workbook(folder / "questionnaire.xlsx", answer_rows(document))
    ingest(raw, tmp_path / "out")
    (failure,) = report(tmp_path / "out")["failures"]
    assert failure["rule"] == "one_questionnaire" and "[questionnaire] file" in failure["message"]


def test_semicolon_decimal_comma_questionnaire_as_declared(tmp_path):
    document, raw, folder = session(tmp_path, {"delimiter": ";", "decimal": ",", "encoding": "cp1252", "comment": "#"})
    answers = closedform.questionnaire(document)
    items = [c for c in answers.columns if c.startswith("q")]
    text = "# Fragebogen, Prüfgelände\n" + answers.astype({c: float for c in items}).to_csv(index=False, sep=";", decimal=",")  # "7,0"
    (folder / "questionnaire.csv").write_bytes(text.encode("cp1252"))
    result = ingest(raw, tmp_path / "out")
    assert result.clean, failures_of(result)
    pd.testing.assert_frame_equal(stored_answers(tmp_path / "out"), answers, check_dtype=False)


def test_semicolon_questionnaire_undeclared_is_one_failure_naming_the_delimiter(tmp_path):
    document, raw, folder = session(tmp_path)
    closedform.questionnaire(document).to_csv(folder / "questionnaire.csv", index=False, sep=";")
    ingest(raw, tmp_path / "out")
    (failure,) = report(tmp_path / "out")["failures"]
    assert failure["rule"] == "csv_dialect"
    assert "set [questionnaire] delimiter = ';'" in failure["message"]


@pytest.mark.parametrize(
    "table, rule, column",
    [
        ({"file": "answers.ods"}, "file_format", "questionnaire.file"),
        ({"delimiter": ""}, "delimiter", "questionnaire.delimiter"),
        ({"units_row": True}, "known_column", "questionnaire.units_row"),
    ],
)
def test_bad_questionnaire_keys(tmp_path, table, rule, column):
    session(tmp_path, table, remove_csv=False)
    result = ingest(tmp_path / "raw", tmp_path / "out")
    assert [o.status for o in result.outcomes] == ["quarantined"]
    (failure,) = report(tmp_path / "out")["failures"]
    assert (failure["rule"], failure["column"]) == (rule, column)


def test_questionnaire_file_outside_the_session(tmp_path):
    session(tmp_path, {"file": "../questionnaire.csv"}, remove_csv=False)
    ingest(tmp_path / "raw", tmp_path / "out")
    (failure,) = report(tmp_path / "out")["failures"]
    assert failure["rule"] == "file_inside_session"
