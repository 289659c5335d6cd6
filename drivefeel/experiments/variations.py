"""Table 3 with uncertainty: planners A and B on the same variations of a scenario, judge by judge.

One A/B pair on one scenario says little: a planner's result moves with where the obstacle stands
and how fast the car comes. :func:`variations` draws variations of a scenario (obstacles along and
across the road, on a bend round it; the ego's speed); A and B drive each, and :func:`paired_table` gives, for every
judge of :mod:`drivefeel.experiments.judges` and the safety figures, the mean of A, of B and of the
paired differences B - A with a percentile-bootstrap interval over the variations. Which way is
better is fixed per judge in :data:`JUDGED` before any result is seen; a verdict is only given
where the interval excludes zero.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pandas as pd

from planner.reference import ReferencePath
from planner.scenario import Scenario, StaticObstacle, Trajectory
from schemas.labels import GENTLER_THAN_DOMAIN, OUT_OF_DOMAIN
from schemas.units import KMH
from vehicle.steering_point import PSYCHOLOGICAL_LAST_POINT_TO_STEER_M

#: The figures compared, with the better direction: -1 lower is better, +1 higher is better,
#: 0 neither (reported, never judged).
JUDGED = {
    "collision": -1,
    "left_road": -1,
    "comfortable": +1,
    "nuplan_lat_acceleration_peak": -1,
    "nuplan_jerk_peak": -1,
    "nuplan_yaw_rate_peak": -1,
    "settling_s": -1,
    "rms_ay_last_3s_mps2": -1,
    "offset_crossings_after_return": -1,
    "min_clearance_m": +1,
    "manoeuvre_onset_m": 0,
    "good_share": +1,
    "poor_share": -1,
    "gentler_than_domain_share": 0,
    "out_of_domain_share": 0,
}
#: Fewer pairs than this give no verdict: a percentile bootstrap over two or three pairs says nothing.
MIN_PAIRS = 5


def variations(scenario: Scenario, count: int, seed: int, obstacle_shift_m: float, obstacle_offset_m: float, speed_delta_kmh: float) -> list[Scenario]:
    """``count`` variations of ``scenario``: each obstacle moved along and across the road and the
    ego's speed changed, each by a uniform draw within the given reach (all obstacles move together,
    so a double obstacle keeps its spacing). The speed stays within the paper's 10-80 km/h, where
    the psychological last point to steer is known (the 10 km/h scenario varies upwards only).

    Along and across are the road's: arc length and offset in the frame of the ego lane's centre
    line (:attr:`planner.scenario.Scenario.frame`, the planner's), so on a bend an
    obstacle moves round the curve and keeps its heading relative to the road (its true outline,
    where it has one, turned and moved with it); on a straight road along x this is x and y. A
    moving obstacle is moved along the road only, pose by pose at the same times (its trajectory
    moved by the same arc length, each pose keeping its offset and its heading relative to the
    road): it keeps to its lane and its timetable, so it passes each station earlier or later by
    the shift over its speed; the offset, a parked obstacle's, is not drawn for it."""
    rng = np.random.default_rng(seed)
    frame = scenario.frame
    found = []
    for i in range(count):
        along, across, dv = rng.uniform(-1, 1, size=3) * (obstacle_shift_m, obstacle_offset_m, speed_delta_kmh * KMH)
        obstacles = tuple(_moved_obstacle(frame, o, along, across) for o in scenario.obstacles)
        moving = tuple(dataclasses.replace(o, trajectory=_moved_trajectory(frame, o.trajectory, along)) for o in scenario.moving)
        ego = dataclasses.replace(scenario.ego, speed_mps=float(np.clip(scenario.ego.speed_mps + dv, min(PSYCHOLOGICAL_LAST_POINT_TO_STEER_M), max(PSYCHOLOGICAL_LAST_POINT_TO_STEER_M))))
        found.append(dataclasses.replace(scenario, obstacles=obstacles, moving=moving, ego=ego, name=scenario.name))
    return found


def _moved_poses(frame: ReferencePath, x_m, y_m, psi_rad, along_m: float, across_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Poses moved ``along_m`` along ``frame`` and ``across_m`` across it, each keeping its heading
    relative to the frame's tangent."""
    s, d = frame.to_frenet(x_m, y_m)
    x, y = frame.to_cartesian(s + along_m, d + across_m)
    return x, y, np.asarray(psi_rad, float) + frame.heading_at(s + along_m) - frame.heading_at(s)


def _moved_obstacle(frame: ReferencePath, obstacle: StaticObstacle, along_m: float, across_m: float) -> StaticObstacle:
    """``obstacle`` moved along and across the road (:func:`_moved_poses`), its outline with it, rigidly."""
    x, y, psi = (float(v) for v in _moved_poses(frame, obstacle.x_m, obstacle.y_m, obstacle.psi_rad, along_m, across_m))
    outline = obstacle.outline_xy_m
    if outline is not None:
        turn = psi - obstacle.psi_rad
        dx, dy = (np.asarray(outline, float) - (obstacle.x_m, obstacle.y_m)).T
        outline = tuple(zip((x + dx * math.cos(turn) - dy * math.sin(turn)).tolist(), (y + dx * math.sin(turn) + dy * math.cos(turn)).tolist()))
    return dataclasses.replace(obstacle, x_m=x, y_m=y, psi_rad=psi, outline_xy_m=outline)


def _moved_trajectory(frame: ReferencePath, trajectory: Trajectory, along_m: float) -> Trajectory:
    """``trajectory``'s poses moved ``along_m`` along the road at the same times (:func:`_moved_poses`)."""
    x, y, psi = _moved_poses(frame, trajectory.x_m, trajectory.y_m, trajectory.psi_rad, along_m, 0.0)
    return Trajectory(trajectory.t_s, tuple(x.tolist()), tuple(y.tolist()), tuple(psi.tolist()))


def judged_figures(summary: dict, labels: np.ndarray | None) -> dict:
    """One closed loop's figures of :data:`JUDGED` (label shares only where ``labels`` are given)."""
    judges = summary["judges"]
    checks = judges["nuplan"]["checks"]
    figures = {
        "collision": float(summary["collision"]),
        "left_road": float(summary["left_road"]),
        "comfortable": float(judges["nuplan"]["comfortable"]),
        "nuplan_lat_acceleration_peak": abs(checks["lat_acceleration"]["peak"]),
        "nuplan_jerk_peak": abs(checks["jerk"]["peak"]),
        "nuplan_yaw_rate_peak": abs(checks["yaw_rate"]["peak"]),
        "settling_s": judges["settling_s"],
        "rms_ay_last_3s_mps2": judges["rms_ay_last_3s_mps2"],
        "offset_crossings_after_return": float(judges["offset_crossings_after_return"]),
        "min_clearance_m": summary["min_clearance_m"],
        "manoeuvre_onset_m": judges["manoeuvre_onset_m"],
    }
    if labels is not None and len(labels):
        figures |= {"good_share": float(np.mean(labels == "good")), "poor_share": float(np.mean(labels == "poor")), "gentler_than_domain_share": float(np.mean(labels == GENTLER_THAN_DOMAIN)), "out_of_domain_share": float(np.mean(labels == OUT_OF_DOMAIN))}
    return {k: (np.nan if v is None else float(v)) for k, v in figures.items()}


def paired_table(scenario: str, a: list[dict], b: list[dict], confidence: float, bootstrap: int, seed: int) -> pd.DataFrame:
    """Judge by judge, A's and B's means over the variations and the paired difference B - A with
    its percentile-bootstrap interval; ``verdict`` says "B better" or "B worse" where the interval
    excludes zero in a judged direction, else "no difference shown". A pair where either run has no
    value (never settled, never moved aside) is left out of that judge, and ``n`` counts the rest;
    ``unsettled_a``/``unsettled_b`` of the settling judge count such runs."""
    rng = np.random.default_rng(seed)
    rows = []
    tail = 100 * (1 - confidence) / 2
    for judge, direction in JUDGED.items():
        va = np.array([r.get(judge, np.nan) for r in a], float)
        vb = np.array([r.get(judge, np.nan) for r in b], float)
        both = np.isfinite(va) & np.isfinite(vb)
        diff = vb[both] - va[both]
        row = {"scenario": scenario, "judge": judge, "n": int(both.sum()), "missing_a": int((~np.isfinite(va)).sum()), "missing_b": int((~np.isfinite(vb)).sum())}
        if len(diff):
            means = diff[rng.integers(0, len(diff), size=(bootstrap, len(diff)))].mean(axis=1)
            low, high = np.percentile(means, [tail, 100 - tail])
            row |= {"mean_a": float(va[both].mean()), "mean_b": float(vb[both].mean()), "mean_diff": float(diff.mean()), "diff_low": float(low), "diff_high": float(high)}
            better = direction * low > 0 if direction > 0 else direction * high > 0
            worse = direction * high < 0 if direction > 0 else direction * low < 0
            row["verdict"] = "-" if direction == 0 else f"too few pairs (< {MIN_PAIRS})" if len(diff) < MIN_PAIRS else "B better" if better else "B worse" if worse else "no difference shown"
        else:
            row |= {"mean_a": np.nan, "mean_b": np.nan, "mean_diff": np.nan, "diff_low": np.nan, "diff_high": np.nan, "verdict": "-"}
        rows.append(row)
    return pd.DataFrame(rows)
