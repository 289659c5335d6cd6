"""Judges of a closed loop that no planner optimises: nuPlan's comfort checks, settling and weave.

A planner that optimises a classifier's cost must not be called better by that classifier alone.
These judges read only the executed log (and the lane it started in), with thresholds and filters
published elsewhere or fixed here in advance, so a planner cannot be tuned to them through its cost.

**nuPlan's ``ego_is_comfortable``** (nuplan-devkit, ``planning/metrics/evaluation_metrics/common``
and ``metrics/utils/state_extractors.py``): the ego's states at nuPlan's 10 Hz, Savitzky-Golay
filtered as there, each within its published bound over the whole run:

=========================  =======================  ====================================================
check                      bound                    signal (window, polynomial order, at 0.1 s)
=========================  =======================  ====================================================
``lon_acceleration``       -4.05 to 2.40 m/s^2      a_x smoothed (8, 2)
``lat_acceleration``       |a_y| <= 4.89 m/s^2      a_y smoothed (8, 2)
``jerk``                   |j| <= 8.37 m/s^3        d/dt of the smoothed |a| (15, 2)
``lon_jerk``               |j_x| <= 4.13 m/s^3      d/dt of the smoothed a_x (15, 2)
``yaw_acceleration``       |r'| <= 1.93 rad/s^2     d2/dt2 of the unwrapped heading (5, 3)
``yaw_rate``               |r| <= 0.95 rad/s        d/dt of the unwrapped heading (5, 2)
=========================  =======================  ====================================================

Each check reports its peak (the largest magnitude, signed), the time spent outside the bound and
whether it passed (strictly inside the bound at every sample, as nuPlan's ``within_bound``).

Comfort is what a passenger feels, on a bend as on a straight, so these checks read the absolute
accelerations and yaw (a bend taken at 5 m/s^2 fails ``lat_acceleration`` however cleanly it is
driven, as in nuPlan).

**Settling and weave** (this module's definitions, fixed before any planner was judged by them)
judge how the car returns to its lane, so they read the lateral acceleration *beyond the road's*:
a_y less ``v^2 kappa`` (:func:`road_lateral_acceleration_mps2`), the curvature ``kappa`` of the
ego lane's centre line at the car's foot on it. On a bend a car driving its lane perfectly has
``a_y = v^2 kappa`` (2.5-4.4 m/s^2 on the bundled curves) and would never count as settled; on a
straight road ``kappa`` is 0 and the a_y is the log's. The car is *settled* at a sample when it is
within :data:`SETTLED_OFFSET_M` of its lane's centre line (across the lane) with that a_y below
:data:`SETTLED_AY_MPS2`; ``settling_s`` is the time from which it stays settled to the end of
the run, ``None`` if it is not settled for the last :data:`SETTLED_HOLD_S` (a weave passing
through the band at the last sample has not settled). ``rms_ay_last_3s_mps2`` is the RMS of that
a_y over the last :data:`TAIL_S` of the run. ``offset_crossings_after_return`` counts the sign
changes of the lateral offset (beyond a :data:`CROSSING_DEADBAND_M` dead band, so that numerical
jitter around zero is no crossing) after the car first came back within :data:`SETTLED_OFFSET_M` of
its lane's centre from its largest excursion: a car that swings across its lane after the
obstacle weaves.

**Onset of the manoeuvre**: the avoidance manoeuvre is the excursion towards the passing side
that the car is in when its front reaches the near face of the first obstacle in its lane; it
starts at the last sample before that at which the car was still within :data:`MANOEUVRE_START_M`
of its lane's centre (or on the other side of it). ``manoeuvre_onset_m`` is the distance from the
car's front there to that near face, along the road: positions are arc lengths of the car's and
the obstacle's feet on the ego lane's centre line (the planner's frame), offsets are across it. A
wiggle or weave before the manoeuvre crosses the lane's centre before it, so it cannot set the
onset.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from planner.reference import ReferencePath

#: nuPlan's sampling period of ego states, at which its filters' windows are counted.
NUPLAN_PERIOD_S = 0.1
#: nuPlan's rounding of every filtered signal.
NUPLAN_DECIMALS = 8


@dataclass(frozen=True)
class ComfortCheck:
    """One of nuPlan's comfort checks: its signal's unit and its bounds."""

    name: str
    unit: str
    low: float
    high: float


#: nuPlan's six comfort checks with their published thresholds (``ego_is_comfortable``).
NUPLAN_COMFORT = (
    ComfortCheck("lon_acceleration", "m/s^2", -4.05, 2.40),
    ComfortCheck("lat_acceleration", "m/s^2", -4.89, 4.89),
    ComfortCheck("jerk", "m/s^3", -8.37, 8.37),
    ComfortCheck("lon_jerk", "m/s^3", -4.13, 4.13),
    ComfortCheck("yaw_acceleration", "rad/s^2", -1.93, 1.93),
    ComfortCheck("yaw_rate", "rad/s", -0.95, 0.95),
)

SETTLED_OFFSET_M = 0.2
SETTLED_AY_MPS2 = 0.5
SETTLED_HOLD_S = 1.0
TAIL_S = 3.0
CROSSING_DEADBAND_M = 0.05
MANOEUVRE_START_M = 0.05


def _savgol(values: np.ndarray, window: int, order: int, deriv: int = 0) -> np.ndarray:
    """nuPlan's filter: the window shrinks to the series' length, the result is rounded."""
    from scipy.signal import savgol_filter

    window = min(window, len(values))
    if window <= order:
        return np.full(len(values), np.nan)
    filtered = savgol_filter(values, window_length=window, polyorder=order, deriv=deriv, delta=NUPLAN_PERIOD_S)
    return np.round(filtered, NUPLAN_DECIMALS)


def nuplan_signals(log: pd.DataFrame) -> pd.DataFrame:
    """The six signals nuPlan judges, at its 10 Hz, from a closed-loop log (``t_s``, ``ax_mps2``,
    ``ay_mps2``, ``psi_rad``); body-frame accelerations as nuPlan's ``center_acceleration_2d``."""
    t = log["t_s"].to_numpy()
    grid = np.arange(t[0], t[-1] + 1e-9, NUPLAN_PERIOD_S)
    ax = np.interp(grid, t, log["ax_mps2"].to_numpy())
    ay = np.interp(grid, t, log["ay_mps2"].to_numpy())
    heading = np.interp(grid, t, np.unwrap(log["psi_rad"].to_numpy()))
    ax_smooth, ay_smooth = _savgol(ax, 8, 2), _savgol(ay, 8, 2)
    magnitude = _savgol(np.hypot(ax, ay), 8, 2)
    return pd.DataFrame(
        {
            "t_s": grid,
            "lon_acceleration": ax_smooth,
            "lat_acceleration": ay_smooth,
            "jerk": _savgol(magnitude, 15, 2, deriv=1),
            "lon_jerk": _savgol(ax_smooth, 15, 2, deriv=1),
            "yaw_acceleration": _savgol(heading, 5, 3, deriv=2),
            "yaw_rate": _savgol(heading, 5, 2, deriv=1),
        }
    )


