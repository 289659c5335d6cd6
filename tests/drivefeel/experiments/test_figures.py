"""Evaluation figures: each writes a PNG, the same bytes for the same inputs, atomically (no
temporary file left beside it), and the confidence legend counts every label, zeros included."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from drivefeel.experiments import figures
from planner.scenario import load_bundled

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"

LIMITS = {
    "max_sideslip_rad": np.radians(3.0),
    "max_lateral_acceleration_mps2": 4.0,
    "max_steer_rad": np.radians(10.0),
    "max_yaw_rate_radps": np.radians(20.0),
}


def lane_change(rows: int = 200, speed_mps: float = 30 / 3.6, width_m: float = 3.5, shift_x_m: float = 0.0) -> pd.DataFrame:
    """A smooth (cosine) change from lane 0 to lane 1 at constant speed, with its derived signals."""
    t_s = np.linspace(0.0, 12.0, rows)
    x_m = speed_mps * t_s + shift_x_m
    phase = np.clip((t_s - 3.0) / 4.0, 0.0, 1.0) * np.pi
    y_m = width_m * (1 - np.cos(phase)) / 2
    psi_rad = np.arctan2(np.gradient(y_m, t_s), speed_mps)
    yaw_rate_radps = np.gradient(psi_rad, t_s)
    ay_mps2 = speed_mps * yaw_rate_radps
    return pd.DataFrame(
        {
            "t_s": t_s,
            "x_m": x_m,
            "y_m": y_m,
            "psi_rad": psi_rad,
            "vx_mps": np.full(rows, speed_mps),
            "ay_mps2": ay_mps2,
            "yaw_rate_radps": yaw_rate_radps,
            "steer_rad": 2.8 * yaw_rate_radps / speed_mps,
            "sideslip_rad": 0.1 * psi_rad,
            "lateral_jerk_mps3": np.gradient(ay_mps2, t_s),
        }
    )


@pytest.fixture(scope="module")
def scenario():
    return load_bundled("double_obstacle_30kmh")


@pytest.fixture(scope="module")
def log():
    return lane_change()


def labels_for(log: pd.DataFrame) -> np.ndarray:
    return np.where(np.abs(log["ay_mps2"]) > 0.5, "poor", np.where(np.abs(log["ay_mps2"]) > 0.2, "normal", "good"))


def draw(kind: str, log, scenario, path):
    if kind == "dynamics":
        return figures.dynamics(log, LIMITS, path)
    if kind == "paths":
        runs = {"S = 20": log, "S = 30": lane_change(shift_x_m=5.0)}
        return figures.paths(runs, scenario, path, title="double obstacle")
    logs = {"A (R = 0)": log, "B (with the confidence model)": lane_change(shift_x_m=5.0)}
    labels = {name: labels_for(run) for name, run in logs.items()}
    return figures.confidence_paths(logs, labels, scenario, path)


@pytest.mark.parametrize("kind", ["dynamics", "paths", "confidence_paths"])
def test_each_figure_is_a_png_written_atomically_and_reproducibly(kind, log, scenario, tmp_path):
    first, second = tmp_path / "first.png", tmp_path / "second.png"
    assert draw(kind, log, scenario, first) == first
    assert draw(kind, log, scenario, second) == second
    data = first.read_bytes()
    assert data.startswith(PNG_SIGNATURE) and len(data) > 1000
    assert second.read_bytes() == data
    assert sorted(p.name for p in tmp_path.iterdir()) == ["first.png", "second.png"]


def test_the_label_counts_cover_every_label_in_the_legend_order():
    counts = figures.label_counts(np.array(["poor", "good", "good", "poor", "good"]))
    assert counts == {"good": 3, "normal": 0, "poor": 2, "gentler_than_domain": 0, "out_of_domain": 0}
    assert list(counts) == list(figures.LABEL_COLOURS)


def test_an_unknown_label_is_refused_rather_than_left_undrawn():
    with pytest.raises(ValueError, match="excellent"):
        figures.label_counts(np.array(["good", "excellent"]))


def test_labels_must_match_the_log_row_for_row(log, scenario, tmp_path):
    with pytest.raises(ValueError, match="199 labels for 200 log rows"):
        figures.confidence_paths({"A": log}, {"A": labels_for(log)[:-1]}, scenario, tmp_path / "c.png")
    assert list(tmp_path.iterdir()) == []
