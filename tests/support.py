"""What the tests share: paths, small helpers, and the builders of the expensive fixtures.

tests/conftest.py turns the builders into session fixtures, each built once per test run: by the
first pytest process that asks for it, while the others (pytest-xdist workers) wait for it and
load what it left (:func:`built_once`). Nothing here is a test module, and no test module is
imported by another: a helper two modules need lives here.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import pickle
import shutil
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

REPO = Path(__file__).resolve().parents[1]
SHARED_DATA = REPO.parent / "shared" / "data"
#: The committed demo sessions (``make demo-data``).
DEMO_RAW = REPO / "data" / "raw"
#: The shared CommonRoad reference files (tests that need them skip without ../shared/data).
COMMONROAD = SHARED_DATA / "commonroad"
#: The real comma2k19 drive and its channel map: sensor frame x forward, y right, z down
#: (../shared/data/README.md), so ISO 8855 flips y and the yaw rate.
REAL_LOG = SHARED_DATA / "real" / "comma2k19_segment40.mf4"
REAL_LOG_CHANNELS = {
    "time": {"canonical": "t_s", "unit": "s"},
    "CAN.speed": {"canonical": "vx_mps", "unit": "m/s"},
    "IMU.acc_y": {"canonical": "ay_mps2", "unit": "m/s^2", "sign": -1},
    "IMU.gyro_z": {"canonical": "yaw_rate_radps", "unit": "rad/s", "sign": -1},
    "IMU.acc_x": {"canonical": "ax_mps2", "unit": "m/s^2"},
}


def as_logged():
    """Ingest settings that keep the canonical signals as converted (no low-pass) and check no
    plausibility: for tests of reading and unit conversion on signals made up for that."""
    from pipeline.plausibility import Plausibility
    from pipeline.settings import IngestSettings
    from vehicle.conditioning import Conditioning

    return IngestSettings(conditioning=Conditioning(low_pass=False), plausibility=Plausibility.off())

# ----------------------------------------------------------------------------- built once per run


def shared_root(tmp_path_factory) -> Path:
    """The temporary folder every pytest process of this run sees: the base temporary folder, or
    under pytest-xdist the one its workers' folders are in."""
    base = tmp_path_factory.getbasetemp()
    return base.parent if os.environ.get("PYTEST_XDIST_WORKER") else base


def built_once(tmp_path_factory, name: str, build: Callable[[Path], Any]) -> Any:
    """``build(folder)`` run once per test run, in an empty ``folder`` of its own; its value is
    pickled beside it, and every caller (this process or another worker) gets that pickle's value.

    A file lock makes the other workers wait while one builds. The folder outlives the process
    that built it (it is the run's temporary folder), so what the value points into stays.
    """
    from filelock import FileLock

    root = shared_root(tmp_path_factory)
    folder, value = root / name, root / f"{name}.pickle"
    with FileLock(root / f"{name}.lock"):
        if not value.is_file():
            if folder.exists():  # left by a process that died while building
                shutil.rmtree(folder)
            folder.mkdir()
            partial = value.with_suffix(".partial")
            partial.write_bytes(pickle.dumps(build(folder)))
            partial.replace(value)
        return pickle.loads(value.read_bytes())


def tree_digest(folder: Path) -> dict[str, str]:
    """Every file below ``folder`` by its relative path: its content's sha256."""
    return {p.relative_to(folder).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.rglob("*")) if p.is_file()}


# ----------------------------------------------------------------------------- the demo store


@dataclass(frozen=True)
class DemoStore:
    """data/raw ingested with the default settings: the store, what ingest returned, and the
    store's digest when it was made (the session fixture checks at the end that it is unchanged)."""

    path: Path
    result: Any  # pipeline.ingest.IngestResult
    digest: dict[str, str]

    @property
    def runs(self) -> Path:
        return self.path / "runs.parquet"


def ingest_demo(folder: Path) -> DemoStore:
    from pipeline.ingest import ingest

    out = folder / "processed"
    result = ingest(DEMO_RAW, out)
    return DemoStore(out, result, tree_digest(out))


