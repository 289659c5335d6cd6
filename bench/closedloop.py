"""Where a closed loop's wall time goes: the planner's solves against everything the loop does around them.

Each run is :func:`drivefeel.experiments.closedloop.run_closed_loop` on the single-track plant with
the compiled fatrop planner (the setting ``bench/planner.py``'s real-time factor is measured on),
after a warm-up run of the same scenario, so the compiled library is in the cache and every run
pays only its loading. The baseline, measured in the same run, is the solver: the plans' own solve
times (``plan_solve_s`` of the log). Each part of the loop is timed exclusively (a part's time
leaves out the parts it calls): the planners' construction (loading the compiled library, the
twin that insists on safety), ``plan`` without the solver (its parameters and warm start), the
executed past's peaks (B), the safety check of each plan and of each step, the tracker, the plant,
the summary. The loop's own bookkeeping is what is left.

It prints each part's seconds, its share of the wall time and its ratio to the solver's, the
real-time factor (scenario seconds per wall second) and the two bounds the solver sets on it: the
loop at the solves' cost alone, and with the construction. Issue 16's target, 20 times real time,
is printed beside them as pass/fail text; the exit code is 0 whatever they are.

Run from the repository root: ``.venv/bin/python bench/closedloop.py`` (a few minutes; the first
run of each scenario compiles its problem into a fresh cache).
"""

from __future__ import annotations

import argparse
import contextlib
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.planner import (  # noqa: E402
    BACKENDS,
    CAR,
    CHOSEN,
    TARGETS,
    add_scenario_options,
    fixture_model,
    fresh_compile_cache,
    verdict,
)
from bench.timing import timed  # noqa: E402
from drivefeel.experiments import closedloop  # noqa: E402
from drivefeel.experiments.settings import LoopSettings  # noqa: E402
from planner.mpc_planner import PathPlanner  # noqa: E402
from planner.mpc_tracker import PathTracker  # noqa: E402
from planner.scenario import load_bundled  # noqa: E402
from vehicle.plant import Plant, PlantSettings  # noqa: E402

#: The timed parts: (owner, attribute, label). Module-level functions are looked up by the loop
#: in its module, so they are replaced there.
PARTS = (
    (PathPlanner, "__init__", "construction"),
    (PathPlanner, "plan", "plan, without the solver"),
    (closedloop, "executed_peaks", "executed past's peaks"),
    (closedloop._Safety, "unsafe", "safety check of the plans"),
    (closedloop._Safety, "ending", "safety check of the steps"),
    (PathTracker, "step", "tracker"),
    (Plant, "advance", "plant"),
    (Plant, "measure", "plant"),
    (closedloop, "summarise", "summary"),
)


@contextlib.contextmanager
def exclusive_timers():
    """Replace each of :data:`PARTS` by a timed wrapper for the duration; yields the seconds per
    label, each part's exclusive of the timed parts it calls."""
    seconds: dict[str, float] = {label: 0.0 for _, _, label in PARTS}
    nested = [0.0]  # time spent in timed calls below the current one

    def timer(call, label):
        def timed_call(*args, **kwargs):
            outer, nested[0] = nested[0], 0.0
            start = time.perf_counter()
            try:
                return call(*args, **kwargs)
            finally:
                elapsed = time.perf_counter() - start
                seconds[label] += elapsed - nested[0]
                nested[0] = outer + elapsed

        return timed_call

    originals = [(owner, name, owner.__dict__[name]) for owner, name, _ in PARTS]
    try:
        for (owner, name, label), (_, _, original) in zip(PARTS, originals):
            setattr(owner, name, timer(original, label))
        yield seconds
    finally:
        for owner, name, original in originals:
            setattr(owner, name, original)


def breakdown(name: str, confidence) -> None:
    scenario = load_bundled(name)
    loop = LoopSettings(plant=PlantSettings(model="st"), planner=BACKENDS[CHOSEN])
    closedloop.run_closed_loop(scenario, CAR, confidence, loop)  # warm-up: the library is cached now
    with exclusive_timers() as seconds:
        result, wall, _ = timed(closedloop.run_closed_loop, scenario, CAR, confidence, loop)
    solver = float(result.log["plan_solve_s"].sum())
    seconds["plan, without the solver"] -= solver
    parts = {"solver (the baseline)": solver, **seconds}
    parts["the loop's own bookkeeping"] = wall - sum(parts.values())
    construction = seconds["construction"]
    rtf = scenario.duration_s / wall
    print(f"\n {name}, planner {'B' if confidence is not None else 'A'}: {scenario.duration_s:g} s in {wall:.2f} s wall, {rtf:.1f}x real time "
          f"(target >= {TARGETS['rtf']:g}x: {verdict(rtf >= TARGETS['rtf'])}); {int(result.summary['planner_solves'])} solves, median {result.summary['planner_solve_median_ms']:.2f} ms")
    print(f"  {'part':<30} {'seconds':>8} {'share':>7} {'/ solver':>9}")
    for label, value in parts.items():
        print(f"  {label:<30} {value:>8.3f} {value / wall:>7.1%} {value / solver:>8.2f}x")
    print(f"  bounds the solver sets: {scenario.duration_s / solver:.1f}x real time with nothing but the solves, "
          f"{scenario.duration_s / (solver + construction):.1f}x with the construction")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_scenario_options(parser)
    args = parser.parse_args(argv)
    model = fixture_model()
    with fresh_compile_cache():
        print(f"closed-loop benchmark: {CAR.name}, st plant, {CHOSEN}; {os.cpu_count()} CPUs, load average {os.getloadavg()[0]:.2f}")
        for name in args.scenarios:
            for planner_name in args.planners:
                breakdown(name, model if planner_name == "B" else None)


if __name__ == "__main__":
    main()
