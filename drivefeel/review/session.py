"""A session in Rerun: each run's signals and indices over time, its path, answers, score and label.

Read from the processed store (``drivefeel ingest``): ``sessions.parquet`` for the metadata,
``runs.parquet`` for the answers, AHP score, label and run-level indices, and
``samples/<session_id>.parquet`` for the signals. The entity layout is :mod:`review`'s.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from drivefeel.review.recording import (
    DISTANCE_TIMELINE,
    FRAMED_OFFSET_M,
    LABEL_RGB,
    LATERAL_ROOT,
    LATERAL_SCALE,
    TIMELINE,
    ReviewError,
    framed_eye,
    index_columns,
    log_lateral_root,
    manoeuvre_bounds,
    marker_style,
    past_obstacle_cm,
    send_series,
    series_style,
    series_view,
    write_recording,
)
from foundation.catalog import Store
from schemas.questionnaire import ITEMS
from schemas.session import GEOMETRY_KEYS
from schemas.signals import INDEX_COLUMNS
from vehicle.params import vehicle
from vehicle.steering_point import (
    PhysicalLimits,
    lateral_offset_needed_m,
    physical_last_point_to_steer_m,
    psychological_last_point_to_steer_m,
)

#: Sample columns that index the rows rather than measure the car.
KEY_COLUMNS = ("session_id", "run_id", "t_s")
#: What a path is drawn in when the run has no label.
UNLABELLED_RGB = (128, 128, 128)
#: The obstacle's near face, and the two last points to steer (scene and plot markers).
OBSTACLE_RGB = (90, 90, 90)
LAST_POINT_RGB = {"psychological": (148, 103, 189), "physical": (23, 190, 207)}
#: Signals whose plots carry no last-point markers: the markers sit at 0, and the speed lies far
#: from it (a 10 km/h tab's vx plot was squashed into a line along its top).
UNMARKED = frozenset({"vx_mps"})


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
    lines += [
        "",
        "## Reading the views",
        "",
        "A tab per test and target speed overlays its runs, coloured by label (green good, amber normal, red poor). "
        f"The plots follow the time panel's timeline: `{DISTANCE_TIMELINE}` lines obstacle runs up on the obstacle "
        "(cm past its near face, negative before it; the diamonds mark the last points to steer), `time` is seconds from each log's start. "
        f"The scenes' \"lateral ×{LATERAL_SCALE:g}\" view stretches y, across the track, {LATERAL_SCALE:g} times.",
    ]
    header = ["run", "driver", "test", "target km/h", "label", "AHP score", *ITEMS, "samples"]
    lines += ["", f"## Runs ({shown})", "", "| " + " | ".join(header) + " |", "| " + " | ".join("---" for _ in header) + " |"]
    for (_, meta), (_, run) in zip(data.meta.iterrows(), data.runs.iterrows()):
        speed = meta.get("target_speed_mps")
        cells = [meta["run_id"], meta["driver_id"], meta["test"], None if speed is None or pd.isna(speed) else float(speed) * 3.6, run["label"], run["score"], *(run[q] for q in ITEMS), len(data.samples[str(meta["run_id"])])]
        lines.append("| " + " | ".join(_text(c) for c in cells) + " |")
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
    """A run's path, position and series are drawn in its label's colour, so every view shows who felt what."""
    return LABEL_RGB.get(str(label), UNLABELLED_RGB) if pd.notna(label) else UNLABELLED_RGB


@dataclass(frozen=True)
class Group:
    """Runs of one test at one target speed: one tab, its runs overlaid, coloured by label.

    ``low``/``high`` frame its manoeuvre from above (None without positions); ``last_points_m``
    maps each last point to steer to its distance before the obstacle (obstacle tests only).
    """

    name: str
    key: str  # the name as an entity path part
    runs: tuple[str, ...]
    columns: tuple[str, ...]
    low: tuple[float, float] | None
    high: tuple[float, float] | None
    last_points_m: dict[str, float]
    aligned: bool  # its runs are on DISTANCE_TIMELINE too


def _obstacle_x_m(meta: pd.Series) -> float | None:
    """The obstacle's near face (x, track frame) of an obstacle-avoidance run, or None."""
    value = meta.get("obstacle_x_m")
    return float(value) if meta.get("test") == "obstacle_avoidance" and value is not None and pd.notna(value) else None


def past_obstacle_m(samples: pd.DataFrame, obstacle_x_m: float | None) -> np.ndarray | None:
    """How far the logged position is past the obstacle's near face along the track's x, at every
    sample (positions interpolated over time where a sample has none), or None without an obstacle
    or positions. The session does not say where on the car its position is logged, so this is
    the logged point's distance, not the front's."""
    located = positions_m(samples)
    if obstacle_x_m is None or located is None:
        return None
    at_s, positions = located
    return np.interp(samples["t_s"].to_numpy(dtype=float), at_s, positions[:, 0]) - obstacle_x_m


