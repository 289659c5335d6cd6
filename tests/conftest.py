"""The fixtures every test folder may use: a hand-made store, and the expensive session fixtures,
each built once per test run (tests/support.py has their builders; under pytest-xdist the first
worker that needs one builds it, and the others wait for it and load it).

- ``demo_store``: data/raw ingested (a :class:`support.DemoStore`). Read-only; a test that writes
  into a store takes a ``support.copy_demo_store`` copy. Used by pipeline/test_dataset, test_demo,
  test_ingest_dask; fieldsim/test_simulate; models/test_training; drivefeel/test_team_server;
  drivefeel/experiments/test_evaluate; drivefeel/review/test_review_session,
  test_review_classifier and test_review_cli (a copy).
- ``fixture_champion``: minimum_risk_bayes on ``support.labelled_indices``, as the planner loads
  an export (experiments/test_evaluate; review/test_review_evaluation; experiments/test_sweep
  writes the same document, ``support.fixture_champion_document``).
- ``tiny_suite``: the tiny paper suite with the fixture champion, read-only
  (experiments/test_evaluate, review/test_review_evaluation).
- ``mlflow_template``: an empty, migrated MLflow sqlite store. Nobody uses it itself: each user
  takes a copy with ``support.mlflow_copy`` (models/test_training, experiments/test_evaluate,
  experiments/test_sweep).
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

# One BLAS / OpenMP thread per process, set before numpy is first imported (subprocesses and Dask
# workers inherit it). The tests run beside each other (pytest-xdist workers, the Dask clusters of
# the sweep and ingest tests, CLI subprocesses) on few cores, where every process's OpenBLAS
# threads only compete: two closed loops at once took a third longer each with two threads.
for _variable in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_variable, "1")

from pipeline.ingest import ingest  # noqa: E402  (numpy, after the thread settings)
from tests import support  # noqa: E402

#: The longest test files (a minute or so each on two cores, then half a minute), run first:
#: pytest-xdist (``--dist loadfile --no-loadscope-reorder``, see the Makefile) hands out whole files
#: in collection order, and a long file left for the end keeps one worker busy while the other
#: waits. The order within a file stays as written.
LONGEST_FIRST = (
    "drivefeel/test_team_server.py",
    "drivefeel/experiments/test_sweep.py",
    "drivefeel/experiments/test_evaluate.py",
    "drivefeel/experiments/test_closed_loop.py",
    "fieldsim/test_simulate.py",
    "pipeline/test_ingest_dask.py",
    "models/test_training.py",
    "drivefeel/test_cli.py",
)
TESTS = Path(__file__).resolve().parent


def pytest_collection_modifyitems(config, items):
    rank = {name: i for i, name in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: rank.get(item.path.relative_to(TESTS).as_posix() if item.path.is_relative_to(TESTS) else "", len(rank)))


class Store:
    """A raw folder and a processed store in a temporary directory."""

    def __init__(self, root: Path):
        self.raw = root / "raw"
        self.out = root / "processed"
        self.raw.mkdir()

    def ingest(self, **kwargs):
        """Ingest, without the readable reports' figures unless asked (``figures=True``): drawing
        them triples the time of the rule and store tests (446 s against 138 s on two loaded cores),
        and tests/pipeline/test_report.py asks for them."""
        return ingest(self.raw, self.out, **{"figures": False, **kwargs})

    def report(self, session_id: str = "s1") -> dict:
        return json.loads((self.out / "quarantine" / session_id / "report.json").read_text())

    def failures(self, session_id: str = "s1", rule: str | None = None) -> list[dict]:
        found = self.report(session_id)["failures"]
        return [f for f in found if rule is None or f["rule"] == rule]


@pytest.fixture
def store(tmp_path: Path) -> Store:
    return Store(tmp_path)


@pytest.fixture(scope="module")
def temporal(recording):
    """The temporal rows of the module's ``recording`` fixture (a review test's .rrd), by entity."""
    from tests import rrd

    return rrd.tables(recording)


@pytest.fixture(scope="module")
def static(recording):
    """The static rows of the module's ``recording``, by entity."""
    from tests import rrd

    return rrd.tables(recording, static=True)


# ----------------------------------------------------------------------------- built once per run


@pytest.fixture(scope="session")
def demo_store(tmp_path_factory) -> support.DemoStore:
    """The committed demo sessions (data/raw), ingested once. Never write into it."""
    demo = support.built_once(tmp_path_factory, "demo-store", support.ingest_demo)
    yield demo
    now = support.tree_digest(demo.path)
    changed = sorted(k for k in demo.digest.keys() | now.keys() if demo.digest.get(k) != now.get(k))
    assert not changed, f"a test wrote into the shared demo store ({changed}): write into a support.copy_demo_store copy"


@pytest.fixture(scope="session")
def fixture_champion():
    """minimum_risk_bayes fitted on support.labelled_indices, loaded as the planner loads an export."""
    from models import export

    return export.load(support.fixture_champion_document())


@pytest.fixture(scope="session")
def tiny_suite(tmp_path_factory, fixture_champion):
    """The tiny paper suite (A, B, double obstacle; st plant) with the fixture champion. Read-only."""
    return support.built_once(tmp_path_factory, "tiny-suite", lambda folder: support.run_tiny_suite(fixture_champion))


@pytest.fixture(scope="session")
def mlflow_template(tmp_path_factory) -> Path:
    """An empty MLflow sqlite store, migrated once: hand out copies (support.mlflow_copy), never it."""
    return support.built_once(tmp_path_factory, "mlflow-template", support.migrated_mlflow_db)
