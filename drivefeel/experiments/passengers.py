"""The simulated passengers: planner A against planner B, judged by the field test's simulated drivers.

**Simulation, not people.** A simulated session's ``simulation.json`` holds the ground truth of
its simulated drivers (:class:`fieldsim.drivers.DriverProfile`) and of the simulated
questionnaire (:class:`fieldsim.settings.Rater`). This module seats those drivers in the car as
passengers of a closed loop and lets them answer the five items as the field-test simulator lets
them answer after their own runs: the strains of :func:`fieldsim.rater.strains`, the answers of
:func:`fieldsim.rater.answers`, the project's AHP-weighted score of :func:`pipeline.scores.scores`.
The planner never saw these drivers, their tolerances or the rater, so they judge it
independently of its cost (and of the classifier B optimises). A real, measured session has no
simulated drivers: :func:`session_passengers` gives ``None`` and the judge is absent.

**From a closed loop to what the rater needs** (:func:`loop_ride`, :meth:`LoopRide.run_for`):
``strains`` reads a :class:`fieldsim.drivers.SimulatedRun`; one is built per passenger from the
loop, with fieldsim's own definitions:

- ``truth``: the loop's logged plant signals. The loop logs the plant's true state (the plant's
  ``measure``, no sensor noise), as the simulator's truth is, but at the tracker's step (50 Hz);
  ``strains`` differentiates at the simulator's 100 Hz (``fieldsim.drivers.PERIOD_S``), so the
  log is interpolated linearly onto a 100 Hz grid. Linear interpolation invents no peak: a_y and
  r keep their logged peaks, and jerk and yaw acceleration become the log's finite differences.
- ``onset_distance_m``: front of the car to the near face of the first obstacle in its lane where
  the avoidance manoeuvre began, as the simulator's onset (where the driver's lateral step starts,
  front to near face). By default the loop's ``judges.manoeuvre_onset_m`` (where the car last was
  within 0.05 m of its lane's centre before moving aside, which a steering wiggle cannot set);
  ``onset="steering"`` takes ``steering_onset_m`` (road-wheel angle first past the planner's
  ``onset_steer_rad`` towards the passing side). A loop with an obstacle in its lane that never
  moved aside before reaching it gets the other of the two, else 0 m (it steered, if at all, at
  the face). A loop whose obstacles are none in its lane needs no avoidance: its onset is set to
  each driver's own last point (no late-onset strain) while its clearance still counts.
- ``own_last_point_to_steer_m``: :meth:`DriverProfile.own_last_point_to_steer_m` at the loop's
  speed (its first logged ``vx_mps``, the scenario's speed). The paper's table covers 10-80 km/h
  only; a speed outside it is clamped to the table's end for this look-up (``speed_clamped``).
- ``min_obstacle_clearance_m``: the summary's ``min_clearance_m``, the same footprint clearance
  (``vehicle.footprint.clearance_m``) the simulator takes, over all obstacles.

What the passengers do not feel: braking. The simulated tests are steering only, so the rater has
no longitudinal strain, and a loop's braking fallback goes unnoticed by them.

**Scoring** (:func:`expected_scores`): for each passenger, ``draws`` draws of the rater's answer
style (:func:`fieldsim.rater.rater_style`), mood and answer noise, from a seeded
``numpy.random.Generator`` keyed by the seed, the passenger and the draw. Every run a passenger
judges sees the same draws (common random numbers), so identical runs give identical scores and a
paired difference of exactly 0. Answers are scored with the default
:class:`pipeline.scores.QuestionnaireSettings` (AHP weights, 1-10 score scale).

**Verdict** (:func:`passenger_verdict`): paired runs of A and B on the same variations; per
passenger the expected score of A and of B over the draws and variations and their difference;
overall the means with percentile-bootstrap intervals that resample passengers and variations,
and the share of passengers who prefer B (expected score of B strictly above A's; an exact tie
prefers neither and is counted in ``tie_share``).
"""

from __future__ import annotations

import dataclasses
import json
import math
import tomllib
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from scipy.stats import beta

