"""A session's run logs: mapped, converted once to canonical SI signals, validated, gaps filled.

All runs of a session go through one frame indexed by (run_id, row) so that each rule of
``schemas.runlog`` is applied once per session, not once per file.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from pipeline.failures import Failure, validate
from pipeline.readers import RawRun
from pipeline.session import Channel
from schemas.runlog import (
    RunLogRules,
    gaps_schema,
    intervals,
    nominal_interval,
    raw_channels_schema,
    raw_header_schema,
    run_log_schema,
    timing_schema,
)
from schemas.signals import SIGNALS


@dataclass
class CanonicalRuns:
    """The session's valid runs as canonical samples, their statistics, and what failed."""

    samples: pd.DataFrame
    stats: pd.DataFrame
    failures: list[Failure]
    rejected: set[str]


def _nan_gaps(frame: pd.DataFrame, nominal: np.ndarray, absent: dict[str, set[str]]) -> list[dict]:
    """Runs of missing values per (run, column): where they start and how long they last."""
    run_ids = frame.index.get_level_values("run_id").to_numpy()
    rows = frame.index.get_level_values("row").to_numpy()
    t = frame["t_s"].to_numpy()
    gaps = []
    for column in frame.columns.drop("t_s"):
        missing = frame[column].isna().to_numpy() & ~np.isin(run_ids, list(absent.get(column, ())))
        where = np.flatnonzero(missing)
        if where.size == 0:
            continue
        breaks = np.flatnonzero((np.diff(where) != 1) | (run_ids[where[1:]] != run_ids[where[:-1]])) + 1
        starts = where[np.r_[0, breaks]]
        lengths = np.diff(np.r_[0, breaks, where.size])
        for start, length in zip(starts, lengths):
            gaps.append(
                {"run_id": run_ids[start], "column": column, "row": int(rows[start]), "time_s": float(t[start]), "missing_s": float(length * nominal[start])}
            )
    return gaps


def _time_gaps(frame: pd.DataFrame, nominal: np.ndarray, rules: RunLogRules) -> list[dict]:
    """Intervals long enough to have lost samples: the row after the gap and the time lost."""
    dt = intervals(frame["t_s"]).to_numpy()
    where = np.flatnonzero(dt > (1.0 + rules.max_jitter) * nominal)
    index = frame.index
    return [
        {
            "run_id": index[i][0],
            "column": "t_s",
            "row": int(index[i][1]),
            "time_s": float(frame["t_s"].iat[i]),
            "missing_s": float(dt[i] - nominal[i]),
        }
        for i in where
    ]


def _fill(run: pd.DataFrame, nominal: float, rules: RunLogRules, absent: set[str]) -> pd.DataFrame:
    """Insert the samples a time gap lost and interpolate missing values linearly in time."""
    t = run["t_s"].to_numpy()
    dt = np.diff(t)
    lost = np.where(dt > (1.0 + rules.max_jitter) * nominal, np.rint(dt / nominal).astype(int) - 1, 0)
    if lost.any():
        inserted = np.concatenate([t[i] + np.arange(1, k + 1) * dt[i] / (k + 1) for i, k in enumerate(lost) if k > 0])
        run = pd.concat([run, pd.DataFrame({"t_s": inserted})], ignore_index=True).sort_values("t_s", ignore_index=True)
    else:
        run = run.reset_index(drop=True)
    filled = run.drop(columns="t_s").isna()
    filled[[c for c in absent if c in filled]] = False
    t = run["t_s"].to_numpy()
    for column in filled.columns[filled.any()]:
        known = run[column].notna().to_numpy()
        run[column] = np.interp(t, t[known], run[column].to_numpy()[known])
    run["interpolated"] = filled.any(axis=1).to_numpy()
    return run


