"""The store's guarantees: idempotent, incremental, atomic, locked, and raw data left alone."""

from __future__ import annotations

import hashlib
import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

import pipeline.ingest
from fieldsim import closedform
from foundation.files import LOCK
from pipeline.settings import IngestSettings
from schemas.runlog import RunLogRules

DRIVEFEEL = [sys.executable, "-m", "drivefeel.cli"]


def snapshot(folder: Path) -> dict[str, tuple[int, str]]:
    """Every file below ``folder`` (but the lock) with its modification time and content hash."""
    return {
        p.relative_to(folder).as_posix(): (p.stat().st_mtime_ns, hashlib.sha256(p.read_bytes()).hexdigest())
        for p in sorted(folder.rglob("*"))
        if p.is_file() and p.name != LOCK
    }


def two_sessions(store, bad_second: bool = False):
    closedform.write_session(store.raw, closedform.session_document("s1"))
    answers = None
    if bad_second:
        answers = closedform.questionnaire(closedform.session_document("s2")).astype(object)
        answers.loc[0, "q1"] = "x"
    closedform.write_session(store.raw, closedform.session_document("s2"), answers)


def assert_readable(out: Path, killed: bool = False) -> None:
    """Every file of the store parses, no temporary file is left, and the tables agree with the manifest.

    ``killed``: a writer was killed, which may leave the one temporary file it was writing
    (hidden, beside its target; the next ingest removes it under the lock) but no other."""
    temporaries = list(out.rglob("*.tmp"))
    if killed:
        assert len(temporaries) <= 1 and all(t.name.startswith(".") for t in temporaries), temporaries
    else:
        assert not temporaries
    manifest = json.loads((out / "manifest.json").read_text())
    for path in out.rglob("*.parquet"):
        pd.read_parquet(path)
    for path in out.rglob("report.json"):
        json.loads(path.read_text())
    runs = pd.read_parquet(out / "sessions.parquet")
    for session_id, entry in manifest["sessions"].items():
        assert sorted(runs.loc[runs["session_id"] == session_id, "run_id"]) == entry["runs_ingested"]
        if entry["runs_ingested"]:
            samples = pd.read_parquet(out / "samples" / f"{session_id}.parquet")
            assert sorted(samples["run_id"].unique()) == entry["runs_ingested"]
    assert set(runs["session_id"]) <= set(manifest["sessions"])


def test_second_run_writes_nothing(store):
    two_sessions(store, bad_second=True)
    first = store.ingest()
    assert [o.status for o in first.outcomes] == ["ingested", "partial"]
    before = snapshot(store.out)
    time.sleep(0.01)
    second = store.ingest()
    assert [o.status for o in second.outcomes] == ["up_to_date", "up_to_date"]
    assert snapshot(store.out) == before
    assert second.quarantined_sessions == ["s2"]


def test_changed_file_reprocesses_its_session_only(store):
    two_sessions(store)
    store.ingest()
    before = snapshot(store.out)
    run = store.raw / "s2" / "runs" / "r1.csv"
    frame = pd.read_csv(run)
    frame.loc[5, "VehicleSpeed"] += 1.0
    frame.to_csv(run, index=False)
    result = store.ingest()
    assert {o.session_id: o.status for o in result.outcomes} == {"s1": "up_to_date", "s2": "ingested"}
    after = snapshot(store.out)
    assert after["samples/s1.parquet"] == before["samples/s1.parquet"]
    assert after["samples/s2.parquet"] != before["samples/s2.parquet"]
    samples = pd.read_parquet(store.out / "samples" / "s2.parquet")
    first = samples[samples["run_id"] == "r1"].reset_index(drop=True)
    assert first.loc[5, "vx_mps"] == pytest.approx(frame.loc[5, "VehicleSpeed"] / 3.6)


def test_added_and_removed_sessions(store):
    two_sessions(store)
    store.ingest()
    before = snapshot(store.out)
    closedform.write_session(store.raw, closedform.session_document("s3"))
    result = store.ingest()
    assert {o.session_id: o.status for o in result.outcomes} == {"s1": "up_to_date", "s2": "up_to_date", "s3": "ingested"}
    assert snapshot(store.out)["samples/s1.parquet"] == before["samples/s1.parquet"]
    for path in (store.raw / "s2").rglob("*"):
        if path.is_file():
            path.unlink()
    for path in sorted((store.raw / "s2").rglob("*"), reverse=True):
        path.rmdir()
    (store.raw / "s2").rmdir()
    result = store.ingest()
    assert {o.session_id: o.status for o in result.outcomes}["s2"] == "removed"
    assert not (store.out / "samples" / "s2.parquet").exists()
    assert set(pd.read_parquet(store.out / "sessions.parquet")["session_id"]) == {"s1", "s3"}
    assert_readable(store.out)


def test_fixed_session_leaves_quarantine(store):
    two_sessions(store, bad_second=True)
    store.ingest()
    assert (store.out / "quarantine" / "s2" / "report.json").exists()
    closedform.questionnaire(closedform.session_document("s2")).to_csv(store.raw / "s2" / "questionnaire.csv", index=False)
    result = store.ingest()
    assert result.clean and not (store.out / "quarantine" / "s2").exists()
    assert len(pd.read_parquet(store.out / "questionnaire.parquet")) == 6


