"""Sweep speed: a 64-point grid on Dask with 1 and 2 local workers, against a plain loop.

The grid is 2 scenarios (``single_obstacle_30kmh``, ``double_obstacle_30kmh``) x 2 speeds (30 and
60 km/h) x 4 S (30, 50, 65, 80) x 4 R (0, 5, 10, 20) on the single-track plant, with a fixture
champion (minimum-risk Bayes fitted on synthetic indices) so that R matters. This script times

* the baseline: :func:`drivefeel.experiments.sweep.point.run_point` for every point in a plain loop in this process,
  after one warm-up point (imports and the first CasADi construction are not counted);
* for each ``--workers`` count (default 1 and 2): starting the local cluster (``LocalCluster``,
  processes, one thread each), then :func:`drivefeel.experiments.sweep.run.run_sweep` on it into a fresh folder
  without MLflow (the workers' first imports are counted, as a user pays them), then the
  same call again on the finished folder (every point skipped, no cluster needed);
* Dask's own cost per task: 64 no-op tasks submitted and gathered on the same cluster;
* the MLflow logging of the 64 points (:func:`drivefeel.experiments.sweep.tracking.log_sweep`, a parent and 64
  children) into a temporary sqlite store, once.

It prints the wall times, the ratio sweep / baseline, the speed-up against 1 worker, the
overhead per point ((sweep wall x workers - the points' own wall time) / points: what a worker
spends per point besides running it, and (sweep wall - baseline) / points for 1 worker), and
checks that every table equals the loop's (timing columns aside), so a broken sweep cannot report
a fast number. The exit code is 0 whatever the figures.

Run from the repository root: ``.venv/bin/python bench/sweep.py`` (about 5 minutes on 2 cores).
"""

from __future__ import annotations

import argparse
import contextlib
import os
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from bench.timing import timed  # noqa: E402
from drivefeel.experiments.sweep.grid import expand  # noqa: E402
from drivefeel.experiments.sweep.point import run_point  # noqa: E402
from drivefeel.experiments.sweep.run import run_sweep  # noqa: E402
from drivefeel.experiments.sweep.spec import load_sweep  # noqa: E402
from drivefeel.experiments.sweep.table import VOLATILE_COLUMNS, results_table  # noqa: E402
from drivefeel.experiments.sweep.tracking import EXPERIMENT, log_sweep  # noqa: E402
from foundation.cluster import dask_client  # noqa: E402
from models import export  # noqa: E402
from models.classifiers import CLASSIFIERS  # noqa: E402

GRID = """name = "bench"
plant = "st"
[grid]
scenarios = ["single_obstacle_30kmh", "double_obstacle_30kmh"]
speeds_kmh = [30, 60]
S = [30, 50, 65, 80]
R = [0, 5, 10, 20]
models = ["{model}"]
"""


def fixture_champion(path: Path) -> None:
    """Minimum-risk Bayes on synthetic indices whose labels depend on them (the tests' stand-in)."""
    rng = np.random.default_rng(0)
    n = 90
    y = np.array(["good", "normal", "poor"])[np.arange(n) % 3]
    level = np.arange(n) % 3
    X = np.column_stack([10 + 5 * rng.random(n), 2 + 2 * level + rng.normal(0, 0.7, n), 0.2 + 0.1 * level + rng.normal(0, 0.05, n), 5 + 5 * level + rng.normal(0, 2, n), 0.5 + 0.5 * level + rng.normal(0, 0.2, n)])
    export.write(path, export.document(CLASSIFIERS["minimum_risk_bayes"]().fit(X, y), "minimum_risk_bayes", {"data_sha256": "bench fixture"}))


def noop(i: int) -> int:
    return i


def noops(client, values) -> list:
    """A task doing nothing per value, submitted and gathered."""
    return client.gather(client.map(noop, values, pure=False))


