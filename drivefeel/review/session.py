"""A session in Rerun: each run's signals and indices over time, its path, answers, score and label.

Read from the processed store (``drivefeel ingest``): ``sessions.parquet`` for the metadata,
``runs.parquet`` for the answers, AHP score, label and run-level indices, and
``samples/<session_id>.parquet`` for the signals. The entity layout is :mod:`review`'s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from drivefeel.review.recording import (
    LABEL_RGB,
    TIMELINE,
    ReviewError,
    send_series,
    series_style,
    top_down,
    write_recording,
)
from foundation.catalog import Store
from schemas.questionnaire import ITEMS
from schemas.session import GEOMETRY_KEYS
from schemas.signals import INDEX_COLUMNS

#: Sample columns that index the rows rather than measure the car.
KEY_COLUMNS = ("session_id", "run_id", "t_s")
#: What a path is drawn in when the run has no label.
UNLABELLED_RGB = (128, 128, 128)


@dataclass(frozen=True)
class SessionData:
    """What a session recording shows, read and checked: one row per run in ``meta`` and ``runs``."""

    session_id: str
    meta: pd.DataFrame  # sessions.parquet rows, in run order
    runs: pd.DataFrame  # runs.parquet rows, same order
    samples: dict[str, pd.DataFrame]  # run_id -> its samples, in time order
    n_session_runs: int  # runs of the session in the store (more than ``meta`` when one is chosen)


def _read_table(path: Path, columns: tuple[str, ...]) -> pd.DataFrame:
    """A store table, or a ReviewError naming the file and what is wrong with it."""
    if not path.is_file():
        raise ReviewError(f"{path}: not found (rule: store_file); run `drivefeel ingest` first")
    try:
        table = pd.read_parquet(path)
    except (OSError, ValueError) as error:
        raise ReviewError(f"{path}: cannot be read: {error} (rule: readable)") from None
    missing = [c for c in columns if c not in table]
    if missing:
        raise ReviewError(f"{path}: column(s) {', '.join(missing)} missing (rule: store_columns); not a drivefeel store file")
    return table


def read_session(store: Path, session_id: str, run_id: str | None = None) -> SessionData:
    """The session's (or one run's) metadata, run rows and samples from the store, checked."""
    store = Store(store)
    sessions_file = store.sessions
    sessions = _read_table(sessions_file, ("session_id", "run_id", "simulated"))
    meta = sessions[sessions["session_id"].astype(str) == session_id]
    if not len(meta):
        known = ", ".join(sorted(sessions["session_id"].astype(str).unique())) or "none"
        raise ReviewError(f"{sessions_file}: session_id {session_id!r} not found (rule: known_session); sessions: {known}")
    n_session_runs = len(meta)
    if run_id is not None:
        if run_id not in set(meta["run_id"].astype(str)):
            raise ReviewError(f"{sessions_file}: run_id {run_id!r} not found in session {session_id!r} (rule: known_run); runs: {', '.join(meta['run_id'].astype(str))}")
        meta = meta[meta["run_id"].astype(str) == run_id]
    run_ids = list(meta["run_id"].astype(str))

    runs_file = store.runs
    runs = _read_table(runs_file, ("session_id", "run_id", "score", "label", *INDEX_COLUMNS))
    runs = runs[runs["session_id"].astype(str) == session_id].assign(run_id=lambda t: t["run_id"].astype(str)).set_index("run_id")
    absent = [r for r in run_ids if r not in runs.index]
    if absent:
        raise ReviewError(f"{runs_file}: run_id(s) {', '.join(absent)} of session {session_id!r} not found (rule: run_in_dataset); run `drivefeel ingest` again")

    sample_file = store.samples(session_id)
    samples = _read_table(sample_file, KEY_COLUMNS)
    by_run = {str(r): frame for r, frame in samples.groupby(samples["run_id"].astype(str), sort=False) if str(r) in run_ids}
    absent = [r for r in run_ids if r not in by_run]
    if absent:
        raise ReviewError(f"{sample_file}: run_id(s) {', '.join(absent)} have no samples (rule: run_samples); run `drivefeel ingest` again")
    return SessionData(
        session_id,
        meta.reset_index(drop=True),
        runs.loc[run_ids].reset_index(),
        {r: by_run[r].sort_values("t_s", kind="stable").reset_index(drop=True) for r in run_ids},
        n_session_runs,
    )


def signal_columns(samples: pd.DataFrame) -> list[str]:
    """The run's numeric per-sample signals and indices, in store order; a channel the run lacks (all NaN) is left out."""
    return [
        c
        for c in samples.columns
        if c not in KEY_COLUMNS and pd.api.types.is_numeric_dtype(samples[c]) and not pd.api.types.is_bool_dtype(samples[c]) and samples[c].notna().any()
    ]


