"""fatrop on the BLASFEO built for this processor against CasADi's generic build, in the same run.

For each of ``bench/planner.py``'s scenarios and for planners A and B (its stand-in champion), two
fresh interpreters run the same receding-horizon run of the compiled planner on its prediction model
(:func:`bench.planner.receding_horizon`): one with ``DRIVEFEEL_BLASFEO=bundled`` (the baseline),
one with the native build (:mod:`planner.blasfeo`), one after the other. Each takes the least of
three runs; the script prints the median and p95 solve, the time per iteration, the ratio native /
bundled, and the largest difference of the two runs' lateral positions (the same plans). Which
BLASFEO each interpreter ran on is printed too, so a missing native build shows.

Run from the repository root: ``.venv/bin/python bench/blasfeo.py`` (some 5 minutes, most of it
gcc on B's problem, compiled once into a temporary cache both interpreters share).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from bench.planner import SCENARIOS  # noqa: E402
from planner import blasfeo, codegen  # noqa: E402

RUNS = 3


def measure(scenario: str, planner: str) -> dict:
    """This interpreter's run (called in the child): the least of :data:`RUNS` runs' solve times."""
    from bench.planner import BACKENDS, CAR, CHOSEN, fixture_model, receding_horizon
    from planner.mpc_planner import PathPlanner
    from planner.scenario import load_bundled

    loaded, model = load_bundled(scenario), fixture_model() if planner == "B" else None
    best = None
    for _ in range(RUNS):
        built = PathPlanner(loaded, CAR, model, BACKENDS[CHOSEN])
        states, plans = receding_horizon(built, loaded)
        times = np.array([p.solve_time_s for p in plans]) * 1e3
        if best is None or times.sum() < best["total_ms"]:
            best = {"total_ms": float(times.sum()), "median_ms": float(np.median(times[1:])), "p95_ms": float(np.percentile(times[1:], 95)), "iterations": int(sum(p.iterations for p in plans)), "y_m": states[:, 1].tolist(), "linear_algebra": built.linear_algebra}
    return best


def child(scenario: str, planner: str, which: str) -> dict:
    env = dict(os.environ)
    if which == "bundled":
        env[blasfeo.NATIVE_ENV] = "bundled"
    code = f"import json, sys; sys.path.insert(0, {str(ROOT)!r}); from bench.blasfeo import measure; print(json.dumps(measure({scenario!r}, {planner!r})))"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def main() -> None:
    with tempfile.TemporaryDirectory(prefix="drivefeel_bench_cache_") as cache:
        os.environ[codegen.CACHE_DIR_ENV] = cache
        print(f"fatrop's BLASFEO, native / bundled (compiled planner, receding horizon on its prediction model, least of {RUNS} runs); {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}")
        print(f"  {'scenario':<28} {'planner':<7} {'bundled: median / p95 / per iter.':>34} {'native: median / p95 / per iter.':>34} {'per iter.':>10} {'iterations':>10} {'max |dy|':>9}")
        for scenario in SCENARIOS:
            for planner in ("A", "B"):
                runs = {which: child(scenario, planner, which) for which in ("bundled", "native")}
                cells = [f"{r['median_ms']:>7.2f} / {r['p95_ms']:>6.2f} / {r['total_ms'] / r['iterations']:.3f} ms" for r in runs.values()]
                bundled, native = runs["bundled"], runs["native"]
                ratio = (native["total_ms"] / native["iterations"]) / (bundled["total_ms"] / bundled["iterations"])
                same = "" if native["iterations"] == bundled["iterations"] else f" (native {native['iterations']})"
                deviation = np.abs(np.array(native["y_m"]) - np.array(bundled["y_m"])).max()
                print(f"  {scenario:<28} {planner:<7} {cells[0]:>34} {cells[1]:>34} {ratio:>9.2f}x {bundled['iterations']:>10}{same} {deviation:>9.1e}")
        print(f"  native: {runs['native']['linear_algebra']}\n  bundled: {runs['bundled']['linear_algebra']}")


if __name__ == "__main__":
    main()
