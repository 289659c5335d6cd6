"""The simulated questionnaire: how a driver answers the five items after a run.

The rater sees what the driver felt (the plant's true motion, not the logger's noisy record) relative
to the driver's own tolerances, and more than the five indices: how long the lateral
acceleration stayed high, how close the obstacle came, whether steering started later than the
driver's own last point to steer, the driver's answer style and their state on the day. It never
sees the AHP weights. See ``docs/simulated-data.md``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fieldsim.drivers import PERIOD_S, DriverProfile, SimulatedRun
from fieldsim.settings import Rater

#: The strains an answer depends on, in the order of ``Rater.sensitivity``'s columns.
STRAINS = ("lateral_acceleration", "lateral_jerk", "yaw_rate", "yaw_acceleration", "late_onset", "dwell", "near_miss")


def strains(run: SimulatedRun, driver: DriverProfile, rater: Rater) -> dict[str, float]:
    """Each strain, 1 at the driver's tolerance (0 for none); see :data:`STRAINS`."""
    truth = run.truth
    ay = truth["ay_mps2"].to_numpy()
    yaw_rate = truth["yaw_rate_radps"].to_numpy()
    jerk = np.gradient(ay, PERIOD_S)
    yaw_acceleration = np.gradient(yaw_rate, PERIOD_S)
    high = np.abs(ay) > rater.dwell_fraction * driver.lateral_acceleration_tolerance_mps2
    late = 0.0
    near = 0.0
    if run.onset_distance_m is not None:
        late = max(0.0, 1.0 - run.onset_distance_m / run.own_last_point_to_steer_m) * 4.0  # 25 % late = tolerance
        near = max(0.0, 1.0 - run.min_obstacle_clearance_m / rater.comfortable_clearance_m)
    return {
        "lateral_acceleration": float(np.abs(ay).max() / driver.lateral_acceleration_tolerance_mps2),
        "lateral_jerk": float(np.abs(jerk).max() / driver.lateral_jerk_tolerance_mps3),
        "yaw_rate": float(np.abs(yaw_rate).max() / driver.yaw_rate_tolerance_radps),
        "yaw_acceleration": float(np.abs(yaw_acceleration).max() / driver.yaw_acceleration_tolerance_radps2),
        "late_onset": late,
        "dwell": float(high.sum() * PERIOD_S / rater.dwell_tolerance_s),
        "near_miss": near,
    }


@dataclass(frozen=True)
class RaterStyle:
    """A driver's personal answering: factors on each item's sensitivities and a leniency offset."""

    sensitivity_factor: tuple[float, ...]
    leniency: float


def rater_style(rater: Rater, rng: np.random.Generator) -> RaterStyle:
    n_items = len(rater.sensitivity)
    return RaterStyle(
        sensitivity_factor=tuple(np.exp(rng.normal(0.0, rater.sensitivity_sd, n_items))),
        leniency=float(rng.normal(0.0, rater.leniency_sd)),
    )


def penalty(strain: np.ndarray) -> np.ndarray:
    """u^2 up to the tolerance, then growing linearly (continuous in value and slope)."""
    return np.where(strain <= 1.0, strain**2, 2.0 * strain - 1.0)


def answers(run_strains: dict[str, float], style: RaterStyle, rater: Rater, scale: tuple[int, int], rng: np.random.Generator) -> list[int]:
    """The five integer answers on ``scale`` (higher = more confident)."""
    u = np.array([run_strains[name] for name in STRAINS])
    sensitivity = np.array(rater.sensitivity) * np.array(style.sensitivity_factor)[:, None]
    mood = rng.normal(0.0, rater.mood_sd)
    raw = rater.top - sensitivity @ penalty(u) + style.leniency + mood + rng.normal(0.0, rater.answer_noise_sd, len(sensitivity))
    return [int(v) for v in np.clip(np.rint(raw), *scale)]
