"""MLflow helpers shared by training, the planner evaluations and the sweeps.

MLflow is imported inside each helper: loading drivefeel's settings or its CLI must not import it.
"""

from __future__ import annotations

import os

DEFAULT_TRACKING_URI = "sqlite:///mlflow.db"


def tracking_uri(option: str | None = None) -> str:
    """The tracking URI a command uses: its ``--tracking-uri``, else ``$MLFLOW_TRACKING_URI``, else the local sqlite file."""
    return option or os.environ.get("MLFLOW_TRACKING_URI") or DEFAULT_TRACKING_URI


def redacted(uri: str) -> str:
    """A tracking URI without its password (``postgresql://user:***@host/db``), for files and messages."""
    from urllib.parse import urlsplit, urlunsplit

    parts = urlsplit(uri)
    if parts.password is None:
        return uri
    netloc = f"{parts.username}:***@{parts.hostname}" + (f":{parts.port}" if parts.port else "")
    return urlunsplit(parts._replace(netloc=netloc))


def quiet_mlflow():
    """MLflow, imported, without its chatter (progress bars, schema notices) burying the comparison table."""
    import logging

    os.environ.setdefault("MLFLOW_ENABLE_ARTIFACTS_PROGRESS_BAR", "false")
    import mlflow

    logging.getLogger("mlflow").setLevel(logging.WARNING)  # after the import, which sets its own level
    return mlflow


def ensure_experiment(name: str, tracking_uri: str | None = None) -> str:
    """The id of MLflow experiment ``name`` (at ``tracking_uri``, else the current one), created when missing.

    Safe when another process creates it at the same moment (two ``drivefeel train`` against one
    tracking server): the loser of the race takes the winner's experiment. ``mlflow.set_experiment``
    has the same fallback but then returns without making the experiment the active one (MLflow
    3.x), so the runs would land in experiment 0.
    """
    mlflow = quiet_mlflow()
    from mlflow.exceptions import MlflowException

    client = mlflow.MlflowClient(tracking_uri)
    found = client.get_experiment_by_name(name)
    if found is None:
        try:
            return client.create_experiment(name)
        except MlflowException as error:
            if error.error_code != "RESOURCE_ALREADY_EXISTS":
                raise
            found = client.get_experiment_by_name(name)
            if found is None:  # created and deleted for good in between: nothing sensible to join
                raise
    return found.experiment_id
