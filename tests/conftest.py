"""Shared helpers: ingest a hand-made store and read what it reported."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from pipeline.ingest import ingest

from tests.support import REPO, SHARED_DATA  # noqa: F401  (re-exported for the test modules)


class Store:
    """A raw folder and a processed store in a temporary directory."""

    def __init__(self, root: Path):
        self.raw = root / "raw"
        self.out = root / "processed"
        self.raw.mkdir()

    def ingest(self, **kwargs):
        return ingest(self.raw, self.out, **kwargs)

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
