"""The closed loop on randomised curved layouts: crashes, collisions, road departures and fallbacks.

For the seeds 0..199 (``--seeds``) of :func:`planner.layouts.layout` (default ranges), this script
runs the closed loop (:func:`drivefeel.experiments.closedloop.run_closed_loop`, single-track plant,
no confidence model: planner A) and counts, by layout kind (no moving car, a car driving with the
lane, an oncoming one) and by whether :func:`planner.layouts.passing_gap` finds a gap:

* **crashes**: exceptions out of the loop (must be 0; each is listed with its seed);
* **collisions**, which must be 0 where a gap exists; where none does, the loop's documented
  fallback is to keep its lane and brake to a stop (``lane_keeping_brake``), and a collision there
  is counted apart, with why: the stopping distance at the loop's hardest brake from the speed at
  which the braking began, against the distance to the obstacle then; or the moving car ran into
  a car that had stopped or was braking in its own lane;
* road departures, runs with any fallback and with the braking fallback, the runs' outcomes, and
  nuPlan's comfort verdict (``ego_is_comfortable``).

It then prints the worst cases by seed (least clearance, least road margin, every failure) so each
can be replayed: ``drivefeel.experiments.closedloop.run_closed_loop(planner.layouts.layout(SEED).scenario, ...)``.
The per-layout rows go to ``layouts.parquet`` and ``layouts.csv`` in a temporary folder (or
``--out``), never into the repository. There is no baseline: the figures are counts, and the
time per run is printed for scale.

``--workers N`` (N > 1) runs the loops on a local Dask cluster (:func:`foundation.cluster.dask_client`);
the default runs them one after the other in this process. Run it with
``.venv/bin/python bench/layouts.py`` (about 40 minutes for 200 layouts on one core).
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
import tempfile
import time
import traceback
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from drivefeel.experiments.closedloop import (  # noqa: E402
    COLLISION,
    LANE_KEEPING_BRAKE,
    SHIFTED_PLAN,
    run_closed_loop,
)
from drivefeel.experiments.settings import LoopSettings  # noqa: E402
from foundation.files import atomic_write, write_parquet  # noqa: E402
from planner.layouts import layout  # noqa: E402
from schemas.units import KMH  # noqa: E402
from vehicle import footprint  # noqa: E402
from vehicle.params import vehicle  # noqa: E402
from vehicle.plant import PlantSettings  # noqa: E402

#: The loop every layout runs: the single-track plant (the fast option), all else the defaults.
SETTINGS = LoopSettings(plant=PlantSettings(model="st"))
#: The table's layout kinds, in its order.
KINDS = ("no moving car", "same direction", "oncoming")
#: How many of the worst cases by each figure are listed.
WORST = 5
#: The rows so far are written after every this many layouts.
WRITE_EVERY = 10


def kind_of(drawn) -> str:
    return KINDS[0] if not drawn.moving else KINDS[2] if drawn.oncoming else KINDS[1]


def collision_cause(drawn, log: pd.DataFrame, collided_with: list[str], settings: LoopSettings) -> dict:
    """Why a run collided: where the braking fallback began (time, speed, distance to the obstacle
    hit), the stopping distance at ``max_brake_mps2`` from that speed, and a sentence."""
    car = vehicle()
    scenario = drawn.scenario
    hit = collided_with[0]
    moving = {o.name: o for o in scenario.moving}
    last = log.iloc[-1]
    braking = np.flatnonzero(log["mode"].to_numpy() == LANE_KEEPING_BRAKE)
    if not len(braking):
        return {"brake_from_s": np.nan, "brake_speed_mps": np.nan, "brake_gap_m": np.nan, "stopping_m": np.nan, "why": f"hit {hit} at {last['vx_mps']:.1f} m/s without the braking fallback"}
    start = log.iloc[braking[0]]
    shape = footprint.footprints([start["x_m"]], [start["y_m"]], [start["psi_rad"]], car.length_m, car.width_m)
    if hit in moving:
        polygon = moving[hit].polygons_at([start["t_s"]])[0]
    else:
        polygon = next(o.polygon for o in scenario.obstacles if o.name == hit)
    gap = float(footprint.clearance_m(shape, polygon)[0]) if polygon is not None else math.inf
    stopping = start["vx_mps"] ** 2 / (2 * settings.max_brake_mps2)
    if hit in moving:
        why = f"{hit} ran into the ego braking in its lane (ego at {last['vx_mps']:.1f} m/s when hit)"
    elif stopping > gap:
        why = f"braking began {gap:.1f} m short of {hit} at {start['vx_mps']:.1f} m/s: {stopping:.1f} m needed at {settings.max_brake_mps2:g} m/s^2"
    else:
        why = f"braking began {gap:.1f} m short of {hit} at {start['vx_mps']:.1f} m/s, room to stop ({stopping:.1f} m needed), yet hit it"
    return {"brake_from_s": float(start["t_s"]), "brake_speed_mps": float(start["vx_mps"]), "brake_gap_m": gap, "stopping_m": float(stopping), "why": why}


def run_layout(seed: int) -> dict:
    """One layout's row: its draws and gap, and how its closed loop went (``error`` if it raised)."""
    drawn = layout(seed)
    row = {
        "seed": seed,
        "kind": kind_of(drawn),
        "gap": drawn.gap.exists,
        "gap_side": drawn.gap.side,
        "free_width_m": drawn.gap.free_width_m,
        "blocked_by": drawn.gap.blocked_by or "",
        "radius_m": drawn.radius_m,
        "curve_angle_deg": drawn.curve_angle_deg,
        "speed_kmh": drawn.scenario.ego.speed_mps / KMH,
        "obstacle_offset_m": drawn.obstacle_offset_m,
        "error": "",
    }
    start = time.perf_counter()
    try:
        result = run_closed_loop(drawn.scenario, vehicle(), None, SETTINGS)
    except Exception:  # a crash is what this benchmark counts
        return row | {"wall_s": time.perf_counter() - start, "error": traceback.format_exc(limit=-3)}
    summary, log = result.summary, result.log
    modes = set(log["mode"])
    row |= {
        "wall_s": time.perf_counter() - start,
        "outcome": summary["outcome"],
        "outcome_s": summary["outcome_s"],
        "collision": summary["collision"],
        "collided_with": ", ".join(summary["collided_with"]),
        "left_road": summary["left_road"],
        "min_clearance_m": summary["min_clearance_m"],
        "min_road_margin_m": summary["min_road_margin_m"],
        "fallbacks": summary["fallbacks"],
        "shifted_plan": SHIFTED_PLAN in modes,
        "braked": LANE_KEEPING_BRAKE in modes,
        "comfortable": summary["judges"]["nuplan"]["comfortable"],
        "min_time_to_collision_s": summary["min_time_to_collision_s"],
        "max_abs_ay_mps2": summary["max_abs_ay_mps2"],
        "planner_solve_median_ms": summary["planner_solve_median_ms"],
    }
    if summary["outcome"] == COLLISION:
        row |= collision_cause(drawn, log, summary["collided_with"], SETTINGS)
    return row


