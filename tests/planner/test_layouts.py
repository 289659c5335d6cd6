"""Randomised layouts on curved roads: reproducible from the seed, within their ranges, every
obstacle on the road and clear of the ego's start, and a gap flag that is right on hand-made cases."""

from __future__ import annotations

import math
from collections import Counter

import numpy as np
import pytest
import shapely

from planner.layouts import LANE_WIDTH_M, LayoutRanges, gap_exists, layout, passing_gap
from planner.scenario import (
    EgoStart,
    MovingObstacle,
    Road,
    Scenario,
    StaticObstacle,
    trajectory_along,
)
from vehicle import curves
from vehicle.footprint import clearance_m, footprints
from vehicle.params import vehicle

CAR = vehicle()
RANGES = LayoutRanges()
SEEDS = range(200)


@pytest.fixture(scope="module")
def layouts():
    return [layout(seed) for seed in SEEDS]


def test_a_layout_is_reproducible_from_its_seed():
    assert layout(17) == layout(17)
    assert layout(17).scenario != layout(18).scenario
    assert layout(17).scenario.name == "layout_017"


def test_every_layout_builds_with_its_obstacle_on_the_road_in_the_curve_and_clear_of_the_ego(layouts):
    for drawn in layouts:
        scenario = drawn.scenario
        (obstacle,) = scenario.obstacles
        assert scenario.road.polygon.covers(obstacle.polygon), drawn.seed
        ego = scenario.ego
        start = footprints([ego.x_m], [ego.y_m], [ego.psi_rad], CAR.length_m, CAR.width_m)
        assert clearance_m(start, obstacle.polygon)[0] > 10.0, drawn.seed
        assert scenario.ego_lane.polygon.contains(start[0])
        # the obstacle stands on the arc: there the reference's curvature is the layout's 1/R
        reference = scenario.road.reference
        s_m, d_m = reference.stations(obstacle.x_m, obstacle.y_m)
        s_knots, _ = curves.knots(reference.pieces)
        assert s_knots[2] <= s_m <= s_knots[3]
        assert float(np.interp(s_m, reference.samples["s_m"], reference.samples["curvature_1pm"])) == pytest.approx(1 / drawn.radius_m)
        assert float(d_m) == pytest.approx(drawn.obstacle_offset_m, abs=1e-3)
        # the ego's run stays on the road
        lane = scenario.ego_lane.centre_line
        assert ego.speed_mps * scenario.duration_s < lane.length - lane.project(shapely.Point(ego.x_m, ego.y_m))
        for car in scenario.moving:
            assert scenario.road.polygon.covers(car.polygons_at([0.0])[0])
            assert clearance_m(start, car.polygons_at([0.0])[0])[0] > 0
            x, y = np.asarray(car.trajectory.x_m), np.asarray(car.trajectory.y_m)
            assert np.abs(scenario.road.lanes[1].lateral_offset_m(x, y)).max() < 1e-3


def test_every_layout_keeps_to_its_ranges(layouts):
    for drawn in layouts:
        scenario = drawn.scenario
        radius = abs(drawn.radius_m)
        assert RANGES.radius_m[0] <= radius <= RANGES.radius_m[1]
        assert RANGES.curve_angle_deg[0] <= drawn.curve_angle_deg <= RANGES.curve_angle_deg[1]
        reference = scenario.road.reference
        s_knots, _ = curves.knots(reference.pieces)
        assert reference.pose_at(s_knots[4])[2] == pytest.approx(math.copysign(math.radians(drawn.curve_angle_deg), drawn.radius_m), abs=1e-4)
        speed_kmh = scenario.ego.speed_mps * 3.6
        assert RANGES.speed_kmh[0] <= speed_kmh <= RANGES.speed_kmh[1]
        tight = radius - LANE_WIDTH_M if drawn.radius_m > 0 else radius
        assert scenario.ego.speed_mps**2 / tight <= RANGES.max_lateral_acceleration_mps2 + 1e-9
        fraction = (drawn.obstacle_s_m - s_knots[2]) / (s_knots[3] - s_knots[2])
        assert RANGES.obstacle_along_arc[0] <= fraction <= RANGES.obstacle_along_arc[1]
        assert RANGES.obstacle_offset_m[0] <= drawn.obstacle_offset_m <= RANGES.obstacle_offset_m[1]
        assert len(scenario.moving) == drawn.moving
        for car in scenario.moving:
            t, x, y = (np.asarray(v) for v in (car.trajectory.t_s, car.trajectory.x_m, car.trajectory.y_m))
            speed_mps = np.hypot(np.diff(x), np.diff(y)) / np.diff(t)
            assert RANGES.moving_speed_kmh[0] / 3.6 - 1e-3 <= speed_mps.mean() <= RANGES.moving_speed_kmh[1] / 3.6 + 1e-3