def runs_subset(runs: Path, destination: Path, rows: Callable[[Any], Any]) -> Path:
    """A smaller training set: ``runs`` (a runs.parquet) cut to ``rows(frame)`` (a frame of some of
    its rows), with its metadata (the feature definition training reads) kept."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    table = pq.read_table(runs)
    kept = pa.Table.from_pandas(rows(table.to_pandas()), preserve_index=False)
    pq.write_table(kept.replace_schema_metadata(table.schema.metadata), destination)
    return destination


def copy_demo_store(demo: DemoStore, destination: Path) -> Path:
    """A copy of the demo store at ``destination``, for a test that writes into it. The manifest
    names the raw files relative to the raw folder: the copy is up to date with data/raw."""
    shutil.copytree(demo.path, destination)
    return destination


# ----------------------------------------------------------------------------- a fixture champion

LABELS = np.array(["good", "normal", "poor"])


def labelled_indices(n=90, seed=0):
    """Five indices in SI with three labels that depend on them (a stand-in for runs.parquet)."""
    rng = np.random.default_rng(seed)
    y = LABELS[np.arange(n) % 3]
    level = np.array([{"good": 0.0, "normal": 1.0, "poor": 2.0}[v] for v in y])
    X = np.column_stack([
        10 + 5 * rng.random(n),
        2 + 2 * level + rng.normal(0, 0.7, n),
        0.2 + 0.1 * level + rng.normal(0, 0.05, n),
        5 + 5 * level + rng.normal(0, 2, n),
        0.5 + 0.5 * level + rng.normal(0, 0.2, n),
    ])  # fmt: skip
    return X, y


def fixture_champion_document() -> dict:
    """The export document of minimum_risk_bayes fitted on :func:`labelled_indices`, provenance
    ``{"data_sha256": "fixture"}``: the champion of the suite and sweep tests."""
    from models import export
    from models.classifiers import CLASSIFIERS

    X, y = labelled_indices()
    return export.document(CLASSIFIERS["minimum_risk_bayes"]().fit(X, y), "minimum_risk_bayes", {"data_sha256": "fixture"})


# ----------------------------------------------------------------------------- the tiny paper suite


def fast_loop():
    """Closed loops on the single-track plant (the fast option)."""
    from drivefeel.experiments.settings import LoopSettings
    from vehicle.plant import PlantSettings

    return LoopSettings(plant=PlantSettings(model="st"))


def tiny_suite_settings():
    """The paper suite cut down to A, B and the double obstacle: one S, one horizon, one speed."""
    from drivefeel.experiments.settings import SuiteSettings

    return SuiteSettings(sweep_S=(50.0,), sweep_horizon_s=(6.0,), ab_extra_scenarios=(), speed_scenarios=("single_obstacle_30kmh",), variations=0)


def run_tiny_suite(champion):
    """The tiny suite with ``champion`` on the default car and the single-track plant (about 13 s)."""
    from drivefeel.experiments.suite import run_paper_suite
    from vehicle.params import vehicle

    return run_paper_suite(vehicle(), champion, tiny_suite_settings(), fast_loop())


# ----------------------------------------------------------------------------- MLflow


def migrated_mlflow_db(folder: Path) -> Path:
    """An empty MLflow sqlite store with every migration applied (about 2 s), as a template."""
    import mlflow

    path = folder / "mlflow.db"
    mlflow.MlflowClient(f"sqlite:///{path}").search_experiments()
    return path


def mlflow_copy(template: Path, folder: Path) -> str:
    """``folder/mlflow.db``, a copy of the migrated template: its sqlite tracking URI."""
    folder.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(template, folder / "mlflow.db")
    return f"sqlite:///{folder / 'mlflow.db'}"


@contextlib.contextmanager
def mlflow_state_restored() -> Iterator[None]:
    """MLflow's process-wide tracking URI and active experiment (and MLFLOW_* variables), as they
    were before: ``train`` and ``export_model`` set them, and they must not leak into later tests."""
    import mlflow
    from mlflow.tracking import fluent
    from mlflow.tracking._tracking_service import utils

    uri, experiment = utils._tracking_uri, fluent._active_experiment_id
    environ = {k: v for k, v in os.environ.items() if k.startswith("MLFLOW_")}
    try:
        yield
    finally:
        mlflow.set_tracking_uri(uri)
        fluent._active_experiment_id = experiment
        for key in [k for k in os.environ if k.startswith("MLFLOW_")]:
            del os.environ[key]
        os.environ.update(environ)


# ----------------------------------------------------------------------------- Rerun blueprints


def views_of(container):
    """Every view below a blueprint container."""
    for part in container.contents:
        if hasattr(part, "class_identifier"):
            yield part
        else:
            yield from views_of(part)
