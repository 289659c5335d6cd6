"""Plausibility: rules that compare a session's signals with each other and with its metadata.

The format's rules (``schemas``) see one value at a time; a wrong channel map or a wrong
``[[runs]]`` entry passes them all. These rules read the conditioned samples of a session
(:mod:`vehicle.conditioning`, with the per-sample indices) against the physics and against what
``session.toml`` declares. Each has its tolerances and a severity in ``[ingest.plausibility]``:
``warning`` (reported, the run goes in), ``quarantine`` (the run is kept out like any failure) or
``off`` (not checked).

- ``scale_use``: the session's answers reach the upper and the lower part of the declared scale;
- ``ay_matches_vx_r``: in cornering the lateral acceleration follows v_x·r (sign, correlation),
  in steady cornering it is v_x·r (ratio);
- ``speed_matches_target``: the run's mean speed is its ``target_speed_kmh``;
- ``radius_matches_curve``: a turning run's radius v_x / |r| is its ``curve_radius_m``.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Literal

import numpy as np
import pandas as pd

from pipeline.failures import Failure
from pipeline.session import SessionSpec
from schemas.questionnaire import ITEMS
from schemas.units import si_factor
from vehicle.conditioning import run_blocks
from vehicle.indices import kinematic_lateral_acceleration

Severity = Literal["warning", "quarantine", "off"]
SEVERITIES = ("warning", "quarantine", "off")


def _checked(settings) -> None:
    """A rule's settings: a known severity, every tolerance a number >= 0."""
    if getattr(settings, "severity", "warning") not in SEVERITIES:
        raise ValueError(f"severity must be one of {', '.join(SEVERITIES)}, not {settings.severity!r}")
    for f in fields(settings):
        value = getattr(settings, f.name)
        if f.name != "severity" and not (isinstance(value, (int, float)) and not isinstance(value, bool) and value >= 0):
            raise ValueError(f"{f.name} must be a number >= 0, not {value!r}")


@dataclass(frozen=True)
class ScaleUse:
    """``scale_use``: answers on a shorter scale than the one declared stop short of its top.

    Attributes
    ----------
    edge_fraction : float
        The upper and the lower part are this fraction of the scale's span at each end (0.25:
        8–10 and 1–3 on a 1–10 scale). Answers on 1–7 declared as 1–10 reach at most 7, below
        the top quarter; a session that used the declared scale has its best runs in it.
    min_runs : int
        Sessions of fewer runs are not checked (5): a few runs may honestly all feel alike.
    severity : {"warning", "quarantine", "off"}
        A warning: a session of only good (or only poor) runs is possible, and a person has to say.
    """

    edge_fraction: float = 0.25
    min_runs: int = 5
    severity: Severity = "warning"

    def __post_init__(self):
        _checked(self)
        if not self.edge_fraction < 0.5:
            raise ValueError(f"edge_fraction must be below 0.5, not {self.edge_fraction!r}")


@dataclass(frozen=True)
class SteadyCornering:
    """Which samples are cornering, and steady cornering, where a_y = v_x·r holds (the sideslip
    angle constant).

    Attributes
    ----------
    min_lateral_mps2 : float
        Cornering: |v_x·r| at least this (0.2 m/s²), far above the low-passed noise of v_x·r (below
        0.01 m/s² on the simulated logger) and low enough that a highway's gentle curves count
        (the real log's peak |v_x·r| is 0.64 m/s²).
    max_yaw_acc_radps2 : float
        Steady: besides, |dr/dt| at most this (0.1 rad/s²): the yaw rate holds, and so does the
        sideslip angle, nearly.
    min_duration_s : float
        A run with less cornering (steady cornering) than this (0.5 s) is not checked by the
        rules that read it: a lane change at 10 km/h hardly reaches 0.2 m/s².
    """

    min_lateral_mps2: float = 0.2
    max_yaw_acc_radps2: float = 0.1
    min_duration_s: float = 0.5

    def __post_init__(self):
        _checked(self)


