"""The record of a point and ``results.parquet``: their columns, in order, with their types."""

from __future__ import annotations

import pandas as pd

from drivefeel.experiments.judges import JUDGE_COLUMNS

#: The summary entries of a closed loop each record carries, beside :data:`drivefeel.experiments.suite.RUN_METRICS`.
EXTRA_METRICS = ("left_road", "min_road_margin_m", "final_lateral_offset_m", "planner_solves")
#: Columns that differ between two runs of the same point (timings, where and when it ran).
VOLATILE_COLUMNS = ("planner_solve_median_ms", "planner_solve_p95_ms", "tracker_solve_median_ms", "wall_s", "worker", "finished_at")

#: The record's (and ``results.parquet``'s) columns in order, with their types.
COLUMN_TYPES = {
    "index": "Int64",
    "key": "string",
    "label": "string",
    "status": "string",
    "error": "string",
    "scenario": "string",
    "scenario_name": "string",
    "speed_kmh": "float64",
    "duration_s": "float64",
    "style": "string",
    "Q": "float64",
    "S": "float64",
    "L": "float64",
    "R": "float64",
    "model": "string",
    "classifier": "string",
    "plant": "string",
    "loop_status": "string",
    "collision": "boolean",
    "min_clearance_m": "float64",
    "max_abs_ay_mps2": "float64",
    "max_abs_lateral_jerk_mps3": "float64",
    "steering_onset_m": "float64",
    "psychological_last_point_m": "float64",
    "physical_last_point_m": "float64",
    "horizon_m": "float64",
    "back_in_lane_s": "float64",
    "fallbacks": "Int64",
    "left_road": "boolean",
    "min_road_margin_m": "float64",
    "final_lateral_offset_m": "float64",
    "planner_solves": "Int64",
    **JUDGE_COLUMNS,
    "points": "Int64",
    "good": "Int64",
    "normal": "Int64",
    "poor": "Int64",
    "gentler_than_domain": "Int64",
    "out_of_domain": "Int64",
    "planner_solve_median_ms": "float64",
    "planner_solve_p95_ms": "float64",
    "tracker_solve_median_ms": "float64",
    "wall_s": "float64",
    "worker": "string",
    "finished_at": "string",
    "scenario_sha256": "string",
    "model_sha256": "string",
    "settings_sha256": "string",
    "traceback": "string",
}
COLUMNS = tuple(COLUMN_TYPES)


def results_table(records: list[dict]) -> pd.DataFrame:
    """Records as the results table: :data:`COLUMNS` in order, nullable types, one row per record."""
    frame = pd.DataFrame([{k: r.get(k) for k in COLUMNS} for r in records], columns=list(COLUMNS))
    return frame.astype(COLUMN_TYPES)