def write_rows(out: Path, rows: list[dict]) -> pd.DataFrame:
    """The rows so far as a table by seed, written to ``layouts.parquet`` and ``layouts.csv`` in ``out``."""
    table = pd.DataFrame(rows).sort_values("seed").reset_index(drop=True)
    for column in ("outcome", "collided_with", "why"):
        if column not in table:
            table[column] = None
    write_parquet(out / "layouts.parquet", table)
    atomic_write(out / "layouts.csv", lambda path: table.to_csv(path, index=False))
    return table


def run_all(seeds: list[int], workers: int, out: Path) -> list[dict]:
    """Every seed's row, printing progress as each one finishes and writing the rows so far every
    :data:`WRITE_EVERY` (a long run interrupted still leaves its rows)."""
    rows, began = [], time.perf_counter()

    def report(row: dict) -> None:
        rows.append(row)
        if len(rows) % WRITE_EVERY == 0:
            write_rows(out, rows)
        done = f"{row.get('outcome', 'CRASH')}" + (f" ({row['why']})" if isinstance(row.get("why"), str) else "")
        print(f"  [{len(rows):>3}/{len(seeds)} {(time.perf_counter() - began) / 60:5.1f} min] seed {row['seed']:>3} {row['kind']:<14} {'gap' if row['gap'] else 'no gap':<6} {row['wall_s']:5.1f} s  {done}", flush=True)

    if workers <= 1:
        for seed in seeds:
            report(run_layout(seed))
        return rows
    from distributed import as_completed

    from foundation.cluster import dask_client

    with dask_client(workers=workers) as client:
        futures = [client.submit(run_layout, seed, key=f"drivefeel-layout-{seed}", pure=False) for seed in seeds]
        for future in as_completed(futures, loop=client.loop):
            report(future.result())
    return rows