@dataclass(frozen=True)
class AyMatchesVxR:
    """``ay_matches_vx_r``: the lateral acceleration against v_x·r, its correlation over the
    cornering, its ratio over the steady cornering.

    Attributes
    ----------
    ratio_tolerance : float
        The least-squares ratio k of a_y to v_x·r must lie within 1 ± this (0.3). Body roll
        (g·sin φ, about 7 % at 4 m/s² with a roll gradient of 4°/g), a road's crossfall and the
        sideslip rate left in "steady" samples (k = 0.92 at worst on the simulated lane changes)
        stay inside; the smallest unit confusion the unit table allows (mph for km/h, 1.61×) and
        g for m/s² (9.81×) do not.
    min_correlation : float
        The uncentred correlation Σ a_y·v_x r / √(Σ a_y² Σ (v_x r)²) must reach this (0.8): the
        part of a_y that v_x·r does not explain keeps under 36 % of its energy. It is −1 for a
        flipped sign and near 0 for another signal mapped as a_y; unlike Pearson's, it stays
        meaningful on a constant-radius turn, where v_x·r hardly varies. The simulated 10 km/h
        lane changes come closest (0.83): at that speed a_y = v_x·(r + dβ/dt) differs in shape.
    severity : {"warning", "quarantine", "off"}
        Quarantine: a run whose channels disagree has wrong indices.
    """

    ratio_tolerance: float = 0.3
    min_correlation: float = 0.8
    severity: Severity = "quarantine"

    def __post_init__(self):
        _checked(self)


@dataclass(frozen=True)
class SpeedMatchesTarget:
    """``speed_matches_target``: the run's mean speed against its ``target_speed_kmh``.

    Attributes
    ----------
    tolerance : float
        Relative (0.15): a driver holds a target speed within a few per cent, and neighbouring
        speeds of a test plan (10/30/60/80 km/h in the simulated one) lie 33 % or more apart.
    severity : {"warning", "quarantine", "off"}
        Quarantine: an entry that does not describe its file's drive may pair the file with
        another run's answers.
    """

    tolerance: float = 0.15
    severity: Severity = "quarantine"

    def __post_init__(self):
        _checked(self)


@dataclass(frozen=True)
class RadiusMatchesCurve:
    """``radius_matches_curve``: a turning run's radius v_x / |r| (median over its steady
    cornering) against its ``curve_radius_m``.

    Attributes
    ----------
    tolerance : float
        Relative (0.2): a path half a lane (1.75 m) inside or outside a declared radius of 9 m
        or more passes; the simulated plan's radii (30 and 50 m) lie 67 % apart.
    severity : {"warning", "quarantine", "off"}
        Quarantine, as for the speed.
    """

    tolerance: float = 0.2
    severity: Severity = "quarantine"

    def __post_init__(self):
        _checked(self)


@dataclass(frozen=True)
class Plausibility:
    """The plausibility rules (``[ingest.plausibility]``), each with its tolerances and severity."""

    scale_use: ScaleUse = field(default_factory=ScaleUse)
    steady: SteadyCornering = field(default_factory=SteadyCornering)
    ay_matches_vx_r: AyMatchesVxR = field(default_factory=AyMatchesVxR)
    speed_matches_target: SpeedMatchesTarget = field(default_factory=SpeedMatchesTarget)
    radius_matches_curve: RadiusMatchesCurve = field(default_factory=RadiusMatchesCurve)

    @classmethod
    def off(cls) -> "Plausibility":
        """Every rule switched off: for signals made up to test something else."""
        return cls(ScaleUse(severity="off"), SteadyCornering(), AyMatchesVxR(severity="off"), SpeedMatchesTarget(severity="off"), RadiusMatchesCurve(severity="off"))


@dataclass
class Checked:
    """What the rules found: warnings (the runs go in), failures (quarantines), the runs kept out."""

    warnings: list[Failure] = field(default_factory=list)
    failures: list[Failure] = field(default_factory=list)
    rejected: set[str] = field(default_factory=set)


@dataclass(frozen=True)
class SessionFiles:
    """How a session's files are named in messages: session.toml, the questionnaire, each run's file."""

    session_toml: str
    questionnaire: str
    runs: dict[str, str]