def test_changed_rules_reprocess(store):
    two_sessions(store)
    store.ingest()
    stricter = IngestSettings(rules=RunLogRules(max_speed_mps=10.0))  # the 60 km/h runs break it
    result = store.ingest(settings=stricter)
    assert [o.status for o in result.outcomes] == ["partial", "partial"]
    assert {f.rule for o in result.outcomes for f in o.failures} == {"speed_range"}


def test_raw_data_is_never_modified(store):
    two_sessions(store, bad_second=True)
    before = snapshot(store.raw)
    store.ingest()
    store.ingest()
    assert snapshot(store.raw) == before


def test_crash_between_sessions_leaves_store_readable(store, monkeypatch):
    for name in ("s1", "s2", "s3"):
        closedform.write_session(store.raw, closedform.session_document(name))
    store.ingest()
    for name in ("s1", "s2", "s3"):  # change every session, then crash after the first commit
        (store.raw / name / "questionnaire.csv").write_text(
            closedform.questionnaire(closedform.session_document(name)).assign(q1=9).to_csv(index=False)
        )
    commit = pipeline.ingest._commit
    calls = []

    def crash_after_one(*args, **kwargs):
        if calls:
            raise KeyboardInterrupt("power cut")
        calls.append(1)
        commit(*args, **kwargs)

    monkeypatch.setattr(pipeline.ingest, "_commit", crash_after_one)
    with pytest.raises(KeyboardInterrupt):
        store.ingest()
    assert_readable(store.out)
    answers = pd.read_parquet(store.out / "questionnaire.parquet").set_index("session_id")["q1"]
    assert set(answers["s1"]) == {9} and 9 not in set(answers["s2"])
    monkeypatch.undo()
    result = store.ingest()
    assert {o.session_id: o.status for o in result.outcomes} == {"s1": "up_to_date", "s2": "ingested", "s3": "ingested"}
    assert set(pd.read_parquet(store.out / "questionnaire.parquet")["q1"]) == {9}


def test_killed_process_leaves_store_readable(store):
    for k in range(8):
        document = closedform.session_document(f"s{k}", n_runs=6)
        signals = {r["run_id"]: closedform.run_signals(r["test"], r["target_speed_kmh"], duration_s=20.0) for r in document["runs"]}
        closedform.write_session(store.raw, document, signals=signals)
    process = subprocess.Popen([*DRIVEFEEL, "ingest", str(store.raw), "--out", str(store.out)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.monotonic() + 60
    while not (store.out / "manifest.json").exists() and process.poll() is None and time.monotonic() < deadline:
        time.sleep(0.005)
    process.send_signal(signal.SIGKILL)
    assert process.wait() == -signal.SIGKILL  # killed mid-ingest, not finished
    assert_readable(store.out, killed=True)
    result = store.ingest()
    assert result.clean and sum(o.runs_ingested for o in result.outcomes) == 48
    assert_readable(store.out)


def test_concurrent_ingests(store):
    for k in range(4):
        closedform.write_session(store.raw, closedform.session_document(f"s{k}"))
    command = [*DRIVEFEEL, "ingest", str(store.raw), "--out", str(store.out)]
    processes = [subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for _ in range(2)]
    outputs = [p.communicate(timeout=120) for p in processes]
    assert [p.returncode for p in processes] == [0, 0], outputs
    ingested_lines = sum(out.count(": ingested") for out, _ in outputs)
    assert ingested_lines == 4  # each session processed once, by one of the two
    assert any("4 session(s) up to date" in out for out, _ in outputs)
    assert_readable(store.out)
    assert len(pd.read_parquet(store.out / "sessions.parquet")) == 12


def test_lock_timeout(store):
    from filelock import FileLock

    closedform.write_session(store.raw)
    store.out.mkdir()
    with FileLock(store.out / LOCK):
        done = subprocess.run(
            [*DRIVEFEEL, "--set", "ingest.lock_timeout_s=0.2", "ingest", str(store.raw), "--out", str(store.out)],
            capture_output=True,
            text=True,
            timeout=60,
        )
    assert done.returncode == 3
    assert "held by another ingest" in done.stderr and "Traceback" not in done.stderr
    assert not (store.out / "manifest.json").exists()


def test_stale_temporary_files_are_cleared(store):
    closedform.write_session(store.raw)
    (store.out / "samples").mkdir(parents=True)
    stale = store.out / "samples" / ".s1.parquet.999.tmp"
    stale.write_bytes(b"half")
    store.ingest()
    assert not stale.exists()


def test_a_fault_of_drivefeel_quarantines_one_session(store, monkeypatch):
    two_sessions(store)
    canonical_runs = pipeline.ingest.canonical_runs

    def fails_on_s1(raw_runs, files, *args):
        if any("/s1/" in f for f in files.values()):
            raise ZeroDivisionError("a bug")
        return canonical_runs(raw_runs, files, *args)

    monkeypatch.setattr(pipeline.ingest, "canonical_runs", fails_on_s1)
    result = store.ingest()
    assert {o.session_id: o.status for o in result.outcomes} == {"s1": "quarantined", "s2": "ingested"}
    report = store.report("s1")
    assert report["failures"][0]["rule"] == "internal_error" and "ZeroDivisionError" in report["traceback"]
    assert_readable(store.out)
