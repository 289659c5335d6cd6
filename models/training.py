"""``drivefeel train``: cross-validate the four classifiers, record everything in MLflow, crown a champion.

One MLflow parent run per training, one nested run per classifier (its settings, metrics with
intervals, confusion matrix, the data's content hash, its export and its model). The champion's
model is registered as ``drivefeel-confidence`` and given the alias ``champion``. Models are
logged as code (:mod:`models.mlflow_model`) with the export JSON as their artifact: no pickle.

Trainings may run at once against one tracking server (docs/scaling.md): the experiment is
created once (:func:`ensure_experiment`) and the alias ends on the newest of their versions
(:func:`crown`).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from foundation.files import read_parquet_metadata, sha256
from foundation.tracking import ensure_experiment, quiet_mlflow
from models import baselines, evaluation, export
from models.settings import ModelSettings
from schemas.signals import INDEX_COLUMNS
from vehicle.indices import Aggregates

EXPORT_FILE = "confidence-model.json"
MODEL_CODE = Path(__file__).with_name("mlflow_model.py")
#: Tag of the model versions a training registers: the alias it registered them for.
ALIAS_TAG = "drivefeel.alias"


class TrainingError(ValueError):
    """Data that cannot be trained on, named."""

@dataclass
class TrainResult:
    table: pd.DataFrame
    champion: str
    reason: str
    parent_run_id: str
    model_version: str
    fold_note: str
    champion_scores: evaluation.Scores
    alias_version: str  # where the alias ended: model_version, or a newer one an overlapping training registered


def read_dataset(path: Path) -> tuple[pd.DataFrame, str]:
    """``runs.parquet`` and its content hash, checked for what training needs."""
    try:
        data = path.read_bytes()
    except OSError as error:
        raise TrainingError(f"{path}: {error.strerror or error}; run `drivefeel ingest` first") from None
    table = pd.read_parquet(path)
    missing = [c for c in ("driver_id", "label", *INDEX_COLUMNS) if c not in table]
    if missing:
        raise TrainingError(f"{path}: columns {', '.join(missing)} missing: not a drivefeel runs.parquet")
    table = table.dropna(subset=["label", *INDEX_COLUMNS]).reset_index(drop=True)
    if table["label"].nunique() < 2:
        raise TrainingError(f"{path}: {len(table)} labelled runs with {table['label'].nunique()} label(s); training needs at least two")
    try:
        table.attrs["aggregates"] = Aggregates(**read_parquet_metadata(path)["aggregates"])
    except (KeyError, TypeError, ValueError):
        raise TrainingError(f"{path}: no feature definition (how each index is aggregated over a run) in its metadata; run `drivefeel ingest` again to rebuild it") from None
    return table, hashlib.sha256(data).hexdigest()


def cross_validate(table: pd.DataFrame, settings: ModelSettings):
    """Out-of-fold predictions, scores and the comparison table (with the trivial baselines of
    :mod:`models.baselines`), all on the same folds."""
    X = table[list(INDEX_COLUMNS)].to_numpy(dtype=float)
    y = table["label"].astype(str).to_numpy()
    fold_sets = evaluation.folds(table, settings.cv)
    oof = {name: evaluation.out_of_fold(factory, X, y, fold_sets) for name, factory in settings.factories().items()}
    scores = {name: evaluation.score_predictions(y, predictions, settings.cv) for name, predictions in oof.items()}
    trivial = {name: baselines.out_of_fold(name, table, fold_sets) for name in baselines.BASELINES}
    comparison = evaluation.compare(scores, oof, y, settings.cv, baselines={name: (evaluation.score_predictions(y, p, settings.cv), p) for name, p in trivial.items()})
    return fold_sets, scores, comparison


def _metrics(scores) -> dict[str, float]:
    out = {}
    for name in ("accuracy", "balanced_accuracy", "macro_f1"):
        point, low, high = getattr(scores, name)
        out |= {name: point, f"{name}_low": low, f"{name}_high": high}
    for label, (point, low, high) in scores.recall.items():
        out |= {f"recall_{label}": point, f"recall_{label}_low": low, f"recall_{label}_high": high}
    return out


def _requirements() -> list[str]:
    """What loading a logged model needs: drivefeel itself (its loader) and the libraries it pins."""
    from importlib.metadata import version

    return [f"{name}=={version(name)}" for name in ("drivefeel", "mlflow", "casadi", "numpy", "pandas")]


def crown(client, name: str, alias: str) -> str | None:
    """Point ``alias`` at the newest READY version of ``name`` that a training registered for it.

    Trainings tag the versions they register (:data:`ALIAS_TAG`), then crown. One at a time, that
    is the version just registered. When trainings overlap against one tracking server, each
    sets the alias and reads again until what it set is still the newest, so the alias ends on
    the newest of their versions whatever order their writes reach the server in (a plain
    "set my version" would leave it on whichever wrote last). Returns the version the alias was
    set to.
    """
    query = f"name = '{name}' AND tags.`{ALIAS_TAG}` = '{alias}'"
    target = None
    for _ in range(20):  # each round moves to a newer version: it ends once the trainings stop
        newest = max((int(v.version) for v in client.search_model_versions(query) if v.status == "READY"), default=None)
        if newest is None or newest == target:
            break
        client.set_registered_model_alias(name, alias, str(newest))
        target = newest
    return None if target is None else str(target)


def train(data_path: Path, settings: ModelSettings = ModelSettings(), tracking_uri: str | None = None) -> TrainResult:
    """Cross-validate, log to MLflow, fit every classifier on all runs, register the champion."""
    mlflow = quiet_mlflow()
    from mlflow.models import infer_signature

    table, data_hash = read_dataset(data_path)
    fold_sets, scores, comparison = cross_validate(table, settings)
    name, reason = evaluation.champion(comparison, settings.cv)
    comparison["champion"] = comparison["classifier"] == name
    X = table[list(INDEX_COLUMNS)]
    y = table["label"].astype(str).to_numpy()
    requirements = _requirements()

    if tracking_uri:
        mlflow.set_tracking_uri(tracking_uri)
    experiment_id = ensure_experiment(settings.experiment)
    mlflow.set_experiment(experiment_id=experiment_id)
    config = json.loads(json.dumps(dataclasses.asdict(settings)))
    with mlflow.start_run(run_name="train", experiment_id=experiment_id) as parent, tempfile.TemporaryDirectory() as scratch:
        mlflow.log_params({"data_path": str(data_path), "data_sha256": data_hash, "runs": len(table), "drivers": table["driver_id"].nunique(), "cv_scheme": settings.cv.scheme, "cv_folds": fold_sets.n_splits, "cv_repeats": len(fold_sets)})
        mlflow.log_dict(config, "config.json")
        mlflow.log_text(evaluation.format_table(comparison), "comparison.txt")
        mlflow.log_dict(json.loads(comparison.to_json(orient="records")), "comparison.json")
        mlflow.set_tags({"champion": name, "champion_reason": reason})
        model_uris = {}
        for classifier, factory in settings.factories().items():
            with mlflow.start_run(run_name=classifier, nested=True):
                fitted = factory().fit(X.to_numpy(dtype=float), y)
                mlflow.log_params({"classifier": classifier, "data_sha256": data_hash, **{k: str(v) for k, v in fitted.get_params().items()}})
                mlflow.log_metrics(_metrics(scores[classifier]))
                confusion = scores[classifier].confusion
                mlflow.log_dict({"classes": list(scores[classifier].classes), **{k: np.asarray(v).tolist() for k, v in confusion.items()}}, "confusion_matrix.json")
                mlflow.log_dict(config, "config.json")
                path = Path(scratch) / classifier / EXPORT_FILE
                path.parent.mkdir()
                run_id = mlflow.active_run().info.run_id
                doc = export.document(fitted, classifier, {"mlflow_run_id": run_id, "data_sha256": data_hash}, aggregates=table.attrs["aggregates"])
                export.write(path, doc)
                monotonicity, planner = doc["audit"]["monotonicity"], doc["audit"]["planner_monotonicity"]
                mlflow.log_metrics({"monotone_sweeps": monotonicity["monotone"], "rewarding_sweeps": monotonicity["rewarding"], "audit_sweeps": monotonicity["sweeps"]})
                mlflow.log_metrics({"planner_monotone_sweeps": planner["monotone"], "planner_rewarding_sweeps": planner["rewarding"]})
                mlflow.log_dict(doc["audit"], "monotonicity.json")
                mlflow.log_artifact(str(path), "export")
                signature = infer_signature(X.head(2), np.array(["good", "poor"]))
                info = mlflow.pyfunc.log_model(
                    name="model",
                    python_model=str(MODEL_CODE),
                    artifacts={"export": str(path)},
                    signature=signature,
                    input_example=X.head(2),
                    pip_requirements=requirements,  # stated, not inferred: inference costs ~2 s per model
                )
                model_uris[classifier] = info.model_uri
        version = mlflow.register_model(model_uris[name], settings.registered_model, tags={ALIAS_TAG: settings.alias})
        alias_version = crown(mlflow.MlflowClient(), settings.registered_model, settings.alias)
        mlflow.set_tag("champion_version", version.version)
    return TrainResult(comparison, name, reason, parent.info.run_id, str(version.version), fold_sets.note, scores[name], alias_version)


def export_model(model_uri: str, out: Path, tracking_uri: str | None = None) -> export.ConfidenceModel:
    """Write the export of a registered model (e.g. ``models:/drivefeel-confidence@champion``) to ``out``.

    The export is the JSON logged with the model; it is checked by the loader before it is written.
    """
    mlflow = quiet_mlflow()
    if tracking_uri:
        mlflow.set_tracking_uri(tracking_uri)
    with tempfile.TemporaryDirectory() as scratch:
        local = Path(mlflow.artifacts.download_artifacts(artifact_uri=model_uri, dst_path=scratch))
        found = sorted(local.rglob(EXPORT_FILE))
        if not found:
            raise export.ExportError(f"{model_uri}: the model holds no {EXPORT_FILE}; not a drivefeel confidence model")
        doc = json.loads(found[0].read_text(encoding="utf-8"))
    model = export.load(doc)
    export.write(out, doc)
    return model


def load_confidence_model(reference: str, champion_path: Path | str, tracking_uri: str | None = None):
    """A confidence model for the planner and its provenance, from an export file or a registered model.

    ``reference`` is a ``FILE.json`` export, a ``models:/NAME@ALIAS`` or ``models:/NAME/VERSION``
    URI (exported to ``champion_path`` first, so the output folder keeps what it used),
    or ``"none"`` (no model). Raises :class:`models.export.ExportError` (MLflow's errors too) or
    ``OSError`` with the reason.
    """

    if reference == "none":
        return None, None
    if reference.startswith("models:/"):
        mlflow = quiet_mlflow()
        path = Path(champion_path)
        try:
            model = export_model(reference, path, tracking_uri)
            name, _, rest = reference.removeprefix("models:/").partition("@")
            version = mlflow.MlflowClient(tracking_uri).get_model_version_by_alias(name, rest).version if rest else reference.rsplit("/", 1)[-1]
        except mlflow.exceptions.MlflowException as error:
            raise export.ExportError(str(error)) from None
    else:
        path, version = Path(reference), ""
        model = export.load(path)
    provenance = {"source": reference, "version": str(version), "classifier": model.classifier, "sha256": sha256(path.read_bytes()), "data_sha256": model.provenance.get("data_sha256", "")}
    return model, provenance
