"""Every ingest's readable report: reports/<session>/report.md with two figures per ingested run,
for clean, partial and wholly quarantined sessions; rewritten and removed with the session."""

from __future__ import annotations

import re
import shutil

import numpy as np
import pandas as pd
import tomli_w

from fieldsim import closedform
from foundation.catalog import Store
from pipeline import report

PNG = b"\x89PNG\r\n\x1a\n"


def linked_figures(text: str) -> list[str]:
    return re.findall(r"!\[[^\]]*\]\((figures/[^)]+)\)", text)


def partial_session(store):
    """s1 with three runs, r2's speed logged far over the speed range: r2 is quarantined."""
    document = closedform.session_document("s1")
    bad = closedform.run_signals("obstacle_avoidance", 60.0).assign(VehicleSpeed=400.0)
    return closedform.write_session(store.raw, document, signals={"r2": bad})


def test_a_clean_session_has_a_report_with_two_figures_per_run(store):
    closedform.write_session(store.raw, closedform.session_document("s1"))
    result = store.ingest(figures=True)
    assert result.clean
    paths = Store(store.out)
    text = paths.readable_report("s1").read_text()
    assert text.startswith("# Session s1: ingested") and "## Failures" not in text
    assert linked_figures(text) == [f"figures/r{k}-{kind}.png" for k in (1, 2, 3) for kind in ("signals", "ay-vs-vx-r")]
    for link in linked_figures(text):
        assert (paths.reports("s1") / link).read_bytes().startswith(PNG)
    assert not paths.quarantine("s1").exists()  # report.json only where something failed


def test_the_report_states_the_peaks_of_the_stored_samples(store):
    closedform.write_session(store.raw, closedform.session_document("s1"))
    store.ingest(figures=True)
    samples = pd.read_parquet(Store(store.out).samples("s1"))
    text = Store(store.out).readable_report("s1").read_text()
    for run_id, run in samples.groupby("run_id", observed=True):
        kinematic = report.kinematic_lateral_acceleration(run["vx_mps"], run["yaw_rate_radps"])
        line = f"peak |a_y| {np.abs(run['ay_mps2']).max():.2f} m/s², peak |v_x·r| {np.abs(kinematic).max():.2f} m/s²"
        assert line in text.split(f"### {run_id}\n", 1)[1].split("###")[0]


def test_a_partial_session_lists_its_failures_and_draws_only_the_runs_that_went_in(store):
    partial_session(store)
    store.ingest(figures=True)
    paths = Store(store.out)
    text = paths.readable_report("s1").read_text()
    failures = store.failures("s1")
    assert failures and all(f["rule"] == "speed_range" for f in failures)
    assert text.startswith("# Session s1: partly ingested")
    assert f"## Failures ({len(failures)})" in text and "| speed_range |" in text
    assert "Runs: `r2`" in text and "Their questionnaire rows, as written:" in text
    assert sorted(p.name for p in paths.report_figures("s1").iterdir()) == ["r1-ay-vs-vx-r.png", "r1-signals.png", "r3-ay-vs-vx-r.png", "r3-signals.png"]


def test_a_session_quarantined_as_a_whole_is_a_list_of_failures(store):
    document = closedform.session_document("s1")
    del document["track"]
    closedform.write_session(store.raw, document)
    store.ingest(figures=True)
    paths = Store(store.out)
    text = paths.readable_report("s1").read_text()
    assert text.startswith("# Session s1: quarantined") and "none of its runs was read" in text
    assert "| required_column |" in text and "| track |" in text
    assert not paths.report_figures("s1").exists() and "## Runs" not in text


def test_the_report_is_rewritten_with_the_session_and_removed_with_it(store):
    folder = partial_session(store)
    store.ingest(figures=True)
    paths = Store(store.out)
    closedform.write_session(store.raw, closedform.session_document("s1"))  # r2 fixed
    store.ingest(figures=True)
    text = paths.readable_report("s1").read_text()
    assert text.startswith("# Session s1: ingested") and "## Failures" not in text
    assert len(list(paths.report_figures("s1").iterdir())) == 6
    document = closedform.session_document("s1")
    document["runs"] = document["runs"][:1]
    (folder / "session.toml").write_text(tomli_w.dumps(document))
    closedform.questionnaire(document).to_csv(folder / "questionnaire.csv", index=False)
    store.ingest(figures=True)
    assert sorted(p.name for p in paths.report_figures("s1").iterdir()) == ["r1-ay-vs-vx-r.png", "r1-signals.png"]
    shutil.rmtree(folder)
    store.ingest(figures=True)
    assert not paths.reports("s1").exists()


def test_a_store_without_reports_gets_them_at_the_next_ingest(store):
    closedform.write_session(store.raw, closedform.session_document("s1"))
    store.ingest(figures=True)
    paths = Store(store.out)
    shutil.rmtree(paths.reports("s1"))
    outcome = store.ingest(figures=True).outcomes[0]
    assert outcome.status == "ingested" and paths.readable_report("s1").is_file()


def test_without_figures_the_report_says_so_and_a_later_ingest_draws_them(store):
    closedform.write_session(store.raw, closedform.session_document("s1"))
    store.ingest(figures=False)
    paths = Store(store.out)
    text = paths.readable_report("s1").read_text()
    assert "Figures not drawn (`drivefeel ingest --no-figures`)." in text and not linked_figures(text)
    assert not paths.report_figures("s1").exists() and "### r1" in text
    assert store.ingest(figures=False).outcomes[0].status == "up_to_date"
    assert store.ingest(figures=True).outcomes[0].status == "ingested"
    assert len(linked_figures(paths.readable_report("s1").read_text())) == 6


def test_warnings_of_a_report_are_shown_when_it_has_them():
    said = {"session_id": "s1", "status": "ingested", "runs_ingested": 0, "failures": [], "warnings": [{"file": "raw/s1/runs/r1.csv", "column": "ay_mps2", "rule": "lateral_consistency", "message": "a_y and v_x·r disagree in sign"}]}
    text, figures = report.render(said, pd.DataFrame(), None)
    assert "## Warnings (1)" in text and "| raw/s1/runs/r1.csv | ay_mps2 | lateral_consistency | a_y and v_x·r disagree in sign |" in text
    assert figures == {}
    text, _ = report.render({**said, "warnings": []}, pd.DataFrame(), None)
    assert "## Warnings (0)" in text and "None." in text
    assert "## Warnings" not in report.render({k: v for k, v in said.items() if k != "warnings"}, pd.DataFrame(), None)[0]
