"""Training end to end: MLflow on a temporary sqlite store, the champion alias, and its export."""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from models import export
from models.evaluation import CrossValidation
from models.training import (
    EXPORT_FILE,
    ModelSettings,
    TrainingError,
    export_model,
    read_dataset,
    train,
)
from schemas.signals import INDEX_COLUMNS
from tests.support import DEMO_RAW, mlflow_copy, mlflow_state_restored

QUICK = ModelSettings(cv=CrossValidation(repeats=2, bootstrap=200))
#: The trained fixture's settings: one candidate of `drivefeel screen` beside the five.
EXTRA = ("ay_mps2_peak_to_peak",)


@pytest.fixture(scope="module")
def runs_parquet(demo_store):
    return demo_store.runs


@pytest.fixture(scope="module")
def candidates(demo_store):
    """The demo store's candidate indices, as `drivefeel train` computes them (the screen's functions)."""
    from pipeline.dataset import DatasetSettings
    from pipeline.screen import store_candidates
    from pipeline.settings import IngestSettings

    return store_candidates(demo_store.path, IngestSettings().derivatives, DatasetSettings().aggregates)


@pytest.fixture(scope="module")
def trained(runs_parquet, demo_store, candidates, tmp_path_factory, mlflow_template):
    """One training against a sqlite store (a copy of the migrated template) whose artifacts also
    live under the test's folder, with one extra candidate and the demo's simulator truth. MLflow's
    global tracking URI is this store's for the module."""
    import mlflow

    from models.ceiling import locate

    root = tmp_path_factory.mktemp("mlflow")
    uri = mlflow_copy(mlflow_template, root)
    settings = dataclasses.replace(QUICK, extra_features=EXTRA)
    with mlflow_state_restored():
        mlflow.set_tracking_uri(uri)
        mlflow.create_experiment(QUICK.experiment, artifact_location=(root / "mlruns").as_uri())
        yield uri, root, train(runs_parquet, settings, uri, candidates=candidates, truth=locate(demo_store.path, DEMO_RAW))


def test_training_records_a_parent_and_one_nested_run_per_classifier(trained, runs_parquet):
    import mlflow

    uri, root, result = trained
    client = mlflow.MlflowClient(uri)
    parent = client.get_run(result.parent_run_id)
    assert parent.data.tags["champion"] == result.champion
    assert parent.data.params["data_sha256"] == read_dataset(runs_parquet)[1]
    children = client.search_runs([parent.info.experiment_id], filter_string=f"tags.mlflow.parentRunId = '{parent.info.run_id}'")
    assert sorted(r.data.params["classifier"] for r in children) == ["euclidean_centre", "mahalanobis", "minimum_risk_bayes", "template_matching"]
    for child in children:
        metrics = child.data.metrics
        assert 0 <= metrics["balanced_accuracy_low"] <= metrics["balanced_accuracy"] <= metrics["balanced_accuracy_high"] <= 1
        assert {"accuracy", "macro_f1", "recall_good", "recall_normal", "recall_poor"} <= set(metrics)
        artifacts = {a.path for a in client.list_artifacts(child.info.run_id)}
        assert {"confusion_matrix.json", "config.json", "export"} <= artifacts
    assert str(root) in parent.info.artifact_uri  # nothing written outside the test's folder
    assert set(result.table.loc[result.table["kind"] == "classifier", "classifier"]) == {r.data.params["classifier"] for r in children}
    assert result.table["champion"].sum() == 1


