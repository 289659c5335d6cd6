"""The planner's solve time in the closed loop on every bundled scenario and every shared CommonRoad file.

``bench/planner.py`` times the planner on its own prediction model over four scenarios; this script
times it where it is used: in the closed loop (:func:`drivefeel.experiments.closedloop.run_closed_loop`,
single-track plant, the planner asked every 0.1 s from the plant's measured state), on each
scenario of :func:`planner.scenario.bundled` and each ``*.xml`` in ``../shared/data/commonroad``
(left out, saying so, where that folder is absent). For each scenario and backend (fatrop compiled,
the one the targets are on, and fatrop interpreted beside it) it prints the median, p95 and max of
the planner's solve times (``plan_solve_s`` of the loop's log: the solver call), the number of
solves, the solver's iterations (in all, and the median and p95 of the warm solves: unlike the
times, they do not depend on what else the machine runs) and the loop's outcome, so a scenario
that ends early is seen as such.

The baseline of the same run is the interpreted solver on the same scenario: the ratio
interpreted / compiled is printed beside each row. Targets (issue 18, compiled): median <= 5 ms,
p95 <= 10 ms on every scenario, printed as pass/fail text; the exit code is 0 whatever they are.

Planner A (no confidence model) by default; ``--planners A B`` adds B with the stand-in champion of
``bench/planner.py`` (each compile of B's problem takes some 30 s of gcc, 60-150 s before the planner supplied its own derivatives). The compiled libraries go
to a temporary cache, so each compile is measured. Run it with ``.venv/bin/python bench/scenarios.py``
(some 10 minutes for A on 2 cores).
"""

from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from bench.planner import BACKENDS, CAR, CHOSEN, TARGETS, fixture_model, verdict  # noqa: E402
from planner import codegen  # noqa: E402

SHARED_COMMONROAD = ROOT.parent / "shared" / "data" / "commonroad"
INTERPRETED = "fatrop interpreted"


def scenarios() -> list[tuple[str, object]]:
    """``(name, scenario)`` of every bundled scenario, then of every shared CommonRoad file."""
    from planner.commonroad import read_commonroad
    from planner.scenario import bundled, load_scenario

    found = [(path.stem, load_scenario(path)) for path in bundled()]
    if SHARED_COMMONROAD.is_dir():
        found += [(path.stem, read_commonroad(path)) for path in sorted(SHARED_COMMONROAD.glob("*.xml"))]
    else:
        print(f"(no {SHARED_COMMONROAD}: the shared CommonRoad files are left out)")
    return found


def loop_figures(scenario, confidence, backend: str) -> dict:
    """Solve-time figures (ms) of one closed loop on ``backend``, with its outcome."""
    from drivefeel.experiments.closedloop import run_closed_loop
    from drivefeel.experiments.settings import LoopSettings
    from vehicle.plant import PlantSettings

    settings = LoopSettings(plant=PlantSettings(model="st"), planner=BACKENDS[backend])
    result = run_closed_loop(scenario, CAR, confidence, settings)
    solves = result.log["plan_solve_s"].dropna().to_numpy() * 1e3
    iterations = result.log["plan_iterations"].dropna().to_numpy()
    warm = solves[1:] if len(solves) > 1 else solves
    warm_iterations = iterations[1:] if len(iterations) > 1 else iterations
    return {
        "median_ms": float(np.median(warm)),
        "p95_ms": float(np.percentile(warm, 95)),
        "max_ms": float(warm.max()),
        "solves": len(solves),
        "iterations": int(iterations.sum()),
        "median_iterations": float(np.median(warm_iterations)),
        "p95_iterations": float(np.percentile(warm_iterations, 95)),
        "outcome": result.summary.get("outcome", ""),
    }


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--planners", nargs="+", default=["A"], choices=["A", "B"], help="A (no model, the default), B (the stand-in champion)")
    parser.add_argument("--only", nargs="+", default=None, help="scenario names to keep (default: all)")
    args = parser.parse_args(argv)
    models = {"A": None, "B": fixture_model() if "B" in args.planners else None}
    with tempfile.TemporaryDirectory(prefix="drivefeel_bench_cache_") as cache:
        os.environ[codegen.CACHE_DIR_ENV] = cache
        print(f"planner solves in the closed loop (st plant), {CAR.name}; {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}")
        print(f"  {'scenario':<30} {'planner':<7} {'backend':<19} {'solves':>6} {'median':>9} {'p95':>9} {'max':>9} {'interp./comp.':>13} {'iterations (all, median, p95)':>30}  outcome; targets median <= {TARGETS['median_ms']:g} ms, p95 <= {TARGETS['p95_ms']:g} ms")
        failing = []
        for name, scenario in scenarios():
            if args.only and name not in args.only:
                continue
            for planner in args.planners:
                figures = {backend: loop_figures(scenario, models[planner], backend) for backend in (CHOSEN, INTERPRETED)}
                compiled = figures[CHOSEN]
                ok = compiled["median_ms"] <= TARGETS["median_ms"] and compiled["p95_ms"] <= TARGETS["p95_ms"]
                if not ok:
                    failing.append(f"{name} {planner}")
                for backend, f in figures.items():
                    ratio = f"{f['median_ms'] / compiled['median_ms']:>12.2f}x" if backend == INTERPRETED else f"{'':>13}"
                    tail = f"{f['outcome']}; {verdict(ok)}" if backend == CHOSEN else f["outcome"]
                    print(f"  {name:<30} {planner:<7} {backend:<19} {f['solves']:>6} {f['median_ms']:>6.2f} ms {f['p95_ms']:>6.2f} ms {f['max_ms']:>6.2f} ms {ratio} {f['iterations']:>12d} {f['median_iterations']:>8.1f} {f['p95_iterations']:>8.1f}  {tail}")
        print(f"targets met on every scenario: {verdict(not failing)}" + (f" (not on: {', '.join(failing)})" if failing else ""))


if __name__ == "__main__":
    main()
