"""Plant speed: real-time factor of each model, measured against the bare cost of its dynamics.

Human-driver simulations and planner evaluations run on :mod:`vehicle.plant`, so its speed bounds
how many of them fit in a day. For each model ("mb", "st") and each speed (60 km/h, and 10 km/h
where the multi-body model's wheel-spin mode makes its step smallest), in each of ``--repeat``
rounds, this script times

* the plant: :func:`vehicle.plant.run` of a weave (a lane-change-like sine steer, period 4 s) for
  ``--duration-s`` at 100 Hz, with the actuator, the speed holder and the logged signals;
* the baseline: the model's right-hand side alone, CommonRoad's ``vehicle_dynamics_mb`` or
  ``vehicle_dynamics_st`` called 4 times per RK4 step for as many steps as the plant took, on a
  cornering state taken from the plant's run, with no state update and no bookkeeping;

and prints the best (and median) wall time of each, the real-time factor (simulated seconds per
wall second) of the plant, the overhead ratio plant / baseline, and the same ratio in CPU time (on
a shared machine the wall ratio moves with the neighbours' load).

Both are timed in this process after a warm-up run of each model, so that importing pandas and
``vehiclemodels`` is not counted. Every plant run must return one finite row per period, hold its
speed within 1 % and actually weave, so a broken plant cannot report a fast number. The exit code
is 0 whatever the figures: a benchmark reports, it does not fail.

Run from the repository root: ``.venv/bin/python bench/plant.py``.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from vehiclemodels.init_mb import init_mb  # noqa: E402
from vehiclemodels.vehicle_dynamics_mb import vehicle_dynamics_mb  # noqa: E402
from vehiclemodels.vehicle_dynamics_st import vehicle_dynamics_st  # noqa: E402

from bench.timing import timed  # noqa: E402
from vehicle.params import vehicle  # noqa: E402
from vehicle.plant import Plant, PlantSettings, SteeringPolicy, run  # noqa: E402

PERIOD_S = 0.01
WEAVE_PERIOD_S = 4.0
WEAVE_LATERAL_ACCELERATION_MPS2 = 2.0
MAX_WEAVE_STEER_RAD = 0.1
SPEEDS_KMH = (60.0, 10.0)
MODELS = ("mb", "st")
DYNAMICS = {"mb": vehicle_dynamics_mb, "st": vehicle_dynamics_st}


def weave(speed_mps: float) -> SteeringPolicy:
    """A sine steer of period ``WEAVE_PERIOD_S`` peaking at 2 m/s^2 (at most 0.1 rad of steer)."""
    amplitude = min(MAX_WEAVE_STEER_RAD, WEAVE_LATERAL_ACCELERATION_MPS2 * vehicle().wheelbase_m / speed_mps**2)
    return lambda measurement: amplitude * math.sin(2 * math.pi * measurement["t_s"] / WEAVE_PERIOD_S)


def rk4_steps(plant: Plant, duration_s: float) -> int:
    """How many RK4 steps :func:`vehicle.plant.run` takes for ``duration_s`` at ``PERIOD_S``."""
    per_period = max(1, math.ceil(PERIOD_S / plant.step_s - 1e-9))
    return int(round(duration_s / PERIOD_S)) * per_period


def cornering_state(model: str, frame: pd.DataFrame, parameters) -> list[float]:
    """The model's full state at the run's largest steer, as the baseline's evaluation point."""
    row = frame.loc[frame["steer_rad"].abs().idxmax()]
    speed = math.hypot(row["vx_mps"], row["vy_mps"])
    core = [row["x_m"], row["y_m"], row["steer_rad"], speed, row["psi_rad"], row["yaw_rate_radps"], row["sideslip_rad"]]
    return [float(v) for v in (init_mb(core, parameters) if model == "mb" else core)]


def right_hand_side_only(model: str, state: list[float], parameters, steps: int) -> None:
    """Call the model's dynamics 4 times per step for ``steps`` steps, as RK4 would, and nothing else."""
    dynamics, inputs = DYNAMICS[model], [0.0, 0.0]
    for _ in range(steps):
        dynamics(state, inputs, parameters)
        dynamics(state, inputs, parameters)
        dynamics(state, inputs, parameters)
        dynamics(state, inputs, parameters)


def check(frame: pd.DataFrame, duration_s: float, speed_mps: float) -> None:
    """Raise unless the run has one finite row per period, held its speed and weaved."""
    rows = int(round(duration_s / PERIOD_S)) + 1
    speed_error = float(np.abs(frame["vx_mps"] / speed_mps - 1).max())
    lateral_m = float(np.ptp(frame["y_m"]))
    if len(frame) != rows or not np.isfinite(frame.to_numpy()).all() or speed_error > 0.01 or lateral_m < 0.1:
        raise RuntimeError(f"bad plant run: {len(frame)} rows of {rows}, speed off by {speed_error:.2%}, weave {lateral_m:.2f} m")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration-s", type=float, default=20.0, help="simulated seconds per run (default 20)")
    parser.add_argument("--repeat", type=int, default=3, help="timed rounds; the best and the median are reported (default 3)")
    args = parser.parse_args(argv)
    if args.repeat < 1 or args.duration_s < 1.0:
        parser.error("--repeat must be at least 1 and --duration-s at least 1")

    car = vehicle()
    parameters = car.commonroad()
    for model in MODELS:
        run(Plant(car, PlantSettings(model=model), speed_mps=SPEEDS_KMH[0] / 3.6), weave(SPEEDS_KMH[0] / 3.6), 0.5, PERIOD_S)

    print(
        f"plant benchmark: {car.name}, weave (sine steer, period {WEAVE_PERIOD_S:g} s) for {args.duration_s:g} s "
        f"at {1 / PERIOD_S:g} Hz; best (median) of {args.repeat}"
    )
    print(f"  {'model':<5} {'speed':>9} {'RK4 step':>9} {'steps':>7}  {'plant wall':>17} {'RTF':>7}  {'baseline wall':>17}  {'overhead':>8} {'cpu':>6}")
    for model in MODELS:
        for speed_kmh in SPEEDS_KMH:
            speed = speed_kmh / 3.6
            plant_wall, plant_cpu, base_wall, base_cpu = [], [], [], []
            for _ in range(args.repeat):
                plant = Plant(car, PlantSettings(model=model), speed_mps=speed)
                frame, seconds, cpu = timed(run, plant, weave(speed), args.duration_s, PERIOD_S)
                check(frame, args.duration_s, speed)
                plant_wall.append(seconds)
                plant_cpu.append(cpu)
                steps = rk4_steps(plant, args.duration_s)
                _, seconds, cpu = timed(right_hand_side_only, model, cornering_state(model, frame, parameters), parameters, steps)
                base_wall.append(seconds)
                base_cpu.append(cpu)
            best_plant, best_base = min(plant_wall), min(base_wall)
            print(
                f"  {model:<5} {speed_kmh:>5g} km/h {args.duration_s / steps * 1e3:>6.3f} ms {steps:>7,}  "
                f"{best_plant:>6.3f} s ({statistics.median(plant_wall):6.3f} s) {args.duration_s / best_plant:>6.1f}x  "
                f"{best_base:>6.3f} s ({statistics.median(base_wall):6.3f} s)  {best_plant / best_base:>7.2f}x {min(plant_cpu) / min(base_cpu):>5.2f}x"
            )
    print("  RTF: simulated seconds per wall second (> 1 is faster than real time);")
    print("  overhead: plant wall / baseline wall, baseline = 4 bare dynamics calls per RK4 step; cpu: the same in CPU time")


if __name__ == "__main__":
    main()
