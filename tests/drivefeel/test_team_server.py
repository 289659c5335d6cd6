"""drivefeel against a team tracking server: `mlflow server` on PostgreSQL with served artifacts.

Everything here talks to a real server: the one ``scripts/services.sh start`` (``make services``)
runs, whose URI is in ``.services/tracking_uri``, or the one ``$DRIVEFEEL_TRACKING_SERVER``
names (then ``$DRIVEFEEL_SERVER_ARTIFACTS`` may name its ``--artifacts-destination`` folder, for
the checks on disk). Without either, the tests are skipped. The server keeps what earlier tests
and sessions logged: each test uses its own experiment and model names, except the default
``drivefeel-confidence`` training that export and evaluate use, which counts from what is there.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import threading
import time
import urllib.request
import uuid
from pathlib import Path
from unittest import mock

import pytest

from models import export
from models.settings import ModelSettings
from tests.support import REPO

pytestmark = pytest.mark.server

#: Fewer CV repeats and bootstrap resamples: a training in ~5 s instead of ~15 s.
QUICK = ("--set", "models.cv.repeats=2", "--set", "models.cv.bootstrap=200")
CLASSIFIERS = {"euclidean_centre", "mahalanobis", "minimum_risk_bayes", "template_matching"}
REGISTERED = re.compile(r"registered (\S+) version (\d+) as @(\S+) \((\S+), run ([0-9a-f]+)\)")
DEFAULT = ModelSettings()


class Server:
    def __init__(self, uri: str, artifacts: Path | None):
        self.uri, self.artifacts = uri, artifacts

    def client(self):
        import mlflow

        return mlflow.MlflowClient(self.uri)

    def on_disk(self, artifact_uri: str) -> Path | None:
        """Where the server keeps an ``mlflow-artifacts:/...`` location, when its folder is known."""
        assert artifact_uri.startswith("mlflow-artifacts:/"), artifact_uri
        return None if self.artifacts is None else self.artifacts / artifact_uri.removeprefix("mlflow-artifacts:/").lstrip("/")


@pytest.fixture(scope="module")
def server() -> Server:
    uri, artifacts = os.environ.get("DRIVEFEEL_TRACKING_SERVER"), os.environ.get("DRIVEFEEL_SERVER_ARTIFACTS")
    if not uri:
        found = REPO / ".services" / "tracking_uri"
        if not found.is_file():
            pytest.skip("no MLflow server: run `make services` (scripts/services.sh start)")
        uri, artifacts = found.read_text().strip(), artifacts or REPO / ".services" / "artifacts"
    try:
        with urllib.request.urlopen(uri.rstrip("/") + "/health", timeout=10) as answer:
            assert answer.status == 200
    except OSError as error:
        pytest.fail(f"MLflow server {uri} does not answer /health ({error}): restart it with scripts/services.sh stop && scripts/services.sh start")
    return Server(uri, Path(artifacts) if artifacts else None)


@pytest.fixture(scope="module")
def runs_parquet(demo_store) -> Path:
    return demo_store.runs


@pytest.fixture
def in_process_mlflow():
    """MLflow used in this process (it sets its tracking URI and active experiment globally and in
    os.environ): put both back afterwards, so that nothing leaks into later tests or subprocesses."""
    import mlflow
    from mlflow.tracking import fluent
    from mlflow.tracking._tracking_service import utils

    uri, experiment = utils._tracking_uri, fluent._active_experiment_id
    with mock.patch.dict(os.environ):  # restores MLFLOW_TRACKING_URI and MLFLOW_EXPERIMENT_ID
        yield
        mlflow.set_tracking_uri(uri)
        fluent._active_experiment_id = experiment


def clean_env(**extra: str) -> dict[str, str]:
    """This environment without MLflow's variables (which an in-process MLflow may have set), plus ``extra``."""
    return {**{k: v for k, v in os.environ.items() if not k.startswith("MLFLOW_")}, **extra}


