"""Simulated field-test sessions, written in the raw format ``drivefeel ingest`` reads.

Two sessions per simulation, one track day each: ``sim<seed>-turning`` (every driver on every
curve radius) and ``sim<seed>-obstacle`` (every driver at every instructed speed), the day after.
Every random draw comes from a seed sequence keyed by what it is for (the population, a session's
logger, a driver's answering style, one run), so a run regenerates identically by itself and in
any order, on any number of workers.
"""

from __future__ import annotations

import dataclasses
import datetime as dt
import json
import os
import shutil
import tempfile
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from fieldsim import drivers as field_test
from fieldsim import logger as data_logger
from fieldsim import rater as questionnaire
from fieldsim.settings import SimulationSettings
from vehicle.params import vehicle

SCALE = (1, 10)
POPULATION, LOGGER, STYLE, RUN = range(4)  # seed-sequence keys


class SimulationError(ValueError):
    """A simulation that cannot be written as asked (existing sessions, bad arguments)."""


def _rng(seed: int, *key: int) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence(seed, spawn_key=key))


@dataclass(frozen=True)
class PlannedRun:
    """One run of the plan: who drives which test with what parameter."""

    session: str  # "turning" or "obstacle"
    run_id: str
    driver_index: int
    parameter: float  # curve radius (m) or instructed speed (km/h)
    file_format: str  # "csv" or "mf4"


def plan(n_drivers: int, settings: SimulationSettings) -> list[PlannedRun]:
    """Every driver on every curve and at every speed; drivers take turns, as on a track day."""
    runs = []
    for session, parameters in (("turning", settings.design.curve_radii_m), ("obstacle", settings.design.obstacle_speeds_kmh)):
        number = 0
        for parameter in parameters:
            for driver in range(n_drivers):
                number += 1
                file_format = "mf4" if number % settings.logger.mdf_every == 0 else "csv"
                runs.append(PlannedRun(session, f"r{number:03d}", driver, float(parameter), file_format))
    return runs


def session_ids(seed: int) -> dict[str, str]:
    return {"turning": f"sim{seed}-turning", "obstacle": f"sim{seed}-obstacle"}


@dataclass
class RunOutcome:
    """A simulated run as written: the planned run, the ground truth, the logger's record, the answers."""

    planned: PlannedRun
    run: field_test.SimulatedRun
    record: pd.DataFrame
    answers: list[int]
    strains: dict[str, float]


def simulate_run(planned: PlannedRun, n_drivers: int, seed: int, settings: SimulationSettings) -> RunOutcome:
    """One run, from its own seeds only."""
    population = field_test.sample_drivers(n_drivers, settings.population, _rng(seed, POPULATION))
    driver = population[planned.driver_index]
    car = vehicle(settings.vehicle)
    rng = _rng(seed, RUN, 0 if planned.session == "turning" else 1, int(planned.run_id[1:]))
    if planned.session == "turning":
        run = field_test.turning_run(driver, car, settings.plant, settings.design, settings.population, planned.parameter, rng)
    else:
        run = field_test.obstacle_run(driver, car, settings.plant, settings.design, settings.population, planned.parameter, rng)
    session_biases = data_logger.biases(settings.logger, _rng(seed, LOGGER, 0 if planned.session == "turning" else 1))
    record = data_logger.record(run.truth, settings.logger, session_biases, rng)
    style = questionnaire.rater_style(settings.rater, _rng(seed, STYLE, planned.driver_index))
    strains = questionnaire.strains(run, driver, settings.rater)
    return RunOutcome(planned, run, record, questionnaire.answers(strains, style, settings.rater, SCALE, rng), strains)


def _session_document(session: str, seed: int, n_drivers: int, settings: SimulationSettings, outcomes: list[RunOutcome]) -> dict:
    day = dt.date.fromisoformat(settings.first_date) + dt.timedelta(days=0 if session == "turning" else 1)
    test = "turning" if session == "turning" else "obstacle_avoidance"
    car = vehicle(settings.vehicle)
    return {
        "session_id": session_ids(seed)[session],
        "date": day.isoformat(),
        "track": "simulated proving ground",
        "vehicle": f"{car.name} (simulated, CommonRoad {settings.plant.model} model)",
        "simulated": True,
        "description": (
            f"SIMULATED by drivefeel simulate-sessions (seed {seed}, {n_drivers} drivers): simulated drivers, vehicle, "
            f"logger and questionnaire, not a field test. See docs/simulated-data.md."
        ),
        "questionnaire": {"scale": list(SCALE)},
        "channels": data_logger.channel_map(settings.logger),
        "runs": [
            {
                "run_id": o.planned.run_id,
                "driver_id": f"d{o.planned.driver_index + 1:02d}",
                "test": test,
                "file": f"runs/{o.planned.run_id}.{o.planned.file_format}",
                "target_speed_kmh": round(o.run.target_speed_mps * 3.6, 2),
                **o.run.geometry,
            }
            for o in outcomes
        ],
    }


