"""Scores, labels and runs.parquet: hand-checked rows, the demo dataset, rebuilds only on change."""

from __future__ import annotations

import json
import subprocess
import sys
import tomllib

import numpy as np
import pandas as pd
import pyarrow.parquet as pq
import pytest

from drivefeel.settings import load_settings
from foundation.config import SettingsError
from foundation.files import PARQUET_METADATA_KEY, sha256
from pipeline.dataset import COLUMNS, DatasetSettings, config_hash
from pipeline.ingest import ingest
from pipeline.scores import (
    LabelThresholds,
    QuestionnaireSettings,
    item_weights,
    labels,
    scores,
)
from pipeline.settings import IngestSettings
from schemas.signals import INDEX_COLUMNS
from tests.support import DEMO_RAW
from vehicle.indices import DerivativeFilter

PAPER_WEIGHTS = (0.09, 0.18, 0.18, 0.18, 0.37)
DEMO = DEMO_RAW


def answers(rows, scale=(1, 10)) -> pd.DataFrame:
    frame = pd.DataFrame(rows, columns=["q1", "q2", "q3", "q4", "q5"])
    return frame.assign(scale_min=scale[0], scale_max=scale[1])


def test_scores_and_labels_on_hand_checked_rows():
    rows = answers([(7, 8, 6, 7, 8), (5, 5, 5, 5, 5), (4, 4, 4, 4, 5), (7, 7, 7, 7, 7), (10, 10, 10, 10, 10)])
    w = np.array(PAPER_WEIGHTS)
    s = scores(rows, w, (1.0, 10.0))
    # 0.09*7 + 0.18*(8+6+7) + 0.37*8 = 0.63 + 3.78 + 2.96
    assert list(s) == pytest.approx([7.37, 5.0, 4.37, 7.0, 10.0])
    assert list(labels(s, LabelThresholds())) == ["good", "normal", "poor", "good", "good"]
    # exactly on a threshold is on it, despite 0.09*7 + ... not being exact in binary
    assert s.iloc[3] == 7.0
    assert list(labels(s, LabelThresholds(good_from=7.5, poor_below=4.0))) == ["normal", "normal", "normal", "normal", "good"]


def test_answers_on_another_scale_are_mapped_onto_the_score_scale():
    five_point = answers([(5, 5, 5, 5, 5), (1, 1, 1, 1, 1), (3, 3, 3, 3, 3)], scale=(1, 5))
    assert list(scores(five_point, np.array(PAPER_WEIGHTS), (1.0, 10.0))) == pytest.approx([10.0, 1.0, 5.5])


def test_weights_come_from_the_matrix_or_are_given():
    weights, result = item_weights(QuestionnaireSettings())
    assert [round(w, 2) for w in weights] == list(PAPER_WEIGHTS) and result.cr < 0.1
    given, none = item_weights(QuestionnaireSettings(weights=PAPER_WEIGHTS))
    assert list(given) == list(PAPER_WEIGHTS) and none is None


@pytest.mark.parametrize(
    "toml, message",
    [
        ("[dataset.questionnaire]\nweights = [0.2, 0.2, 0.2, 0.2, 0.3]\n", "sum to 1"),
        ("[dataset.questionnaire]\nweights = [0.5, 0.5]\n", "5 positive numbers"),
        ("[dataset.questionnaire]\nweights = [-0.1, 0.3, 0.3, 0.2, 0.3]\n", "positive"),
        ("[dataset.questionnaire]\nmatrix = [[1, 9, 0.111], [0.111, 1, 9], [9, 0.111, 1]]\n", "5 rows"),
        (
            "[dataset.questionnaire]\nmatrix = [[1,9,9,9,9],[0.111,1,9,0.111,9],[0.111,0.111,1,9,0.111],[0.111,9,0.111,1,9],[0.111,0.111,9,0.111,1]]\n",
            "consistency ratio",
        ),
        ("[dataset.questionnaire]\nmatrix = [[1,2,1,1,1],[1,1,1,1,1],[1,1,1,1,1],[1,1,1,1,1],[1,1,1,1,1]]\n", "not reciprocal"),
        ("[dataset.labels]\ngood_from = 4.0\n", "must not exceed"),
        ("[dataset.questionnaire]\nscore_scale = [10, 1]\n", "score_scale"),
        ("[ingest.derivatives]\nmethod = 'spline'\n", "savgol or butterworth"),
        ("[dataset.aggregates]\nay_mps2 = 'max'\n", "must be one of"),
    ],
)
def test_a_bad_project_config_is_refused_on_load_with_a_clear_message(tmp_path, toml, message):
    config = tmp_path / "drivefeel.toml"
    config.write_text(toml)
    with pytest.raises(SettingsError, match=message):
        load_settings(config)