def drivefeel(*args: str, cwd: Path, env: dict[str, str] | None = None, wait: bool = True):
    """``drivefeel ARGS`` in a subprocess in ``cwd`` (where the default sqlite:///mlflow.db would go)."""
    command = [sys.executable, "-m", "drivefeel.cli", *args]
    process = subprocess.Popen(command, cwd=cwd, env={**(env or clean_env()), "PYTHONPATH": str(REPO)}, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return finish(process) if wait else process


def finish(process: subprocess.Popen, timeout: float = 300) -> subprocess.CompletedProcess:
    out, err = process.communicate(timeout=timeout)
    done = subprocess.CompletedProcess(process.args, process.returncode, out, err)
    assert done.returncode == 0, f"{' '.join(map(str, process.args))} exited {done.returncode}\n{out}\n{err}"
    return done


def registered(stdout: str) -> dict:
    """What ``drivefeel train`` said it registered: model, version, alias, URI, parent run."""
    match = REGISTERED.search(stdout)
    assert match, stdout
    return dict(zip(("model", "version", "alias", "uri", "parent"), match.groups(), strict=True))


def names(tag: str) -> tuple[str, ...]:
    """``--set`` overrides giving a test its own experiment and registered model."""
    name = f"team-{tag}-{uuid.uuid4().hex[:8]}"
    return ("--set", f"models.experiment={name}", "--set", f"models.registered_model={name}")


def check_training(server: Server, parent_id: str, experiment: str) -> list:
    """The training's parent run and its four nested runs are FINISHED in ``experiment``, their
    artifacts stored through the server; returns the nested runs."""
    client = server.client()
    parent = client.get_run(parent_id)
    assert parent.info.status == "FINISHED"
    assert client.get_experiment(parent.info.experiment_id).name == experiment
    assert parent.info.artifact_uri.startswith("mlflow-artifacts:/")
    assert {a.path for a in client.list_artifacts(parent_id)} >= {"config.json", "comparison.txt", "comparison.json"}
    children = client.search_runs([parent.info.experiment_id], filter_string=f"tags.mlflow.parentRunId = '{parent_id}'")
    assert {c.data.params["classifier"] for c in children} == CLASSIFIERS and len(children) == 4
    assert all(c.info.status == "FINISHED" for c in children)
    return children


def test_server_runs_on_postgresql_and_serves_artifacts(server):
    """The URI is an http server (not a file or sqlite store) and experiments get served artifact roots."""
    assert server.uri.startswith("http"), server.uri
    default = server.client().get_experiment("0")
    assert default.artifact_location.startswith("mlflow-artifacts:/")
    if server.artifacts is not None:
        assert server.artifacts.is_dir()
    state = REPO / ".services" / "state.env"
    if not os.environ.get("DRIVEFEEL_TRACKING_SERVER") and state.is_file():
        import psycopg2

        values = dict(re.findall(r"^(\w+)='([^']*)'$", state.read_text(), re.MULTILINE))
        with psycopg2.connect(host="127.0.0.1", port=int(values["PG_PORT"]), dbname="mlflow", user="mlflow", password=values["DB_PASSWORD"]) as db, db.cursor() as cursor:
            cursor.execute("SELECT count(*) FROM experiments WHERE experiment_id = 0")
            assert cursor.fetchone() == (1,)  # MLflow's tables live in PostgreSQL


@pytest.fixture(scope="module")
def default_training(server, runs_parquet, tmp_path_factory) -> dict:
    """``drivefeel train --tracking-uri`` with the default experiment, model and alias names."""
    before = {v.version for v in server.client().search_model_versions(f"name = '{DEFAULT.registered_model}'")}
    cwd = tmp_path_factory.mktemp("train")
    done = drivefeel(*QUICK, "train", "--data", str(runs_parquet), "--tracking-uri", server.uri, cwd=cwd)
    said = registered(done.stdout)
    assert not (cwd / "mlflow.db").exists() and not (cwd / "mlruns").exists()  # nothing went to the default store
    return {**said, "before": before, "cwd": cwd}


def test_train_and_export_with_tracking_uri(server, default_training, tmp_path):
    said = default_training
    assert (said["model"], said["alias"], said["uri"]) == (DEFAULT.registered_model, DEFAULT.alias, server.uri)
    assert said["version"] not in said["before"]
    children = check_training(server, said["parent"], DEFAULT.experiment)
    client = server.client()
    parent = client.get_run(said["parent"])
    champion = next(c for c in children if c.data.params["classifier"] == parent.data.tags["champion"])
    # the artifacts went through the server into its --artifacts-destination
    folder = server.on_disk(champion.info.artifact_uri)
    if folder is not None:
        assert (folder / "export" / "confidence-model.json").is_file()
        assert (folder / "confusion_matrix.json").is_file() and (server.on_disk(parent.info.artifact_uri) / "comparison.txt").is_file()

    out = tmp_path / "champion.json"
    done = drivefeel("export", "--tracking-uri", server.uri, "--out", str(out), cwd=tmp_path)
    assert "wrote" in done.stdout and not (tmp_path / "mlflow.db").exists()
    model = export.load(out)
    # what models:/drivefeel-confidence@champion resolves to on the server
    version = client.get_model_version_by_alias(DEFAULT.registered_model, DEFAULT.alias)
    assert version.status == "READY" and version.version == said["version"]
    assert version.run_id == champion.info.run_id and client.get_run(version.run_id).data.tags["mlflow.parentRunId"] == said["parent"]
    logged = client.get_logged_model(version.model_id or version.source.removeprefix("models:/"))
    assert logged.artifact_location.startswith("mlflow-artifacts:/")
    import mlflow

    source = client.get_model_version_download_uri(DEFAULT.registered_model, version.version)
    assert source == logged.artifact_location
    local = Path(mlflow.artifacts.download_artifacts(artifact_uri=source, dst_path=str(tmp_path / "download"), tracking_uri=server.uri))
    [served] = local.rglob("confidence-model.json")
    assert json.loads(out.read_text()) == json.loads(served.read_text())
    assert model.classifier == parent.data.tags["champion"] and model.provenance["mlflow_run_id"] == version.run_id
    on_disk = server.on_disk(logged.artifact_location)
    if on_disk is not None:
        assert list(on_disk.rglob("confidence-model.json"))


def test_train_and_export_with_the_environment_variable(server, runs_parquet, tmp_path):
    overrides = names("env")
    name = overrides[1].split("=", 1)[1]
    env = clean_env(MLFLOW_TRACKING_URI=server.uri)
    said = registered(drivefeel(*QUICK, *overrides, "train", "--data", str(runs_parquet), cwd=tmp_path, env=env).stdout)
    assert (said["model"], said["version"], said["uri"]) == (name, "1", server.uri)
    check_training(server, said["parent"], name)
    out = tmp_path / "champion.json"
    drivefeel("export", "--model", f"models:/{name}@champion", "--out", str(out), cwd=tmp_path, env=env)
    assert export.load(out).provenance["mlflow_run_id"] == server.client().get_model_version_by_alias(name, "champion").run_id
    assert not (tmp_path / "mlflow.db").exists() and not (tmp_path / "mlruns").exists()


def test_two_trainings_at_once_both_land_and_the_alias_ends_on_one(server, runs_parquet, tmp_path):
    overrides = names("pair")
    name = overrides[1].split("=", 1)[1]
    started = time.perf_counter()
    processes = [drivefeel(*QUICK, *overrides, "train", "--data", str(runs_parquet), "--tracking-uri", server.uri, cwd=tmp_path, wait=False) for _ in range(2)]
    said = [registered(finish(p).stdout) for p in processes]
    print(f"two trainings at once against {server.uri}: {time.perf_counter() - started:.1f} s")
    client = server.client()
    parents = {s["parent"] for s in said}
    assert len(parents) == 2 and sorted(s["version"] for s in said) == ["1", "2"]
    versions = {v.version: v for v in client.search_model_versions(f"name = '{name}'")}
    assert set(versions) == {"1", "2"} and all(v.status == "READY" for v in versions.values())
    [experiment] = [e for e in client.search_experiments(filter_string=f"name = '{name}'")]  # created once, both runs in it
    for parent in parents:
        check_training(server, parent, name)
        assert client.get_run(parent).info.experiment_id == experiment.experiment_id
    champion = client.get_model_version_by_alias(name, "champion")
    assert champion.status == "READY"
    owner = client.get_run(champion.run_id).data.tags["mlflow.parentRunId"]
    assert owner in parents
    assert client.get_run(owner).data.tags["champion_version"] == champion.version
    assert champion.version == "2"  # models.training.crown: the newest of the two, whichever wrote last


def test_concurrent_experiment_creation_yields_one_experiment(server):
    """The race two trainings run into at their start, made certain: eight creators at once."""
    from foundation.tracking import ensure_experiment

    name = f"team-race-{uuid.uuid4().hex[:8]}"
    barrier, ids, errors = threading.Barrier(8), [], []

    def create():
        barrier.wait()
        try:
            ids.append(ensure_experiment(name, server.uri))
        except Exception as error:  # noqa: BLE001 - any failure is the test's failure
            errors.append(error)

    threads = [threading.Thread(target=create) for _ in range(8)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert not errors and len(set(ids)) == 1 and len(ids) == 8
    assert server.client().get_experiment_by_name(name).experiment_id == ids[0]


def test_evaluation_logs_to_the_server(server, default_training, tmp_path, in_process_mlflow):
    from drivefeel.experiments.settings import LoopSettings, SuiteSettings
    from drivefeel.experiments.suite import (
        EXPERIMENT,
        log_to_mlflow,
        run_paper_suite,
        write_suite,
    )
    from models.training import load_confidence_model
    from vehicle.params import vehicle
    from vehicle.plant import PlantSettings

    reference = f"models:/{DEFAULT.registered_model}@{DEFAULT.alias}"
    model, provenance = load_confidence_model(reference, tmp_path / "champion.json", server.uri)
    client = server.client()
    assert provenance["version"] == client.get_model_version_by_alias(DEFAULT.registered_model, DEFAULT.alias).version
    tiny = SuiteSettings(sweep_S=(50.0,), sweep_horizon_s=(6.0,), ab_extra_scenarios=(), speed_scenarios=("single_obstacle_30kmh",), variations=0)
    car = vehicle()
    result = run_paper_suite(car, model, tiny, LoopSettings(plant=PlantSettings(model="st")))
    info = {"suite": "paper", "vehicle": car.name, "model": provenance}
    paths = write_suite(result, tmp_path / "paper", info)
    run_id = log_to_mlflow(result, paths, info, server.uri)

    parent = client.get_run(run_id)
    assert parent.info.status == "FINISHED" and client.get_experiment(parent.info.experiment_id).name == EXPERIMENT
    assert parent.data.params["model_source"] == reference and parent.data.params["model_version"] == provenance["version"]
    assert parent.info.artifact_uri.startswith("mlflow-artifacts:/")
    assert {a.path for a in client.list_artifacts(run_id)} >= {"summary.json", "report.md"}
    children = {c.info.run_name: c for c in client.search_runs([parent.info.experiment_id], filter_string=f"tags.mlflow.parentRunId = '{run_id}'")}
    assert set(children) == set(result.tables) and {"ab", "s_sweep", "dynamics"} <= set(children)
    for kind, child in children.items():
        assert child.info.status == "FINISHED"
        logs = {Path(a.path).name for a in client.list_artifacts(child.info.run_id, "logs")}
        assert logs == {f"{name}.parquet" for name in child.data.params["runs"].split(",")}, kind
        folder = server.on_disk(child.info.artifact_uri)
        if folder is not None:
            assert {p.name for p in (folder / "logs").iterdir()} == logs