from fieldsim.drivers import PERIOD_S, DriverProfile, SimulatedRun
from fieldsim.rater import STRAINS, answers, rater_style, strains
from fieldsim.settings import Rater
from pipeline.scores import QuestionnaireSettings, item_weights, scores
from schemas.questionnaire import ITEMS
from schemas.session import DEFAULT_SCALE
from vehicle.steering_point import PSYCHOLOGICAL_LAST_POINT_TO_STEER_M

SIMULATION_FILE = "simulation.json"
SESSION_FILE = "session.toml"
NOTE = (
    "SIMULATED passengers: the simulated drivers of {source} (fieldsim DriverProfile and Rater, "
    "drivefeel simulate-sessions), not people; their answers are drawn by fieldsim's simulated "
    "questionnaire and scored with the project's AHP weights."
)
#: The plant signals of a closed-loop log carried into a ride's ``truth`` (those present).
TRUTH_COLUMNS = ("vx_mps", "ay_mps2", "yaw_rate_radps", "x_m", "y_m", "psi_rad", "ax_mps2", "steer_rad", "vy_mps")
ONSETS = ("manoeuvre", "steering")


class PassengerError(ValueError):
    """A simulation file that cannot give passengers (missing, unreadable, not a drivefeel simulation)."""


@dataclass(frozen=True)
class Passengers:
    """A simulated session's drivers as passengers, with the simulated questionnaire they answer.

    Attributes
    ----------
    source : Path
        The ``simulation.json`` they come from.
    drivers : tuple of DriverProfile
    rater : Rater
        The rater settings the simulation used.
    scale : tuple of int
        The questionnaire's answer scale (the session's ``[questionnaire] scale``).
    seed : int or None
        The simulation's seed (for the record).
    """

    source: Path
    drivers: tuple[DriverProfile, ...]
    rater: Rater
    scale: tuple[int, int]
    seed: int | None = None


def _fail(path: Path, key: str, message: str) -> PassengerError:
    return PassengerError(f"{path}: {key}: {message}" if key else f"{path}: {message}")


def _session_scale(folder: Path) -> tuple[int, int]:
    """The answer scale of the session beside a simulation file (its default when unstated)."""
    toml = folder / SESSION_FILE
    if not toml.is_file():
        return tuple(DEFAULT_SCALE)
    try:
        document = tomllib.loads(toml.read_text(encoding="utf-8"))
    except (OSError, tomllib.TOMLDecodeError) as error:
        raise _fail(toml, "", f"cannot be read: {error}") from None
    scale = document.get("questionnaire", {}).get("scale", DEFAULT_SCALE)
    if not (isinstance(scale, (list, tuple)) and len(scale) == 2 and all(isinstance(v, int) for v in scale) and scale[0] < scale[1]):
        raise _fail(toml, "questionnaire.scale", f"must be [lowest, highest] integers, got {scale!r}")
    return int(scale[0]), int(scale[1])