def test_the_cli_refuses_a_bad_config_before_ingesting(tmp_path):
    (tmp_path / "drivefeel.toml").write_text("[dataset.questionnaire]\nweights = [0.2, 0.2, 0.2, 0.2, 0.3]\n")
    done = subprocess.run([sys.executable, "-m", "drivefeel.cli", "ingest", str(DEMO), "--out", str(tmp_path / "out")], capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 2
    assert "dataset.questionnaire" in done.stderr and "sum to 1" in done.stderr and "Traceback" not in done.stderr
    assert not (tmp_path / "out").exists()


def test_ingest_builds_runs_parquet_from_the_demo_sessions(demo_store):
    out, result = demo_store.path, demo_store.result
    runs = pd.read_parquet(out / "runs.parquet")
    assert result.dataset is not None and len(result.dataset) == len(runs) == 60
    assert list(runs.columns) == list(COLUMNS)
    assert set(runs["label"]) == {"good", "normal", "poor"}
    assert runs["simulated"].all() and set(runs["test"]) == {"turning", "obstacle_avoidance"}
    assert (runs["config_hash"] == config_hash(DatasetSettings(), DerivativeFilter())).all()
    assert runs[list(INDEX_COLUMNS)].notna().all().all() and (runs[list(INDEX_COLUMNS)] >= 0).all().all()


def test_run_rows_agree_with_the_store(demo_store):
    out = demo_store.path
    runs = pd.read_parquet(out / "runs.parquet")
    questionnaire = pd.read_parquet(out / "questionnaire.parquet")
    joined = runs.merge(questionnaire, on=["session_id", "run_id"], suffixes=("", "_store"))
    for item in ("q1", "q2", "q3", "q4", "q5"):
        assert (joined[item] == joined[f"{item}_store"]).all()
    weights, _ = item_weights(QuestionnaireSettings())
    assert np.allclose(runs["score"], runs[["q1", "q2", "q3", "q4", "q5"]].to_numpy() @ weights, atol=1e-8)
    samples = pd.read_parquet(out / "samples" / "sim2026-obstacle.parquet")
    assert {"lateral_jerk_mps3", "yaw_acc_radps2"} <= set(samples.columns)
    one = samples[samples["run_id"] == "r001"]
    row = runs[(runs["session_id"] == "sim2026-obstacle") & (runs["run_id"] == "r001")].iloc[0]
    assert row["ay_mps2"] == pytest.approx(one["ay_mps2"].abs().max())
    assert row["lateral_jerk_mps3"] == pytest.approx(one["lateral_jerk_mps3"].abs().max())
    assert row["vx_mps"] == pytest.approx(one["vx_mps"].mean())


def test_unchanged_input_and_config_rebuild_nothing_and_a_changed_config_rebuilds(tmp_path):
    out = tmp_path / "store"
    ingest(DEMO, out)
    before = (out / "runs.parquet").stat().st_mtime_ns
    again = ingest(DEMO, out)
    assert again.dataset is None and (out / "runs.parquet").stat().st_mtime_ns == before
    stricter = DatasetSettings(labels=LabelThresholds(good_from=8.0))
    relabelled = ingest(DEMO, out, dataset_settings=stricter)
    assert relabelled.dataset is not None
    assert all(o.status == "up_to_date" for o in relabelled.outcomes)  # only the dataset was rebuilt
    runs = pd.read_parquet(out / "runs.parquet")
    assert (runs["config_hash"] == config_hash(stricter, DerivativeFilter())).all()
    assert (runs["label"] == "good").sum() < (relabelled.dataset["score"] >= 7.0).sum()
    # a different differentiator changes the per-sample indices: the sessions are processed again
    wider = IngestSettings(derivatives=DerivativeFilter(window_s=0.5))
    refiltered = ingest(DEMO, out, wider, dataset_settings=stricter)
    assert all(o.status == "ingested" for o in refiltered.outcomes)
    assert (refiltered.dataset["lateral_jerk_mps3"] < runs["lateral_jerk_mps3"]).mean() > 0.9  # smoother: lower peaks


def test_a_runs_table_of_an_older_layout_is_rebuilt_by_the_next_ingest(tmp_path):
    out = tmp_path / "store"
    ingest(DEMO, out)
    # as an older drivefeel left it: no features' definition in the metadata, a key without the format
    runs = pd.read_parquet(out / "runs.parquet")
    runs.to_parquet(out / "runs.parquet")
    manifest = json.loads((out / "manifest.json").read_text())
    manifest["dataset"]["key"] = sha256(json.dumps({"sessions": manifest["sessions"], "config_hash": manifest["dataset"]["config_hash"]}, sort_keys=True).encode())
    (out / "manifest.json").write_text(json.dumps(manifest))
    assert PARQUET_METADATA_KEY not in (pq.read_schema(out / "runs.parquet").metadata or {})
    again = ingest(DEMO, out)
    assert again.dataset is not None and all(o.status == "up_to_date" for o in again.outcomes)
    assert "signals" in json.loads(pq.read_schema(out / "runs.parquet").metadata[PARQUET_METADATA_KEY])
    assert ingest(DEMO, out).dataset is None  # and then it is up to date


def test_an_empty_raw_directory_gives_an_empty_dataset(tmp_path):
    (tmp_path / "raw").mkdir()
    result = ingest(tmp_path / "raw", tmp_path / "out")
    runs = pd.read_parquet(tmp_path / "out" / "runs.parquet")
    assert len(runs) == 0 and list(runs.columns) == list(COLUMNS) and result.dataset is not None


def drivefeel(*args, cwd) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "drivefeel.cli", *args], capture_output=True, text=True, cwd=cwd)