def scale_use(answers: pd.DataFrame, scale: tuple[int, int], file: str, settings: ScaleUse) -> list[Failure]:
    """The session's answers (``q1``…``q5`` of its valid rows) against both ends of its declared scale."""
    if answers["run_id"].nunique() < settings.min_runs:
        return []
    values = answers[list(ITEMS)].to_numpy(dtype=float)
    low, high = scale
    edge = settings.edge_fraction * (high - low)
    found, seen = [], f"the answers of {answers['run_id'].nunique()} runs span {values.min():g}–{values.max():g}"
    fix = "if the drivers answered on another scale, declare it as [questionnaire] scale = [lowest, highest]"
    if values.max() < high - edge:
        found.append(Failure(file, "scale_use", f"{seen} and never reach the upper part of the declared scale {low}–{high} (≥ {high - edge:g}): {fix}", "q1…q5", value=float(values.max())))
    if values.min() > low + edge:
        found.append(Failure(file, "scale_use", f"{seen} and never reach the lower part of the declared scale {low}–{high} (≤ {low + edge:g}): {fix}", "q1…q5", value=float(values.min())))
    return found


@dataclass(frozen=True)
class RunSignals:
    """One run's conditioned signals the rules read, as arrays, and its median sample interval."""

    dt: float
    vx_mps: np.ndarray
    ay_mps2: np.ndarray
    yaw_rate_radps: np.ndarray
    yaw_acc_radps2: np.ndarray

    @classmethod
    def of(cls, t_s: np.ndarray, columns: dict[str, np.ndarray]) -> "RunSignals":
        return cls(float(np.median(np.diff(t_s))) if len(t_s) > 1 else 0.0, *(columns[name] for name in ("vx_mps", "ay_mps2", "yaw_rate_radps", "yaw_acc_radps2")))

    @property
    def lateral_mps2(self) -> np.ndarray:
        """v_x·r: the lateral acceleration of the path driven, at a constant sideslip angle."""
        return kinematic_lateral_acceleration(self.vx_mps, self.yaw_rate_radps)


def cornering(run: RunSignals, settings: SteadyCornering) -> tuple[np.ndarray, np.ndarray]:
    """The samples of one run in cornering (|v_x·r| large enough) and, of those, in steady
    cornering (the yaw rate holding too)."""
    lateral = np.abs(run.lateral_mps2) >= settings.min_lateral_mps2
    return lateral, lateral & (np.abs(run.yaw_acc_radps2) <= settings.max_yaw_acc_radps2)


def ay_matches_vx_r(run: RunSignals, turning: np.ndarray, steady: np.ndarray | None, file: str, column: str, run_id: str, settings: AyMatchesVxR) -> list[Failure]:
    """a_y against v_x·r in one run: the correlation (and with it the sign) over its cornering,
    the ratio over its steady cornering (None: too little of it to say)."""
    ay, lateral = run.ay_mps2, run.lateral_mps2
    correlation = float(ay[turning] @ lateral[turning] / np.sqrt((ay[turning] @ ay[turning]) * (lateral[turning] @ lateral[turning])))
    ratio = float(ay[steady] @ lateral[steady] / (lateral[steady] @ lateral[steady])) if steady is not None else None
    over = f"over {turning.sum() * run.dt:.2f} s of cornering (correlation {correlation:.2f}" + (f", ratio {ratio:.2f} in steady cornering)" if ratio is not None else ")")
    if correlation < -settings.min_correlation:
        message = f"a_y runs against v_x·r {over}: the lateral acceleration's sign is flipped; set `sign = -1` (or remove it) for {column!r} in [channels], or declare [logger] imu_mounting_deg"
    elif correlation < settings.min_correlation:
        message = f"a_y does not follow v_x·r {over}, correlation below {settings.min_correlation:g}: is another channel mapped to ay_mps2, or the yaw rate's?"
    elif ratio is not None and abs(ratio - 1.0) > settings.ratio_tolerance:
        message = f"a_y is {ratio:.2f} × v_x·r {over}, outside 1 ± {settings.ratio_tolerance:g}: the unit or `scale` of ay_mps2, vx_mps or yaw_rate_radps is wrong"
    else:
        return []
    return [Failure(file, "ay_matches_vx_r", message, column, value=round(ratio if ratio is not None else correlation, 3), run_id=run_id)]


