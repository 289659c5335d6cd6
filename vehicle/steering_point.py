"""The last points to steer: how far before an obstacle steering must begin.

Psychological: from the paper's field test, 7.67, 8.65, 15.27 and 18.15 m before the obstacle at
10, 30, 60 and 80 km/h, measured from the vehicle's front to the obstacle's near face. Between the
measured speeds the distance is interpolated linearly in speed. Outside 10-80 km/h nothing was
measured, so asking is an error rather than an extrapolation.

Physical: from kinematics, the distance covered while reacting plus while moving sideways by the
offset the obstacle demands at the largest lateral acceleration, ``v t_r + v sqrt(2 dy / a_max)``.

A planner must start steering no later than the larger of the two (:func:`required_onset_m`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from schemas.units import KMH

#: The paper's table: speed (m/s) -> psychological last point to steer (m).
PSYCHOLOGICAL_LAST_POINT_TO_STEER_M = {10 * KMH: 7.67, 30 * KMH: 8.65, 60 * KMH: 15.27, 80 * KMH: 18.15}


def psychological_last_point_to_steer_m(speed_mps: float) -> float:
    """Distance before the obstacle (front to near face) at which drivers feel they must steer."""
    speeds = np.array(list(PSYCHOLOGICAL_LAST_POINT_TO_STEER_M))
    tolerance = 1e-9
    if not speeds[0] - tolerance <= speed_mps <= speeds[-1] + tolerance:
        raise ValueError(f"the psychological last point to steer is known for 10-80 km/h only, not {speed_mps * 3.6:.1f} km/h")
    return float(np.interp(speed_mps, speeds, list(PSYCHOLOGICAL_LAST_POINT_TO_STEER_M.values())))


@dataclass(frozen=True)
class PhysicalLimits:
    """What the physical last point to steer assumes.

    Attributes
    ----------
    max_lateral_acceleration_mps2 : float
        The largest lateral acceleration of the avoidance (8 m/s^2: about 0.8 of a dry road's
        grip, the same limit the simulated drivers plan within).
    reaction_time_s : float
        Time from the decision to steering: a planner's replanning period plus the actuator's lag.
    clearance_m : float
        Lateral clearance wanted between ego and obstacle.
    """

    max_lateral_acceleration_mps2: float = 8.0
    reaction_time_s: float = 0.2
    clearance_m: float = 0.3

    def __post_init__(self):
        if self.max_lateral_acceleration_mps2 <= 0 or self.reaction_time_s < 0 or self.clearance_m < 0:
            raise ValueError("max_lateral_acceleration_mps2 must be > 0, reaction_time_s and clearance_m >= 0")


def lateral_offset_needed_m(obstacle_y_m: float, obstacle_width_m: float, ego_y_m: float, ego_width_m: float, clearance_m: float) -> float:
    """How far the ego must move sideways to pass the obstacle with ``clearance_m`` (0 if it already does)."""
    overlap = (obstacle_width_m + ego_width_m) / 2 + clearance_m - abs(obstacle_y_m - ego_y_m)
    return max(0.0, overlap)


def physical_last_point_to_steer_m(speed_mps: float, lateral_offset_m: float, limits: PhysicalLimits = PhysicalLimits()) -> float:
    """``v t_r + v sqrt(2 dy / a_max)``: the latest point from which the offset can still be reached."""
    return speed_mps * limits.reaction_time_s + speed_mps * math.sqrt(2 * max(lateral_offset_m, 0.0) / limits.max_lateral_acceleration_mps2)


def required_onset_m(speed_mps: float, lateral_offset_m: float, limits: PhysicalLimits = PhysicalLimits()) -> float:
    """Steering must begin at least this far before the obstacle: the larger last point to steer."""
    return max(psychological_last_point_to_steer_m(speed_mps), physical_last_point_to_steer_m(speed_mps, lateral_offset_m, limits))