def load_passengers(path: str | Path) -> Passengers:
    """The simulated passengers of a ``simulation.json`` (or of the session folder holding one).

    Raises :class:`PassengerError`, naming the file and the key, when the file is missing or
    unreadable, is not a drivefeel simulation (``simulated`` not true), or its ``drivers`` or
    ``settings.rater`` do not match :class:`DriverProfile` and :class:`Rater`.
    """
    path = Path(path)
    if path.is_dir():
        path = path / SIMULATION_FILE
    if not path.is_file():
        raise _fail(path, "", f"no such file (a simulated session's ground truth, written by drivefeel simulate-sessions as {SIMULATION_FILE})")
    try:
        document = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as error:
        raise _fail(path, "", f"is not readable JSON: {error}") from None
    if not isinstance(document, dict) or document.get("simulated") is not True:
        raise _fail(path, "simulated", "missing or not true: not a drivefeel simulation (drivefeel simulate-sessions writes simulated = true)")
    fields = [f.name for f in dataclasses.fields(DriverProfile)]
    raw_drivers = document.get("drivers")
    if not isinstance(raw_drivers, list) or not raw_drivers:
        raise _fail(path, "drivers", "must be a non-empty list of simulated drivers")
    drivers = []
    for i, raw in enumerate(raw_drivers):
        key = f"drivers[{i}]"
        if not isinstance(raw, dict):
            raise _fail(path, key, "must be a table of a driver's parameters")
        missing, unknown = [f for f in fields if f not in raw], sorted(set(raw) - set(fields))
        if missing or unknown:
            raise _fail(path, f"{key}.{(missing or unknown)[0]}", f"{'missing' if missing else 'unknown'} (a driver has exactly {', '.join(fields)})")
        if not isinstance(raw["driver_id"], str) or not raw["driver_id"]:
            raise _fail(path, f"{key}.driver_id", f"must be a non-empty string, got {raw['driver_id']!r}")
        for name in fields:
            if name != "driver_id" and (not isinstance(raw[name], (int, float)) or isinstance(raw[name], bool) or not math.isfinite(raw[name])):
                raise _fail(path, f"{key}.{name}", f"must be a finite number, got {raw[name]!r}")
        drivers.append(DriverProfile(**{name: (raw[name] if name == "driver_id" else float(raw[name])) for name in fields}))
    settings = document.get("settings")
    raw_rater = settings.get("rater") if isinstance(settings, dict) else None
    if not isinstance(raw_rater, dict):
        raise _fail(path, "settings.rater", "missing: the simulated questionnaire's settings")
    rater_fields = {f.name for f in dataclasses.fields(Rater)}
    missing, unknown = sorted(rater_fields - set(raw_rater)), sorted(set(raw_rater) - rater_fields)
    if missing or unknown:
        raise _fail(path, f"settings.rater.{(missing or unknown)[0]}", f"{'missing' if missing else 'unknown'} (the rater has exactly {', '.join(sorted(rater_fields))})")
    try:
        values = dict(raw_rater)
        if "sensitivity" in values:
            values["sensitivity"] = tuple(tuple(float(v) for v in row) for row in values["sensitivity"])
        rater = Rater(**values)
    except (TypeError, ValueError) as error:
        raise _fail(path, "settings.rater.sensitivity", f"must be rows of numbers: {error}") from None
    if len(rater.sensitivity) != len(ITEMS) or any(len(row) != len(STRAINS) for row in rater.sensitivity):
        raise _fail(path, "settings.rater.sensitivity", f"must be {len(ITEMS)} rows (items) of {len(STRAINS)} numbers (strains {', '.join(STRAINS)})")
    seed = document.get("seed")
    return Passengers(source=path, drivers=tuple(drivers), rater=rater, scale=_session_scale(path.parent), seed=seed if isinstance(seed, int) else None)


