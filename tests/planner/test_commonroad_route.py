"""CommonRoad routes: successors joined into lanes, forks chosen towards the goal, lane changes,
curves, and the networks a route cannot follow, each refused by its rule (or, for a lane that
ends beside the route, handled by leaving it out)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import shapely

from planner.commonroad import JOINT_TOLERANCE_M
from tests.planner.commonroad_documents import (
    goal_state,
    lanelet,
    lanelet_of,
    links,
    problem,
    read,
    rectangle_xml,
    refusal,
)

GOAL_KEY = "planningProblem[@id='7']/goalState[1]/position"


def two_lane_chain(goal_on=None, right_links=None) -> tuple[str, ...]:
    """Three sections of 50 m, each a right lanelet (1, 2, 3; y 0 to 3.5) and a left one (11, 12,
    13; y 3.5 to 7), all along +x, successors 1 -> 2 -> 3 and 11 -> 12 -> 13."""
    parts = []
    for i in range(3):
        right, left = str(i + 1), str(i + 11)
        after = [str(i + 2)] if i < 2 else []
        after_left = [str(i + 12)] if i < 2 else []
        x0, x1 = 50.0 * i, 50.0 * (i + 1)
        parts.append(lanelet(right, 3.5, 0.0, x0=x0, x1=x1, adjacent=links(successors=after, left=(left, "same")) if right_links is None else right_links[i]))
        parts.append(lanelet(left, 7.0, 3.5, x0=x0, x1=x1, adjacent=links(successors=after_left, right=(right, "same"))))
    return tuple(parts)


def test_successors_are_joined_into_lanes_that_run_the_whole_route(tmp_path: Path):
    scenario = read(tmp_path, *two_lane_chain(), problem())
    # no goal: the route follows the first successor to the network's end
    assert scenario.goal is None and scenario.route_lanelet_ids == ("1", "2", "3")
    assert scenario.lane_lanelet_ids == (("1", "2", "3"), ("11", "12", "13")) and scenario.ego.lane == 0
    right, left = scenario.road.lanes
    # each joint's second point is dropped: 3 lanelets of 3 points make 7
    assert right.centre_xy_m == tuple((x, 1.75) for x in (0.0, 25.0, 50.0, 75.0, 100.0, 125.0, 150.0))
    assert left.centre_xy_m[0] == (0.0, 5.25) and left.centre_xy_m[-1] == (150.0, 5.25)
    assert (right.width_m, left.width_m) == pytest.approx((3.5, 3.5))
    assert scenario.road.polygon.equals(shapely.box(0.0, 0.0, 150.0, 7.0))
    assert scenario.duration_s == pytest.approx(140.0 / 10.0) and scenario.skipped_other == ()


def test_a_successor_known_only_from_its_predecessor_list_is_followed(tmp_path: Path):
    parts = (lanelet("1", 3.5, 0.0, x0=0.0, x1=50.0), lanelet("2", 3.5, 0.0, x0=50.0, x1=100.0, adjacent=links(predecessors=["1"])))
    assert read(tmp_path, *parts, problem()).lane_lanelet_ids == (("1", "2"),)


def test_opposite_lanelets_are_joined_along_their_predecessors(tmp_path: Path):
    # 11 and 12 run towards -x on the left; in their own direction 12 comes first, its successor 11
    parts = (
        lanelet("1", 3.5, 0.0, x0=0.0, x1=50.0, adjacent=links(successors=["2"], left=("11", "opposite"))),
        lanelet("2", 3.5, 0.0, x0=50.0, x1=100.0, adjacent=links(left=("12", "opposite"))),
        lanelet("11", 3.5, 7.0, forward=False, x0=0.0, x1=50.0, adjacent=links(left=("1", "opposite"))),
        lanelet("12", 3.5, 7.0, forward=False, x0=50.0, x1=100.0, adjacent=links(successors=["11"], left=("2", "opposite"))),
    )
    scenario = read(tmp_path, *parts, problem())
    assert scenario.lane_lanelet_ids == (("1", "2"), ("11", "12")) and scenario.opposite_lanelet_ids == ("11", "12")
    assert scenario.road.lanes[1].centre_xy_m[0] == (0.0, 5.25) and scenario.road.lanes[1].centre_xy_m[-1] == (100.0, 5.25)
    assert scenario.road.left_edge_xy_m[0] == (0.0, 7.0) and scenario.road.left_edge_xy_m[-1] == (100.0, 7.0)


def fork() -> tuple[str, ...]:
    """Lanelet 1 (0 to 100 m along +x) forks into 2 (straight on) and 3 (climbing to the left, 0.2 m per m)."""
    return (
        lanelet("1", 3.5, 0.0, x0=0.0, x1=100.0, adjacent=links(successors=["2", "3"])),
        lanelet("2", 3.5, 0.0, x0=100.0, x1=200.0),
        lanelet_of("3", [(100.0, 3.5), (150.0, 13.5), (200.0, 23.5)], [(100.0, 0.0), (150.0, 10.0), (200.0, 20.0)]),
    )


@pytest.mark.parametrize(("goal_at", "route"), [((175.0, 16.75), ("1", "3")), ((175.0, 1.75), ("1", "2"))])
def test_at_a_fork_the_route_takes_the_branch_that_leads_to_the_goal(tmp_path: Path, goal_at, route):
    goal = goal_state(rectangle_xml(5, 2, *goal_at, orientation=0.0))
    scenario = read(tmp_path, *fork(), problem(goals=goal))
    assert scenario.route_lanelet_ids == route and scenario.lane_lanelet_ids == (route,)
    assert scenario.road.lanes[0].centre_xy_m[-1] == ((200.0, 21.75) if route[-1] == "3" else (200.0, 1.75))
    assert scenario.road.lanes[0].polygon.covers(shapely.Point(goal_at))
    other = {"2", "3"} - set(route)
    assert scenario.skipped_other == tuple(f"lanelet {id_}" for id_ in other)


def test_where_lanelets_overlap_at_the_ego_the_route_starts_on_the_one_leading_to_the_goal(tmp_path: Path):
    # at a junction: lanelet 1 runs straight on and ends; lanelet 2, over it, bends left into 3
    parts = (
        lanelet("1", 3.5, 0.0, x0=0.0, x1=100.0),
        lanelet_of("2", [(0.0, 3.5), (50.0, 3.5), (100.0, 13.5)], [(0.0, 0.0), (50.0, 0.0), (100.0, 10.0)], links(successors=["3"])),
        lanelet_of("3", [(100.0, 13.5), (150.0, 23.5)], [(100.0, 10.0), (150.0, 20.0)]),
    )
    scenario = read(tmp_path, *parts, problem(goals=goal_state('<lanelet ref="3"/>')))
    assert scenario.route_lanelet_ids == ("2", "3") and "lanelet 1" in scenario.skipped_other
    # without a goal: the lanelet heading most nearly the ego's way; both head along +x there, so the file's first
    assert read(tmp_path, *parts, problem()).route_lanelet_ids == ("1",)
    error = refusal(tmp_path, *parts, lanelet("9", 33.5, 30.0), problem(goals=goal_state('<lanelet ref="9"/>')))
    assert error.rule == "goal_reachable" and "from the ego's lanelets 1, 2 reaches" in str(error)


def test_without_a_goal_a_fork_is_passed_by_its_first_successor(tmp_path: Path):
    assert read(tmp_path, *fork(), problem()).route_lanelet_ids == ("1", "2")


def test_the_route_changes_lanes_where_the_goal_lies_in_the_next_lane(tmp_path: Path):
    scenario = read(tmp_path, *two_lane_chain(), problem(goals=goal_state('<lanelet ref="13"/>')))
    # breadth-first: along the ego's lane, then across into lanelet 13
    assert scenario.route_lanelet_ids == ("1", "2", "3", "13")
    assert scenario.lane_lanelet_ids == (("1", "2", "3"), ("11", "12", "13")) and scenario.ego.lane == 0
    assert scenario.goal.region.equals(shapely.box(100.0, 3.5, 150.0, 7.0))


def test_the_route_runs_on_while_the_goal_region_lies_on_the_next_lanelet(tmp_path: Path):
    # the goal from x = 45 to 55 lies on lanelets 1 and 2: the road must hold all of it, and no more
    scenario = read(tmp_path, *two_lane_chain(), problem(goals=goal_state(rectangle_xml(10, 2, 50.0, 1.75))))
    assert scenario.route_lanelet_ids == ("1", "2") and scenario.lane_lanelet_ids == (("1", "2"), ("11", "12"))
    assert scenario.road.polygon.covers(scenario.goal.region) and "lanelet 3" in scenario.skipped_other


def test_a_curved_route_is_joined_into_a_curved_lane(tmp_path: Path):
    # a left turn of 90 degrees on a radius of 50 m (centre (0, 50)), in two lanelets of 45 degrees
    radius, centre = 50.0, np.array([0.0, 50.0])

    def arc(r, degrees):
        angles = np.radians(degrees)
        return [tuple(centre + r * np.array([math.sin(a), -math.cos(a)])) for a in angles]

    parts = (
        lanelet_of("1", arc(radius - 1.75, np.arange(0, 46, 5)), arc(radius + 1.75, np.arange(0, 46, 5)), links(successors=["2"])),
        lanelet_of("2", arc(radius - 1.75, np.arange(45, 91, 5)), arc(radius + 1.75, np.arange(45, 91, 5))),
    )
    ego_x, ego_y = arc(radius, [2.0])[0]
    scenario = read(tmp_path, *parts, problem(x=ego_x, y=ego_y, psi=math.radians(2.0)))
    (lane,) = scenario.road.lanes
    assert scenario.lane_lanelet_ids == (("1", "2"),) and lane.width_m == pytest.approx(3.5)
    centre_line = np.asarray(lane.centre_xy_m)
    assert len(centre_line) == 19
    np.testing.assert_allclose(np.hypot(*(centre_line - centre).T), radius)
    # 18 chords of 5 degrees: 78.51 m, against 78.54 m of arc
    assert lane.centre_line.length == pytest.approx(18 * 2 * radius * math.sin(math.radians(2.5)))
    assert lane.centre_xy_m[-1] == pytest.approx((50.0, 50.0))


def test_a_lane_that_ends_beside_the_route_is_left_out(tmp_path: Path):
    # the right lane (1) ends after 50 m; the ego drives the left one, 11 -> 12
    parts = (
        lanelet("1", 3.5, 0.0, x0=0.0, x1=50.0, adjacent=links(left=("11", "same"))),
        lanelet("11", 7.0, 3.5, x0=0.0, x1=50.0, adjacent=links(successors=["12"], right=("1", "same"))),
        lanelet("12", 7.0, 3.5, x0=50.0, x1=100.0),
    )
    scenario = read(tmp_path, *parts, problem(y=5.25))
    assert scenario.lane_lanelet_ids == (("11", "12"),) and scenario.ego.lane == 0
    assert scenario.skipped_other == ("lanelet 1 (its lane does not run the route's length)",)


def test_a_route_through_a_lane_that_ends_is_refused(tmp_path: Path):
    # the same network, the ego in the ending lane 1 and its goal on 12: it must change lanes before 1 ends
    parts = (
        lanelet("1", 3.5, 0.0, x0=0.0, x1=50.0, adjacent=links(left=("11", "same"))),
        lanelet("11", 7.0, 3.5, x0=0.0, x1=50.0, adjacent=links(successors=["12"], right=("1", "same"))),
        lanelet("12", 7.0, 3.5, x0=50.0, x1=100.0),
    )
    error = refusal(tmp_path, *parts, problem(goals=goal_state('<lanelet ref="12"/>')))
    assert (error.key, error.rule) == ("lanelet[@id='1']", "lane_continuity")


@pytest.mark.parametrize(
    "goal",
    [
        goal_state('<lanelet ref="0"/>'),  # the lanelet behind the ego: no successor leads back to it
        goal_state('<lanelet ref="9"/>'),  # a lanelet that no successor reaches
        goal_state(rectangle_xml(4, 2, 75.0, 30.0)),  # a region on no lanelet
    ],
)
def test_a_goal_off_the_route_is_refused(tmp_path: Path, goal):
    parts = (
        lanelet("0", 3.5, 0.0, x0=-50.0, x1=0.0, adjacent=links(successors=["1"])),
        lanelet("1", 3.5, 0.0, x0=0.0, x1=50.0, adjacent=links(successors=["2"])),
        lanelet("2", 3.5, 0.0, x0=50.0, x1=100.0),
        lanelet("9", 33.5, 30.0, x0=50.0, x1=100.0),
    )
    error = refusal(tmp_path, *parts, problem(goals=goal))
    assert (error.key, error.rule) == (GOAL_KEY, "goal_reachable")


@pytest.mark.parametrize(("gap_m", "joined"), [(0.5, False), (JOINT_TOLERANCE_M / 2, True)])
def test_lanelets_whose_ends_do_not_meet_are_refused(tmp_path: Path, gap_m, joined):
    parts = (lanelet("1", 3.5, 0.0, x0=0.0, x1=50.0, adjacent=links(successors=["2"])), lanelet("2", 3.5, 0.0, x0=50.0 + gap_m, x1=100.0))
    if joined:
        assert read(tmp_path, *parts, problem()).lane_lanelet_ids == (("1", "2"),)
    else:
        error = refusal(tmp_path, *parts, problem())
        assert (error.key, error.rule) == ("lanelet[@id='1']", "lanelet_joint") and "0.500 m apart" in str(error)


@pytest.mark.parametrize(("narrowed_to_m", "refused"), [(2.4, True), (2.6, False)])
def test_a_lane_of_the_route_whose_width_changes_too_much_is_refused(tmp_path: Path, narrowed_to_m, refused):
    # lanelet 2 narrows from 3.5 m to narrowed_to_m, its left bound closing in: by 1.1 m (refused) or 0.9 m
    parts = (
        lanelet("1", 3.5, 0.0, x0=0.0, x1=50.0, adjacent=links(successors=["2"])),
        lanelet_of("2", [(50.0, 3.5), (75.0, (3.5 + narrowed_to_m) / 2), (100.0, narrowed_to_m)], [(50.0, 0.0), (75.0, 0.0), (100.0, 0.0)]),
    )
    if refused:
        error = refusal(tmp_path, *parts, problem())
        assert (error.key, error.rule) == ("lanelet[@id='2']", "lane_width") and "2.40 to 3.50 m wide" in str(error)
    else:
        (lane,) = read(tmp_path, *parts, problem()).road.lanes
        assert lane.width_m == pytest.approx(np.mean([3.5, 3.5, 3.5, (3.5 + 2.6) / 2, 2.6]))


def test_a_neighbour_whose_width_changes_too_much_is_left_out(tmp_path: Path):
    # the left lane widens from 3.5 m to 5 m (a ramp); the ego's lane keeps 3.5 m
    parts = (
        lanelet("1", 3.5, 0.0, adjacent=links(left=("11", "same"))),
        lanelet_of("11", [(0.0, 7.0), (50.0, 7.75), (100.0, 8.5)], [(0.0, 3.5), (50.0, 3.5), (100.0, 3.5)], links(right=("1", "same"))),
    )
    scenario = read(tmp_path, *parts, problem())
    assert scenario.lane_lanelet_ids == (("1",),) and scenario.skipped_other == ("lanelet 11 (its lane varies in width by more than 1.0 m)",)
