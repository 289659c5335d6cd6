"""The committed demo sessions ingest clean and say what they are."""

from __future__ import annotations

import pandas as pd

from pipeline.ingest import ingest
from tests.conftest import REPO


def test_demo_sessions_ingest_clean(tmp_path):
    result = ingest(REPO / "data" / "raw", tmp_path)
    assert result.outcomes and result.clean
    runs = pd.read_parquet(tmp_path / "sessions.parquet")
    assert len(runs) == sum(o.runs_ingested for o in result.outcomes) > 0
    assert runs["simulated"].all()  # nothing committed here is a real field test
    assert set(runs["test"]) == {"turning", "obstacle_avoidance"}
    samples = pd.read_parquet(tmp_path / "samples" / f"{runs['session_id'].iloc[0]}.parquet")
    assert {"t_s", "vx_mps", "ay_mps2", "yaw_rate_radps"} <= set(samples.columns)
