"""The sweep in MLflow: one parent run per output folder and tracking store, one child per point record."""

from __future__ import annotations

import time
from pathlib import Path

import pandas as pd

from drivefeel.experiments.sweep.spec import WEIGHTS, SweepSpec
from drivefeel.experiments.sweep.table import COLUMN_TYPES
from foundation.tracking import ensure_experiment, quiet_mlflow, redacted

#: The MLflow experiment of the sweeps.
EXPERIMENT = "drivefeel-sweeps"


def _parent_run(client, experiment_id: str, spec: SweepSpec, document: dict, tracking_uri: str):
    """The folder's parent run in this store: the one ``sweep.json`` names if it still exists, else a new one."""
    # heavy (MLflow); log_sweep has imported it already
    from mlflow.entities import RunTag

    known = document.get("mlflow", {}).get(redacted(tracking_uri), {}).get("parent_run_id")
    parent = None
    if known:
        try:
            run = client.get_run(known)
            if run.info.experiment_id == experiment_id and run.info.lifecycle_stage == "active":
                parent = run.info.run_id
        except Exception:  # deleted, or another store: start a new parent
            pass
    if parent is None:
        parent = client.create_run(experiment_id, run_name=f"sweep {spec.name}").info.run_id
    # tags, not params: a re-run may change the file's path, its plant or compile flag
    tags = {"drivefeel.sweep": spec.name, "plant": spec.plant, "compile": spec.compile, "settings_sha256": document["settings_sha256"], "source": spec.source}
    client.log_batch(parent, tags=[RunTag(k, str(v)) for k, v in tags.items()])
    return parent


def _child_runs(client, experiment_id: str, parent: str) -> set[tuple[str, str]]:
    """(key, finished_at) of every child of ``parent``."""
    found, token = set(), None
    while True:
        page = client.search_runs([experiment_id], f"tags.mlflow.parentRunId = '{parent}'", max_results=1000, page_token=token)
        found |= {(r.data.tags.get("drivefeel.key", ""), r.data.tags.get("drivefeel.finished_at", "")) for r in page}
        token = page.token
        if not token:
            return found


def _missing(value) -> bool:
    """None, NaN or pandas.NA."""
    return value is None or (not isinstance(value, str) and bool(pd.isna(value)))


def log_sweep(spec: SweepSpec, table: pd.DataFrame, paths: dict[str, Path], tracking_uri: str, document: dict) -> str:
    """Record the sweep in experiment :data:`EXPERIMENT`: the folder's parent run (the spec, the
    results table, counts per invocation as metrics) and a child for every record not logged yet
    (params: the point's parameters, key and hashes; metrics: its numbers; tags: status, error,
    worker). Returns the parent's run id."""

    mlflow = quiet_mlflow()
    # heavy (MLflow); after quiet_mlflow, which quiets its import
    from mlflow.entities import Metric, Param

    client = mlflow.MlflowClient(tracking_uri)
    experiment_id = ensure_experiment(EXPERIMENT, tracking_uri)  # safe when two sweeps create it at once
    parent = _parent_run(client, experiment_id, spec, document, tracking_uri)
    logged = _child_runs(client, experiment_id, parent)
    now = int(time.time() * 1000)
    params_of = ("index", "key", "label", "scenario", "scenario_name", "speed_kmh", "duration_s", "style", *WEIGHTS, "model", "classifier", "plant", "scenario_sha256", "model_sha256", "settings_sha256")
    text_of = {column for column, kind in COLUMN_TYPES.items() if kind == "string"} | set(params_of)
    for row in table.to_dict(orient="records"):
        row = {k: (None if _missing(v) else v) for k, v in row.items()}
        if (row["key"], row["finished_at"] or "") in logged:
            continue
        label = f"{row['index']:04d} {row['label']}"
        tags = {"mlflow.parentRunId": parent, "drivefeel.key": row["key"], "drivefeel.finished_at": row["finished_at"] or "", "status": row["status"], "worker": row["worker"] or ""}
        if row["error"]:
            tags["error"] = row["error"][:5000]
        run = client.create_run(experiment_id, run_name=label, tags=tags)
        params = [Param(k, "" if row[k] is None else str(row[k])) for k in params_of]
        metrics = [Metric(k, float(v), now, 0) for k, v in row.items() if k not in text_of and v is not None]
        client.log_batch(run.info.run_id, metrics=metrics, params=params)
        if row["traceback"]:
            client.log_text(run.info.run_id, row["traceback"], "traceback.txt")
        client.set_terminated(run.info.run_id, "FINISHED" if row["status"] == "ok" else "FAILED")
    invocation = len(client.get_metric_history(parent, "points"))
    counts = table["status"].value_counts()
    last = document["last_run"]
    metrics = {"points": len(table), "ok": int(counts.get("ok", 0)), "failed": int(counts.get("failed", 0)), "ran": last["ran"], "skipped": last["skipped"]}
    client.log_batch(parent, metrics=[Metric(k, float(v), now, invocation) for k, v in metrics.items()])
    client.log_dict(parent, {**document, "mlflow": None}, "sweep.json")
    client.log_artifact(parent, str(paths["results"]))
    client.set_terminated(parent, "FINISHED")
    return parent
