"""``drivefeel view`` as a user meets it: headless it saves and says where; bad input exits 2 with
the reason; ``--save`` writes where asked. The recordings' content is tested beside each module."""

from __future__ import annotations

import os
import subprocess
import sys

import pandas as pd
import pytest

from models import export
from models.classifiers import CLASSIFIERS
from schemas.signals import INDEX_COLUMNS
from tests import rrd
from tests.support import copy_demo_store

HEADLESS = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}


def drivefeel(*args: str, cwd) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "drivefeel.cli", *args], capture_output=True, text=True, timeout=300, cwd=cwd, env=HEADLESS)


@pytest.fixture(scope="module")
def project(tmp_path_factory, demo_store):
    """A working folder with the demo sessions ingested (a copy of the shared store: the tests
    write into it) and a classifier exported."""
    root = tmp_path_factory.mktemp("project")
    store = copy_demo_store(demo_store, root / "data" / "processed")
    runs = pd.read_parquet(store / "runs.parquet")
    model = CLASSIFIERS["euclidean_centre"]().fit(runs[list(INDEX_COLUMNS)].to_numpy(), runs["label"].to_numpy())
    export.write(store / "confidence-model.json", export.document(model, "euclidean_centre", {"data_sha256": "test"}))
    return root


def test_headless_view_session_saves_in_the_default_place_and_says_how_to_open_it(project):
    done = drivefeel("view", "session", "sim2026-turning", cwd=project)
    path = project / "data" / "processed" / "recordings" / "session-sim2026-turning.rrd"
    assert done.returncode == 0, done.stderr
    assert "no display" in done.stdout and f"rerun {path.relative_to(project)}" in done.stdout
    assert "/session" in rrd.archetypes(path)


def test_view_model_saves_where_asked(project):
    target = project / "elsewhere" / "model.rrd"
    done = drivefeel("view", "model", "--x", "yaw_rate_radps", "--save", str(target), cwd=project)
    assert done.returncode == 0, done.stderr
    assert f"wrote {target}" in done.stdout and "/classifier/regions" in rrd.archetypes(target)


@pytest.mark.parametrize(
    "args, named",
    [
        (("view", "session", "no-such-session"), "no-such-session"),
        (("view", "session", "sim2026-turning", "--run", "r999"), "r999"),
        (("view", "model", "--x", "speed_kmh"), "speed_kmh"),
        (("view", "evaluation", "no-such-suite"), "summary.json"),
        (("view", "simulation", "no-such-scenario"), "simulations/no-such-scenario/summary.json: missing (rule: evaluation_folder) — run drivefeel simulate first"),
    ],
)
def test_bad_input_exits_2_with_the_reason_and_no_traceback(project, args, named):
    done = drivefeel(*args, cwd=project)
    assert done.returncode == 2 and named in done.stderr and "Traceback" not in done.stderr, done.stderr