def nuplan_comfort(log: pd.DataFrame) -> dict:
    """Each of :data:`NUPLAN_COMFORT`'s checks on ``log``: ``{name: {peak, time_over_s, passed}}``,
    and ``comfortable`` (all six passed)."""
    signals = nuplan_signals(log)
    checks = {}
    for check in NUPLAN_COMFORT:
        values = signals[check.name].to_numpy()
        outside = (values <= check.low) | (values >= check.high)
        peak = float(values[np.nanargmax(np.abs(values))]) if np.isfinite(values).any() else None
        checks[check.name] = {"peak": peak, "time_over_s": float(outside.sum() * NUPLAN_PERIOD_S), "passed": bool(np.isfinite(values).all() and not outside.any())}
    return {"checks": checks, "comfortable": all(c["passed"] for c in checks.values())}


def road_lateral_acceleration_mps2(frame: ReferencePath, s_m: np.ndarray, speed_mps: np.ndarray) -> np.ndarray:
    """The lateral acceleration the road calls for, ``v^2 kappa(s)``: what a car driving the centre
    line of ``frame`` (the ego lane's, :attr:`planner.scenario.Scenario.frame`) at
    ``speed_mps`` has at the arc lengths ``s_m``, positive to the left (ISO 8855)."""
    return np.asarray(speed_mps, float) ** 2 * frame.curvature_at(s_m)


