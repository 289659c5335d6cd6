"""The ceiling from a simulation's truth: how well a classifier could rate simulated runs if it
knew what the simulated drivers felt. Simulation only.

A simulated session's raw folder holds ``simulation.json`` (``drivefeel simulate-sessions``,
:func:`fieldsim.sessions._ground_truth`): each simulated driver's parameters, among them the
tolerances of lateral acceleration, lateral jerk, yaw rate and yaw acceleration, and each run's
true ``strains`` (``fieldsim.rater.strains``: what the rater answers from, each 1 at the driver's
tolerance). Two ceilings are cross-validated on the same folds as the classifiers:

``true_strains``
    a classifier given the run's true strains (all of them, :data:`STRAINS` of the file) instead
    of the five indices: what limits it is the rater's answer style, mood and noise, not the
    indices;
``per_driver_tolerance``
    the five indices with the four lateral ones divided by the driver's own tolerance (the speed
    stays as it is): what knowing each driver would add to the logged indices.

Each is cross-validated with all four classifiers and the best of them is the row (an upper
figure, chosen after seeing the scores). They are never champion: the planner has neither the
true strains nor the tolerances of the passenger it drives.

The store does not record where its raw folder is (the manifest names each session's inputs
relative to it, with their content hashes): :func:`locate` takes the raw folder
(``drivefeel train --raw``, default ``data/raw`` as for ``ingest``) and uses a session's
``simulation.json`` only when the manifest lists it and its hash matches, so the truth is that of
the sessions the store holds.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from foundation.catalog import Store
from foundation.files import read_manifest, sha256
from schemas.signals import INDEX_COLUMNS

SIMULATION_FILE = "simulation.json"
#: The simulated driver's tolerance of each lateral index (fieldsim.drivers.DriverProfile).
TOLERANCES = {
    "ay_mps2": "lateral_acceleration_tolerance_mps2",
    "yaw_rate_radps": "yaw_rate_tolerance_radps",
    "lateral_jerk_mps3": "lateral_jerk_tolerance_mps3",
    "yaw_acc_radps2": "yaw_acceleration_tolerance_radps2",
}
#: The strains of a run (fieldsim.rater.STRAINS), the true_strains ceiling's features.
STRAINS = ("lateral_acceleration", "lateral_jerk", "yaw_rate", "yaw_acceleration", "late_onset", "dwell", "near_miss")
CEILINGS = ("true_strains", "per_driver_tolerance")
KEYS = ["session_id", "run_id"]


class TruthError(ValueError):
    """A simulation file that cannot give the ceiling, named with the key."""


@dataclass(frozen=True)
class Truth:
    """What the simulations of a store's sessions know of its runs.

    Attributes
    ----------
    runs : DataFrame
        ``session_id``, ``run_id`` and one ``strain_<name>`` column per :data:`STRAINS`.
    drivers : DataFrame
        ``session_id``, ``driver_id`` and the tolerance columns of :data:`TOLERANCES`.
    sources : dict
        Session id -> the ``simulation.json`` read.
    note : str
        Why there is no truth (then ``runs`` is empty): the one line ``train`` prints instead of
        the ceiling rows.
    """

    runs: pd.DataFrame = field(default_factory=lambda: pd.DataFrame(columns=[*KEYS, *(f"strain_{s}" for s in STRAINS)]))
    drivers: pd.DataFrame = field(default_factory=lambda: pd.DataFrame(columns=["session_id", "driver_id", *TOLERANCES.values()]))
    sources: dict[str, Path] = field(default_factory=dict)
    note: str = ""

    def __bool__(self) -> bool:
        return bool(len(self.runs))


def _number(path: Path, key: str, value) -> float:
    if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
        raise TruthError(f"{path}: {key}: must be a finite number, got {value!r}")
    return float(value)


def read(session_id: str, path: Path) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The runs' strains and the drivers' tolerances of one ``simulation.json``."""
    try:
        document = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        raise TruthError(f"{path}: not readable JSON: {error}") from None
    if not isinstance(document, dict) or document.get("simulated") is not True:
        raise TruthError(f"{path}: simulated: missing or not true: not a drivefeel simulation")
    drivers, runs = document.get("drivers"), document.get("runs")
    if not isinstance(drivers, list) or not drivers or not all(isinstance(d, dict) for d in drivers):
        raise TruthError(f"{path}: drivers: must be a non-empty list of simulated drivers")
    if not isinstance(runs, dict) or not runs or not all(isinstance(r, dict) for r in runs.values()):
        raise TruthError(f"{path}: runs: must be a table of runs by run id")
    driver_rows = []
    for i, driver in enumerate(drivers):
        missing = [k for k in ("driver_id", *TOLERANCES.values()) if k not in driver]
        if missing:
            raise TruthError(f"{path}: drivers[{i}].{missing[0]}: missing")
        tolerances = {k: _number(path, f"drivers[{i}].{k}", driver[k]) for k in TOLERANCES.values()}
        if min(tolerances.values()) <= 0:
            raise TruthError(f"{path}: drivers[{i}]: tolerances must be > 0, got {tolerances}")
        driver_rows.append({"session_id": session_id, "driver_id": str(driver["driver_id"]), **tolerances})
    run_rows = []
    for run_id, run in runs.items():
        strains = run.get("strains")
        if not isinstance(strains, dict) or any(s not in strains for s in STRAINS):
            raise TruthError(f"{path}: runs.{run_id}.strains: must hold {', '.join(STRAINS)}")
        run_rows.append({"session_id": session_id, "run_id": str(run_id), **{f"strain_{s}": _number(path, f"runs.{run_id}.strains.{s}", strains[s]) for s in STRAINS}})
    return pd.DataFrame(run_rows), pd.DataFrame(driver_rows)


