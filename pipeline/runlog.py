"""A session's run logs: mapped, converted once to canonical SI signals, validated, gaps filled.

All runs of a session go through one frame indexed by (run_id, row) so that each rule of
``schemas.runlog`` is applied once per session, not once per file.
"""

from __future__ import annotations

import re
from collections import Counter
from dataclasses import dataclass

import numpy as np
import pandas as pd
import pyarrow as pa
import pyarrow.compute as pc

from pipeline.failures import Failure, jsonable, validate
from pipeline.readers import RawRun
from pipeline.session import Channel, RunSpec
from schemas.runlog import (
    RunLogRules,
    clock_schema,
    file_units_schema,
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


def clock_values(column: pa.ChunkedArray, time_format: str, factor: float) -> tuple[np.ndarray, np.ndarray]:
    """A time column as numbers in its declared unit (``factor`` to seconds), counted from the
    log's first sample for the wall clocks ("unix", "iso8601"), and the cells that hold a value
    but no time of that format. "elapsed" is left as written (a text cell is the numeric rule's)."""
    if time_format == "iso8601":
        if pa.types.is_timestamp(column.type):
            stamps = pd.to_datetime(column.to_pandas(), utc=True)
        else:
            text = column.to_pandas().astype(object) if pa.types.is_string(column.type) else column.cast(pa.string()).to_pandas()
            stamps = pd.to_datetime(text, format="ISO8601", utc=True, errors="coerce")
        known = stamps.dropna()
        seconds = (stamps - known.iloc[0]).dt.total_seconds() if len(known) else pd.Series(np.nan, index=stamps.index)
        values = seconds.to_numpy(float) / factor
    else:
        values = pd.to_numeric(column.to_pandas(), errors="coerce").to_numpy(float)
        known = np.flatnonzero(np.isfinite(values))
        if time_format == "unix" and known.size:
            values = values - values[known[0]]
    if time_format == "elapsed":
        return values, np.zeros(values.size, dtype=bool)
    written = pc.is_valid(column).to_numpy(zero_copy_only=False)
    return values, np.isnan(values) & written


_DATE_TIME = re.compile(r"\d{4}-\d{2}-\d{2}[T ]\d")


def _first_date_time(column: pa.ChunkedArray) -> str | None:
    """The first cell of a time column as written, when the column holds date-times (a
    timestamp type, or text that starts like ISO-8601); None for numbers."""
    valid = column.drop_null()
    if len(valid) == 0 or not (pa.types.is_timestamp(column.type) or pa.types.is_string(column.type)):
        return None
    first = valid[0].as_py()
    text = first.isoformat() if hasattr(first, "isoformat") else str(first)
    return text if pa.types.is_timestamp(column.type) or _DATE_TIME.match(text) else None


@dataclass(frozen=True)
class _Window:
    """A run's rows in its file, ``[first, stop)``, and the times they span."""

    first: int
    stop: int
    start_s: float
    end_s: float


def _window(run: RunSpec, table: pa.Table, t_s: np.ndarray, where: str, toml_name: str) -> _Window | Failure:
    """Which rows of its file a run is: all, those in ``[start_s, end_s)``, or the one
    contiguous span where its event channel equals its value."""

    def failure(rule: str, message: str, column: str, value) -> Failure:
        return Failure(toml_name, rule, message, column, run.entry, None, value, run.run_id)

    finite = np.isfinite(t_s)
    if not finite.any():
        return _Window(0, len(t_s), np.nan, np.nan)
    first_s, last_s = float(t_s[finite][0]), float(t_s[finite][-1])
    span = f"{where} spans {first_s:g} to {last_s:g} s"
    if run.event_channel is not None:
        if run.event_channel not in table.column_names:
            return failure("required_column", f"the event channel {run.event_channel!r} is not in {where}", "event_channel", run.event_channel)
        raw = pd.to_numeric(table.column(run.event_channel).to_pandas(), errors="coerce").to_numpy(float)
        rows = np.flatnonzero(raw == run.event_value)
        if rows.size == 0:
            return failure("window_not_empty", f"{run.event_channel} never equals {run.event_value:g} in {where}", "event_value", run.event_value)
        breaks = np.flatnonzero(np.diff(rows) > 1)
        if breaks.size:
            spans = ", ".join(f"{t_s[a]:g}-{t_s[b]:g} s" for a, b in zip(rows[np.r_[0, breaks + 1]], rows[np.r_[breaks, rows.size - 1]]))
            message = f"{run.event_channel} equals {run.event_value:g} in {breaks.size + 1} separate spans of {where} ({spans}): give each its own value, or start_s/end_s"
            return failure("event_span", message, "event_value", run.event_value)
    elif run.start_s is not None or run.end_s is not None:
        start = first_s if run.start_s is None else run.start_s
        end = np.inf if run.end_s is None else run.end_s
        step = float(np.median(np.diff(t_s[finite]))) if finite.sum() > 1 else 0.0
        if start < first_s - step or start > last_s:
            return failure("window_inside_log", f"start_s = {start:g} s lies outside the log: {span}", "start_s", run.start_s)
        if run.end_s is not None and (end > last_s + step or end <= first_s):
            return failure("window_inside_log", f"end_s = {end:g} s lies outside the log: {span}", "end_s", run.end_s)
        rows = np.flatnonzero((t_s >= start) & (t_s < end))
        if rows.size == 0:
            return failure("window_not_empty", f"no sample of {where} lies in [{start:g}, {end:g}) s; {span}", "start_s", run.start_s)
    else:
        return _Window(0, len(t_s), first_s, last_s)
    return _Window(int(rows[0]), int(rows[-1]) + 1, float(t_s[rows[0]]), float(t_s[rows[-1]]))


def cut_runs(
    whole: dict[str, RawRun], runs: tuple[RunSpec, ...], time: Channel, files: dict[str, str], toml_name: str
) -> tuple[dict[str, RawRun], list[Failure]]:
    """Each run's rows of its file, with a wall-clock time column counted from the log's start.

    ``whole`` holds each run's file as read (one object for runs that share a file); ``files``
    names each run's file as the report does. Runs keep the log's own time base: a window does not
    restart t_s at 0. A window outside the log, an empty one, windows of one file that overlap,
    and time cells the run's clock cannot read are failures of the runs concerned.
    """
    failures: list[Failure] = []
    cut: dict[str, RawRun] = {}
    by_file: dict[int, list[tuple[RunSpec, _Window]]] = {}
    clocks: dict[int, tuple[pa.Table, np.ndarray, np.ndarray]] = {}
    users = Counter(id(raw) for raw in whole.values())
    for run in runs:
        raw = whole.get(run.run_id)
        if raw is None:
            continue
        if time.raw_name in raw.table.column_names and run.dialect.time == "elapsed":
            written = _first_date_time(raw.table.column(time.raw_name))
            if written is not None:
                message = 'holds date-times, not numbers of seconds: set [format] time = "iso8601"'
                failures.append(Failure(files[run.run_id], "time_readable", message, time.raw_name, None, None, written, run.run_id))
                continue
        alone = users[id(raw)] == 1 and not run.cut and run.dialect.time == "elapsed"
        if time.raw_name not in raw.table.column_names or alone:
            cut[run.run_id] = raw
            continue
        if id(raw) not in clocks:
            values, bad = clock_values(raw.table.column(time.raw_name), run.dialect.time, time.factor)
            table = raw.table
            if run.dialect.time != "elapsed":
                table = table.set_column(table.column_names.index(time.raw_name), time.raw_name, pa.array(values))
            clocks[id(raw)] = (table, values * time.factor, bad)
        table, t_s, bad = clocks[id(raw)]
        window = _window(run, raw.table, t_s, files[run.run_id], toml_name)
        if isinstance(window, Failure):
            failures.append(window)
            continue
        unreadable = bad[window.first : window.stop]
        if unreadable.any():
            written = raw.table.column(time.raw_name).slice(window.first, window.stop - window.first).to_pylist()
            rows = pd.MultiIndex.from_arrays([np.zeros(unreadable.size, int), raw.first_row + window.first + np.arange(unreadable.size)], names=["run", "row"])

            def locate(case: dict, run=run, written=written, first=raw.first_row + window.first) -> Failure:
                row = case["index"][1] if isinstance(case["index"], tuple) else None
                value = written[row - first] if row is not None else None
                return Failure(files[run.run_id], case["rule"], case["message"], time.raw_name, row, None, jsonable(value), run.run_id)

            failures += validate(clock_schema(run.dialect.time), pd.DataFrame({"present": ~unreadable}, index=rows), locate)
            continue
        by_file.setdefault(id(raw), []).append((run, window))
        cut[run.run_id] = RawRun(table.slice(window.first, window.stop - window.first), raw.missing, raw.units, raw.first_row + window.first)
    for windows in by_file.values():
        windows.sort(key=lambda w: w[1].first)
        for k, (run, window) in enumerate(windows):
            for other, theirs in windows[:k] + windows[k + 1 :]:
                if window.first < theirs.stop and theirs.first < window.stop:
                    message = (
                        f"its window of {files[run.run_id]} ({window.start_s:g}-{window.end_s:g} s) overlaps that of run "
                        f"{other.run_id} (entry {other.entry}, {theirs.start_s:g}-{theirs.end_s:g} s)"
                    )
                    key = "event_value" if run.event_channel is not None else "start_s"
                    failures.append(Failure(toml_name, "windows_disjoint", message, key, run.entry, None, getattr(run, key), run.run_id))
                    cut.pop(run.run_id, None)
                    break
    return cut, failures


def _nan_gaps(frame: pd.DataFrame, nominal: np.ndarray, absent: dict[str, set[int]]) -> list[dict]:
    """Runs of missing values per (run, column): where they start and how long they last."""
    runs = frame.index.get_level_values("run").to_numpy()
    rows = frame.index.get_level_values("row").to_numpy()
    t = frame["t_s"].to_numpy()
    gaps = []
    for column in frame.columns.drop("t_s"):
        missing = frame[column].isna().to_numpy() & ~np.isin(runs, list(absent.get(column, ())))
        where = np.flatnonzero(missing)
        if where.size == 0:
            continue
        breaks = np.flatnonzero((np.diff(where) != 1) | (runs[where[1:]] != runs[where[:-1]])) + 1
        starts = where[np.r_[0, breaks]]
        lengths = np.diff(np.r_[0, breaks, where.size])
        gaps += [
            {"run": runs[i], "column": column, "row": rows[i], "time_s": t[i], "missing_s": n * nominal[i]}
            for i, n in zip(starts, lengths)
        ]
    return gaps


def _time_gaps(frame: pd.DataFrame, nominal: np.ndarray, rules: RunLogRules) -> list[dict]:
    """Intervals long enough to have lost samples: the row after the gap and the time lost."""
    dt = intervals(frame["t_s"]).to_numpy()
    runs = frame.index.get_level_values("run").to_numpy()
    rows = frame.index.get_level_values("row").to_numpy()
    t = frame["t_s"].to_numpy()
    return [
        {"run": runs[i], "column": "t_s", "row": rows[i], "time_s": t[i], "missing_s": dt[i] - nominal[i]}
        for i in np.flatnonzero(dt > (1.0 + rules.max_jitter) * nominal)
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


def _column(table: pa.Table, name: str, numeric: bool) -> np.ndarray:
    if name not in table.column_names:
        return np.full(table.num_rows, np.nan if numeric else None, dtype=float if numeric else object)
    column = table.column(name)
    return column.to_numpy().astype(float) if numeric else np.asarray(column.to_pylist(), dtype=object)


def _stack(tables: list[pa.Table], names: list[str], first_rows: list[int]) -> pd.DataFrame:
    """One frame of every run's raw channels, indexed by (run number, row of the file, counted from 1).

    A channel a run lacks is missing (NaN) there; a channel that is text in any file stays text
    (object) so that its bad cells can be reported as written.
    """
    lengths = [t.num_rows for t in tables]
    index = pd.MultiIndex.from_arrays(
        [np.repeat(np.arange(len(tables)), lengths), np.concatenate([np.arange(first, first + n) for first, n in zip(first_rows, lengths)])],
        names=["run", "row"],
    )
    columns = {}
    for name in names:
        types = [t.schema.field(name).type for t in tables if name in t.column_names]
        if types:
            numeric = all(pa.types.is_integer(t) or pa.types.is_floating(t) or pa.types.is_null(t) for t in types)
            columns[name] = np.concatenate([_column(t, name, numeric) for t in tables])
    # object, not pandas' inferred string dtype: a text cell is reported as written, numbers beside it
    return pd.DataFrame({name: pd.Series(values, index=index, dtype=values.dtype) for name, values in columns.items()}, index=index)


def canonical_runs(
    raw_runs: dict[str, RawRun], files: dict[str, str], channels: tuple[Channel, ...], rules: RunLogRules
) -> CanonicalRuns:
    """Map, convert and validate every run of a session; fill the short gaps of the valid ones.

    ``files`` gives each run's file as the report names it.
    """
    failures: list[Failure] = []
    run_ids = list(raw_runs)
    if not run_ids:
        return CanonicalRuns(pd.DataFrame(), pd.DataFrame(), failures, set())
    bad: set[int] = set()
    by_canonical = {c.canonical: c for c in channels}
    required_raw = [c.raw_name for c in channels if SIGNALS[c.canonical].required]

    def place(case: dict, column: str | None = None, value=None, value_si=None, time_s=None) -> Failure:
        run, row = case["index"] if isinstance(case["index"], tuple) else (case["index"], None)
        bad.add(run)
        value = case["value"] if value is None else value
        return Failure(files[run_ids[run]], case["rule"], case["message"], column or case["column"], row, time_s, value, run_ids[run], value_si)

    header = pd.DataFrame(
        {"present": [name not in raw.missing for raw in raw_runs.values() for name in required_raw]},
        index=pd.MultiIndex.from_product([range(len(run_ids)), required_raw], names=["run", "column"]),
    )
    failures += validate(
        raw_header_schema(), header, lambda case: place({**case, "index": (case["index"][0], None), "value": None}, column=case["index"][1])
    )
    stated = [(k, c.raw_name, raw.units[c.raw_name], c.unit) for k, raw in enumerate(raw_runs.values()) for c in channels if c.raw_name in raw.units]
    if stated:
        units = pd.DataFrame(
            {"declared": [d for *_, d in stated]},
            index=pd.MultiIndex.from_tuples([s[:3] for s in stated], names=["run", "column", "logged"]),
        )
        failures += validate(
            file_units_schema(),
            units,
            lambda case: place({**case, "index": (case["index"][0], None), "value": case["index"][2]}, column=case["index"][1]),
        )
    if len(bad) == len(run_ids):
        return _result(pd.DataFrame(), pd.DataFrame(), failures, run_ids, bad)

    raw = _stack([r.table for r in raw_runs.values()], [c.raw_name for c in channels], [r.first_row for r in raw_runs.values()])
    raw = raw[~raw.index.get_level_values("run").isin(list(bad))]
    absent = {
        c.canonical: {k for k, r in enumerate(raw_runs.values()) if c.raw_name in r.missing} for c in channels
    }
    text = [n for n in raw.columns if raw[n].dtype == object]
    if text:
        failures += validate(raw_channels_schema(text), raw[text], place)
    frame = pd.DataFrame(
        {
            c.canonical: (pd.to_numeric(raw[c.raw_name], errors="coerce") if c.raw_name in text else raw[c.raw_name]).to_numpy(float) * c.factor
            for c in sorted(channels, key=lambda c: list(SIGNALS).index(c.canonical))
            if c.raw_name in raw.columns
        },
        index=raw.index,
    )

    def place_sample(case: dict) -> Failure:
        channel = by_canonical[case["column"]]
        index = case["index"]
        if not isinstance(index, tuple) or index[1] is None:
            return place(case, column=channel.raw_name)
        written = jsonable(raw[channel.raw_name].loc[index])
        return place(
            case,
            column=channel.raw_name,
            value=written,
            value_si=case["value"] if case["value"] != written else None,
            time_s=jsonable(float(frame["t_s"].loc[index])),
        )

    failures += validate(run_log_schema(rules), frame, place_sample)

    nominal = nominal_interval(frame["t_s"])
    timing = pd.DataFrame({"sample_rate_hz": 1.0 / nominal.groupby(level="run", sort=True).first()})
    time_channel = by_canonical["t_s"].raw_name
    failures += validate(timing_schema(rules), timing, lambda case: place({**case, "index": (case["index"], None)}, column=time_channel))

    gaps = (
        pd.DataFrame(
            _nan_gaps(frame, nominal.to_numpy(), absent) + _time_gaps(frame, nominal.to_numpy(), rules),
            columns=["run", "column", "row", "time_s", "missing_s"],
        )
        .astype({"time_s": float, "missing_s": float})
        .set_index(["run", "column", "row"])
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

    run_of_sample = frame.index.get_level_values("run")
    valid = [k for k in range(len(run_ids)) if k not in bad]
    to_fill = sorted(set(gaps.index.get_level_values("run")) & set(valid))
    whole = frame[run_of_sample.isin([k for k in valid if k not in to_fill])]
    pieces = [whole.reset_index("row", drop=True).reset_index().assign(interpolated=False)]
    for k in to_fill:
        absent_here = {c for c, runs in absent.items() if k in runs}
        pieces.append(_fill(frame.xs(k, level="run"), float(nominal.xs(k, level="run").iloc[0]), rules, absent_here).assign(run=k))
    samples = pd.concat(pieces, ignore_index=True)
    if to_fill:
        samples = samples.sort_values(["run", "t_s"], ignore_index=True)
    grouped = samples.groupby("run", sort=True)
    stats = pd.DataFrame(
        {
            "n_samples": grouped.size(),
            "duration_s": grouped["t_s"].max() - grouped["t_s"].min(),
            "sample_rate_hz": timing["sample_rate_hz"],
            "interpolated_samples": grouped["interpolated"].sum(),
        }
    ).loc[valid]
    samples.insert(0, "run_id", pd.Categorical.from_codes(samples.pop("run").to_numpy(), categories=run_ids))
    return _result(samples[[c for c in samples.columns if c != "interpolated"] + ["interpolated"]], stats, failures, run_ids, bad)


def _result(samples: pd.DataFrame, stats: pd.DataFrame, failures: list[Failure], run_ids: list[str], bad: set[int]) -> CanonicalRuns:
    if len(stats):
        stats.index = [run_ids[k] for k in stats.index]
    return CanonicalRuns(samples, stats, failures, {run_ids[k] for k in bad})
