"""The canonical signals: names that carry their SI unit, ISO 8855 axes (x forward, y left, z up)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Signal:
    """A canonical signal: its name, its physical dimension and whether every run must have it."""

    name: str
    dimension: str
    required: bool
    description: str


SIGNALS: dict[str, Signal] = {
    s.name: s
    for s in (
        Signal("t_s", "time", True, "time since the start of the log"),
        Signal("vx_mps", "speed", True, "longitudinal speed"),
        Signal("ay_mps2", "acceleration", True, "lateral acceleration (measured, positive left)"),
        Signal("yaw_rate_radps", "angular_rate", True, "yaw rate (positive counter-clockwise)"),
        Signal("x_m", "length", False, "position east/forward in the track frame"),
        Signal("y_m", "length", False, "position north/left in the track frame"),
        Signal("psi_rad", "angle", False, "heading (yaw angle)"),
        Signal("ax_mps2", "acceleration", False, "longitudinal acceleration"),
        Signal("az_mps2", "acceleration", False, "vertical acceleration (measured specific force, positive up: +g at rest)"),
        Signal("roll_rad", "angle", False, "body roll angle to the horizontal (positive right side down)"),
        Signal("pitch_rad", "angle", False, "body pitch angle to the horizontal (positive nose down)"),
        Signal("steer_rad", "angle", False, "road-wheel steering angle (positive left)"),
        Signal("steering_wheel_rad", "angle", False, "steering-wheel angle (positive left)"),
    )
}

REQUIRED_SIGNALS: tuple[str, ...] = tuple(s.name for s in SIGNALS.values() if s.required)

#: The five indices (the paper's: speed, lateral acceleration, yaw rate, lateral jerk, yaw
#: acceleration), in the order the classifiers take them. The per-sample columns of the store's
#: samples and the run-level columns of ``runs.parquet`` carry these names.
INDEX_COLUMNS = ("vx_mps", "ay_mps2", "yaw_rate_radps", "lateral_jerk_mps3", "yaw_acc_radps2")
#: The four lateral indices: a manoeuvre's peaks of them are what the confidence cost must never reward.
LATERAL_INDICES = INDEX_COLUMNS[1:]