def canonical_runs(
    raw_runs: dict[str, RawRun], files: dict[str, str], channels: tuple[Channel, ...], rules: RunLogRules
) -> CanonicalRuns:
    """Map, convert and validate every run of a session; fill the short gaps of the valid ones.

    ``files`` gives each run's file as the report names it.
    """
    failures: list[Failure] = []
    rejected: set[str] = set()
    by_canonical = {c.canonical: c for c in channels}
    raw_to_canonical = {c.raw_name: c.canonical for c in channels}
    required_raw = [c.raw_name for c in channels if SIGNALS[c.canonical].required]

    def place(case: dict, column: str | None = None, value_si=None, time_s=None) -> Failure:
        run_id, row = case["index"] if isinstance(case["index"], tuple) else (case["index"], None)
        rejected.add(run_id)
        return Failure(files[run_id], case["rule"], case["message"], column or case["column"], row, time_s, case["value"], run_id, value_si)

    header = pd.DataFrame(
        {"present": [name not in raw.missing for raw in raw_runs.values() for name in required_raw]},
        index=pd.MultiIndex.from_tuples([(r, n) for r in raw_runs for n in required_raw], names=["run_id", "column"]),
    )
    failures += validate(raw_header_schema(), header, lambda case: place({**case, "value": None}, column=case["index"][1]))
    usable = {r: raw for r, raw in raw_runs.items() if r not in rejected}
    if not usable:
        return CanonicalRuns(pd.DataFrame(), pd.DataFrame(), failures, rejected)

    raw = pd.concat({r: run.frame for r, run in usable.items()}, names=["run_id", "row"])
    raw.index = raw.index.set_levels(raw.index.levels[1] + 1, level="row")
    absent = {raw_to_canonical[n]: {r for r, run in usable.items() if n in run.missing} for n in raw_to_canonical}
    mapped = [c.raw_name for c in channels if c.raw_name in raw.columns]
    failures += validate(raw_channels_schema(mapped), raw[mapped], place)

    frame = pd.DataFrame(
        {c.canonical: pd.to_numeric(raw[c.raw_name], errors="coerce").astype(float) * c.factor for c in channels if c.raw_name in raw.columns},
        index=raw.index,
    )
    frame = frame[[name for name in SIGNALS if name in frame.columns]]

    def place_sample(case: dict) -> Failure:
        canonical = case["column"]
        index = case["index"]
        time_s = None
        raw_value = case["value"]
        if isinstance(index, tuple) and index[1] is not None:
            time_s = float(frame["t_s"].loc[index])
            raw_value = raw[by_canonical[canonical].raw_name].loc[index]
            raw_value = raw_value.item() if hasattr(raw_value, "item") else raw_value
            if isinstance(raw_value, float) and not np.isfinite(raw_value):
                raw_value = str(raw_value)
        return place({**case, "value": raw_value}, column=by_canonical[canonical].raw_name, value_si=case["value"] if case["value"] != raw_value else None, time_s=time_s)

    failures += validate(run_log_schema(rules), frame, place_sample)

    nominal = nominal_interval(frame["t_s"])
    timing = pd.DataFrame({"sample_rate_hz": 1.0 / nominal.groupby(level="run_id", sort=False).first()})
    time_column = by_canonical["t_s"].raw_name
    failures += validate(timing_schema(rules), timing, lambda case: place({**case, "index": (case["index"], None)}, column=time_column))

    gap_rows = _nan_gaps(frame, nominal.to_numpy(), absent) + _time_gaps(frame, nominal.to_numpy(), rules)
    gaps = (
        pd.DataFrame(gap_rows, columns=["run_id", "column", "row", "time_s", "missing_s"])
        .astype({"time_s": float, "missing_s": float})
        .set_index(["run_id", "column", "row"])
    )
    failures += validate(
        gaps_schema(rules),
        gaps,
        lambda case: place(
            {**case, "index": (case["index"][0], case["index"][2])},
            column=by_canonical[case["index"][1]].raw_name,
            time_s=float(gaps["time_s"].loc[case["index"]]),
        ),
    )

    valid = [r for r in usable if r not in rejected]
    gap_runs = set(gaps.index.get_level_values("run_id"))
    pieces = []
    for run_id in valid:
        run = frame.xs(run_id, level="run_id")
        if run_id in gap_runs:
            absent_here = {c for c, runs in absent.items() if run_id in runs}
            run = _fill(run, float(nominal.loc[run_id].iloc[0]), rules, absent_here)
        else:
            run = run.reset_index(drop=True).assign(interpolated=False)
        pieces.append(run.assign(run_id=run_id))
    if not pieces:
        return CanonicalRuns(pd.DataFrame(), pd.DataFrame(), failures, rejected)
    samples = pd.concat(pieces, ignore_index=True)
    samples = samples[["run_id", *[c for c in samples.columns if c not in ("run_id", "interpolated")], "interpolated"]]
    grouped = samples.groupby("run_id", sort=False)
    stats = pd.DataFrame(
        {
            "n_samples": grouped.size(),
            "duration_s": grouped["t_s"].max() - grouped["t_s"].min(),
            "sample_rate_hz": timing["sample_rate_hz"].reindex(valid),
            "interpolated_samples": grouped["interpolated"].sum(),
        }
    )
    return CanonicalRuns(samples, stats, failures, rejected)