def test_the_champion_alias_points_at_the_champions_model_and_exports(trained, runs_parquet, tmp_path):
    import mlflow

    uri, _, result = trained
    client = mlflow.MlflowClient(uri)
    version = client.get_model_version_by_alias(QUICK.registered_model, QUICK.alias)
    assert str(version.version) == result.model_version
    out = tmp_path / "champion.json"
    model = export_model(f"models:/{QUICK.registered_model}@{QUICK.alias}", out, uri)
    assert model.classifier == result.champion
    doc = json.loads(out.read_text())
    assert doc["provenance"]["data_sha256"] == read_dataset(runs_parquet)[1]
    # the features' definition travels with the model: the store's conditioning and differentiator
    from pipeline.settings import IngestSettings

    table_attrs = read_dataset(runs_parquet)[0].attrs
    assert (model.conditioning, model.derivatives) == (table_attrs["conditioning"], table_attrs["derivatives"])
    assert model.conditioning == IngestSettings().conditioning and model.derivatives == IngestSettings().derivatives
    # the exported function is the champion refit on all runs: its labels equal the logged model's
    table = pd.read_parquet(runs_parquet)
    logged = mlflow.pyfunc.load_model(f"models:/{QUICK.registered_model}@{QUICK.alias}")
    scores, _, costs = export.load(out).evaluate(table[list(INDEX_COLUMNS)].to_numpy(float))
    assert list(np.array(model.classes)[np.argmin(scores, axis=1)]) == list(logged.predict(table[list(INDEX_COLUMNS)]))
    assert np.all((costs >= 0) & (costs <= 1))


def test_training_needs_a_labelled_dataset(tmp_path):
    with pytest.raises(TrainingError, match="drivefeel ingest"):
        read_dataset(tmp_path / "missing.parquet")
    pd.DataFrame({"driver_id": ["d1"], "label": ["good"], **{c: [1.0] for c in INDEX_COLUMNS}}).to_parquet(tmp_path / "one.parquet")
    with pytest.raises(TrainingError, match="at least two"):
        read_dataset(tmp_path / "one.parquet")
    pd.DataFrame({"x": [1]}).to_parquet(tmp_path / "foreign.parquet")
    with pytest.raises(TrainingError, match="not a drivefeel runs.parquet"):
        read_dataset(tmp_path / "foreign.parquet")