def positions_m(samples: pd.DataFrame) -> tuple[np.ndarray, np.ndarray] | None:
    """The times (s) and (x, y, 0) positions where both coordinates are known, or None when the run
    has none: then it has no path or position entity."""
    if "x_m" not in samples or "y_m" not in samples:
        return None
    xy = samples[["x_m", "y_m"]].to_numpy(dtype=float)
    known = np.isfinite(xy).all(axis=1)
    if not known.any():
        return None
    return samples["t_s"].to_numpy(dtype=float)[known], np.column_stack([xy[known], np.zeros(known.sum())])


def _text(value) -> str:
    """A table cell: numbers to four significant digits, missing values as a dash."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "–"
    if isinstance(value, (float, np.floating)):
        return f"{value:.4g}"
    return str(value)


def _table(rows: list[tuple[str, object]]) -> str:
    return "\n".join(["| | |", "| --- | --- |", *(f"| {key} | {_text(value)} |" for key, value in rows)])


def session_markdown(data: SessionData) -> str:
    """The ``/session`` document: what, where and when, with SIMULATED at the top when it was simulated."""
    first = data.meta.iloc[0]
    simulated = bool(first["simulated"])
    lines = [f"# {'SIMULATED session' if simulated else 'Session'} {data.session_id}", ""]
    if simulated:
        lines += ["> **SIMULATED**: these runs were generated by a simulation, not measured on a track.", ""]
    lines.append(_table([(key, first.get(key)) for key in ("date", "track", "vehicle", "simulated", "description")]))
    shown = f"{len(data.meta)} of {data.n_session_runs}" if len(data.meta) < data.n_session_runs else f"{len(data.meta)}"
    lines += ["", f"## Runs ({shown})", "", "| run | driver | test | label | AHP score | samples |", "| --- | --- | --- | --- | --- | --- |"]
    for meta, run in zip(data.meta.itertuples(index=False), data.runs.itertuples(index=False)):
        lines.append(f"| {meta.run_id} | {meta.driver_id} | {meta.test} | {_text(run.label)} | {_text(run.score)} | {len(data.samples[str(meta.run_id)])} |")
    return "\n".join(lines) + "\n"


def run_markdown(meta: pd.Series, run: pd.Series) -> str:
    """A run's ``info`` document: its metadata, the five answers, the AHP score and label, the run-level indices."""

    scale = f" (answers on {_text(meta.get('scale_min'))}–{_text(meta.get('scale_max'))})"
    geometry = [(key, meta[key]) for key in GEOMETRY_KEYS if key in meta and pd.notna(meta[key])]
    about = [
        ("driver", meta.get("driver_id")),
        ("test", meta.get("test")),
        ("target_speed_mps", meta.get("target_speed_mps")),
        *geometry,
        ("samples", meta.get("n_samples")),
        ("duration_s", meta.get("duration_s")),
        ("sample_rate_hz", meta.get("sample_rate_hz")),
        ("interpolated samples", meta.get("interpolated_samples")),
        ("source file", meta.get("source_file")),
        ("source sha256", meta.get("source_sha256")),
    ]
    return "\n".join(
        [
            f"# Run {meta['run_id']} of {meta['session_id']}",
            "",
            f"**Label: {_text(run['label'])}** · AHP score {_text(run['score'])}{scale}",
            "",
            _table(about),
            "",
            "## Answers",
            "",
            "| " + " | ".join(ITEMS) + " |",
            "| " + " | ".join("---" for _ in ITEMS) + " |",
            "| " + " | ".join(_text(run[q]) for q in ITEMS) + " |",
            "",
            "## Run-level indices",
            "",
            _table([(c, run[c]) for c in INDEX_COLUMNS]),
        ]
    ) + "\n"


def path_rgb(label) -> tuple[int, int, int]:
    """A run's path and position are drawn in its label's colour, so the plan view shows who felt what."""
    return LABEL_RGB.get(str(label), UNLABELLED_RGB) if pd.notna(label) else UNLABELLED_RGB