def locate(store: Path | Store, raw_root: Path) -> Truth:
    """The truth of the store's sessions from their ``simulation.json`` below ``raw_root``.

    Empty, with a one-line :attr:`Truth.note` saying why, when the store has no manifest, when no session of the store's manifest
    lists a ``simulation.json`` (measured data), when only some do (a ceiling must cover every
    run), or when a listed file is missing below ``raw_root`` or differs from the one ingested.
    Raises :class:`TruthError` for a file that is there, matches, and cannot be read.
    """
    store = store if isinstance(store, Store) else Store(store)
    if not store.manifest.is_file():
        return Truth(note=f"{store.manifest} not found: no ingested sessions to find a simulator truth for")
    sessions = read_manifest(store.manifest)["sessions"]
    simulated = sorted(s for s, entry in sessions.items() if SIMULATION_FILE in entry.get("inputs", {}))
    if not simulated:
        return Truth(note=f"no session of {store.root} was ingested with a {SIMULATION_FILE}: measured data, no simulator truth to bound Table 2")
    measured = sorted(set(sessions) - set(simulated))
    if measured:
        return Truth(note=f"sessions {', '.join(measured)} have no {SIMULATION_FILE}: a ceiling needs the truth of every run")
    sources, run_tables, driver_tables = {}, [], []
    for session_id in simulated:
        path = Path(raw_root) / session_id / SIMULATION_FILE
        if not path.is_file():
            return Truth(note=f"{path} not found: pass --raw, the raw folder the store was ingested from")
        if sha256(path.read_bytes()) != sessions[session_id]["inputs"][SIMULATION_FILE]:
            return Truth(note=f"{path} differs from the one ingested into {store.root}: ingest again")
        runs, drivers = read(session_id, path)
        sources[session_id] = path
        run_tables.append(runs)
        driver_tables.append(drivers)
    return Truth(pd.concat(run_tables, ignore_index=True), pd.concat(driver_tables, ignore_index=True), sources)


def features(table: pd.DataFrame, truth: Truth) -> tuple[dict[str, np.ndarray], str]:
    """Each ceiling's feature matrix for the runs of ``table`` (``session_id``, ``run_id``,
    ``driver_id`` and the five indices), in its row order, and an empty note; or no matrices and a
    note saying which runs the truth does not cover."""
    if not {*KEYS, "driver_id"} <= set(table):
        return {}, "the training table has no session_id, run_id and driver_id to find the simulator truth of its runs: no ceiling rows"
    keys = table[[*KEYS, "driver_id"]].astype(str)
    runs = keys.merge(truth.runs.astype({"session_id": str, "run_id": str}), on=KEYS, how="left", validate="one_to_one")
    runs = runs.merge(truth.drivers.astype({"session_id": str, "driver_id": str}), on=["session_id", "driver_id"], how="left", validate="many_to_one")
    strain_columns = [f"strain_{s}" for s in STRAINS]
    uncovered = runs[runs[[*strain_columns, *TOLERANCES.values()]].isna().any(axis=1)]
    if len(uncovered):
        named = ", ".join(f"{r.session_id}/{r.run_id}" for r in uncovered.head(3).itertuples())
        return {}, f"{len(uncovered)} of {len(table)} runs ({named}{', ...' if len(uncovered) > 3 else ''}) have no simulator truth: no ceiling rows"
    scaled = table[list(INDEX_COLUMNS)].to_numpy(dtype=float).copy()
    for column, tolerance in TOLERANCES.items():
        scaled[:, INDEX_COLUMNS.index(column)] /= runs[tolerance].to_numpy(dtype=float)
    return {"true_strains": runs[strain_columns].to_numpy(dtype=float), "per_driver_tolerance": scaled}, ""