def same_results(table: pd.DataFrame, baseline: pd.DataFrame) -> bool:
    try:
        pd.testing.assert_frame_equal(table.drop(columns=list(VOLATILE_COLUMNS)), baseline.drop(columns=list(VOLATILE_COLUMNS)))
    except AssertionError:
        return False
    return bool((table["status"] == "ok").all())


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2], help="local worker counts to time (default: 1 2)")
    args = parser.parse_args(argv)
    if min(args.workers) < 1:
        parser.error("--workers must be at least 1")
    with tempfile.TemporaryDirectory(prefix="drivefeel-bench-sweep-") as tmp:
        tmp = Path(tmp)
        fixture_champion(tmp / "champion.json")
        (tmp / "bench.toml").write_text(GRID.format(model=tmp / "champion.json"), encoding="utf-8")
        spec = load_sweep(tmp / "bench.toml")
        points = expand(spec, tmp / "loop" / spec.name)
        n = len(points)
        print(f"sweep benchmark: {n} points (2 scenarios x 2 speeds x 4 S x 4 R), {spec.plant} plant, fixture champion; {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}")
        run_point(points[-1])  # warm-up: imports, the first planner construction
        records, loop_s, _ = timed(lambda: [run_point(p) for p in points])
        baseline = results_table(records)
        own_s = float(baseline["wall_s"].sum())
        print(f"  simulated: {baseline['duration_s'].sum():.0f} s of closed loop; points {baseline['wall_s'].min():.2f}-{baseline['wall_s'].max():.2f} s each, all ok: {bool((baseline['status'] == 'ok').all())}")
        print(f"  {'':<22} {'start':>7} {'wall':>8} {'per point':>10} {'ratio':>7} {'speed-up':>9} {'overhead':>9} {'vs loop':>8} {'same':>5} {'re-run':>7} {'no-op task':>11}")
        print(f"  {'baseline (plain loop)':<22} {'':>7} {loop_s:>6.1f} s {loop_s / n * 1e3:>7.0f} ms {1.0:>6.2f}x")
        one_worker_s = None
        table = None
        for workers in args.workers:
            stack = contextlib.ExitStack()
            client, start_s, _ = timed(stack.enter_context, dask_client(workers=workers))  # the local cluster the sweep starts
            with stack:
                result, sweep_s, _ = timed(run_sweep, spec, tmp / f"w{workers}", client)
                again, rerun_s, _ = timed(run_sweep, spec, tmp / f"w{workers}", client)
                noops(client, range(n))  # warm
                _, noop_s, _ = timed(noops, client, range(n, 2 * n))
            table = result.table
            one_worker_s = sweep_s if workers == 1 else one_worker_s
            overhead = (sweep_s * workers - float(table["wall_s"].sum())) / n
            vs_loop = f"{(sweep_s - loop_s) / n * 1e3:+.0f} ms" if workers == 1 else "-"
            speed_up = f"{one_worker_s / sweep_s:>8.2f}x" if one_worker_s else f"{'-':>9}"
            label = f"sweep, {workers} worker" + ("s" if workers > 1 else "")
            print(
                f"  {label:<22} {start_s:>5.1f} s {sweep_s:>6.1f} s {sweep_s / n * 1e3:>7.0f} ms {sweep_s / loop_s:>6.2f}x {speed_up} "
                f"{overhead * 1e3:>6.0f} ms {vs_loop:>8} {'yes' if same_results(table, baseline) else 'NO':>5} {rerun_s:>5.2f} s {noop_s / n * 1e3:>8.2f} ms"
            )
            assert again.ran == 0
        uri = f"sqlite:///{tmp / 'mlflow.db'}"
        from foundation.tracking import quiet_mlflow

        quiet_mlflow().MlflowClient(uri).create_experiment(EXPERIMENT, artifact_location=(tmp / "mlruns").as_uri())
        folder = tmp / f"w{args.workers[-1]}" / spec.name
        document = {"settings_sha256": points[0].settings_sha256, "last_run": {"ran": n, "skipped": 0}, "mlflow": {}}
        paths = {"results": folder / "results.parquet"}
        _, mlflow_s, _ = timed(log_sweep, spec, table, paths, uri, document)
        print(f"  MLflow (sqlite): a parent and {n} children in {mlflow_s:.1f} s, {mlflow_s / n * 1e3:.0f} ms per point")
        print("  start: LocalCluster + Client; wall: run_sweep on it, fresh folder, no MLflow (the workers' first imports included); per point: wall / points;")
        print("  ratio: wall / baseline wall; speed-up: against 1 worker; overhead: per point, (wall x workers - the points' own wall_s) / points;")
        print(f"  vs loop: per point, (wall - baseline wall) / points (1 worker); the points' own wall_s summed in the loop: {own_s:.1f} s;")
        print("  same: every point ok and the table equals the loop's but for the timing columns; re-run: run_sweep again on the finished folder")
        print("  (every point skipped); no-op task: submit + gather of a task doing nothing, per task")


if __name__ == "__main__":
    main()