def last_points_to_steer_m(speed_mps: float, obstacle_width_m: float) -> dict[str, float]:
    """The two last points to steer at the test's speed (:mod:`vehicle.steering_point`) for an
    obstacle in the car's lane, with the default vehicle's width and :class:`PhysicalLimits`'
    clearance (the session does not say more); the psychological one only within 10-80 km/h."""
    limits = PhysicalLimits()
    points = {}
    try:
        points["psychological"] = psychological_last_point_to_steer_m(speed_mps)
    except ValueError:
        pass
    offset = lateral_offset_needed_m(0.0, obstacle_width_m, 0.0, vehicle().width_m, limits.clearance_m)
    points["physical"] = physical_last_point_to_steer_m(speed_mps, offset, limits)
    return points


def series_columns(samples: pd.DataFrame) -> list[str]:
    """The signals logged as series: :func:`signal_columns` but the positions where the run has
    them, which its path and position entities hold."""
    columns = signal_columns(samples)
    return [c for c in columns if c not in ("x_m", "y_m")] if positions_m(samples) is not None else columns


def session_groups(data: SessionData) -> list[Group]:
    """The session's runs grouped by test and target speed, in the order they first come."""
    keys: dict[tuple, list[int]] = {}
    for i, meta in data.meta.iterrows():
        speed = meta.get("target_speed_mps")
        keys.setdefault((str(meta.get("test")), None if speed is None or pd.isna(speed) else round(float(speed) * 3.6, 1)), []).append(i)
    groups = []
    for (test, speed_kmh), rows in keys.items():
        name = test if speed_kmh is None else f"{test} {speed_kmh:g} km/h"
        runs = tuple(str(data.meta.at[i, "run_id"]) for i in rows)
        columns = tuple(dict.fromkeys(c for r in runs for c in series_columns(data.samples[r])))
        interesting, everything, aligned = [], [], True
        last_points: dict[str, float] = {}
        for i in rows:
            meta, samples = data.meta.loc[i], data.samples[str(data.meta.at[i, "run_id"])]
            located, obstacle_x = positions_m(samples), _obstacle_x_m(meta)
            aligned &= past_obstacle_m(samples, obstacle_x) is not None
            if located is None:
                continue
            xy = located[1][:, :2]
            everything.append(xy)
            interesting.append(xy[np.abs(xy[:, 1] - xy[0, 1]) > FRAMED_OFFSET_M])
            if obstacle_x is not None:
                width = float(meta.get("obstacle_width_m"))
                if speed_kmh is not None and not last_points:
                    last_points = last_points_to_steer_m(speed_kmh / 3.6, width)
                interesting.append(np.array([[obstacle_x, -width / 2], [obstacle_x, width / 2], *[[obstacle_x - d, 0.0] for d in last_points.values()]]))
        low = high = None
        if everything:
            low, high = (tuple(float(v) for v in b) for b in manoeuvre_bounds(np.vstack(interesting), np.vstack(everything)))
        groups.append(Group(name, re.sub(r"[^A-Za-z0-9]+", "_", name).strip("_"), runs, columns, low, high, last_points if aligned else {}, aligned and bool(rows)))
    return groups


def session_blueprint(groups: list[Group]):
    """The layout: a tab per group (test and speed), its paths from above (lateral ×5 and true
    scale side by side, framed on the manoeuvre) over one plot per signal with every run of the group
    overlaid, coloured by label; then the session document with every run's answers and label.

    The plots follow the time panel's timeline, :data:`DISTANCE_TIMELINE` (runs aligned on the
    obstacle) where every group has it, else ``time``.
    """
    import rerun.blueprint as rrb

    key = "colour = label: green good, amber normal, red poor"
    tabs = []
    for group in groups:
        scenes = []
        if group.low is not None:
            for root, scale, title in ((LATERAL_ROOT, LATERAL_SCALE, f"{group.name}: paths from above, lateral ×{LATERAL_SCALE:g}"), ("", 1.0, f"{group.name}: paths from above, true scale")):
                contents = [f"{root}/runs/{r}/{part}" for r in group.runs for part in ("path", "obstacle", *(("position",) if not root else ()))] + ([f"{root}/groups/{group.key}/last_points"] if group.last_points_m else [])
                scenes.append(rrb.Spatial3DView(origin="/", contents=contents, name=title, eye_controls=framed_eye(group.low, group.high, scale), line_grid=False))
        markers = [f"/groups/{group.key}/markers/{point}" for point in group.last_points_m]
        plots = rrb.Grid(*[series_view(f"{column}, {group.name}, {key}", [f"/runs/{r}/signals/{column}" for r in group.runs] + ([] if column in UNMARKED else markers)) for column in group.columns], grid_columns=3)
        body = [rrb.Horizontal(*scenes), plots] if scenes else [plots]
        tabs.append(rrb.Vertical(*body, row_shares=[2, 3][: len(body)], name=f"{group.name} ({len(group.runs)} runs)"))
    tabs.append(rrb.TextDocumentView(origin="/session", name="session and runs"))
    timeline = DISTANCE_TIMELINE if groups and all(g.aligned for g in groups) else TIMELINE
    return rrb.Blueprint(rrb.Tabs(*tabs, active_tab=0), rrb.BlueprintPanel(state="collapsed"), rrb.SelectionPanel(state="collapsed"), rrb.TimePanel(state="expanded", timeline=timeline))


