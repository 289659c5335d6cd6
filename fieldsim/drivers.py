"""Simulated human drivers and the two field tests they drive on the plant.

A driver is a preview steering controller (pure pursuit on a path, with a personal gain, look-ahead
and reaction delay, plus small random corrections) and a set of tolerances. The turning test gives
them a curve and lets them pick the speed; the obstacle-avoidance test gives them the speed and an
obstacle in their lane, and they choose when and how hard to change lanes.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np
import pandas as pd
import shapely

from fieldsim.settings import Population, TestDesign
from vehicle import curves, footprint
from vehicle.params import VehicleParams
from vehicle.plant import Plant, PlantSettings, run
from vehicle.steering_point import psychological_last_point_to_steer_m

PERIOD_S = 0.01  # the driver acts (and the plant is sampled) at the logger's 100 Hz


@dataclass(frozen=True)
class DriverProfile:
    """One simulated driver (all draws of :func:`sample_drivers`)."""

    driver_id: str
    boldness: float
    lateral_acceleration_tolerance_mps2: float
    lateral_jerk_tolerance_mps3: float
    yaw_rate_tolerance_radps: float
    yaw_acceleration_tolerance_radps2: float
    preview_time_s: float
    steering_gain: float
    reaction_delay_s: float
    steering_noise_curvature_1pm: float
    own_last_point_factor: float
    lane_change_time_s: float
    clearance_margin_m: float
    return_margin_m: float

    def own_last_point_to_steer_m(self, speed_mps: float) -> float:
        """Where this driver feels they must steer at the latest (front to obstacle)."""
        return psychological_last_point_to_steer_m(speed_mps) * self.own_last_point_factor


def sample_drivers(n: int, population: Population, rng: np.random.Generator) -> list[DriverProfile]:
    """``n`` drivers ``d01``, ``d02``, … drawn from ``population``."""

    def between(bounds, position):
        low, high = bounds
        return low + (high - low) * position

    drivers = []
    for i in range(n):
        boldness = rng.uniform()

        def tolerance(bounds):
            return between(bounds, float(np.clip(boldness + rng.normal(0, population.tolerance_scatter), 0, 1)))

        drivers.append(
            DriverProfile(
                driver_id=f"d{i + 1:02d}",
                boldness=boldness,
                lateral_acceleration_tolerance_mps2=tolerance(population.lateral_acceleration_tolerance_mps2),
                lateral_jerk_tolerance_mps3=tolerance(population.lateral_jerk_tolerance_mps3),
                yaw_rate_tolerance_radps=tolerance(population.yaw_rate_tolerance_radps),
                yaw_acceleration_tolerance_radps2=tolerance(population.yaw_acceleration_tolerance_radps2),
                preview_time_s=between(population.preview_time_s, rng.uniform()),
                steering_gain=between(population.steering_gain, rng.uniform()),
                reaction_delay_s=between(population.reaction_delay_s, rng.uniform()),
                steering_noise_curvature_1pm=between(population.steering_noise_curvature_1pm, rng.uniform()),
                # bolder drivers feel they can leave it later
                own_last_point_factor=math.exp(population.own_last_point_factor_sd * (rng.normal() - 2.0 * (boldness - 0.5))),
                lane_change_time_s=between(population.lane_change_time_s, 1.0 - boldness * rng.uniform()),
                clearance_margin_m=between(population.clearance_margin_m, rng.uniform()),
                return_margin_m=between(population.return_margin_m, rng.uniform()),
            )
        )
    return drivers


class Path:
    """A reference path as a dense polyline with its curvature, for a preview driver."""

    WINDOW = 400  # samples searched ahead of the last nearest point (the car moves far less per step)

    def __init__(self, x_m: np.ndarray, y_m: np.ndarray, curvature_1pm: np.ndarray):
        self.x, self.y, self.curvature = (np.asarray(v, float) for v in (x_m, y_m, curvature_1pm))
        self.s = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(self.x), np.diff(self.y)))])
        self.heading = np.unwrap(np.arctan2(np.gradient(self.y), np.gradient(self.x)))
        self._hint: int | None = None

    @classmethod
    def from_curvature(cls, curvature_1pm: np.ndarray, step_m: float, x0_m: float = 0.0) -> "Path":
        """Integrate heading and position along a curvature profile sampled every ``step_m``, from (x0, 0) heading +x (:func:`vehicle.curves.integrate`)."""
        x, y, _ = curves.integrate(curvature_1pm, step_m, x0_m=x0_m)
        return cls(x, y, curvature_1pm)

    @classmethod
    def lateral_profile(cls, x_m: np.ndarray, y_m: np.ndarray) -> "Path":
        """A path given as y(x) along the x axis, curvature from its derivatives."""
        dy, d2y = np.gradient(y_m, x_m), np.gradient(np.gradient(y_m, x_m), x_m)
        return cls(x_m, y_m, d2y / (1 + dy**2) ** 1.5)

    def errors(self, x: float, y: float, psi: float) -> tuple[float, float, float]:
        """Arc length of the car's projection on the path, lateral offset of the path from the car
        (positive when the path is to the car's left), and heading error (path minus car)."""
        lo, hi = (0, len(self.s)) if self._hint is None else (self._hint, min(len(self.s), self._hint + self.WINDOW))
        i = lo + int(np.argmin((self.x[lo:hi] - x) ** 2 + (self.y[lo:hi] - y) ** 2))
        self._hint = i
        heading = self.heading[i]
        dx, dy = x - self.x[i], y - self.y[i]
        along = dx * math.cos(heading) + dy * math.sin(heading)
        offset = -dx * math.sin(heading) + dy * math.cos(heading)
        heading_error = (float(np.interp(self.s[i] + along, self.s, self.heading)) - psi + math.pi) % (2 * math.pi) - math.pi
        return float(self.s[i] + along), -offset, heading_error

    def curvature_at(self, s_m: float) -> float:
        return float(np.interp(s_m, self.s, self.curvature))


class PreviewDriver:
    """A two-level preview steering controller (anticipatory and compensatory, after Donges).

    Anticipation: the road-wheel angle the path's curvature needs, looked up as far ahead as the
    driver's reaction delay, the steering's lag and the tyres' force build-up carry the car, times
    the driver's gain (a gain
    above 1 oversteers the plan). Compensation: lateral and heading errors, fed back with a
    bandwidth of one over the driver's preview time (damping 0.7). The sum reaches the steering
    after the reaction delay, with small correlated random corrections on top.
    """

    NOISE_CORRELATION_S = 0.5
    DAMPING = 0.7

    def __init__(self, driver: DriverProfile, vehicle: VehicleParams, speed_mps: float, path: Path, steer_lag_s: float, rng: np.random.Generator):
        self.driver, self.path, self.rng = driver, path, rng
        self.wheelbase = vehicle.wheelbase_m
        self.max_steer = vehicle.max_steer_rad
        # look ahead by what delays the car's response: reaction, steering lag, and the build-up of
        # the tyres' side force (m v / (Cf + Cr), the lateral time constant of the bicycle)
        build_up_s = vehicle.mass_kg * speed_mps / (vehicle.cornering_stiffness_front_npr + vehicle.cornering_stiffness_rear_npr)
        self.anticipation_m = speed_mps * (driver.reaction_delay_s + steer_lag_s + build_up_s)
        natural = 1.0 / driver.preview_time_s
        self.lateral_gain = self.wheelbase * natural**2 / speed_mps**2
        self.heading_gain = 2 * self.DAMPING * natural * self.wheelbase / speed_mps
        self.pending = deque([0.0] * int(round(driver.reaction_delay_s / PERIOD_S)))
        self.noise = 0.0
        self.noise_decay = math.exp(-PERIOD_S / self.NOISE_CORRELATION_S)
        self.noise_sd = driver.steering_noise_curvature_1pm * self.wheelbase

    def __call__(self, m: dict[str, float]) -> float:
        s, lateral_error, heading_error = self.path.errors(m["x_m"], m["y_m"], m["psi_rad"])
        anticipation = self.driver.steering_gain * self.wheelbase * self.path.curvature_at(s + self.anticipation_m)
        compensation = self.lateral_gain * lateral_error + self.heading_gain * heading_error
        self.noise = self.noise_decay * self.noise + math.sqrt(1 - self.noise_decay**2) * self.noise_sd * self.rng.normal()
        self.pending.append(anticipation + compensation + self.noise)
        return float(np.clip(self.pending.popleft(), -self.max_steer, self.max_steer))


@dataclass
class SimulatedRun:
    """A run's ground truth: the plant's signals and what the driver experienced and did."""

    test: str
    target_speed_mps: float
    truth: pd.DataFrame
    geometry: dict[str, float]
    onset_distance_m: float | None
    own_last_point_to_steer_m: float | None
    min_obstacle_clearance_m: float | None
    min_road_margin_m: float


PATH_STEP_M = 0.05


def turning_run(driver: DriverProfile, vehicle: VehicleParams, plant_settings: PlantSettings, design: TestDesign, population: Population, radius_m: float, rng: np.random.Generator) -> SimulatedRun:
    """The driver picks the speed they believe gives their tolerated lateral acceleration on the curve."""
    belief = math.exp(rng.normal(0.0, population.speed_judgement_sd))
    speed = math.sqrt(driver.lateral_acceleration_tolerance_mps2 * belief * radius_m)
    lead, transition = speed * design.lead_in_s, speed * design.curve_transition_s
    arc = radius_m * math.radians(design.curve_angle_deg) - transition  # each clothoid turns transition / (2 R)
    if arc < 0:
        raise ValueError(f"a {design.curve_angle_deg} deg curve of radius {radius_m} m is too short for {design.curve_transition_s} s clothoids at {speed:.1f} m/s")
    run_out = speed * design.run_out_s
    spare = 30.0  # path beyond the end of the run, for the look-ahead
    pieces = (
        curves.straight(5.0 + lead),
        curves.clothoid(transition, 0.0, 1 / radius_m),
        curves.arc(arc, radius_m),
        curves.clothoid(transition, 1 / radius_m, 0.0),
        curves.straight(run_out + spare),
    )
    knots, _ = curves.knots(pieces)
    _, curvature = curves.sampled_curvature(pieces, PATH_STEP_M)
    centre = Path.from_curvature(curvature, PATH_STEP_M, x0_m=-5.0)
    plant = Plant(vehicle, plant_settings, speed_mps=speed)
    steer_lag = plant_settings.steer_lag_s
    duration = (knots[-2] - 5.0) / speed
    truth = run(plant, PreviewDriver(driver, vehicle, speed, centre, steer_lag, rng), duration, PERIOD_S)
    # the centre line within 1 mm by far fewer vertices: the road's edge is what margins are measured to
    line = shapely.simplify(shapely.LineString(np.column_stack([centre.x, centre.y])), 0.001)
    road = line.buffer(design.curve_road_width_m / 2, cap_style="flat")
    shapes = footprint.footprints(truth["x_m"], truth["y_m"], truth["psi_rad"], vehicle.length_m, vehicle.width_m)
    return SimulatedRun(
        test="turning",
        target_speed_mps=speed,
        truth=truth,
        geometry={"curve_radius_m": radius_m},
        onset_distance_m=None,
        own_last_point_to_steer_m=None,
        min_obstacle_clearance_m=None,
        min_road_margin_m=float(footprint.road_margin_m(shapes, road).min()),
    )


def minimum_jerk(u: np.ndarray) -> np.ndarray:
    """The minimum-jerk step from 0 to 1 over u in [0, 1] (zero slope and curvature at both ends)."""
    u = np.clip(u, 0.0, 1.0)
    return u**3 * (10 - 15 * u + 6 * u**2)


#: Peak second and third derivative of :func:`minimum_jerk` per unit height and length.
MINIMUM_JERK_PEAK_CURVATURE = 10 / math.sqrt(3)
MINIMUM_JERK_PEAK_JERK = 60.0


def shortest_lane_change_m(speed_mps: float, lane_width_m: float, wheelbase_m: float, max_acceleration_mps2: float, max_steer_rate_radps: float) -> float:
    """The shortest minimum-jerk lane change within a lateral acceleration and a steering rate.

    Peak lateral acceleration is ``5.77 W v^2 / L^2``; peak road-wheel rate, from delta = l kappa,
    is ``60 l W v / L^3``.
    """
    by_acceleration = speed_mps * math.sqrt(MINIMUM_JERK_PEAK_CURVATURE * lane_width_m / max_acceleration_mps2)
    by_steer_rate = (MINIMUM_JERK_PEAK_JERK * wheelbase_m * lane_width_m * speed_mps / max_steer_rate_radps) ** (1 / 3)
    return max(by_acceleration, by_steer_rate)


def obstacle_run(driver: DriverProfile, vehicle: VehicleParams, plant_settings: PlantSettings, design: TestDesign, population: Population, speed_kmh: float, rng: np.random.Generator) -> SimulatedRun:
    """Approach at the instructed speed, change to the left lane, pass the obstacle, return.

    Onset: the driver's own last point to steer times a per-run factor, but never so late that
    the lane change would need more than the planned acceleration or the steering's rate limit.
    The lane change is a minimum-jerk step over the driver's preferred duration, shortened when
    the obstacle leaves no room so that the path reaches the driver's clearance beside the
    obstacle's near face.
    """
    speed = speed_kmh / 3.6
    lane = design.lane_width_m
    half_length = vehicle.length_m / 2
    near_face = round(speed * design.approach_s + design.approach_extra_m, 1)
    clear_y = (design.obstacle_width_m + vehicle.width_m) / 2 + driver.clearance_margin_m
    grid = np.linspace(0.0, 1.0, 10001)
    reach = float(np.interp(clear_y / lane, minimum_jerk(grid), grid))  # fraction of the lane change to reach clear_y
    own_last_point = driver.own_last_point_to_steer_m(speed)
    onset = own_last_point * math.exp(math.log(population.onset_factor_median) + population.onset_factor_sd * rng.normal())
    plant = Plant(vehicle, plant_settings, speed_mps=speed)
    shortest = shortest_lane_change_m(speed, lane, vehicle.wheelbase_m, population.max_planned_acceleration_mps2, plant.steer_rate_limit_radps)
    onset = max(onset, shortest * reach)
    preferred = max(speed * driver.lane_change_time_s, population.min_lane_change_length_m)
    length = min(preferred, onset / reach)
    start_x = near_face - half_length - onset  # centre of gravity where steering starts
    return_x = near_face + design.obstacle_length_m + half_length + driver.return_margin_m
    return_length = max(preferred, shortest)
    end_x = return_x + return_length + speed * design.settle_s
    x = np.arange(-5.0, end_x + 30.0, PATH_STEP_M)
    y = lane * (minimum_jerk((x - start_x) / length) - minimum_jerk((x - return_x) / return_length))
    path = Path.lateral_profile(x, y)
    truth = run(plant, PreviewDriver(driver, vehicle, speed, path, plant_settings.steer_lag_s, rng), end_x / speed, PERIOD_S)
    shapes = footprint.footprints(truth["x_m"], truth["y_m"], truth["psi_rad"], vehicle.length_m, vehicle.width_m)
    obstacle = footprint.obstacle(near_face, design.obstacle_length_m, design.obstacle_width_m)
    road = shapely.box(-10.0, -lane / 2, x[-1], 1.5 * lane)
    return SimulatedRun(
        test="obstacle_avoidance",
        target_speed_mps=speed,
        truth=truth,
        geometry={"obstacle_x_m": near_face, "obstacle_width_m": design.obstacle_width_m, "lane_width_m": lane},
        onset_distance_m=onset,
        own_last_point_to_steer_m=own_last_point,
        min_obstacle_clearance_m=float(footprint.clearance_m(shapes, obstacle).min()),
        min_road_margin_m=float(footprint.road_margin_m(shapes, road).min()),
    )
