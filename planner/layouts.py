"""Randomised layouts on curved roads: a seed in, a :class:`~planner.scenario.Scenario` out.

Each layout is the field tests' kind of curve (a straight lead-in, a clothoid, an arc, a clothoid,
a straight run-out) on a two-lane road of 3.5 m lanes, turning left or right, driven at a drawn
speed in the right lane (lane 0, the reference line), with one static car-sized obstacle somewhere
along the arc and across the ego's lane, and, or not, a car in the other lane driving with the
lane or against it. :func:`layout` is pure: the same seed and ranges give an equal layout.

Whether the ego can get past is worked out from the geometry (:func:`passing_gap`): the wider
side of the obstacle must leave the ego's width plus the planner's keep-out margins, and a car in
that band must not be within reach while the ego would be out of its lane. Layouts without a gap
are kept: they are where the closed loop's fallback (brake, stay in lane) must show.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np

from planner.fields import FieldSettings
from planner.scenario import (
    EgoStart,
    MovingObstacle,
    Road,
    Scenario,
    StaticObstacle,
    trajectory_along,
)
from schemas.units import KMH
from vehicle import curves
from vehicle.params import VehicleParams, vehicle

LANES = 2
LANE_WIDTH_M = 3.5  # the obstacle-avoidance field test's
BEHIND_EGO_M = 20.0  # road behind the ego's start, as in the bundled scenarios


@dataclass(frozen=True)
class LayoutRanges:
    """What :func:`layout` draws from (each a (low, high) of a uniform draw, or a probability).

    Attributes
    ----------
    radius_m : (float, float)
        The arc's radius, from the field tests' tightest curve (30 m) to 150 m, a rural road's
        bend at which the curve still matters at 70 km/h (3.5 m/s^2).
    right_turn_probability : float
        Half the curves turn right, so that the passing lane is the inner one on left curves and
        the outer one on right curves.
    curve_angle_deg : (float, float)
        How far the curve turns, clothoids included: from a quarter turn to the field tests' 180
        degrees.
    speed_kmh : (float, float)
        The ego's speed, capped at ``max_lateral_acceleration_mps2`` on the tighter of the two
        lanes' radii (where it passes on a left curve).
    max_lateral_acceleration_mps2 : float
        4.3 m/s^2, what the demo's drivers chose on the field tests' curves (41 km/h on 30 m,
        53 km/h on 50 m); the moving car's speed is capped the same way on its lane.
    obstacle_along_arc : (float, float)
        Where the obstacle's centre stands, as a fraction of the arc's length (clothoids
        excluded), so that the avoidance happens in the curve.
    obstacle_offset_m : (float, float)
        Its centre's lateral offset from the ego lane's centre: from touching the road's right
        edge (-0.85 m) to straddling the lane's left boundary (+1.75 m), where it narrows both
        sides to 2.6 m.
    obstacle_length_m, obstacle_width_m : float
        The obstacle-avoidance field test's box, 4.0 x 1.8 m; the moving car is the same size.
    moving_probability : float
        How often a car drives in the other lane.
    oncoming_probability : float
        How often that car drives against the lane's direction.
    moving_speed_kmh : (float, float)
        Its speed along its lane (capped like the ego's).
    encounter_s : (float, float)
        When the moving car reaches the obstacle's station, relative to when the ego would: from
        6 s before to 6 s after, so that some cars are in the ego's way and some are not.
    lead_in_s, transition_s, run_out_s : float
        The field tests' design (2 s, 1.5 s, 2 s at the ego's speed); the road runs on past the
        run-out for ``horizon_s`` (6 s, the planner's longest horizon).
    """

    radius_m: tuple[float, float] = (30.0, 150.0)
    right_turn_probability: float = 0.5
    curve_angle_deg: tuple[float, float] = (90.0, 180.0)
    speed_kmh: tuple[float, float] = (20.0, 70.0)
    max_lateral_acceleration_mps2: float = 4.3
    obstacle_along_arc: tuple[float, float] = (0.2, 0.8)
    obstacle_offset_m: tuple[float, float] = (-0.85, 1.75)
    obstacle_length_m: float = 4.0
    obstacle_width_m: float = 1.8
    moving_probability: float = 0.5
    oncoming_probability: float = 0.5
    moving_speed_kmh: tuple[float, float] = (20.0, 70.0)
    encounter_s: tuple[float, float] = (-6.0, 6.0)
    lead_in_s: float = 2.0
    transition_s: float = 1.5
    run_out_s: float = 2.0
    horizon_s: float = 6.0


@dataclass(frozen=True)
class Gap:
    """Whether and where the ego can get past one obstacle.

    Attributes
    ----------
    side : str
        ``"left"`` or ``"right"``: the obstacle's side with more room to the road's edge.
    free_width_m : float
        The room on that side, from the obstacle to the road's edge.
    needed_width_m : float
        The ego's width plus the planner's lateral and edge margins.
    blocked_by : str or None
        The moving obstacle in the passing band while the ego would be out of its lane, if any.
    """

    side: str
    free_width_m: float
    needed_width_m: float
    blocked_by: str | None

    @property
    def exists(self) -> bool:
        return self.free_width_m >= self.needed_width_m and self.blocked_by is None


@dataclass(frozen=True)
class Layout:
    """A drawn layout: the scenario, the draws that made it, and its gap."""

    seed: int
    scenario: Scenario
    radius_m: float
    curve_angle_deg: float
    obstacle_s_m: float
    obstacle_offset_m: float
    moving: bool
    oncoming: bool
    gap: Gap


def passing_gap(
    scenario: Scenario,
    obstacle: StaticObstacle,
    ego_vehicle: VehicleParams | None = None,
    fields: FieldSettings | None = None,
    lane_change_s: float = 4.0,
    headway_s: float = 1.0,
    dt_s: float = 0.05,
) -> Gap:
    """Whether the ego, holding its speed along its lane, finds room to pass ``obstacle``.

    Room: the obstacle's extent across the road (its corners' offsets from the reference line)
    against the road's edges; the wider side must take the ego's width plus the planner's
    lateral margin to the obstacle and edge margin to the road (``fields``'s, the keep-outs the
    planner plans with). Traffic: the ego is out of its lane while it is within ``lane_change_s``
    (4 s, the slowest lane change of the field tests' drivers) at its speed of the obstacle's
    extent along the road; a moving obstacle blocks the gap if, at any time in that window, it
    overlaps the band the ego passes in (hugging the obstacle by the lateral margin) and comes
    within the planner's longitudinal margin plus ``headway_s`` (1 s) at the ego's speed of the
    ego's extent along the road.

    Needs a road built along a reference line (``scenario.road.reference``).
    """
    reference = scenario.road.reference
    if reference is None:
        raise ValueError(f"scenario {scenario.name!r}: passing_gap needs a road built along a reference line (Road.along)")
    ego_vehicle = ego_vehicle or vehicle()
    fields = fields or FieldSettings()
    width = scenario.road.lanes[0].width_m
    right_edge, left_edge = -width / 2, (len(scenario.road.lanes) - 0.5) * width
    corners = np.asarray(obstacle.polygon.exterior.coords)[:-1]
    s_corners, d_corners = reference.stations(corners[:, 0], corners[:, 1])
    free = {"left": left_edge - d_corners.max(), "right": d_corners.min() - right_edge}
    side = max(free, key=free.get)
    needed = ego_vehicle.width_m + fields.lateral_margin_m + fields.edge_margin_m
    if side == "left":
        band = (d_corners.max() + fields.lateral_margin_m, d_corners.max() + fields.lateral_margin_m + ego_vehicle.width_m)
    else:
        band = (d_corners.min() - fields.lateral_margin_m - ego_vehicle.width_m, d_corners.min() - fields.lateral_margin_m)

    ego = scenario.ego
    s_ego0, d_ego = reference.stations(ego.x_m, ego.y_m)
    path = trajectory_along(reference, float(s_ego0), float(d_ego), ego.speed_mps, scenario.duration_s, dt_s=dt_s)
    t = np.asarray(path.t_s)
    s_ego, _ = reference.stations(path.x_m, path.y_m)
    reach = ego_vehicle.length_m / 2 + ego.speed_mps * lane_change_s
    out_of_lane = (s_ego >= s_corners.min() - reach) & (s_ego <= s_corners.max() + reach)
    blocked_by = None
    for other in scenario.moving:
        present = other.trajectory.present(t) & out_of_lane
        if not present.any():
            continue
        x, y, _ = other.trajectory.pose_at(t[present])
        s_other, d_other = reference.stations(x, y)
        across = (d_other + other.width_m / 2 > band[0]) & (d_other - other.width_m / 2 < band[1])
        along = np.abs(s_other - s_ego[present]) < (ego_vehicle.length_m + other.length_m) / 2 + fields.longitudinal_margin_m + headway_s * ego.speed_mps
        if (across & along).any():
            blocked_by = other.name
            break
    return Gap(side=side, free_width_m=float(free[side]), needed_width_m=needed, blocked_by=blocked_by)


def gap_exists(scenario: Scenario, ego_vehicle: VehicleParams | None = None) -> bool:
    """Whether every static obstacle of ``scenario`` leaves a gap (:func:`passing_gap`)."""
    return all(passing_gap(scenario, obstacle, ego_vehicle).exists for obstacle in scenario.obstacles)


def _between(rng: np.random.Generator, bounds: tuple[float, float], cap: float | None = None) -> float:
    """A uniform draw from ``bounds``, its top lowered to ``cap`` where that is lower."""
    low, top = bounds
    top = top if cap is None else min(top, cap)
    if top < low:
        raise ValueError(f"the range {bounds} lies wholly above its cap {cap:.1f} (a lateral acceleration limit on the curve): lower its bottom or widen radius_m")
    return float(rng.uniform(low, top))


def layout(seed: int, ranges: LayoutRanges = LayoutRanges(), ego_vehicle: VehicleParams | None = None) -> Layout:
    """The layout drawn from ``seed`` within ``ranges`` (see the module docstring)."""
    rng = np.random.default_rng(seed)
    radius = _between(rng, ranges.radius_m)
    sign = -1.0 if rng.uniform() < ranges.right_turn_probability else 1.0
    angle_deg = _between(rng, ranges.curve_angle_deg)
    # the tighter lane's radius: the inner one, lane 1 on a left curve and lane 0 on a right one
    tight_m = radius - LANE_WIDTH_M if sign > 0 else radius
    cap_kmh = math.sqrt(ranges.max_lateral_acceleration_mps2 * tight_m) / KMH
    speed = _between(rng, ranges.speed_kmh, cap_kmh) * KMH

    transition = speed * ranges.transition_s
    arc = radius * math.radians(angle_deg) - transition  # the clothoids turn transition / (2 R) each
    if arc <= 0:
        raise ValueError(f"seed {seed}: a {angle_deg:.0f} deg curve of radius {radius:.1f} m is too short for {ranges.transition_s} s clothoids at {speed / KMH:.1f} km/h; widen curve_angle_deg or radius_m")
    lead_in = BEHIND_EGO_M + speed * ranges.lead_in_s
    run_out = speed * ranges.run_out_s
    curvature = sign / radius
    reference = curves.Curve(
        (
            curves.straight(lead_in),
            curves.clothoid(transition, 0.0, curvature),
            curves.arc(arc, sign * radius),
            curves.clothoid(transition, curvature, 0.0),
            curves.straight(run_out + speed * ranges.horizon_s),
        ),
        x0_m=-BEHIND_EGO_M,
    )
    road = Road.along(reference, LANES, LANE_WIDTH_M)
    duration = math.ceil((lead_in - BEHIND_EGO_M + 2 * transition + arc + run_out) / speed * 10) / 10
    ego_x, ego_y, ego_psi = (float(v) for v in reference.pose_at(BEHIND_EGO_M))
    ego = EgoStart(lane=0, x_m=ego_x, y_m=ego_y, speed_mps=speed, psi_rad=ego_psi)

    obstacle_s = lead_in + transition + _between(rng, ranges.obstacle_along_arc) * arc
    offset = _between(rng, ranges.obstacle_offset_m)
    x, y = reference.offset_at(obstacle_s, offset)
    obstacle = StaticObstacle(float(x), float(y), ranges.obstacle_length_m, ranges.obstacle_width_m, float(reference.pose_at(obstacle_s)[2]), name="obstacle")

    moving: tuple[MovingObstacle, ...] = ()
    present = rng.uniform() < ranges.moving_probability
    oncoming = bool(rng.uniform() < ranges.oncoming_probability)
    other_d = LANE_WIDTH_M  # lane 1's centre
    other_tight = radius - other_d if sign > 0 else radius + other_d
    other_speed = _between(rng, ranges.moving_speed_kmh, math.sqrt(ranges.max_lateral_acceleration_mps2 * other_tight) / KMH) * KMH
    encounter = _between(rng, ranges.encounter_s)
    if present:
        # where it must start to reach the obstacle's station `encounter` seconds after the ego would
        along = reference.offset_lengths_m(other_d)
        at_obstacle = float(np.interp(obstacle_s, reference.samples["s_m"], along))
        ego_there_s = (obstacle_s - BEHIND_EGO_M) / speed
        travelled = other_speed * max(0.0, ego_there_s + encounter)
        start = at_obstacle + travelled if oncoming else at_obstacle - travelled
        half = ranges.obstacle_length_m / 2 + 0.1
        start = float(np.clip(start, half, along[-1] - half))
        start_s = float(np.interp(start, along, reference.samples["s_m"]))
        trajectory = trajectory_along(reference, start_s, other_d, other_speed, duration, oncoming)
        moving = (MovingObstacle(trajectory, ranges.obstacle_length_m, ranges.obstacle_width_m, name="oncoming car" if oncoming else "car in the other lane"),)

    scenario = Scenario(
        name=f"layout_{seed:03d}",
        road=road,
        ego=ego,
        duration_s=duration,
        obstacles=(obstacle,),
        moving=moving,
        description=(
            f"A {'right' if sign < 0 else 'left'} curve of {radius:.1f} m turning {angle_deg:.0f} degrees at {speed / KMH:.1f} km/h, an obstacle "
            f"{offset:+.2f} m off the ego lane's centre {(obstacle_s - lead_in - transition) / arc:.0%} along the arc"
            + (f", {'an oncoming' if oncoming else 'a'} car at {other_speed / KMH:.1f} km/h in the other lane reaching the obstacle {encounter:+.1f} s from the ego" if present else "")
            + "."
        ),
        origin=f"planner.layouts.layout(seed={seed}) with {'the default ranges' if ranges == LayoutRanges() else dataclasses.asdict(ranges)}; drivefeel's randomised test of the planner on curved roads.",
    )
    return Layout(
        seed=seed,
        scenario=scenario,
        radius_m=sign * radius,
        curve_angle_deg=angle_deg,
        obstacle_s_m=obstacle_s,
        obstacle_offset_m=offset,
        moving=present,
        oncoming=oncoming,
        gap=passing_gap(scenario, obstacle, ego_vehicle),
    )
