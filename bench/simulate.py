"""Field-test simulator speed: sessions per minute, measured against the bare plant.

``drivefeel simulate-sessions`` regenerates the demo data and will feed larger studies, so its
speed bounds how many simulated drivers fit in an afternoon. In each of ``--repeat`` rounds this
script times

* the simulator: :func:`fieldsim.sessions.simulate_sessions` for ``--drivers`` drivers
  (default 2) with the default settings (multi-body plant, both tests: 2 sessions of 4 and 8 runs
  for 2 drivers), written to a temporary directory, once for each ``--workers`` count (default 1
  and 2);
* the baseline: the plant alone, :func:`vehicle.plant.run` with a zero-steer policy on the same
  multi-body plant, once per simulated run at that run's speed and for that run's duration (taken
  from the outcomes ``simulate_sessions`` hands to ``on_run``), so the same total simulated
  seconds at the same integration steps (the multi-body step shrinks with speed);

and prints the best (and median) wall time, runs and sessions per minute, simulated seconds per
wall second, and the ratio simulator / baseline: what the drivers, the logger, the rater and the
file writing add on top of the vehicle model (with more than one worker the ratio also includes
the parallel speed-up, so it can fall below 1). For one worker the same ratio is printed in CPU
time as well (on a shared machine the wall ratio moves with the neighbours' load).

Everything is timed in this process after a warm-up (one short run of each kind), so that
importing pandas, shapely, asammdf and ``vehiclemodels`` is not counted; process start-up of the
workers is counted, as a user pays it. Every simulation must write both sessions with one file per
planned run and return finite signals, so a broken simulator cannot report a fast number. The exit
code is 0 whatever the figures: a benchmark reports, it does not fail.

Run from the repository root: ``.venv/bin/python bench/simulate.py``.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from bench.timing import timed  # noqa: E402
from fieldsim.drivers import PERIOD_S  # noqa: E402
from fieldsim.sessions import RunOutcome, plan, simulate_run, simulate_sessions  # noqa: E402
from fieldsim.settings import SimulationSettings  # noqa: E402
from vehicle.params import vehicle  # noqa: E402
from vehicle.plant import Plant, run  # noqa: E402


def zero_steer(measurement: dict[str, float]) -> float:
    return 0.0


def simulate(out: Path, n_drivers: int, seed: int, settings: SimulationSettings, workers: int) -> list[RunOutcome]:
    """One simulation into ``out``; raise unless it wrote every planned run with finite signals."""
    outcomes: list[RunOutcome] = []
    written = simulate_sessions(out, n_drivers, seed, settings, workers=workers, on_run=outcomes.append)
    planned = plan(n_drivers, settings)
    files = [f for folder in written for f in (folder / "runs").iterdir()]
    finite = all(np.isfinite(o.run.truth.to_numpy()).all() for o in outcomes)
    if len(written) != 2 or len(outcomes) != len(planned) or len(files) != len(planned) or not finite:
        raise RuntimeError(f"bad simulation: {len(written)} sessions, {len(outcomes)} outcomes and {len(files)} files for {len(planned)} runs, finite: {finite}")
    return outcomes


def duration_s(outcome: RunOutcome) -> float:
    return float(outcome.run.truth["t_s"].iloc[-1])


def plant_alone(outcomes: list[RunOutcome], settings: SimulationSettings) -> None:
    """The plant with a zero steer, at each run's speed for each run's duration."""
    car = vehicle(settings.vehicle)
    for outcome in outcomes:
        run(Plant(car, settings.plant, speed_mps=outcome.run.target_speed_mps), zero_steer, duration_s(outcome), PERIOD_S)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--drivers", type=int, default=2, help="simulated drivers (default 2: 2 sessions of 4 and 8 runs)")
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2], help="worker counts to time (default: 1 2)")
    parser.add_argument("--repeat", type=int, default=2, help="timed rounds; the best and the median are reported (default 2)")
    parser.add_argument("--seed", type=int, default=2026, help="simulation seed (default 2026)")
    args = parser.parse_args(argv)
    if args.repeat < 1 or args.drivers < 1 or min(args.workers) < 1:
        parser.error("--repeat, --drivers and --workers must be at least 1")

    settings = SimulationSettings()
    warm_up = [p for p in plan(1, settings) if p.session == "turning"][:1] + [p for p in plan(1, settings) if p.session == "obstacle"][-1:]
    for planned in warm_up:
        simulate_run(planned, 1, args.seed, settings)

    runs = len(plan(args.drivers, settings))
    print(
        f"simulator benchmark: {args.drivers} drivers, seed {args.seed}, default design = 2 sessions, {runs} runs, "
        f"CommonRoad {settings.plant.model} plant; best (median) of {args.repeat}"
    )
    wall: dict[int, list[float]] = {w: [] for w in args.workers}
    cpu: dict[int, list[float]] = {w: [] for w in args.workers}
    base_wall, base_cpu = [], []
    simulated_s = 0.0
    with tempfile.TemporaryDirectory(prefix="drivefeel-bench-") as tmp:
        for round_ in range(args.repeat):
            for workers in args.workers:
                outcomes, seconds, cpu_seconds = timed(simulate, Path(tmp) / f"r{round_}-w{workers}", args.drivers, args.seed, settings, workers)
                wall[workers].append(seconds)
                cpu[workers].append(cpu_seconds)
            simulated_s = sum(duration_s(o) for o in outcomes)
            _, seconds, cpu_seconds = timed(plant_alone, outcomes, settings)
            base_wall.append(seconds)
            base_cpu.append(cpu_seconds)

    best_base = min(base_wall)
    print(f"  simulated: {simulated_s:.1f} s in {runs} runs (sum of the runs' durations)")
    print(f"  {'':<22} {'wall':>17} {'runs/min':>9} {'sessions/min':>13} {'sim s/wall s':>13} {'ratio':>7} {'cpu':>6}")
    print(f"  {'baseline (plant only)':<22} {best_base:>6.2f} s ({statistics.median(base_wall):6.2f} s) {'':>9} {'':>13} {simulated_s / best_base:>12.1f}x")
    for workers in args.workers:
        best = min(wall[workers])
        cpu_ratio = f"{min(cpu[workers]) / min(base_cpu):>5.2f}x" if workers == 1 else f"{'-':>6}"
        print(
            f"  {f'simulator, {workers} worker' + ('s' if workers > 1 else ''):<22} {best:>6.2f} s ({statistics.median(wall[workers]):6.2f} s) "
            f"{runs * 60 / best:>9.1f} {2 * 60 / best:>13.2f} {simulated_s / best:>12.1f}x {best / best_base:>6.2f}x {cpu_ratio}"
        )
    print("  ratio: simulator wall / baseline wall, baseline = the mb plant alone (zero steer) for the same runs' speeds and durations;")
    print("  cpu: the same ratio in this process's CPU time (one worker only; workers' CPU is not this process's)")


if __name__ == "__main__":
    main()
