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
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from foundation.files import read_parquet_metadata, sha256
from foundation.tracking import ensure_experiment, quiet_mlflow
from models import baselines, ceiling, evaluation, export
from models.settings import ModelSettings
from schemas.session import TESTS
from schemas.signals import INDEX_COLUMNS
from vehicle.conditioning import Conditioning
from vehicle.indices import Aggregates, DerivativeFilter

EXPORT_FILE = "confidence-model.json"
MODEL_CODE = Path(__file__).with_name("mlflow_model.py")
#: Tag of the model versions a training registers: the alias it registered them for.
ALIAS_TAG = "drivefeel.alias"
#: The artifact of a training's parent run that holds what it warned of, its own and the libraries'.
WARNINGS_FILE = "warnings.txt"
#: Characters of the runs table's SHA-256 in its MLflow dataset digest: MLflow stores at most 36
#: (its ``datasets`` table); the whole hash is the dataset input's ``sha256`` tag.
DATASET_DIGEST_CHARS = 32
#: How often a training logs its rows as a run's dataset input where a concurrent training of
#: the same rows registered the dataset at the same moment (:func:`_log_training_input`).
INPUT_ATTEMPTS = 3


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
    ceiling_note: str = ""  # why Table 2 has no ceiling rows (empty when it has them)
    extra_features: tuple[str, ...] = field(default_factory=tuple)
    warnings: tuple[str, ...] = ()  # what the runs do not cover (coverage_warnings)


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
        metadata = read_parquet_metadata(path)
        table.attrs["aggregates"] = Aggregates(**metadata["aggregates"])
        table.attrs["conditioning"] = Conditioning(**metadata["signals"]["conditioning"])
        table.attrs["derivatives"] = DerivativeFilter(**metadata["signals"]["derivatives"])
    except (KeyError, TypeError, ValueError):
        raise TrainingError(f"{path}: no feature definition (how the signals were conditioned and differentiated, and how each index is aggregated over a run) in its metadata; run `drivefeel ingest` again to rebuild it") from None
    return table, hashlib.sha256(data).hexdigest()


def coverage_warnings(table: pd.DataFrame) -> tuple[str, ...]:
    """What the training runs do not cover, each in one line: a single test type (the model never
    saw the other manoeuvre) or a single driver (the scores say how this driver's runs are rated,
    not a new driver's)."""
    found = []
    tests = sorted(table["test"].dropna().astype(str).unique()) if "test" in table else []
    if len(tests) == 1:
        others = ", ".join(t for t in TESTS if t != tests[0])
        found.append(f"only {tests[0]} runs ({len(table)}): the model has seen no {others} run and rates those from {tests[0]} alone")
    drivers = sorted(table["driver_id"].astype(str).unique())
    if len(drivers) == 1:
        found.append(f"only one driver ({drivers[0]}, {len(table)} runs): the scores say how this driver's runs are rated, not a driver the model has not seen")
    return tuple(found)


def training_input(table: pd.DataFrame, data_path: Path, data_hash: str):
    """The runs table as an MLflow dataset and the tags of its input: the table's digest (the
    file's SHA-256, shortened to :data:`DATASET_DIGEST_CHARS`), its source (the file in the store)
    and the sessions it holds, so the runs list of ``mlflow ui`` says what a model learnt from."""
    import mlflow.data

    source = Path(data_path).resolve()
    with warnings.catch_warnings():
        # MLflow registers two local-file sources that both claim a path, says so, and takes the first.
        warnings.filterwarnings("ignore", message="The specified dataset source can be interpreted in multiple ways")
        dataset = mlflow.data.from_pandas(table, source=str(source), name=f"{source.parent.name}/{source.name}", digest=data_hash[:DATASET_DIGEST_CHARS], targets="label")
    sessions = sorted(table["session_id"].astype(str).unique()) if "session_id" in table else []
    listed = ", ".join(sessions)
    if len(listed) > 500:  # MLflow's limit on an input tag's value; the full list is dataset.json
        listed = f"{len(sessions)} sessions, listed in dataset.json"
    tags = {"sha256": data_hash, "sessions": listed or "none named", "runs": str(len(table))}
    return dataset, tags