def session_blueprint(signals: dict[str, list[str]], paths_xy: list[np.ndarray]):
    """The layout: the paths from above and the session document on the left; on the right a tab of
    the five indices with every run overlaid, then one tab per run (info, answers, a plot per signal).

    ``signals`` maps each run to its signal columns; ``paths_xy`` holds the runs' positions (the
    3D view is left out when there are none).
    """
    import rerun.blueprint as rrb

    runs = list(signals)
    left = []
    if paths_xy:
        xy = np.vstack([p[:, :2] for p in paths_xy])
        low, high = xy.min(axis=0), xy.max(axis=0)
        centre = tuple(float(v) for v in (low + high) / 2)
        height_m = 1.2 * max(float((high - low).max()), 10.0)
        contents = [f"/runs/{r}/{part}" for r in runs for part in ("path", "position")]
        left.append(rrb.Spatial3DView(origin="/runs", contents=contents, name="paths (from above)", eye_controls=top_down(centre, height_m)))
    left.append(rrb.TextDocumentView(origin="/session", name="session"))
    indices = rrb.Grid(
        *[rrb.TimeSeriesView(origin="/runs", contents=[f"/runs/{r}/signals/{index}" for r in runs if index in signals[r]], name=index) for index in INDEX_COLUMNS],
        name="indices, all runs",
    )
    per_run = [
        rrb.Horizontal(
            rrb.Vertical(rrb.TextDocumentView(origin=f"/runs/{r}/info", name="info"), rrb.BarChartView(origin=f"/runs/{r}/questionnaire", name="answers q1..q5")),
            rrb.Grid(*[rrb.TimeSeriesView(origin=f"/runs/{r}/signals/{c}", name=c) for c in signals[r]]),
            column_shares=[1, 2],
            name=r,
        )
        for r in runs
    ]
    return rrb.Blueprint(rrb.Horizontal(rrb.Vertical(*left, row_shares=[2, 1][: len(left)]), rrb.Tabs(indices, *per_run), column_shares=[1, 2]))


def log_session(stream, data: SessionData) -> None:
    """Log everything :mod:`review`'s session layout holds; series and positions in bulk, one column each."""
    import rerun as rr


    stream.log("/session", rr.TextDocument(session_markdown(data), media_type=rr.MediaType.MARKDOWN), static=True)
    stream.log("/runs", rr.ViewCoordinates.FLU, static=True)
    for (_, meta), (_, run) in zip(data.meta.iterrows(), data.runs.iterrows()):
        run_id = str(meta["run_id"])
        root = f"/runs/{run_id}"
        samples = data.samples[run_id]
        stream.log(f"{root}/info", rr.TextDocument(run_markdown(meta, run), media_type=rr.MediaType.MARKDOWN), static=True)
        stream.log(f"{root}/questionnaire", rr.BarChart(run[list(ITEMS)].to_numpy(dtype=float), abscissa=np.arange(1, len(ITEMS) + 1)), static=True)
        t_s = samples["t_s"].to_numpy(dtype=float)
        for column in signal_columns(samples):
            entity = f"{root}/signals/{column}"
            series_style(stream, entity, f"{run_id} {column}")
            send_series(stream, entity, t_s, samples[column].to_numpy(dtype=float))
        located = positions_m(samples)
        if located is not None:
            at_s, positions = located
            rgb = path_rgb(run["label"])
            stream.log(f"{root}/path", rr.LineStrips3D([positions], colors=[rgb]), static=True)
            stream.log(f"{root}/position", rr.Points3D.from_fields(colors=[rgb], radii=rr.components.Radius.ui_points(6.0)), static=True)
            stream.send_columns(f"{root}/position", indexes=[rr.TimeColumn(TIMELINE, duration=at_s)], columns=rr.Points3D.columns(positions=positions))


def record_session(store: Path, session_id: str, out: Path, run_id: str | None = None) -> Path:
    """Write the session's recording (only ``run_id`` when given) to ``out``; the store is only read.

    Raises
    ------
    ReviewError
        When the store lacks the session, the run or a file, naming which.
    """
    data = read_session(store, session_id, run_id)
    located = [found[1] for found in map(positions_m, data.samples.values()) if found is not None]
    blueprint = session_blueprint({r: signal_columns(s) for r, s in data.samples.items()}, located)
    name = f"session {session_id}" + (f" run {run_id}" if run_id else "")
    return write_recording(out, f"session:{session_id}", name, blueprint, lambda stream: log_session(stream, data))
