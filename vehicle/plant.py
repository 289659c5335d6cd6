"""The plant: CommonRoad's nonlinear vehicle models with a steering actuator and a speed holder.

This is the "real car" that human-driver simulations and planner evaluations run on, in the role
CarSim plays in the paper. It shares nothing with any controller's prediction model but the
vehicle's parameters.

- ``model="mb"`` (default): CommonRoad's multi-body model ``vehicle_dynamics_mb`` (29 states: sprung
  and unsprung masses, suspension, Pacejka tyres, wheel spin).
- ``model="st"``: CommonRoad's single-track model ``vehicle_dynamics_st`` (7 states, linear tyres
  with load transfer), much faster.

CommonRoad's lateral tyre formula multiplies the constant horizontal and vertical shifts
(``p_hy1``, ``p_vy1``: conicity and ply steer) by ``sign(camber)``, so they flip each time the
camber crosses zero. On a straight road that switch feeds back through the body roll and the
multi-body car weaves at 1.6 Hz with +-0.3 m/s^2 of lateral acceleration and no steering at all.
The plant sets those two shifts to zero (the camber-proportional terms stay); the weave falls to
1e-3 m/s^2.

Integration is classic fourth-order Runge-Kutta with a fixed step. The step is the smaller of
``max_step_s`` and ``stability_fraction`` of RK4's stability bound (2.78 / |lambda|) for the model's
stiffest mode at the lowest speed of the run: the wheel-spin mode of the multi-body model,
lambda = R_w^2 * k_x * F_z / (I_w * v), which stiffens as speed falls, or the lateral mode of the
single-track model, lambda = (Cf + Cr) / (m v) + (lf^2 Cf + lr^2 Cr) / (Iz v).

Inputs: a road-wheel steering command, followed by a first-order lag with a rate limit (the
actuator); and a target speed, held by a PI controller on the longitudinal acceleration input, since
both field tests and the planner's manoeuvres are steering-only at constant speed.

Outputs: what a logger sees, in SI units and ISO 8855 axes (:data:`LOGGED_SIGNALS`), plus the
ground truth a logger cannot see (:data:`TRUTH_SIGNALS`). Accelerations are those of the body
(the sprung mass for ``mb``) in its own axes, ``a_y = dv_y/dt + r v_x``, not ``v r``.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Callable, Literal

import numpy as np
import pandas as pd

from vehicle.params import VehicleParams

LOGGED_SIGNALS = ("t_s", "vx_mps", "ay_mps2", "yaw_rate_radps", "x_m", "y_m", "psi_rad", "ax_mps2", "steer_rad")
TRUTH_SIGNALS = ("vy_mps", "sideslip_rad", "steer_cmd_rad")

RK4_STABILITY_BOUND = 2.78  # |h lambda| on the negative real axis
#: The plant's models are singular at standstill; it runs above this speed.
MIN_SPEED_MPS = 0.5


@dataclass(frozen=True)
class PlantSettings:
    """How the plant is built and integrated.

    Attributes
    ----------
    model : {"mb", "st"}
        CommonRoad multi-body (high fidelity) or single-track (fast) model.
    max_step_s : float
        Upper bound of the RK4 step.
    stability_fraction : float
        Fraction of RK4's stability bound used for the stiffest mode.
    steer_lag_s : float
        Time constant of the steering actuator's first-order lag.
    steer_rate_limit_radps : float or None
        The actuator's road-wheel rate limit; ``None`` takes the vehicle's
        (``VehicleParams.max_steer_rate_radps``, 0.4 rad/s for CommonRoad's sets). A human at the
        wheel is not bound by a steering motor's limit, so the field-test simulator sets its own.
    speed_kp_1ps, speed_ki_1ps2 : float
        Gains of the speed-holding PI controller (acceleration per speed error, per its integral).
    """

    model: Literal["mb", "st"] = "mb"
    max_step_s: float = 0.002
    stability_fraction: float = 0.5
    steer_lag_s: float = 0.05
    steer_rate_limit_radps: float | None = None
    speed_kp_1ps: float = 1.0
    speed_ki_1ps2: float = 0.2


def _mb_dynamics():
    from vehiclemodels.vehicle_dynamics_mb import vehicle_dynamics_mb

    return vehicle_dynamics_mb


def _st_dynamics():
    from vehiclemodels.vehicle_dynamics_st import vehicle_dynamics_st

    return vehicle_dynamics_st


class Plant:
    """One vehicle on the plane, driven by steering commands at a held speed.

    Parameters
    ----------
    vehicle : VehicleParams
        The vehicle; the plant runs on ``vehicle.commonroad()``.
    settings : PlantSettings
        Model and integration.
    speed_mps : float
        Initial (and, until changed, target) speed, driving straight ahead.
    x_m, y_m, psi_rad : float
        Initial position of the centre of gravity and heading.
    min_speed_mps : float, optional
        The lowest speed the run will see, for the step size; default the initial speed. When
        the car slows below the speed the step was sized for (a braking fallback), the step
        shrinks to suit the new speed.
    """

    def __init__(self, vehicle: VehicleParams, settings: PlantSettings = PlantSettings(), *, speed_mps: float, x_m: float = 0.0, y_m: float = 0.0, psi_rad: float = 0.0, min_speed_mps: float | None = None):
        if settings.model not in ("mb", "st"):
            raise ValueError(f"unknown plant model {settings.model!r}; known: mb, st")
        if speed_mps <= MIN_SPEED_MPS:
            raise ValueError(f"the plant needs a speed above {MIN_SPEED_MPS} m/s, got {speed_mps}")
        self.vehicle = vehicle
        self.settings = settings
        self._p = vehicle.commonroad()
        if settings.steer_rate_limit_radps is not None:
            limit = settings.steer_rate_limit_radps
            self._p = dataclasses.replace(self._p, steering=dataclasses.replace(self._p.steering, v_max=limit, v_min=-limit))
        core = [x_m, y_m, 0.0, speed_mps, psi_rad, 0.0, 0.0]
        if settings.model == "mb":
            from vehiclemodels.init_mb import init_mb

            self._p = dataclasses.replace(self._p, tire=dataclasses.replace(self._p.tire, p_hy1=0.0, p_vy1=0.0))

            self._f = _mb_dynamics()
            self._x = [float(v) for v in init_mb(core, self._p)]
        else:
            self._f = _st_dynamics()
            self._x = [float(v) for v in core]
        self._sized_for_mps = min_speed_mps or speed_mps
        self.step_s = self._step_for(self._sized_for_mps)
        self.t_s = 0.0
        self.target_speed_mps = speed_mps
        self.steer_cmd_rad = 0.0
        self.acceleration_cmd_mps2: float | None = None
        self._speed_error_integral = 0.0

    @property
    def steer_rate_limit_radps(self) -> float:
        return self._p.steering.v_max

    def _step_for(self, speed_mps: float) -> float:
        return min(self.settings.max_step_s, self.settings.stability_fraction * RK4_STABILITY_BOUND / self._stiffest_mode_1ps(speed_mps))

    def _stiffest_mode_1ps(self, speed_mps: float) -> float:
        p, g = self._p, 9.81
        if self.settings.model == "mb":
            wheel_load_n = (p.m_s * g * max(p.a, p.b) / (p.a + p.b) + max(p.m_uf, p.m_ur) * g) / 2
            return p.R_w**2 * p.tire.p_kx1 * wheel_load_n / (p.I_y_w * speed_mps)
        v = self.vehicle
        cf, cr = v.cornering_stiffness_front_npr, v.cornering_stiffness_rear_npr
        lf, lr = v.cog_to_front_axle_m, v.cog_to_rear_axle_m
        return (cf + cr) / (v.mass_kg * speed_mps) + (lf**2 * cf + lr**2 * cr) / (v.yaw_inertia_kgm2 * speed_mps)

    def _vx(self, x) -> float:
        return x[3] if self.settings.model == "mb" else x[3] * math.cos(x[6])

    def _inputs(self, x) -> tuple[float, float]:
        """Steering velocity from the actuator, acceleration from the speed holder."""
        limit = self.steer_rate_limit_radps
        steer_rate = min(limit, max(-limit, (self.steer_cmd_rad - x[2]) / self.settings.steer_lag_s))
        if self.acceleration_cmd_mps2 is not None:
            return steer_rate, self.acceleration_cmd_mps2
        error = self.target_speed_mps - self._vx(x)
        accel = self.settings.speed_kp_1ps * error + self.settings.speed_ki_1ps2 * self._speed_error_integral
        return steer_rate, accel

    def advance(self, steer_cmd_rad: float, duration_s: float, target_speed_mps: float | None = None, acceleration_mps2: float | None = None) -> None:
        """Hold ``steer_cmd_rad`` (and the target speed) for ``duration_s``, integrating with RK4.

        ``acceleration_mps2`` commands the longitudinal acceleration directly instead of the speed
        holder (a braking manoeuvre); once given, it holds until a target speed is given again.
        """
        self.steer_cmd_rad = float(steer_cmd_rad)
        if target_speed_mps is not None:
            self.target_speed_mps = float(target_speed_mps)
            self.acceleration_cmd_mps2 = None
        if acceleration_mps2 is not None:
            self.acceleration_cmd_mps2 = float(acceleration_mps2)
        speed = self._vx(self._x)
        if speed < self._sized_for_mps:  # slower than the step was sized for (braking): shrink it
            self._sized_for_mps = max(speed, MIN_SPEED_MPS)
            self.step_s = self._step_for(self._sized_for_mps)
        n = max(1, math.ceil(duration_s / self.step_s - 1e-9))
        h = duration_s / n
        f, p = self._f, self._p
        x = self._x
        for _ in range(n):
            u = self._inputs(x)
            k1 = f(list(x), u, p)
            k2 = f([a + 0.5 * h * b for a, b in zip(x, k1)], u, p)
            k3 = f([a + 0.5 * h * b for a, b in zip(x, k2)], u, p)
            k4 = f([a + h * b for a, b in zip(x, k3)], u, p)
            x = [a + h / 6.0 * (b1 + 2.0 * b2 + 2.0 * b3 + b4) for a, b1, b2, b3, b4 in zip(x, k1, k2, k3, k4)]
            if self.acceleration_cmd_mps2 is None:
                self._speed_error_integral += h * (self.target_speed_mps - self._vx(x))
        if not all(math.isfinite(v) for v in x):
            raise FloatingPointError(f"the {self.settings.model} plant diverged at t = {self.t_s:.3f} s (step {h:.2e} s)")
        self._x = x
        self.t_s += duration_s

    def measure(self) -> dict[str, float]:
        """The logged signals and the ground truth at the current time."""
        x = self._x
        u = self._inputs(x)
        dx = self._f(list(x), u, self._p)
        r = x[5]
        if self.settings.model == "mb":
            vx, vy = x[3], x[10]
            ax, ay = dx[3] - r * vy, dx[10] + r * vx
        else:
            v, beta = x[3], x[6]
            vx, vy = v * math.cos(beta), v * math.sin(beta)
            course_rate = dx[6] + r
            ax = dx[3] * math.cos(beta) - v * course_rate * math.sin(beta)
            ay = dx[3] * math.sin(beta) + v * course_rate * math.cos(beta)
        return {
            "t_s": self.t_s,
            "vx_mps": vx,
            "ay_mps2": ay,
            "yaw_rate_radps": r,
            "x_m": x[0],
            "y_m": x[1],
            "psi_rad": x[4],
            "ax_mps2": ax,
            "steer_rad": x[2],
            "vy_mps": vy,
            "sideslip_rad": math.atan2(vy, vx),
            "steer_cmd_rad": self.steer_cmd_rad,
        }


#: A steering policy: given the latest measurement, the road-wheel angle to command next.
SteeringPolicy = Callable[[dict[str, float]], float]


def run(plant: Plant, policy: SteeringPolicy, duration_s: float, period_s: float = 0.01) -> pd.DataFrame:
    """Close the loop for ``duration_s``: measure, ask ``policy``, hold its command for ``period_s``.

    Returns one row per period (the first at t = 0) with :data:`LOGGED_SIGNALS` and
    :data:`TRUTH_SIGNALS`.
    """
    steps = int(round(duration_s / period_s))
    rows = []
    for _ in range(steps + 1):
        measurement = plant.measure()
        rows.append(measurement)
        if len(rows) <= steps:
            plant.advance(policy(measurement), period_s)
    frame = pd.DataFrame(rows, columns=[*LOGGED_SIGNALS, *TRUTH_SIGNALS])
    frame["t_s"] = np.arange(steps + 1) * period_s
    return frame
