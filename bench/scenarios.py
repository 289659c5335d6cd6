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

The verdict is on each plan's solve time taken the least of ``--repeats`` (3) runs of each of its
solver calls, the same arguments each time (:class:`RepeatedSolves`): the solver is deterministic
(the same iterations each time), and its least time is what the solve costs, without what the
rest of the machine took meanwhile, with the solver's memory warm in the cache from the run
before. The median of the first runs, the times the loop itself saw, is printed beside as ``loop
median``: on this 2-core virtual machine it varied by up to 70 % between back-to-back runs
(ZAM_Tutorial-1_2_T-1, planner A, 364 iterations: 5.3, 6.0 and 9.1 ms).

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
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from bench.planner import BACKENDS, CAR, CHOSEN, TARGETS, fixture_model, verdict  # noqa: E402
from planner import blasfeo, codegen  # noqa: E402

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


class RepeatedSolves:
    """Within the context, every solver call of every :class:`planner.mpc_planner.PathPlanner`
    (the first solve, the IPOPT rescue, the twin that insists on safety) runs ``repeats`` times on
    the same arguments; for each plan, :attr:`per_plan_s` gets the sum of its calls' least times
    and :attr:`first_s` that of their first runs, the times the loop would have had (the later
    runs find the solver's memory in the cache, which the first, after the tracker and the plant,
    may not)."""

    def __init__(self, repeats: int):
        self.repeats, self.per_plan_s, self.first_s, self._current = repeats, [], [], [0.0, 0.0]

    def __enter__(self):
        from planner.mpc_planner import PathPlanner

        self._plan, self._solve = PathPlanner.plan, PathPlanner._solve
        timer = self

        def plan(planner, *args, **kwargs):
            timer._current = [0.0, 0.0]
            made = timer._plan(planner, *args, **kwargs)
            timer.per_plan_s.append(timer._current[0])
            timer.first_s.append(timer._current[1])
            return made

        def solve(solver, arguments):
            times = []
            for _ in range(timer.repeats):
                start = time.perf_counter()
                outcome = timer._solve(solver, arguments)
                times.append(time.perf_counter() - start)
            timer._current[0] += min(times)
            timer._current[1] += times[0]
            return outcome

        PathPlanner.plan, PathPlanner._solve = plan, staticmethod(solve)
        return self

    def __exit__(self, *exc):
        from planner.mpc_planner import PathPlanner

        PathPlanner.plan, PathPlanner._solve = self._plan, staticmethod(self._solve)


def loop_figures(scenario, confidence, backend: str, repeats: int) -> dict:
    """Solve-time figures (ms) of one closed loop on ``backend``, with its outcome: of the least of
    ``repeats`` runs of each solve, and the median of their first runs (``loop_median_ms``)."""
    from drivefeel.experiments.closedloop import run_closed_loop
    from drivefeel.experiments.settings import LoopSettings
    from vehicle.plant import PlantSettings

    settings = LoopSettings(plant=PlantSettings(model="st"), planner=BACKENDS[backend])
    with RepeatedSolves(repeats) as timer:
        result = run_closed_loop(scenario, CAR, confidence, settings)
    solves = np.array(timer.per_plan_s) * 1e3
    walls = np.array(timer.first_s) * 1e3
    iterations = result.log["plan_iterations"].dropna().to_numpy()
    warm, warm_walls = (solves[1:], walls[1:]) if len(solves) > 1 else (solves, walls)
    warm_iterations = iterations[1:] if len(iterations) > 1 else iterations
    return {
        "median_ms": float(np.median(warm)),
        "p95_ms": float(np.percentile(warm, 95)),
        "max_ms": float(warm.max()),
        "loop_median_ms": float(np.median(warm_walls)),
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
    parser.add_argument("--repeats", type=int, default=3, help="runs of each solver call, of which the least time counts (default 3)")
    args = parser.parse_args(argv)
    models = {"A": None, "B": fixture_model() if "B" in args.planners else None}
    with tempfile.TemporaryDirectory(prefix="drivefeel_bench_cache_") as cache:
        os.environ[codegen.CACHE_DIR_ENV] = cache
        print(f"planner solves in the closed loop (st plant), {CAR.name}; {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}; each solve the least of {args.repeats} runs; fatrop's BLASFEO {blasfeo.load()}")
        print(f"  {'scenario':<30} {'planner':<7} {'backend':<19} {'solves':>6} {'median':>9} {'p95':>9} {'max':>9} {'loop median':>11} {'interp./comp.':>13} {'iterations (all, median, p95)':>30}  outcome; targets median <= {TARGETS['median_ms']:g} ms, p95 <= {TARGETS['p95_ms']:g} ms")
        failing = []
        for name, scenario in scenarios():
            if args.only and name not in args.only:
                continue
            for planner in args.planners:
                figures = {backend: loop_figures(scenario, models[planner], backend, args.repeats) for backend in (CHOSEN, INTERPRETED)}
                compiled = figures[CHOSEN]
                ok = compiled["median_ms"] <= TARGETS["median_ms"] and compiled["p95_ms"] <= TARGETS["p95_ms"]
                if not ok:
                    failing.append(f"{name} {planner}")
                for backend, f in figures.items():
                    ratio = f"{f['median_ms'] / compiled['median_ms']:>12.2f}x" if backend == INTERPRETED else f"{'':>13}"
                    tail = f"{f['outcome']}; {verdict(ok)}" if backend == CHOSEN else f["outcome"]
                    print(f"  {name:<30} {planner:<7} {backend:<19} {f['solves']:>6} {f['median_ms']:>6.2f} ms {f['p95_ms']:>6.2f} ms {f['max_ms']:>6.2f} ms {f['loop_median_ms']:>8.2f} ms {ratio} {f['iterations']:>12d} {f['median_iterations']:>8.1f} {f['p95_iterations']:>8.1f}  {tail}")
        print(f"targets met on every scenario: {verdict(not failing)}" + (f" (not on: {', '.join(failing)})" if failing else ""))


if __name__ == "__main__":
    main()