def session_passengers(folder: str | Path) -> Passengers | None:
    """A session's simulated passengers, or ``None`` for a real session (the judge is then absent).

    A session is simulated when its ``session.toml`` says ``simulated = true`` or it holds a
    ``simulation.json``; a simulated session without a readable simulation file is an error
    (:class:`PassengerError`), as is a folder that does not exist.
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise _fail(folder, "", "no such session folder")
    truth = folder / SIMULATION_FILE
    toml = folder / SESSION_FILE
    simulated = False
    if toml.is_file():
        try:
            simulated = tomllib.loads(toml.read_text(encoding="utf-8")).get("simulated") is True
        except (OSError, tomllib.TOMLDecodeError) as error:
            raise _fail(toml, "", f"cannot be read: {error}") from None
    if not simulated and not truth.exists():
        return None
    return load_passengers(truth)


@dataclass(frozen=True)
class LoopRide:
    """What a passenger of a closed loop experiences, in the terms of :class:`SimulatedRun`.

    Attributes
    ----------
    truth : pandas.DataFrame
        The loop's plant signals on the simulator's 100 Hz grid (``t_s`` and :data:`TRUTH_COLUMNS`).
    speed_mps : float
        The loop's speed (its first logged ``vx_mps``, unless given).
    onset_distance_m : float or None
        Front to near face where the avoidance began; ``None`` when no obstacle was in the lane.
    min_obstacle_clearance_m : float or None
        The loop's minimum footprint clearance to any obstacle; ``None`` without obstacles.
    min_road_margin_m : float
    onset_source : str
        Which of the loop's figures gave the onset (``manoeuvre_onset_m``, ``steering_onset_m``,
        ``never moved aside``, ``no obstacle in the lane``, ``no obstacle``).
    speed_clamped : bool
        The speed was outside the paper's 10-80 km/h, clamped for the last point to steer.
    """

    truth: pd.DataFrame
    speed_mps: float
    onset_distance_m: float | None
    min_obstacle_clearance_m: float | None
    min_road_margin_m: float
    onset_source: str
    speed_clamped: bool

    def run_for(self, driver: DriverProfile) -> SimulatedRun:
        """The ride as a :class:`SimulatedRun` for ``driver`` (their own last point to steer)."""
        if self.min_obstacle_clearance_m is None:
            onset, own = None, None
        else:
            speeds = list(PSYCHOLOGICAL_LAST_POINT_TO_STEER_M)
            own = driver.own_last_point_to_steer_m(float(np.clip(self.speed_mps, speeds[0], speeds[-1])))
            onset = own if self.onset_distance_m is None else self.onset_distance_m
        return SimulatedRun(
            test="closed_loop",
            target_speed_mps=self.speed_mps,
            truth=self.truth,
            geometry={},
            onset_distance_m=onset,
            own_last_point_to_steer_m=own,
            min_obstacle_clearance_m=self.min_obstacle_clearance_m,
            min_road_margin_m=self.min_road_margin_m,
        )


def loop_ride(log: pd.DataFrame, summary: dict, *, speed_mps: float | None = None, onset: str = "manoeuvre") -> LoopRide:
    """A closed loop's log and summary as a passenger's ride (see the module for each figure).

    ``log`` needs ``t_s``, ``ay_mps2`` and ``yaw_rate_radps`` (and ``vx_mps`` unless ``speed_mps``
    is given); ``summary`` is :func:`drivefeel.experiments.closedloop.summarise`'s: its
    ``min_clearance_m``, ``physical_last_point_m`` (set when an obstacle stood in the lane),
    ``steering_onset_m``, ``judges.manoeuvre_onset_m`` and ``min_road_margin_m`` are read.
    """
    if onset not in ONSETS:
        raise ValueError(f"onset must be one of {', '.join(ONSETS)}, not {onset!r}")
    missing = [c for c in ("t_s", "ay_mps2", "yaw_rate_radps", *(() if speed_mps is not None else ("vx_mps",))) if c not in log.columns]
    if missing or len(log) < 2:
        raise ValueError(f"a closed-loop log needs the columns t_s, ay_mps2, yaw_rate_radps and vx_mps and two rows at least; missing {missing}, {len(log)} rows")
    t = log["t_s"].to_numpy(float)
    grid = t[0] + PERIOD_S * np.arange(int(math.floor((t[-1] - t[0]) / PERIOD_S + 1e-9)) + 1)
    truth = pd.DataFrame({"t_s": grid} | {c: np.interp(grid, t, log[c].to_numpy(float)) for c in TRUTH_COLUMNS if c in log.columns})
    speed = float(log["vx_mps"].iloc[0]) if speed_mps is None else float(speed_mps)
    speeds = list(PSYCHOLOGICAL_LAST_POINT_TO_STEER_M)
    clamped = not speeds[0] - 1e-9 <= speed <= speeds[-1] + 1e-9
    clearance = summary.get("min_clearance_m")
    if clearance is None:
        distance, source = None, "no obstacle"
    elif summary.get("physical_last_point_m") is None:
        distance, source = None, "no obstacle in the lane"
    else:
        figures = {"manoeuvre": ("manoeuvre_onset_m", summary.get("judges", {}).get("manoeuvre_onset_m")), "steering": ("steering_onset_m", summary.get("steering_onset_m"))}
        chosen = [figures[onset], *(v for k, v in figures.items() if k != onset)]
        source, distance = next(((name, float(value)) for name, value in chosen if value is not None), ("never moved aside", 0.0))
    return LoopRide(
        truth=truth,
        speed_mps=speed,
        onset_distance_m=distance,
        min_obstacle_clearance_m=None if clearance is None else float(clearance),
        min_road_margin_m=float(summary.get("min_road_margin_m", math.nan)),
        onset_source=source,
        speed_clamped=clamped,
    )


def passenger_strains(ride: LoopRide, passengers: Passengers) -> list[dict[str, float]]:
    """Each passenger's strains on the ride (:func:`fieldsim.rater.strains`), in passenger order."""
    return [strains(ride.run_for(driver), driver, passengers.rater) for driver in passengers.drivers]