def test_the_layouts_mix_the_cases_the_closed_loops_need(layouts):
    counts = Counter((d.moving, d.oncoming if d.moving else None, d.gap.exists) for d in layouts)
    moving = sum(d.moving for d in layouts)
    assert 0.35 * len(layouts) < moving < 0.65 * len(layouts)
    assert counts[(True, True, True)] and counts[(True, True, False)] and counts[(True, False, True)] and counts[(True, False, False)]
    assert all(d.gap.exists for d in layouts if not d.moving)  # with these ranges the room beside the obstacle always suffices
    assert all(gap_exists(d.scenario) == d.gap.exists for d in layouts[:20])


def test_layouts_turn_both_ways(layouts):
    signs = Counter(math.copysign(1, d.radius_m) for d in layouts)
    assert signs[1.0] > 60 and signs[-1.0] > 60


# --- the gap on hand-made cases --------------------------------------------------------------

SPEED_MPS = 10.0
REFERENCE = curves.Curve((curves.straight(400.0),), x0_m=-20.0)


def straight_case(lanes: int, obstacle_d_m: float, *moving: MovingObstacle) -> Scenario:
    """A straight road along +x of ``lanes`` lanes; the ego at the origin at 10 m/s; an obstacle 100 m ahead."""
    return Scenario(
        name="gap_case",
        road=Road.along(REFERENCE, lanes, LANE_WIDTH_M),
        ego=EgoStart(lane=0, x_m=0.0, y_m=0.0, speed_mps=SPEED_MPS),
        duration_s=20.0,
        obstacles=(StaticObstacle(100.0, obstacle_d_m, 4.0, 1.8),),
        moving=moving,
    )


def car(start_s_m: float, speed_mps: float, oncoming: bool = False) -> MovingObstacle:
    return MovingObstacle(trajectory_along(REFERENCE, start_s_m, LANE_WIDTH_M, speed_mps, 20.0, oncoming), 4.0, 1.8, name="car")


def gap_of(scenario: Scenario):
    return passing_gap(scenario, scenario.obstacles[0], CAR)


def test_an_obstacle_in_an_empty_two_lane_road_leaves_the_other_lane():
    gap = gap_of(straight_case(2, 0.0))
    assert gap.side == "left" and gap.free_width_m == pytest.approx(5.25 - 0.9) and gap.exists
    assert gap.needed_width_m == pytest.approx(CAR.width_m + 0.3 + 0.2)  # the planner's lateral and edge margins


def test_the_passing_side_is_the_wider_one():
    gap = gap_of(straight_case(2, 3.5))  # the obstacle in the left lane: pass on the right
    assert gap.side == "right" and gap.free_width_m == pytest.approx(3.5 - 0.9 + 1.75) and gap.exists


def test_a_one_lane_road_leaves_room_only_when_the_obstacle_stands_aside():
    assert not gap_of(straight_case(1, 0.0)).exists  # 0.85 m either side
    needed = CAR.width_m + 0.5
    # pushed left until the room on its right is just the ego's width plus margins, and a bit less
    assert gap_of(straight_case(1, needed + 0.9 - 1.75 + 0.01)).exists
    short = gap_of(straight_case(1, needed + 0.9 - 1.75 - 0.01))
    assert not short.exists and short.side == "right" and short.blocked_by is None


def test_a_car_beside_the_ego_in_the_passing_lane_closes_the_gap():
    blocked = gap_of(straight_case(2, 0.0, car(20.0, SPEED_MPS)))  # alongside the ego all the way
    assert not blocked.exists and blocked.blocked_by == "car" and blocked.free_width_m > blocked.needed_width_m


def test_a_car_far_ahead_or_long_past_leaves_the_gap():
    assert gap_of(straight_case(2, 0.0, car(200.0, SPEED_MPS))).exists  # 180 m ahead, as fast
    assert gap_of(straight_case(2, 0.0, car(40.0, SPEED_MPS, oncoming=True))).exists  # met and gone within 1 s


def test_an_oncoming_car_meeting_the_ego_at_the_obstacle_closes_the_gap():
    # the ego reaches s = 120 (the obstacle) at 10 s; a car from s = 220 at 10 m/s against it gets there then too
    assert not gap_of(straight_case(2, 0.0, car(220.0, SPEED_MPS, oncoming=True))).exists
    # the same car, but only in the ego's own half of the road, does not matter when passing on the right
    assert gap_of(straight_case(2, 3.5, car(220.0, SPEED_MPS, oncoming=True))).side == "right"


def test_the_gap_needs_a_road_with_a_reference_line():
    scenario = straight_case(2, 0.0)
    bare = Scenario("bare", Road.straight(2, 3.5, 400.0, -20.0), scenario.ego, 20.0, scenario.obstacles)
    with pytest.raises(ValueError, match="reference line"):
        passing_gap(bare, bare.obstacles[0])


def test_ranges_that_cannot_be_met_say_which():
    with pytest.raises(ValueError, match="cap"):
        layout(0, LayoutRanges(radius_m=(30.0, 31.0), speed_kmh=(60.0, 70.0)))