def log_session(stream, data: SessionData, groups: list[Group]) -> None:
    """Log everything :mod:`review`'s session layout holds; series and positions in bulk, one column each."""
    import rerun as rr

    stream.log("/session", rr.TextDocument(session_markdown(data), media_type=rr.MediaType.MARKDOWN), static=True)
    stream.log("/", rr.ViewCoordinates.FLU, static=True)
    stream.log("/runs", rr.ViewCoordinates.FLU, static=True)
    log_lateral_root(stream)
    for (_, meta), (_, run) in zip(data.meta.iterrows(), data.runs.iterrows()):
        run_id = str(meta["run_id"])
        root = f"/runs/{run_id}"
        samples = data.samples[run_id]
        rgb = path_rgb(run["label"])
        stream.log(f"{root}/info", rr.TextDocument(run_markdown(meta, run), media_type=rr.MediaType.MARKDOWN), static=True)
        stream.log(f"{root}/questionnaire", rr.BarChart(run[list(ITEMS)].to_numpy(dtype=float), abscissa=np.arange(1, len(ITEMS) + 1)), static=True)
        t_s = samples["t_s"].to_numpy(dtype=float)
        obstacle_x = _obstacle_x_m(meta)
        past = past_obstacle_m(samples, obstacle_x)
        past_cm = None if past is None else past_obstacle_cm(past)
        for column in series_columns(samples):
            entity = f"{root}/signals/{column}"
            series_style(stream, entity, f"{run_id} {column}", rgb)
            send_series(stream, entity, t_s, samples[column].to_numpy(dtype=float), past_cm)
        located = positions_m(samples)
        if located is None:
            continue
        at_s, positions = located
        known = np.isfinite(samples[["x_m", "y_m"]].to_numpy(dtype=float)).all(axis=1)
        stream.log(f"{root}/position", rr.Points3D.from_fields(colors=[rgb], radii=rr.components.Radius.ui_points(6.0)), static=True)
        stream.send_columns(f"{root}/position", indexes=index_columns(at_s, None if past_cm is None else past_cm[known]), columns=rr.Points3D.columns(positions=positions))
        for scene in ("", LATERAL_ROOT):
            stream.log(f"{scene}{root}/path", rr.LineStrips3D([positions], colors=[rgb]), static=True)
            if obstacle_x is not None:
                half = float(meta.get("obstacle_width_m")) / 2
                stream.log(f"{scene}{root}/obstacle", rr.LineStrips3D([[[obstacle_x, -half, 0.0], [obstacle_x, half, 0.0]]], colors=[OBSTACLE_RGB], radii=rr.components.Radius.ui_points(3.0)), static=True)
    for group in groups:
        if not group.last_points_m:
            continue
        obstacle_x = _obstacle_x_m(data.meta.set_index(data.meta["run_id"].astype(str)).loc[group.runs[0]])
        names = [f"{point} last point to steer, {metres:.2f} m before the obstacle" for point, metres in group.last_points_m.items()]
        for scene in ("", LATERAL_ROOT):
            stream.log(f"{scene}/groups/{group.key}/last_points", rr.Points3D([[obstacle_x - d, 0.0, 0.0] for d in group.last_points_m.values()], colors=[LAST_POINT_RGB[p] for p in group.last_points_m], labels=names, show_labels=False, radii=rr.components.Radius.ui_points(8.0)), static=True)
        for (point, metres), name in zip(group.last_points_m.items(), names):
            entity = f"/groups/{group.key}/markers/{point}"
            marker_style(stream, entity, name, LAST_POINT_RGB[point])
            stream.send_columns(entity, indexes=[rr.TimeColumn(DISTANCE_TIMELINE, sequence=past_obstacle_cm([-metres]))], columns=rr.Scalars.columns(scalars=[0.0]))


def record_session(store: Path, session_id: str, out: Path, run_id: str | None = None) -> Path:
    """Write the session's recording (only ``run_id`` when given) to ``out``; the store is only read.

    Raises
    ------
    ReviewError
        When the store lacks the session, the run or a file, naming which.
    """
    data = read_session(store, session_id, run_id)
    groups = session_groups(data)
    name = f"session {session_id}" + (f" run {run_id}" if run_id else "")
    return write_recording(out, f"session:{session_id}", name, session_blueprint(groups), lambda stream: log_session(stream, data, groups))