def expected_scores(run_strains: Sequence[Sequence[dict[str, float]]], passengers: Passengers, *, draws: int = 200, seed: int = 0, questionnaire: QuestionnaireSettings = QuestionnaireSettings()) -> np.ndarray:
    """Expected AHP-weighted score of each passenger on each run, shape (passengers, runs).

    ``run_strains[r]`` is :func:`passenger_strains` of run r. Passenger p's draw d (answer style,
    mood, noise) comes from a generator keyed by ``(seed, p, d)`` and is the same on every run,
    whatever the runs and their order, so equal strains give equal expected scores.
    """
    if draws < 1:
        raise ValueError(f"draws must be at least 1, got {draws}")
    n_runs, n_passengers = len(run_strains), len(passengers.drivers)
    if any(len(s) != n_passengers for s in run_strains):
        raise ValueError(f"each run needs the strains of all {n_passengers} passengers")
    weights, _ = item_weights(questionnaire)
    drawn = np.empty((n_passengers, draws, n_runs, len(ITEMS)), dtype=float)
    for p in range(n_passengers):
        for d in range(draws):
            bits = np.random.PCG64(np.random.SeedSequence(seed, spawn_key=(p, d)))
            style = rater_style(passengers.rater, np.random.Generator(bits))
            start = bits.state
            for r in range(n_runs):
                bits.state = start
                drawn[p, d, r] = answers(run_strains[r][p], style, passengers.rater, passengers.scale, np.random.Generator(bits))
    frame = pd.DataFrame(drawn.reshape(-1, len(ITEMS)), columns=list(ITEMS)).assign(scale_min=passengers.scale[0], scale_max=passengers.scale[1])
    score = scores(frame, weights, questionnaire.score_scale).to_numpy().reshape(n_passengers, draws, n_runs)
    # each run's draws summed as one contiguous row, so a run's mean does not depend on the others
    return np.ascontiguousarray(score.transpose(0, 2, 1)).mean(axis=2)


def _log_and_summary(loop) -> tuple[pd.DataFrame, dict]:
    """A closed loop given as a ``LoopResult`` (``.log``, ``.summary``) or a ``(log, summary)`` pair."""
    if hasattr(loop, "log") and hasattr(loop, "summary"):
        return loop.log, loop.summary
    log, summary = loop
    return log, summary


def _interval(values: np.ndarray, confidence: float) -> list[float]:
    tail = 100 * (1 - confidence) / 2
    return [float(v) for v in np.percentile(values, [tail, 100 - tail])]


def _exact_share(k: int, n: int, confidence: float) -> dict:
    """Clopper-Pearson interval of a share k / n over passengers drawn from the population: unlike
    the bootstrap's, it does not collapse to a point when every passenger agrees."""
    alpha = 1 - confidence
    low = 0.0 if k == 0 else float(beta.ppf(alpha / 2, k, n - k + 1))
    high = 1.0 if k == n else float(beta.ppf(1 - alpha / 2, k + 1, n - k))
    return {"exact_low": low, "exact_high": high}


