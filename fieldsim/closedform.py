"""Closed-form raw sessions: a valid session as plain data, any part of which can be replaced.

Signals are closed-form (a steady circle, a cosine lane change) in a logger's own names and units
(km/h, g, deg/s, deg), with none of the driver simulation's cost. The tests break one rule of such
a session and assert exactly that failure; ``bench/ingest.py`` builds its large stores from them.
They are simulated data like the rest of :mod:`fieldsim`: ``session_document`` says so.
"""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pandas as pd
import tomli_w

CHANNELS = {
    "Time": {"canonical": "t_s", "unit": "s"},
    "VehicleSpeed": {"canonical": "vx_mps", "unit": "km/h"},
    "AccY": {"canonical": "ay_mps2", "unit": "g"},
    "YawRate": {"canonical": "yaw_rate_radps", "unit": "deg/s"},
    "PosX": {"canonical": "x_m", "unit": "m"},
    "PosY": {"canonical": "y_m", "unit": "m"},
    "Heading": {"canonical": "psi_rad", "unit": "deg"},
}


def run_signals(test: str, speed_kmh: float, rate_hz: float = 100.0, duration_s: float = 6.0, seed: int = 0) -> pd.DataFrame:
    """A run in the logger's names and units (km/h, g, deg/s, deg)."""
    rng = np.random.default_rng(seed)
    t = np.arange(int(duration_s * rate_hz)) / rate_hz
    v = speed_kmh / 3.6
    if test == "turning":
        radius = 30.0
        yaw = np.full_like(t, v / radius)
        psi = yaw * t
        x, y = radius * np.sin(psi), radius * (1 - np.cos(psi))
    else:
        x = v * t
        offset, start, length = 3.5, 0.3 * x[-1], 0.4 * x[-1]
        phase = np.clip((x - start) / length, 0.0, 1.0)
        y = offset / 2 * (1 - np.cos(np.pi * phase))
        psi = np.arctan(np.gradient(y, x))
        yaw = np.gradient(psi, t)
    ay = v * yaw
    return pd.DataFrame(
        {
            "Time": t,
            "VehicleSpeed": speed_kmh + rng.normal(0, 0.05, t.size),
            "AccY": ay / 9.80665 + rng.normal(0, 0.002, t.size),
            "YawRate": np.degrees(yaw) + rng.normal(0, 0.05, t.size),
            "PosX": x,
            "PosY": y,
            "Heading": np.degrees(psi),
        }
    )


def session_document(session_id: str = "s1", n_runs: int = 3) -> dict:
    """A valid ``session.toml`` as a dict: alternating turning and obstacle-avoidance runs."""
    runs = []
    for i in range(1, n_runs + 1):
        run = {"run_id": f"r{i}", "driver_id": f"d{(i - 1) % 2 + 1}", "file": f"runs/r{i}.csv"}
        if i % 2:
            run |= {"test": "turning", "target_speed_kmh": 30.0, "curve_radius_m": 30.0}
        else:
            run |= {"test": "obstacle_avoidance", "target_speed_kmh": 60.0, "obstacle_x_m": 50.0, "obstacle_width_m": 1.8, "lane_width_m": 3.5}
        runs.append(run)
    return {
        "session_id": session_id,
        "date": "2026-11-20",
        "track": "test track",
        "vehicle": "test vehicle",
        "simulated": True,
        "description": "hand-made fixture",
        "channels": copy.deepcopy(CHANNELS),
        "runs": runs,
    }


def questionnaire(document: dict) -> pd.DataFrame:
    rows = [
        {"run_id": r["run_id"], "driver_id": r["driver_id"], **{f"q{k}": (i + k) % 10 + 1 for k in range(1, 6)}}
        for i, r in enumerate(document["runs"])
    ]
    return pd.DataFrame(rows)


def write_session(
    root: Path,
    document: dict | None = None,
    answers: pd.DataFrame | None = None,
    signals: dict[str, pd.DataFrame] | None = None,
    folder_name: str | None = None,
) -> Path:
    """Write a session folder (named after its session_id unless told); anything not given is the valid default."""
    document = document or session_document()
    folder = root / (folder_name or document["session_id"])
    (folder / "runs").mkdir(parents=True, exist_ok=True)
    (folder / "session.toml").write_text(tomli_w.dumps(document))
    (questionnaire(document) if answers is None else answers).to_csv(folder / "questionnaire.csv", index=False)
    signals = signals or {}
    for i, run in enumerate(document["runs"]):
        if not isinstance(run.get("file"), str) or ".." in run["file"] or run["file"].startswith("/"):
            continue
        frame = signals.get(run["run_id"])
        if frame is None:
            speed = run.get("target_speed_kmh")
            frame = run_signals(run.get("test", "turning"), speed if isinstance(speed, float) and speed > 0 else 30.0, seed=i)
        path = folder / run["file"]
        path.parent.mkdir(parents=True, exist_ok=True)
        if path.suffix == ".parquet":
            frame.to_parquet(path, index=False)
        else:
            frame.to_csv(path, index=False)
    return folder