def with_candidates(table: pd.DataFrame, candidates: pd.DataFrame | None, names: tuple[str, ...]) -> pd.DataFrame:
    """``table`` with the candidate indices ``names`` of ``candidates`` (one row per ``session_id``,
    ``run_id``, e.g. :func:`pipeline.screen.store_candidates`, joined by the composition root)
    joined to its runs; every run needs a value of each."""
    if not names:
        return table
    if candidates is None:
        raise TrainingError(f"models.extra_features = {list(names)} needs the candidates' values of every run: none given")
    if not {"session_id", "run_id"} <= set(table):
        raise TrainingError("models.extra_features: the training table has no session_id and run_id to join the candidates on")
    missing = [n for n in names if n not in candidates]
    if missing:
        raise TrainingError(f"models.extra_features: {', '.join(missing)} not among the candidates given ({', '.join(c for c in candidates if c not in ('session_id', 'run_id'))})")
    keys = ["session_id", "run_id"]
    values = candidates[[*keys, *names]].astype({"session_id": str, "run_id": str})
    joined = table.drop(columns=[n for n in names if n in table]).astype({"session_id": str, "run_id": str}).merge(values, on=keys, how="left", validate="one_to_one")
    incomplete = {n: int(joined[n].isna().sum()) for n in names if joined[n].isna().any()}
    if incomplete:
        raise TrainingError("models.extra_features: no value for " + ", ".join(f"{n} in {k} of {len(joined)} runs" for n, k in incomplete.items()) + " (a signal not logged, or runs without samples in the store)")
    joined.attrs = table.attrs
    return joined


def extra_row_name(classifier: str, extra_features: tuple[str, ...]) -> str:
    """The Table 2 row of ``classifier`` on the five and ``extra_features``: the names of up to two,
    the number of more (the run's ``extra_features`` param names them)."""
    if len(extra_features) <= 2:
        return " + ".join([classifier, *extra_features])
    return f"{classifier} + {len(extra_features)} candidates"


class CrossValidated(tuple):
    """What :func:`cross_validate` gives: ``(fold_sets, scores, comparison)`` (the folds, the four
    classifiers' scores, Table 2), a tuple that also says why Table 2 has no ceiling rows
    (``ceiling_note``, empty when it has) and holds the scores of every other row cross-validated
    (``other_scores``), by the prefix of their MLflow metrics: ``baseline_<name>``,
    ``extra_<classifier>``, ``ceiling_<ceiling>_<classifier>`` (all four classifiers of each
    ceiling, not only the row's)."""

    def __new__(cls, fold_sets: evaluation.FoldSets, scores: dict[str, evaluation.Scores], comparison: pd.DataFrame, ceiling_note: str, other_scores: dict[str, evaluation.Scores]):
        made = super().__new__(cls, (fold_sets, scores, comparison))
        made.ceiling_note, made.other_scores = ceiling_note, other_scores
        return made

    @property
    def fold_sets(self) -> evaluation.FoldSets:
        return self[0]

    @property
    def scores(self) -> dict[str, evaluation.Scores]:
        return self[1]

    @property
    def comparison(self) -> pd.DataFrame:
        return self[2]


def _best_of(rows: dict[str, evaluation.Row]) -> str:
    """The classifier of the highest balanced accuracy; of tied ones the simplest."""
    ordered = sorted(rows, key=evaluation.SIMPLICITY.index)
    return max(ordered, key=lambda name: rows[name].scores.balanced_accuracy.point)