def speed_matches_target(run: RunSignals, target_mps: float, file: str, run_id: str, settings: SpeedMatchesTarget) -> list[Failure]:
    """The run's mean speed against its ``target_speed_kmh``."""
    mean = float(run.vx_mps.mean())
    if abs(mean - target_mps) <= settings.tolerance * target_mps:
        return []
    message = (
        f"run {run_id!r} is declared at {target_speed_kmh(target_mps):g} km/h but its mean speed is {target_speed_kmh(mean):.1f} km/h, "
        f"more than {settings.tolerance:.0%} off: is target_speed_kmh right, and is the file this run's?"
    )
    return [Failure(file, "speed_matches_target", message, "target_speed_kmh", value=target_speed_kmh(target_mps), run_id=run_id, value_si=target_mps)]


def target_speed_kmh(speed_mps: float) -> float:
    return round(speed_mps / si_factor("km/h"), 2)


def radius_matches_curve(run: RunSignals, steady: np.ndarray, radius_m: float, file: str, run_id: str, settings: RadiusMatchesCurve) -> list[Failure]:
    """A turning run's radius v_x / |r| (median over its steady cornering) against its ``curve_radius_m``."""
    driven = float(np.median(run.vx_mps[steady] / np.abs(run.yaw_rate_radps[steady])))
    if abs(driven - radius_m) <= settings.tolerance * radius_m:
        return []
    message = (
        f"run {run_id!r} is declared on a {radius_m:g} m curve but turns on a radius v_x/|r| of {driven:.1f} m in steady cornering, "
        f"more than {settings.tolerance:.0%} off: is curve_radius_m right, and is the file this run's?"
    )
    return [Failure(file, "radius_matches_curve", message, "curve_radius_m", value=radius_m, run_id=run_id)]


def check_plausibility(samples: pd.DataFrame, spec: SessionSpec, answers: pd.DataFrame, files: SessionFiles, settings: Plausibility) -> Checked:
    """Every plausibility rule over one session's conditioned ``samples`` (runs as contiguous
    blocks, with the per-sample indices) and its valid questionnaire rows ``answers``; each
    finding filed by its rule's severity."""
    checked = Checked()

    def file_as(found: list[Failure], severity: str, runs: set[str]) -> None:
        if not found or severity == "off":
            return
        if severity == "warning":
            checked.warnings.extend(found)
        else:
            checked.failures.extend(found)
            checked.rejected |= runs

    starts = np.append(run_blocks(samples), len(samples)) if len(samples) else np.array([0])
    t = samples["t_s"].to_numpy(float)
    columns = {name: samples[name].to_numpy(float) for name in ("vx_mps", "ay_mps2", "yaw_rate_radps", "yaw_acc_radps2")}
    names = samples["run_id"].to_numpy()
    by_run = {str(names[a]): RunSignals.of(t[a:b], {k: v[a:b] for k, v in columns.items()}) for a, b in zip(starts[:-1], starts[1:])}
    run_ids = [r.run_id for r in spec.runs if r.run_id in by_run]
    file_as(scale_use(answers[answers["run_id"].isin(run_ids)], spec.scale, files.questionnaire, settings.scale_use), settings.scale_use.severity, set(run_ids))
    ay_column = next(c.raw_name for c in spec.channels if c.canonical == "ay_mps2")
    for r in spec.runs:
        if r.run_id not in by_run:
            continue
        run = by_run[r.run_id]
        turning, steady = cornering(run, settings.steady)
        steady = steady if steady.sum() * run.dt >= settings.steady.min_duration_s else None
        if turning.sum() * run.dt >= settings.steady.min_duration_s:
            found = ay_matches_vx_r(run, turning, steady, files.runs[r.run_id], ay_column, r.run_id, settings.ay_matches_vx_r)
            file_as(found, settings.ay_matches_vx_r.severity, {r.run_id})
        file_as(speed_matches_target(run, r.target_speed_mps, files.session_toml, r.run_id, settings.speed_matches_target), settings.speed_matches_target.severity, {r.run_id})
        if steady is not None and "curve_radius_m" in r.geometry and r.test == "turning":
            found = radius_matches_curve(run, steady, r.geometry["curve_radius_m"], files.session_toml, r.run_id, settings.radius_matches_curve)
            file_as(found, settings.radius_matches_curve.severity, {r.run_id})
    return checked