def test_screen_prints_its_table_and_json(demo_store, tmp_path):
    out = demo_store.path
    done = drivefeel("screen", "--store", str(out), "--bootstrap", "200", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    for scope in ("all:", "turning:", "obstacle_avoidance:"):
        assert scope in done.stdout
    assert done.stdout.count("* lateral_jerk_mps3") == 3  # a model index, marked, in each scope
    records = json.loads(drivefeel("screen", "--store", str(out), "--bootstrap", "200", "--json", cwd=tmp_path).stdout)
    overall = [r for r in records if r["scope"] == "all"]
    assert {r["candidate"] for r in overall} >= set(INDEX_COLUMNS) and all(r["n"] == 60 for r in overall)
    missing = drivefeel("screen", "--store", str(tmp_path / "nowhere"), cwd=tmp_path)
    assert missing.returncode == 2 and "drivefeel ingest" in missing.stderr and "Traceback" not in missing.stderr


def test_config_prints_the_settings_in_effect_and_reads_back(tmp_path):
    done = drivefeel("--set", "dataset.labels.good_from=7.5", "config", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    document = tomllib.loads(done.stdout)
    assert document["dataset"]["labels"]["good_from"] == 7.5
    (tmp_path / "drivefeel.toml").write_text(done.stdout)
    assert load_settings(tmp_path / "drivefeel.toml") == load_settings(None, ("dataset.labels.good_from=7.5",))