def cross_validate(table: pd.DataFrame, settings: ModelSettings, truth: ceiling.Truth | None = None) -> CrossValidated:
    """Out-of-fold predictions, scores and the comparison table, all on the same folds: the four
    classifiers on the five indices; with ``settings.extra_features`` (columns of ``table``, see
    :func:`with_candidates`) each also on the five and those; the trivial baselines of
    :mod:`models.baselines`; and with a simulation's ``truth`` the ceilings of :mod:`models.ceiling`."""
    X = table[list(INDEX_COLUMNS)].to_numpy(dtype=float)
    y = table["label"].astype(str).to_numpy()
    cv = settings.cv
    try:
        fold_sets = evaluation.folds(table, cv)
    except evaluation.FoldError as error:
        raise TrainingError(str(error)) from None
    factories = settings.factories()
    oof = {name: evaluation.out_of_fold(factory, X, y, fold_sets) for name, factory in factories.items()}
    scores = {name: evaluation.score_predictions(y, predictions, cv) for name, predictions in oof.items()}

    def rows_on(features: np.ndarray) -> dict[str, evaluation.Row]:
        predicted = {name: evaluation.out_of_fold(factory, features, y, fold_sets) for name, factory in factories.items()}
        return {name: evaluation.Row(evaluation.score_predictions(y, p, cv), p, name) for name, p in predicted.items()}

    others: dict[str, evaluation.Scores] = {}
    extras = {}
    if settings.extra_features:
        missing = [n for n in settings.extra_features if n not in table]
        if missing:
            raise TrainingError(f"models.extra_features: {', '.join(missing)} not in the training table (see models.training.with_candidates)")
        with_extra = rows_on(table[[*INDEX_COLUMNS, *settings.extra_features]].to_numpy(dtype=float))
        extras = {extra_row_name(name, settings.extra_features): with_extra[name] for name in sorted(with_extra, key=evaluation.SIMPLICITY.index)}
        others |= {f"extra_{name}": row.scores for name, row in with_extra.items()}
    trivial = {name: baselines.out_of_fold(name, table, fold_sets) for name in baselines.BASELINES}
    trivial_rows = {name: (evaluation.score_predictions(y, p, cv), p) for name, p in trivial.items()}
    others |= {f"baseline_{name}": scores_ for name, (scores_, _) in trivial_rows.items()}
    ceilings, note = {}, ""
    if truth is None:
        note = "no simulator truth given: no ceiling rows"
    elif not truth:
        note = truth.note
    else:
        matrices, note = ceiling.features(table, truth)
        for kind, features in matrices.items():
            rows = rows_on(features)
            best = _best_of(rows)
            ceilings[f"{kind} ({best})"] = evaluation.Row(rows[best].scores, rows[best].oof)
            others |= {f"ceiling_{kind}_{name}": row.scores for name, row in rows.items()}
    comparison = evaluation.compare(scores, oof, y, cv, baselines=trivial_rows, extras=extras, ceilings=ceilings)
    return CrossValidated(fold_sets, scores, comparison, note, others)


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


def train(
    data_path: Path,
    settings: ModelSettings = ModelSettings(),
    tracking_uri: str | None = None,
    *,
    candidates: pd.DataFrame | None = None,
    truth: ceiling.Truth | None = None,
) -> TrainResult:
    """Cross-validate, log to MLflow, fit every classifier on all runs, register the champion.

    ``candidates`` holds the values of ``settings.extra_features`` per run (see
    :func:`with_candidates`); ``truth`` a simulation's truth for the ceiling rows
    (:func:`models.ceiling.locate`). Neither changes the champion or its export: both are the
    five indices' classifiers. Warnings the libraries raise meanwhile (scikit-learn, MLflow) are
    kept off the screen and logged with the training's own (:func:`coverage_warnings`) as the parent
    run's :data:`WARNINGS_FILE`.
    """
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        return _train(data_path, settings, tracking_uri, candidates, truth, caught)


def _log_training_input(mlflow, dataset, tags: dict) -> None:
    """``mlflow.log_input`` of the training rows, once more where a concurrent training of the
    same rows registered the dataset first. MLflow's tracking store looks the dataset up, then
    inserts it, so two trainings that log one dataset at the same moment can both insert it, and
    one fails on the datasets table's unique key (PostgreSQL's ``dataset_pk``; seen in
    ``tests/drivefeel/test_team_server.py``'s two trainings at once). The store rolled that
    attempt back, and the next one finds the dataset and only links it to the run."""
    from mlflow.exceptions import MlflowException

    for attempt in range(1, INPUT_ATTEMPTS + 1):
        try:
            mlflow.log_input(dataset, context="training", tags=tags)
            return
        except MlflowException as error:
            if attempt == INPUT_ATTEMPTS or "dataset_pk" not in str(error):
                raise


