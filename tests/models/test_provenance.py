"""Provenance a team can browse: every run of a training records the runs table it learnt from as
an MLflow dataset input (digest, source, sessions), read back here from a real sqlite store."""

from __future__ import annotations

import hashlib
import json

import pytest

from models.evaluation import CrossValidation
from models.training import DATASET_DIGEST_CHARS, ModelSettings, train
from tests.support import mlflow_copy, mlflow_state_restored, runs_subset

QUICK = ModelSettings(cv=CrossValidation(repeats=1, bootstrap=100))


@pytest.fixture(scope="module")
def trained(demo_store, tmp_path_factory, mlflow_template):
    """One training on the turning runs only (one session of the demo's two)."""
    import mlflow

    root = tmp_path_factory.mktemp("provenance")
    data = runs_subset(demo_store.runs, root / "runs.parquet", lambda frame: frame[frame["test"] == "turning"])
    uri = mlflow_copy(mlflow_template, root / "mlflow")
    with mlflow_state_restored():
        mlflow.set_tracking_uri(uri)
        mlflow.create_experiment(QUICK.experiment, artifact_location=(root / "mlruns").as_uri())
        yield uri, data, train(data, QUICK, uri)


def test_every_run_of_a_training_names_its_dataset(trained):
    import mlflow

    uri, data, result = trained
    digest = hashlib.sha256(data.read_bytes()).hexdigest()
    parent = mlflow.get_run(result.parent_run_id)
    client = mlflow.MlflowClient(uri)
    children = client.search_runs([parent.info.experiment_id], filter_string=f"tags.mlflow.parentRunId = '{parent.info.run_id}'")
    assert len(children) == 4
    for run in [parent, *children]:
        (found,) = mlflow.get_run(run.info.run_id).inputs.dataset_inputs
        tags = {tag.key: tag.value for tag in found.tags}
        assert tags["mlflow.data.context"] == "training"
        assert found.dataset.digest == digest[:DATASET_DIGEST_CHARS] and tags["sha256"] == digest
        assert json.loads(found.dataset.source) == {"uri": str(data.resolve())} and found.dataset.source_type == "local"
        assert found.dataset.name == f"{data.parent.name}/runs.parquet"
        assert tags["sessions"] == "sim2026-turning" and tags["runs"] == "20"
        assert json.loads(found.dataset.profile)["num_rows"] == 20


def test_the_dataset_and_the_warnings_are_artifacts_of_the_parent_run(trained):
    import mlflow

    uri, data, result = trained
    dataset = mlflow.artifacts.load_dict(f"runs:/{result.parent_run_id}/dataset.json")
    assert dataset["sessions"] == {"sim2026-turning": 20} and dataset["sha256"] == hashlib.sha256(data.read_bytes()).hexdigest()
    warned = mlflow.artifacts.load_text(f"runs:/{result.parent_run_id}/warnings.txt").splitlines()
    assert warned[0] == result.warnings[0] and result.warnings[0].startswith("only turning runs (20)")
