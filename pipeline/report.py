"""Every ingest's readable report: ``reports/<session>/report.md`` and its figures, per session.

``report.json`` is for programs; this is for the test engineer who brought the session back. It
says what became of the session and of each run, lists every failure (and every warning, where
the report holds them) with file, column, row and rule, the runs and questionnaire rows kept out,
and shows each ingested run in two figures: its canonical signals over time, and the measured
lateral acceleration a_y against v_x·r (what a_y is in steady cornering without slip: a channel
mapped with the wrong sign or scale shows as points off the diagonal). A session quarantined as a
whole has no samples: its report is the list of failures.

:func:`render` is pure (markdown text and PNG bytes); :func:`write` writes them, each file
atomically, figures first, and removes the figures of runs no longer there. matplotlib (Agg, no
pyplot state, so the ingest's writer thread may draw) is imported inside the functions.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pandas as pd

from foundation.files import atomic_write
from schemas.signals import SIGNALS
from schemas.units import KMH
from vehicle.indices import kinematic_lateral_acceleration

FIGURES = "figures"
#: Resolution of the figures: legible on a screen, about 40 kB a figure.
DPI = 80
FAILURE_FIELDS = ("file", "column", "row", "time_s", "rule", "message", "value", "value_si")
STATUS_SAID = {
    "ingested": "ingested: every run is in the store",
    "partial": "partly ingested: some runs are quarantined",
    "quarantined": "quarantined",
}


def _cell(value) -> str:
    if value is None or (isinstance(value, float) and np.isnan(value)):
        return ""
    text = f"{value:g}" if isinstance(value, float) else str(value)
    return text.replace("|", "\\|").replace("\n", " ")


def _table(rows: list[dict], columns: tuple[str, ...]) -> list[str]:
    shown = [c for c in columns if any(r.get(c) is not None for r in rows)]
    return [
        "| " + " | ".join(shown) + " |",
        "|" + "---|" * len(shown),
        *("| " + " | ".join(_cell(r.get(c)) for c in shown) + " |" for r in rows),
        "",
    ]


def _signals(samples: pd.DataFrame) -> list[str]:
    """The canonical signals a run has (not all missing), in the order of :data:`SIGNALS`."""
    return [name for name in SIGNALS if name != "t_s" and name in samples and samples[name].notna().any()]


def _png(figure) -> bytes:
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=DPI)
    return buffer.getvalue()


class RunFigures:
    """The two figures of a session's runs: its canonical signals over time (one panel each,
    interpolated samples marked red), and a_y against v_x·r with the diagonal they share in
    steady cornering. Each figure is built once per session and redrawn for every run: building
    the axes and their ticks costs more than drawing them (measured: 0.55 s against 0.33 s of CPU
    for a run's eight panels)."""

    def __init__(self, names: list[str]):
        from matplotlib.figure import Figure

        self.names = names
        height = 1.1 * len(names) + 0.8
        self.signals_figure = Figure(figsize=(8, height))
        # Fixed margins: a layout engine would cost twice the drawing.
        self.signals_figure.subplots_adjust(left=0.11, right=0.98, top=1 - 0.4 / height, bottom=0.45 / height, hspace=0.15)
        self.axes = self.signals_figure.subplots(len(names), 1, sharex=True, squeeze=False)[:, 0]
        self.lines, self.filled = [], []
        for ax, name in zip(self.axes, names):
            self.lines.append(ax.plot([], [], lw=0.8, color="tab:blue")[0])
            self.filled.append(ax.plot([], [], ".", ms=3, color="tab:red")[0])
            ax.set_ylabel(name, fontsize=8)
            ax.tick_params(labelsize=7)
            ax.grid(alpha=0.3)
        self.axes[-1].set_xlabel("t_s")
        self.signals_title = self.signals_figure.suptitle("", fontsize=10)

        self.consistency_figure = Figure(figsize=(4.2, 4.2))
        self.consistency_figure.subplots_adjust(left=0.17, right=0.96, top=0.92, bottom=0.12)
        self.scatter_ax = self.consistency_figure.subplots()
        self.points = self.scatter_ax.plot([], [], ".", ms=1.5, alpha=0.4, color="tab:blue")[0]
        self.diagonal = self.scatter_ax.plot([], [], lw=0.8, color="0.4", label="a_y = v_x·r")[0]
        self.scatter_ax.set_xlabel("v_x·r (m/s²)")
        self.scatter_ax.set_ylabel("a_y (m/s²)")
        self.scatter_ax.set_aspect("equal")
        self.scatter_ax.grid(alpha=0.3)
        self.scatter_ax.legend(fontsize=7, loc="upper left")

    def signals(self, run_id: str, run: pd.DataFrame) -> bytes:
        t = run["t_s"].to_numpy(dtype=float)
        filled = run["interpolated"].to_numpy(dtype=bool) if "interpolated" in run else np.zeros(len(t), dtype=bool)
        for ax, line, marks, name in zip(self.axes, self.lines, self.filled, self.names):
            values = run[name].to_numpy(dtype=float) if name in run else np.full(len(t), np.nan)
            line.set_data(t, values)
            marks.set_data(t[filled], values[filled])
            ax.relim()
            ax.autoscale_view()
        self.signals_title.set_text(f"{run_id}: canonical signals")
        return _png(self.signals_figure)

    def consistency(self, run_id: str, run: pd.DataFrame) -> bytes:
        ay = run["ay_mps2"].to_numpy(dtype=float)
        kinematic = kinematic_lateral_acceleration(run["vx_mps"], run["yaw_rate_radps"])
        finite = np.isfinite(ay) & np.isfinite(kinematic)
        reach = 1.05 * float(np.max(np.abs(np.concatenate([ay[finite], kinematic[finite]])), initial=0.0)) or 1.0
        self.points.set_data(kinematic, ay)
        self.diagonal.set_data([-reach, reach], [-reach, reach])
        self.scatter_ax.set_xlim(-reach, reach)
        self.scatter_ax.set_ylim(-reach, reach)
        self.scatter_ax.set_title(f"{run_id}: a_y against v_x·r", fontsize=10)
        return _png(self.consistency_figure)


def _peak(values) -> float:
    values = np.abs(np.asarray(values, dtype=float))
    return float(np.nanmax(values)) if np.isfinite(values).any() else float("nan")


def figure_files(run_id: str) -> tuple[str, str]:
    """The file names of a run's two figures in ``figures/``: its signals, and a_y against v_x·r."""
    return f"{run_id}-signals.png", f"{run_id}-ay-vs-vx-r.png"


def render(report: dict, runs: pd.DataFrame, samples: pd.DataFrame | None, figures: bool = True) -> tuple[str, dict[str, bytes]]:
    """The markdown of a session's readable report and its figures (PNG bytes by file name under
    ``figures/``; none without ``figures``), from its ``report.json`` content (the same keys for a
    clean session, without failures), its ``sessions.parquet`` rows and its samples (None when no
    run went in)."""
    session_id = report["session_id"]
    failures = report.get("failures", [])
    lines = [f"# Session {session_id}: {STATUS_SAID.get(report['status'], report['status'])}", ""]
    kept_out = report.get("quarantined_runs", [])
    if report.get("session_quarantined"):
        lines += [f"Quarantined as a whole: its metadata is unusable, so none of its runs was read; {len(failures)} failures.", ""]
    else:
        lines += [f"{report.get('runs_ingested', len(runs))} runs ingested, {len(kept_out)} quarantined, {len(failures)} failures.", ""]
    if failures:
        lines += [f"## Failures ({len(failures)})", "", "Row: the data row counted from 1 after the header (line = row + 1), or the `[[runs]]` entry of session.toml.", ""]
        lines += _table(failures, FAILURE_FIELDS)
    if "warnings" in report:
        warnings = report["warnings"]
        lines += [f"## Warnings ({len(warnings)})", ""]
        lines += _table(warnings, FAILURE_FIELDS) if warnings else ["None.", ""]
    if kept_out:
        lines += ["## Kept out", "", "Runs: " + ", ".join(f"`{r}`" for r in kept_out), ""]
        held = report.get("quarantined_questionnaire_rows", [])
        if held:
            lines += ["Their questionnaire rows, as written:", "", *_table(held, tuple(held[0]))]
    drawn_figures: dict[str, bytes] = {}
    if len(runs):
        lines += ["## Runs", ""]
        lines += _table(
            [
                {
                    "run": r.run_id,
                    "driver": r.driver_id,
                    "test": r.test,
                    "target km/h": round(r.target_speed_mps / KMH, 1),
                    "file": r.source_file,
                    "samples": r.n_samples,
                    "duration s": round(r.duration_s, 2),
                    "rate Hz": round(r.sample_rate_hz, 1),
                    "interpolated": r.interpolated_samples,
                }
                for r in runs.itertuples()
            ],
            ("run", "driver", "test", "target km/h", "file", "samples", "duration s", "rate Hz", "interpolated"),
        )
        has_samples = samples is not None and len(samples)
        drawn = RunFigures(_signals(samples)) if has_samples and figures else None
        if has_samples and not figures:
            lines += ["Figures not drawn (`drivefeel ingest --no-figures`).", ""]
        for run_id in runs["run_id"]:
            run = samples[samples["run_id"] == run_id] if has_samples else pd.DataFrame()
            if not len(run):
                continue
            signals, consistency = figure_files(run_id)
            kinematic = kinematic_lateral_acceleration(run["vx_mps"], run["yaw_rate_radps"])
            lines += [
                f"### {run_id}",
                "",
                f"peak |a_y| {_peak(run['ay_mps2']):.2f} m/s², peak |v_x·r| {_peak(kinematic):.2f} m/s², mean v_x {run['vx_mps'].mean() / KMH:.1f} km/h",
                "",
            ]
            if drawn is not None:
                drawn_figures[signals] = drawn.signals(run_id, run)
                drawn_figures[consistency] = drawn.consistency(run_id, run)
                lines += [f"![{run_id}: canonical signals]({FIGURES}/{signals})", f"![{run_id}: a_y against v_x·r]({FIGURES}/{consistency})", ""]
    return "\n".join(lines), drawn_figures


def write(path: Path, report: dict, runs: pd.DataFrame, samples: pd.DataFrame | None, figures: bool = True) -> None:
    """Write the readable report at ``path`` (``report.md``) and, with ``figures``, its figures
    beside it in ``figures/``: each file atomically, the figures first, then the text; figures
    not of this report (runs no longer in the session) are removed."""
    text, figures = render(report, runs, samples, figures)
    folder = path.parent / FIGURES
    for name, data in figures.items():
        atomic_write(folder / name, lambda tmp, data=data: tmp.write_bytes(data))
    atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))
    if folder.exists():
        for stale in folder.iterdir():
            if stale.name not in figures:
                stale.unlink()
        if not figures:
            folder.rmdir()