def passenger_verdict(
    loops_a: Sequence,
    loops_b: Sequence,
    passengers: Passengers,
    *,
    draws: int = 200,
    seed: int = 0,
    confidence: float = 0.95,
    bootstrap: int = 2000,
    onset: str = "manoeuvre",
    questionnaire: QuestionnaireSettings = QuestionnaireSettings(),
) -> dict:
    """Planner A against B as the simulated passengers judge them, on paired runs.

    ``loops_a[i]`` and ``loops_b[i]`` are A's and B's closed loops on the same variation i, each a
    ``LoopResult`` or a ``(log, summary)`` pair. Returns a JSON-ready dict:

    - ``simulated`` (True), ``note``, ``source``, ``passengers``, ``variations``, ``draws``,
      ``seed``, ``confidence``, ``bootstrap``, ``onset``;
    - ``mean_a``, ``mean_b``, ``mean_difference`` (B - A): ``{"mean", "low", "high"}``, the mean
      expected score over passengers and variations with its percentile-bootstrap interval
      (passengers and variations resampled independently, the same resamples for all figures);
    - ``prefer_b_share`` ``{"share", "low", "high", "exact_low", "exact_high"}``: passengers whose
      expected score of B is strictly above A's, with the bootstrap's interval (which collapses
      to a point when all passengers agree, even under resampling) and the Clopper-Pearson
      interval over passengers; ``prefer_a_share`` and ``tie_share`` (exactly equal) beside it;
    - ``per_passenger``: ``driver_id``, ``boldness``, ``expected_a``, ``expected_b``,
      ``difference``, ``prefers`` ("A", "B" or "tie") and the mean strains on A's and B's runs;
    - ``per_variation``: the mean expected score of A and of B over passengers, each ride's onset
      figure and where it came from.
    """
    if len(loops_a) != len(loops_b) or not len(loops_a):
        raise ValueError(f"A and B need runs on the same variations: got {len(loops_a)} and {len(loops_b)}")
    if bootstrap < 1 or not 0 < confidence < 1:
        raise ValueError("bootstrap must be >= 1 and confidence in (0, 1)")
    rides = [[loop_ride(*_log_and_summary(loop), onset=onset) for loop in loops] for loops in (loops_a, loops_b)]
    felt = [[passenger_strains(ride, passengers) for ride in side] for side in rides]
    n_variations = len(loops_a)
    both = expected_scores(felt[0] + felt[1], passengers, draws=draws, seed=seed, questionnaire=questionnaire)
    score_a, score_b = both[:, :n_variations], both[:, n_variations:]
    difference = score_b - score_a
    per_a, per_b, per_diff = score_a.mean(axis=1), score_b.mean(axis=1), difference.mean(axis=1)

    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(len(passengers.drivers), draws, 1)))
    n_passengers = len(passengers.drivers)
    who = rng.integers(0, n_passengers, size=(bootstrap, n_passengers))
    which = rng.integers(0, n_variations, size=(bootstrap, n_variations))

    def resampled(values: np.ndarray) -> np.ndarray:
        return values[who[:, :, None], which[:, None, :]]  # (bootstrap, passengers, variations)

    boot_a, boot_b = resampled(score_a), resampled(score_b)
    boot_diff = boot_b - boot_a
    boot_share = (boot_diff.mean(axis=2) > 0).mean(axis=1)

    def figure(value: float, samples: np.ndarray) -> dict:
        low, high = _interval(samples, confidence)
        return {"mean": float(value), "low": low, "high": high}

    share_low, share_high = _interval(boot_share, confidence)

    def mean_strains(side: list[list[dict]], p: int) -> dict[str, float]:
        return {k: float(np.mean([run[p][k] for run in side])) for k in STRAINS}

    return {
        "simulated": True,
        "note": NOTE.format(source=passengers.source),
        "source": str(passengers.source),
        "passengers": n_passengers,
        "variations": n_variations,
        "draws": draws,
        "seed": seed,
        "confidence": confidence,
        "bootstrap": bootstrap,
        "onset": onset,
        "mean_a": figure(score_a.mean(), boot_a.mean(axis=(1, 2))),
        "mean_b": figure(score_b.mean(), boot_b.mean(axis=(1, 2))),
        "mean_difference": figure(difference.mean(), boot_diff.mean(axis=(1, 2))),
        "prefer_b_share": {"share": float(np.mean(per_diff > 0)), "low": share_low, "high": share_high, **_exact_share(int(np.sum(per_diff > 0)), n_passengers, confidence)},
        "prefer_a_share": float(np.mean(per_diff < 0)),
        "tie_share": float(np.mean(per_diff == 0)),
        "per_passenger": [
            {
                "driver_id": driver.driver_id,
                "boldness": driver.boldness,
                "expected_a": float(per_a[p]),
                "expected_b": float(per_b[p]),
                "difference": float(per_diff[p]),
                "prefers": "B" if per_diff[p] > 0 else "A" if per_diff[p] < 0 else "tie",
                "strains_a": mean_strains(felt[0], p),
                "strains_b": mean_strains(felt[1], p),
            }
            for p, driver in enumerate(passengers.drivers)
        ],
        "per_variation": [
            {
                "variation": i,
                "mean_a": float(score_a[:, i].mean()),
                "mean_b": float(score_b[:, i].mean()),
                "onset_a_m": rides[0][i].onset_distance_m,
                "onset_b_m": rides[1][i].onset_distance_m,
                "onset_source_a": rides[0][i].onset_source,
                "onset_source_b": rides[1][i].onset_source,
            }
            for i in range(n_variations)
        ],
    }