def _ground_truth(session: str, seed: int, n_drivers: int, settings: SimulationSettings, outcomes: list[RunOutcome]) -> dict:
    """What the simulation knows and a logger cannot: for checking, not for ingestion."""
    population = field_test.sample_drivers(n_drivers, settings.population, _rng(seed, POPULATION))
    used = sorted({o.planned.driver_index for o in outcomes})
    return {
        "simulated": True,
        "seed": seed,
        "settings": dataclasses.asdict(settings),
        "drivers": [dataclasses.asdict(population[i]) for i in used],
        "runs": {
            o.planned.run_id: {
                "onset_distance_m": o.run.onset_distance_m,
                "own_last_point_to_steer_m": o.run.own_last_point_to_steer_m,
                "min_obstacle_clearance_m": o.run.min_obstacle_clearance_m,
                "min_road_margin_m": o.run.min_road_margin_m,
                "strains": o.strains,
            }
            for o in outcomes
        },
    }


def write_session(folder: Path, document: dict, outcomes: list[RunOutcome], truth: dict, settings: SimulationSettings) -> None:
    """The session's files in ``folder`` (which must be new and empty).

    Run n of the day starts at 09:00 UTC plus n times five minutes (the MDF4 headers say so).
    """
    import tomli_w

    (folder / "runs").mkdir(parents=True)
    (folder / "session.toml").write_text(tomli_w.dumps(document), encoding="utf-8")
    lines = ["run_id,driver_id,q1,q2,q3,q4,q5", *(f"{o.planned.run_id},d{o.planned.driver_index + 1:02d}," + ",".join(map(str, o.answers)) for o in outcomes)]
    (folder / "questionnaire.csv").write_text("\n".join(lines) + "\n", encoding="utf-8")
    (folder / "simulation.json").write_text(json.dumps(truth, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    for o in outcomes:
        path = folder / "runs" / f"{o.planned.run_id}.{o.planned.file_format}"
        if o.planned.file_format == "csv":
            data_logger.write_csv(path, o.record, settings.logger)
        else:
            start = dt.datetime.combine(dt.date.fromisoformat(document["date"]), dt.time(9, 0), dt.timezone.utc)
            data_logger.write_mdf(path, o.record, settings.logger, start + dt.timedelta(minutes=5 * int(o.planned.run_id[1:])))


def _replace(staged: Path, target: Path) -> None:
    """Move the staged folder to ``target``; an existing ``target`` is swapped out first, then deleted."""
    old = None
    if target.exists():
        old = Path(tempfile.mkdtemp(prefix=f".old-{target.name}-", dir=target.parent))
        os.replace(target, old / target.name)
    os.replace(staged, target)
    if old is not None:
        shutil.rmtree(old)


def _simulate_planned(args: tuple) -> RunOutcome:
    return simulate_run(*args)


def simulate_sessions(
    out: Path,
    n_drivers: int,
    seed: int,
    settings: SimulationSettings = SimulationSettings(),
    *,
    replace: bool = False,
    workers: int = 1,
    on_run: Callable[[RunOutcome], None] | None = None,
) -> list[Path]:
    """Simulate both field tests for ``n_drivers`` drivers and write their sessions below ``out``.

    Each session is written to a hidden folder beside its target and renamed into place when
    complete. An existing session of the same name is an error unless ``replace``.
    """
    if n_drivers < 1:
        raise SimulationError(f"--drivers must be at least 1, got {n_drivers}")
    targets = {session: out / name for session, name in session_ids(seed).items()}
    existing = [p for p in targets.values() if p.exists()]
    if existing and not replace:
        raise SimulationError(f"{', '.join(map(str, existing))} already exist(s); pass --replace to regenerate")
    out.mkdir(parents=True, exist_ok=True)
    planned = plan(n_drivers, settings)
    jobs = [(p, n_drivers, seed, settings) for p in planned]
    if workers > 1:
        with ProcessPoolExecutor(max_workers=workers) as pool:
            outcomes = []
            for outcome in pool.map(_simulate_planned, jobs):
                outcomes.append(outcome)
                if on_run:
                    on_run(outcome)
    else:
        outcomes = []
        for job in jobs:
            outcomes.append(_simulate_planned(job))
            if on_run:
                on_run(outcomes[-1])
    written = []
    for session, target in targets.items():
        mine = [o for o in outcomes if o.planned.session == session]
        staged = Path(tempfile.mkdtemp(prefix=f".new-{target.name}-", dir=out))
        try:
            folder = staged / target.name
            write_session(folder, _session_document(session, seed, n_drivers, settings, mine), mine, _ground_truth(session, seed, n_drivers, settings, mine), settings)
            _replace(folder, target)
        finally:
            shutil.rmtree(staged, ignore_errors=True)
        written.append(target)
    return written