def settling(t_s: np.ndarray, offset_m: np.ndarray, ay_mps2: np.ndarray) -> dict:
    """Settling time, RMS a_y over the run's tail and the offset's crossings after the return (see
    the module); ``ay_mps2`` is the lateral acceleration beyond the road's (the log's a_y less
    :func:`road_lateral_acceleration_mps2`), ``offset_m`` the offset from the lane's centre line."""
    settled = (np.abs(offset_m) < SETTLED_OFFSET_M) & (np.abs(ay_mps2) < SETTLED_AY_MPS2)
    unsettled = np.flatnonzero(~settled)
    settling_s = 0.0 if not len(unsettled) else float(t_s[unsettled[-1] + 1] - t_s[0]) if unsettled[-1] + 1 < len(t_s) else None
    if settling_s is not None and t_s[-1] - t_s[0] - settling_s < SETTLED_HOLD_S and len(unsettled):
        settling_s = None
    tail = t_s >= t_s[-1] - TAIL_S
    peak = int(np.argmax(np.abs(offset_m)))
    back = np.flatnonzero(np.abs(offset_m[peak:]) < SETTLED_OFFSET_M)
    crossings = 0
    if len(back):
        after = offset_m[peak + back[0] :]
        signs = np.sign(after[np.abs(after) > CROSSING_DEADBAND_M])
        crossings = int(np.count_nonzero(np.diff(signs)))
    return {
        "settling_s": settling_s,
        "rms_ay_last_3s_mps2": float(np.sqrt(np.mean(ay_mps2[tail] ** 2))),
        "offset_crossings_after_return": crossings,
        "returned": bool(len(back)),
    }


def manoeuvre_onset_m(x_m: np.ndarray, offset_m: np.ndarray, side: float, near_face_x_m: float, front_overhang_m: float) -> float | None:
    """Distance from the car's front to the obstacle's near face where the avoidance manoeuvre
    began (see the module); ``None`` when the car never moved towards ``side`` before passing it.
    ``x_m`` and ``near_face_x_m`` are along the road (arc lengths on the ego lane's centre line),
    ``offset_m`` across it."""
    before = np.flatnonzero(x_m + front_overhang_m <= near_face_x_m)
    if not len(before):
        return None
    towards = side * offset_m[: before[-1] + 1]
    if towards[-1] <= MANOEUVRE_START_M:
        return None
    centred = np.flatnonzero(towards <= MANOEUVRE_START_M)
    start = int(centred[-1]) if len(centred) else 0
    return float(near_face_x_m - (x_m[start] + front_overhang_m))


#: The judges' figures each result table and sweep record carries, with their column types.
JUDGE_COLUMNS = {
    "comfortable": "boolean",
    "comfort_failed": "string",
    "settling_s": "float64",
    "rms_ay_last_3s_mps2": "float64",
    "offset_crossings_after_return": "Int64",
    "manoeuvre_onset_m": "float64",
}


def judge_metrics(summary: dict) -> dict:
    """A closed loop's judges as flat figures (:data:`JUDGE_COLUMNS`), from its summary's ``judges``."""
    judged = summary["judges"]
    failed = [name for name, check in judged["nuplan"]["checks"].items() if not check["passed"]]
    return {
        "comfortable": judged["nuplan"]["comfortable"],
        "comfort_failed": ", ".join(failed),
        "settling_s": judged["settling_s"],
        "rms_ay_last_3s_mps2": judged["rms_ay_last_3s_mps2"],
        "offset_crossings_after_return": judged["offset_crossings_after_return"],
        "manoeuvre_onset_m": judged["manoeuvre_onset_m"],
    }
