"""Ingestion on Dask (``drivefeel ingest --workers/--scheduler``): the same store as on one
machine, its guarantees kept, on a real local cluster of worker processes."""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys

import pandas as pd
import pytest

from fieldsim import closedform
from foundation.cluster import dask_client
from foundation.files import LOCK
from pipeline.ingest import ingest
from tests.support import DEMO_RAW


def contents(folder) -> dict[str, str]:
    """Every file of a store (but the lock and the manifest's timestamps) by content hash."""
    found = {}
    for path in sorted(folder.rglob("*")):
        if not path.is_file() or path.name == LOCK:
            continue
        data = path.read_bytes()
        if path.name == "manifest.json":
            manifest = json.loads(data)
            data = json.dumps({k: v for k, v in manifest.items() if "time" not in k}, sort_keys=True).encode()
        found[path.relative_to(folder).as_posix()] = hashlib.sha256(data).hexdigest()
    return found


@pytest.fixture(scope="module")
def raw(tmp_path_factory):
    """Four small sessions, one of them with a bad answer (quarantined in part)."""
    root = tmp_path_factory.mktemp("raw")
    for k in range(1, 4):
        closedform.write_session(root, closedform.session_document(f"s{k}"))
    answers = closedform.questionnaire(closedform.session_document("s4")).astype(object)
    answers.loc[0, "q1"] = "x"
    closedform.write_session(root, closedform.session_document("s4"), answers)
    return root


@pytest.fixture(scope="module")
def client():
    with dask_client(workers=2) as client:
        yield client


def test_two_workers_write_the_same_store_as_one_machine(raw, client, tmp_path):
    serial = ingest(raw, tmp_path / "serial")
    parallel = ingest(raw, tmp_path / "dask", client=client)
    assert [o.status for o in parallel.outcomes] == [o.status for o in serial.outcomes] == ["ingested"] * 3 + ["partial"]
    assert parallel.quarantined_sessions == serial.quarantined_sessions == ["s4"]
    assert contents(tmp_path / "dask") == contents(tmp_path / "serial")
    assert len(client.scheduler_info()["workers"]) == 2


def test_a_rerun_on_dask_leaves_unchanged_sessions_alone_and_takes_a_changed_one(raw, client, tmp_path):
    out = tmp_path / "store"
    ingest(raw, out, client=client)
    before = {p: p.stat().st_mtime_ns for p in out.rglob("*.parquet")}
    again = ingest(raw, out, client=client)
    assert [o.status for o in again.outcomes] == ["up_to_date"] * 4 and again.dataset is None
    assert {p: p.stat().st_mtime_ns for p in out.rglob("*.parquet")} == before
    changed = tmp_path / "raw"
    subprocess.run(["cp", "-r", str(raw), str(changed)], check=True)
    closedform.write_session(changed, closedform.session_document("s2", n_runs=2))
    third = ingest(changed, out, client=client)
    assert {o.session_id: o.status for o in third.outcomes}["s2"] == "ingested"
    assert pd.read_parquet(out / "sessions.parquet").query("session_id == 's2'").shape[0] == 2


def test_the_command_validates_on_a_local_cluster(tmp_path, demo_store):
    """``--workers 2`` from the command line, on the committed demo sessions; the serial ingest
    of the same sessions is the shared ``demo_store``."""
    done = subprocess.run([sys.executable, "-m", "drivefeel.cli", "ingest", str(DEMO_RAW), "--out", str(tmp_path / "store"), "--workers", "2"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    serial = demo_store.result
    assert serial.clean and contents(tmp_path / "store") == contents(demo_store.path)
