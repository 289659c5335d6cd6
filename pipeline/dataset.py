"""The labelled dataset: ``runs.parquet``, one row per ingested run, rebuilt at the end of every ingest.

Each row holds what identifies the run, its five run-level indices, its five answers, the AHP
score and label, and the hash of the configuration that produced them. The table is a pure
function of the store's tables and samples and of the configuration, so it is rebuilt only when
either changed.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

import pandas as pd

from foundation.catalog import Store
from foundation.files import sha256, write_json, write_parquet
from pipeline import scores
from schemas.questionnaire import ITEMS
from schemas.signals import INDEX_COLUMNS
from vehicle.conditioning import Conditioning
from vehicle.indices import Aggregates, DerivativeFilter, run_indices

RUN_KEYS = ("session_id", "run_id", "driver_id", "test", "simulated", "target_speed_mps")
COLUMNS = (*RUN_KEYS, *INDEX_COLUMNS, *ITEMS, "score", "label", "config_hash")
#: The layout of ``runs.parquet`` and its metadata, part of the key that decides whether it is
#: rebuilt: a store written by a drivefeel whose table had another layout (2: the features'
#: definition in the metadata) is rebuilt by the next ingest, not refused later by ``train``.
RUNS_TABLE_FORMAT = 2


@dataclass(frozen=True)
class DatasetSettings:
    """How runs become labelled rows (``[dataset]``): the indices' aggregates, the score, the labels."""

    aggregates: Aggregates = field(default_factory=Aggregates)
    questionnaire: scores.QuestionnaireSettings = field(default_factory=scores.QuestionnaireSettings)
    labels: scores.LabelThresholds = field(default_factory=scores.LabelThresholds)


def config_hash(settings: DatasetSettings, derivatives: DerivativeFilter) -> str:
    """Hash of everything that shapes a row: the dataset settings, the weights they give, the derivative filter."""
    weights, _ = scores.item_weights(settings.questionnaire)
    document = {"dataset": asdict(settings), "weights": [round(float(w), 12) for w in weights], "derivatives": asdict(derivatives)}
    return sha256(json.dumps(document, sort_keys=True).encode())


def runs_table(sessions: pd.DataFrame, questionnaire: pd.DataFrame, indices: pd.DataFrame, settings: DatasetSettings, hash_: str) -> pd.DataFrame:
    """The labelled rows from the store's run table, answers and run-level indices."""
    if not len(sessions):
        return pd.DataFrame({c: pd.Series(dtype=object) for c in COLUMNS})
    weights, _ = scores.item_weights(settings.questionnaire)
    keys = ["session_id", "run_id"]
    rows = (
        sessions[[*RUN_KEYS, "scale_min", "scale_max"]]
        .astype({"session_id": str, "run_id": str})
        .merge(indices.astype({"session_id": str, "run_id": str}), on=keys, how="left", validate="one_to_one")
        .merge(questionnaire[[*keys, *ITEMS]].astype({"session_id": str, "run_id": str}), on=keys, how="left", validate="one_to_one")
    )
    rows["score"] = scores.scores(rows, weights, settings.questionnaire.score_scale)
    rows["label"] = scores.labels(rows["score"], settings.labels)
    rows["config_hash"] = hash_
    return rows[list(COLUMNS)].sort_values(keys, ignore_index=True)


def update(out: Path, manifest: dict, sessions: pd.DataFrame, questionnaire: pd.DataFrame, settings: DatasetSettings, derivatives: DerivativeFilter, conditioning: Conditioning) -> pd.DataFrame | None:
    """Rebuild ``out/runs.parquet`` unless the store's sessions and the configuration are unchanged.

    The key is the manifest's record of every session (its inputs and rules) plus the configuration
    hash and :data:`RUNS_TABLE_FORMAT`, kept in the manifest under ``dataset``. Returns the table
    written, or ``None``.
    """
    hash_ = config_hash(settings, derivatives)
    key = sha256(json.dumps({"sessions": manifest["sessions"], "config_hash": hash_, "format": RUNS_TABLE_FORMAT}, sort_keys=True).encode())
    store = Store(out)
    if manifest.get("dataset", {}).get("key") == key and store.runs.exists():
        return None
    with_runs = [sid for sid, entry in sorted(manifest["sessions"].items()) if entry["runs_ingested"]]
    columns = ["session_id", "run_id", *INDEX_COLUMNS]
    indices = [run_indices(pd.read_parquet(store.samples(sid), columns=columns), settings.aggregates) for sid in with_runs]
    table = runs_table(sessions, questionnaire, pd.concat(indices, ignore_index=True) if indices else pd.DataFrame(columns=columns), settings, hash_)
    # the features' definition, for training and the export: how the signals were conditioned and
    # differentiated, and how each index is aggregated over a run
    write_parquet(store.runs, table, metadata={"aggregates": asdict(settings.aggregates), "signals": {"conditioning": asdict(conditioning), "derivatives": asdict(derivatives)}})
    manifest["dataset"] = {"key": key, "config_hash": hash_, "config": {"dataset": asdict(settings), "derivatives": asdict(derivatives)}}
    write_json(store.manifest, manifest)
    return table