def _train(data_path: Path, settings: ModelSettings, tracking_uri: str | None, candidates: pd.DataFrame | None, truth: ceiling.Truth | None, caught: list) -> TrainResult:
    mlflow = quiet_mlflow()
    from mlflow.models import infer_signature

    table, data_hash = read_dataset(data_path)
    table = with_candidates(table, candidates, settings.extra_features)
    coverage = coverage_warnings(table)
    validated = cross_validate(table, settings, truth)
    fold_sets, scores, comparison = validated
    ceiling_note, other_scores = validated.ceiling_note, validated.other_scores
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
    dataset, input_tags = training_input(table, data_path, data_hash)
    with mlflow.start_run(run_name="train", experiment_id=experiment_id) as parent, tempfile.TemporaryDirectory() as scratch:
        _log_training_input(mlflow, dataset, input_tags)
        mlflow.log_dict({"source": dataset.source.to_dict(), "sha256": data_hash, "sessions": table["session_id"].astype(str).value_counts().sort_index().to_dict() if "session_id" in table else {}}, "dataset.json")
        mlflow.log_params({"data_path": str(data_path), "data_sha256": data_hash, "runs": len(table), "drivers": table["driver_id"].nunique(), "cv_scheme": settings.cv.scheme, "cv_folds": fold_sets.n_splits, "cv_repeats": len(fold_sets), "extra_features": ",".join(settings.extra_features) or "none"})
        mlflow.log_metrics({f"{prefix}_{metric}": value for prefix, row_scores in other_scores.items() for metric, value in _metrics(row_scores).items()})
        if truth is not None and truth:
            mlflow.log_dict({session: str(path) for session, path in truth.sources.items()}, "simulator_truth.json")
        mlflow.log_dict(config, "config.json")
        mlflow.log_text(evaluation.format_table(comparison), "comparison.txt")
        mlflow.log_dict(json.loads(comparison.to_json(orient="records")), "comparison.json")
        mlflow.set_tags({"champion": name, "champion_reason": reason, "ceiling": ceiling_note or "simulator truth (simulation only): " + ", ".join(comparison.loc[comparison["kind"] == "ceiling", "classifier"])})
        model_uris = {}
        for classifier, factory in settings.factories().items():
            with mlflow.start_run(run_name=classifier, nested=True):
                _log_training_input(mlflow, dataset, input_tags)
                fitted = factory().fit(X.to_numpy(dtype=float), y)
                mlflow.log_params({"classifier": classifier, "data_sha256": data_hash, **{k: str(v) for k, v in fitted.get_params().items()}})
                mlflow.log_metrics(_metrics(scores[classifier]))
                confusion = scores[classifier].confusion
                mlflow.log_dict({"classes": list(scores[classifier].classes), **{k: np.asarray(v).tolist() for k, v in confusion.items()}}, "confusion_matrix.json")
                mlflow.log_dict(config, "config.json")
                path = Path(scratch) / classifier / EXPORT_FILE
                path.parent.mkdir()
                run_id = mlflow.active_run().info.run_id
                doc = export.document(fitted, classifier, {"mlflow_run_id": run_id, "data_sha256": data_hash}, aggregates=table.attrs["aggregates"], conditioning=table.attrs["conditioning"], derivatives=table.attrs["derivatives"])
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
        said = [*coverage, *(f"{w.category.__name__} ({w.filename}:{w.lineno}): {w.message}" for w in caught)]
        if said:
            mlflow.log_text("\n".join(said) + "\n", WARNINGS_FILE)
    return TrainResult(comparison, name, reason, parent.info.run_id, str(version.version), fold_sets.note, scores[name], alias_version, ceiling_note, tuple(settings.extra_features), coverage)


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