def counts_table(table: pd.DataFrame) -> pd.DataFrame:
    """Per layout kind x gap: runs, crashes, collisions, road departures, fallbacks, outcomes, nuPlan comfortable."""
    ran = table[table["error"] == ""]
    lines = []
    for kind in KINDS:
        for gap in (True, False):
            group = table[(table["kind"] == kind) & (table["gap"] == gap)]
            if not len(group):
                continue
            done = ran[(ran["kind"] == kind) & (ran["gap"] == gap)]
            outcomes = done["outcome"].value_counts()
            lines.append(
                {
                    "kind": kind,
                    "gap": "gap" if gap else "no gap",
                    "runs": len(group),
                    "crashes": int((group["error"] != "").sum()),
                    "collisions": int(done["collision"].sum()),
                    "left road": int(done["left_road"].sum()),
                    "any fallback": int((done["fallbacks"] > 0).sum()),
                    "braked": int(done["braked"].sum()),
                    "outcomes": ", ".join(f"{name} {count}" for name, count in outcomes.items()),
                    "comfortable": int(done["comfortable"].sum()),
                }
            )
    return pd.DataFrame(lines)


def print_worst(table: pd.DataFrame) -> None:
    ran = table[table["error"] == ""]
    for row in table[table["error"] != ""].itertuples():
        print(f"  CRASH seed {row.seed}: {row.error.strip().splitlines()[-1]}")
    for row in ran[ran["collision"] | ran["left_road"]].itertuples():
        where = "WITH A GAP" if row.gap else "no gap"
        print(f"  seed {row.seed:>3} ({row.kind}, {where}): {row.outcome} at {row.outcome_s:.1f} s" + (f", {row.why}" if row.collision else f", road margin {row.min_road_margin_m:.2f} m"))
    print("  least clearance (with a gap): " + "; ".join(f"seed {r.seed} {r.min_clearance_m:.2f} m" for r in ran[ran["gap"]].nsmallest(WORST, "min_clearance_m").itertuples()))
    print("  least road margin:            " + "; ".join(f"seed {r.seed} {r.min_road_margin_m:.2f} m" for r in ran.nsmallest(WORST, "min_road_margin_m").itertuples()))
    print("  highest peak |a_y|:           " + "; ".join(f"seed {r.seed} {r.max_abs_ay_mps2:.2f} m/s^2" for r in ran.nlargest(WORST, "max_abs_ay_mps2").itertuples()))


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=200, help="run the layouts of seeds 0 .. SEEDS-1 (default 200)")
    parser.add_argument("--first", type=int, default=0, help="the first seed (default 0)")
    parser.add_argument("--workers", type=int, default=1, help="local Dask workers (default 1: in this process)")
    parser.add_argument("--out", type=Path, default=None, help="folder for layouts.parquet and layouts.csv (default: a new temporary folder)")
    args = parser.parse_args(argv)
    if args.seeds < 1 or args.workers < 1:
        parser.error("--seeds and --workers must be at least 1")
    out = args.out or Path(tempfile.mkdtemp(prefix="drivefeel-bench-layouts-"))
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"], capture_output=True, text=True).stdout.strip() or "unknown"
    seeds = list(range(args.first, args.first + args.seeds))
    print(f"layouts benchmark: seeds {seeds[0]}-{seeds[-1]} of planner.layouts.layout, closed loop on the single-track plant, planner A; commit {commit}, {args.workers} worker(s)", flush=True)
    began = time.perf_counter()
    table = write_rows(out, run_all(seeds, args.workers, out))
    wall = time.perf_counter() - began
    print(f"\n{len(table)} layouts in {wall / 60:.1f} min ({table['wall_s'].median():.1f} s median per run); rows in {out}/layouts.parquet and layouts.csv\n")
    print(counts_table(table).to_string(index=False))
    ran = table[table["error"] == ""]
    crashes = int((table["error"] != "").sum())
    gap_collisions = int(ran[ran["gap"]]["collision"].sum())
    print(f"\ncrashes {crashes} (target 0): {'pass' if crashes == 0 else 'FAIL'}; collisions where a gap exists {gap_collisions} (target 0): {'pass' if gap_collisions == 0 else 'FAIL'}")
    print_worst(table)


if __name__ == "__main__":
    main()