def test_cli_errors_are_messages_not_tracebacks(tmp_path, mlflow_template):
    uri = mlflow_copy(mlflow_template, tmp_path)  # an empty store, migrated already
    done = subprocess.run([sys.executable, "-m", "drivefeel.cli", "train", "--data", str(tmp_path / "none.parquet"), "--tracking-uri", uri], capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 2 and "drivefeel ingest" in done.stderr and "Traceback" not in done.stderr
    done = subprocess.run([sys.executable, "-m", "drivefeel.cli", "export", "--model", "models:/nothing@champion", "--out", str(tmp_path / "x.json"), "--tracking-uri", uri], capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 2 and "nothing" in done.stderr and "Traceback" not in done.stderr
    assert not (tmp_path / "x.json").exists()


def test_model_settings_are_validated():
    with pytest.raises(ValueError, match="temperature"):
        ModelSettings(temperature=0.0)
    with pytest.raises(ValueError, match="3x3"):
        dataclasses.replace(ModelSettings(), loss=((0.0, 1.0),))
    assert EXPORT_FILE.endswith(".json")


def test_the_champions_confusion_matrix_counts_every_run(trained, runs_parquet):
    from models.evaluation import format_confusion

    _, _, result = trained
    matrix = np.asarray(result.champion_scores.confusion["matrix"])
    assert matrix.sum() == pytest.approx(len(pd.read_parquet(runs_parquet)))  # every run predicted once per repeat
    text = format_confusion(result.champion_scores)
    assert all(label in text for label in ("good", "normal", "poor"))


def test_table_2_has_every_kind_of_row_on_the_demo_and_mlflow_keeps_their_metrics(trained):
    import mlflow

    uri, _, result = trained
    table = result.table
    assert list(dict.fromkeys(table["kind"])) == ["classifier", "extra", "baseline", "ceiling"]
    assert table.loc[table["champion"], "kind"].item() == "classifier"
    assert result.ceiling_note == "" and result.extra_features == EXTRA
    assert sorted(table.loc[table["kind"] == "ceiling", "classifier"].str.split(" ").str[0]) == ["per_driver_tolerance", "true_strains"]
    assert f"minimum_risk_bayes + {EXTRA[0]}" in set(table["classifier"])
    parent = mlflow.MlflowClient(uri).get_run(result.parent_run_id)
    metrics = parent.data.metrics
    for name in ("euclidean_centre", "mahalanobis", "minimum_risk_bayes", "template_matching"):
        for prefix in (f"extra_{name}", f"ceiling_true_strains_{name}", f"ceiling_per_driver_tolerance_{name}"):
            assert metrics[f"{prefix}_balanced_accuracy_low"] <= metrics[f"{prefix}_balanced_accuracy"] <= metrics[f"{prefix}_balanced_accuracy_high"]
    assert metrics["baseline_majority_class_balanced_accuracy"] == pytest.approx(1 / 3)
    assert parent.data.params["extra_features"] == EXTRA[0]
    assert parent.data.tags["ceiling"].startswith("simulator truth (simulation only): ")
    # the ceiling rows are the best of the four classifiers of their features, as logged
    for row in table[table["kind"] == "ceiling"].itertuples():
        kind = row.classifier.split(" ")[0]
        assert row.balanced_accuracy == pytest.approx(max(metrics[f"ceiling_{kind}_{n}_balanced_accuracy"] for n in ("euclidean_centre", "mahalanobis", "minimum_risk_bayes", "template_matching")))


def test_the_champion_stays_a_model_of_the_five_with_extra_features(trained, tmp_path):
    uri, _, result = trained
    out = tmp_path / "champion.json"
    export_model(f"models:/{QUICK.registered_model}@{QUICK.alias}", out, uri)
    doc = json.loads(out.read_text())
    assert [f["name"] for f in doc["features"]] == list(INDEX_COLUMNS)
    assert len(doc["parameters"]["mean"]) == len(INDEX_COLUMNS)


def test_the_candidates_train_joins_are_the_screens(demo_store, candidates):
    from pipeline.dataset import DatasetSettings
    from pipeline.screen import candidates as session_candidates
    from pipeline.settings import IngestSettings

    samples = pd.read_parquet(sorted((demo_store.path / "samples").glob("*.parquet"))[0])
    one_session = session_candidates(samples, IngestSettings().derivatives, DatasetSettings().aggregates)
    mine = candidates.set_index(["session_id", "run_id"]).loc[one_session.set_index(["session_id", "run_id"]).index]
    assert np.allclose(mine[EXTRA[0]].to_numpy(), one_session[EXTRA[0]].to_numpy())
    assert len(candidates) == len(pd.read_parquet(demo_store.runs))


def test_cli_train_prints_the_ceiling_and_the_candidates_rows(demo_store, tmp_path, mlflow_template):
    uri = mlflow_copy(mlflow_template, tmp_path)
    command = [sys.executable, "-m", "drivefeel.cli", "--set", "models.cv.repeats=1", "--set", "models.cv.bootstrap=100"]
    unknown = subprocess.run([*command, "--set", 'models.extra_features=["jerk_of_jerk"]', "train", "--store", str(demo_store.path), "--tracking-uri", uri], capture_output=True, text=True, cwd=tmp_path)
    assert unknown.returncode == 2 and "models.extra_features: unknown candidate(s) jerk_of_jerk; known: ax_mps2_peak_abs," in unknown.stderr
    done = subprocess.run([*command, "--set", 'models.extra_features=["ax_mps2_peak_abs"]', "train", "--store", str(demo_store.path), "--raw", str(DEMO_RAW), "--tracking-uri", uri], capture_output=True, text=True, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert any(line.startswith("  simulator truth (simulation only") for line in lines)
    assert any(line.startswith("  true_strains (") for line in lines) and any(line.startswith("  per_driver_tolerance (") for line in lines)
    assert any(line.startswith("  minimum_risk_bayes + ax_mps2_peak_abs ") for line in lines)
    assert "candidates (models.extra_features): ax_mps2_peak_abs" in lines
    assert not any(line.startswith("simulator truth:") for line in lines)  # no note: the rows are there
    elsewhere = subprocess.run([*command, "train", "--store", str(demo_store.path), "--raw", str(tmp_path / "no-raw"), "--tracking-uri", uri], capture_output=True, text=True, cwd=tmp_path)
    assert elsewhere.returncode == 0, elsewhere.stderr
    note = [line for line in elsewhere.stdout.splitlines() if line.startswith("simulator truth:")]
    assert len(note) == 1 and "pass --raw" in note[0]
    assert "simulator truth (simulation only" not in elsewhere.stdout
