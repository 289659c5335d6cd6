"""Ingestion throughput, measured against a bare pyarrow read of the same CSV files.

The issue's target: ingesting a store (validation, conversion to canonical SI signals, writing the
Parquet store) takes no more than 3x as long as merely reading its run files with pyarrow. This
script builds a synthetic raw store in a temporary directory (default 4 sessions x 50 runs, each
100 Hz x 20 s, CSV), then, in each of ``--repeat`` rounds, times

* the baseline: ``pyarrow.csv.read_csv`` of every run file, nothing else;
* a cold ingest: ``pipeline.ingest.ingest`` of the raw store into a new, empty store, its
  readable reports without figures (``figures=False``: the target is about validating and
  converting; each figure costs about 0.2 s of CPU more, docs/data-format.md);

and prints the best (and median) wall time of each, rows per second, the ratio ingest / baseline,
and the CPU time of each (on a shared machine the wall ratio moves with the neighbours' load;
the CPU ratio says how much work ingestion adds).
A last, smaller line times an ingest of the unchanged store (every session up to date).

Both are timed in this process after a warm-up ingest of one small session, so that importing
pandas, pandera and pyarrow is not counted; the run files are in the page cache for both. Every
cold ingest must ingest every run, so a broken ingest cannot report a fast number. The exit code is
0 whether or not the target is met: a benchmark reports, it does not fail.

Run from the repository root: ``make bench`` or ``.venv/bin/python bench/ingest.py``.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
from functools import partial
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import pyarrow.csv as pacsv  # noqa: E402

from bench.timing import timed  # noqa: E402
from fieldsim.closedform import run_signals, session_document, write_session  # noqa: E402
from pipeline.ingest import IngestResult, ingest  # noqa: E402

RATE_HZ = 100.0
TARGET = 3.0


def build_raw(root: Path, sessions: int, runs_per_session: int, duration_s: float) -> list[Path]:
    """Write a synthetic raw store of valid CSV sessions.

    Parameters
    ----------
    root : Path
        Folder to hold the session folders.
    sessions, runs_per_session : int
        How many sessions, and how many runs in each.
    duration_s : float
        Length of every run, sampled at ``RATE_HZ``.

    Returns
    -------
    list of Path
        Every run file written.
    """
    files = []
    for s in range(1, sessions + 1):
        document = session_document(f"s{s:02d}", runs_per_session)
        signals = {
            run["run_id"]: run_signals(run["test"], run["target_speed_kmh"], RATE_HZ, duration_s, seed=s * 1000 + k)
            for k, run in enumerate(document["runs"])
        }
        folder = write_session(root, document, signals=signals)
        files += [folder / run["file"] for run in document["runs"]]
    return files


def read_baseline(files: list[Path]) -> int:
    """Read every file with pyarrow's CSV reader and nothing else; return the rows read."""
    return sum(pacsv.read_csv(path).num_rows for path in files)


def check(result: IngestResult, status: str, runs: int) -> None:
    """Raise unless every session has ``status`` and ``runs`` runs are in the store in all."""
    statuses = {o.session_id: o.status for o in result.outcomes if o.status != status}
    ingested = sum(o.runs_ingested for o in result.outcomes)
    if statuses or ingested != runs:
        raise RuntimeError(f"expected every session {status} with {runs} runs in all; got {ingested} runs, {statuses}")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sessions", type=int, default=4, help="sessions in the raw store (default 4)")
    parser.add_argument("--runs-per-session", type=int, default=50, help="runs in each session (default 50)")
    parser.add_argument("--duration-s", type=float, default=20.0, help="length of each run at 100 Hz (default 20)")
    parser.add_argument("--repeat", type=int, default=3, help="timed rounds; the best and the median are reported (default 3)")
    args = parser.parse_args(argv)
    if min(args.sessions, args.runs_per_session, args.repeat) < 1 or args.duration_s <= 0:
        parser.error("counts must be at least 1 and --duration-s positive")
    n_runs = args.sessions * args.runs_per_session

    with tempfile.TemporaryDirectory(prefix="drivefeel-bench-") as tmp:
        tmp = Path(tmp)
        raw = tmp / "raw"
        files = build_raw(raw, args.sessions, args.runs_per_session, args.duration_s)
        build_raw(tmp / "warmup", 1, 2, args.duration_s)
        check(ingest(tmp / "warmup", tmp / "warmup-store"), "ingested", 2)

        baseline, cold, baseline_cpu, cold_cpu = [], [], [], []
        for k in range(args.repeat):
            rows, seconds, cpu = timed(read_baseline, files)
            baseline.append(seconds)
            baseline_cpu.append(cpu)
            out = tmp / f"store-{k}"
            result, seconds, cpu = timed(partial(ingest, figures=False), raw, out)
            cold.append(seconds)
            cold_cpu.append(cpu)
            check(result, "ingested", n_runs)
        result, again, _ = timed(partial(ingest, figures=False), raw, out)
        check(result, "up_to_date", n_runs)

    best_base, best_cold = min(baseline), min(cold)
    ratio = best_cold / best_base
    print(
        f"ingest benchmark: {n_runs} runs ({args.sessions} sessions x {args.runs_per_session}), {rows:,} rows "
        f"({RATE_HZ:g} Hz x {args.duration_s:g} s, CSV); best (median) of {args.repeat}"
    )
    print(f"  baseline  pyarrow.csv.read_csv  {best_base:7.3f} s ({statistics.median(baseline):.3f} s)  {rows / best_base:>12,.0f} rows/s")
    print(f"  ingest    cold, empty store     {best_cold:7.3f} s ({statistics.median(cold):.3f} s)  {rows / best_cold:>12,.0f} rows/s")
    print(f"  ratio     ingest / baseline     {ratio:7.2f} x   target <= {TARGET:g}x: {'met' if ratio <= TARGET else 'NOT met'}")
    cpu_base, cpu_cold = min(baseline_cpu), min(cold_cpu)
    print(f"  cpu time  baseline {cpu_base:.3f} s, ingest {cpu_cold:.3f} s: {cpu_cold / cpu_base:.2f} x (both cores counted)")
    print(f"  (ingest of the unchanged store, all up to date: {again:.3f} s)")


if __name__ == "__main__":
    main()
