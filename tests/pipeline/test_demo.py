"""The committed demo sessions ingest clean and say what they are."""

from __future__ import annotations

import pandas as pd


def test_demo_sessions_ingest_clean(demo_store):
    """The ingest is the shared ``demo_store``'s: data/raw with the default settings."""
    result, store = demo_store.result, demo_store.path
    assert result.outcomes and result.clean
    runs = pd.read_parquet(store / "sessions.parquet")
    assert len(runs) == sum(o.runs_ingested for o in result.outcomes) > 0
    assert runs["simulated"].all()  # nothing committed here is a real field test
    assert set(runs["test"]) == {"turning", "obstacle_avoidance"}
    samples = pd.read_parquet(store / "samples" / f"{runs['session_id'].iloc[0]}.parquet")
    assert {"t_s", "vx_mps", "ay_mps2", "yaw_rate_radps"} <= set(samples.columns)
