"""The road's reference line and the Frenet frame: against exact circles and straight lines."""

from __future__ import annotations

import math

import numpy as np
import pytest

from planner.reference import ReferencePath


def bend(radius_m: float, turn_rad: float = math.pi / 2, lead_m: float = 30.0, every_m: float = 2.0) -> np.ndarray:
    """Points of a straight lead, a left arc of ``radius_m`` and a straight exit, ``every_m`` apart (a file's polyline)."""
    lead = np.column_stack([np.arange(-lead_m, 0.0, every_m), np.zeros(int(lead_m / every_m))])
    angles = np.linspace(0.0, turn_rad, max(3, int(radius_m * turn_rad / every_m)))
    arc = np.column_stack([radius_m * np.sin(angles), radius_m * (1 - np.cos(angles))])
    exit_ = arc[-1] + np.outer(np.arange(every_m, lead_m, every_m), [math.cos(turn_rad), math.sin(turn_rad)])
    return np.vstack([lead, arc, exit_])


@pytest.mark.parametrize("radius_m", [30.0, 50.0])
def test_road_line_follows_the_arc_with_its_curvature_and_continuous_curvature(radius_m):
    line = ReferencePath.road_line(bend(radius_m))
    mid_s = 30.0 + radius_m * math.pi / 4  # the arc's middle
    x, y = line.to_cartesian(mid_s, 0.0)
    assert math.hypot(x, y - radius_m) == pytest.approx(radius_m, abs=0.03)
    assert line.curvature_at(mid_s) == pytest.approx(1 / radius_m, rel=0.05)
    assert line.curvature_at(10.0) == pytest.approx(0.0, abs=2e-3)  # on the lead
    # continuous: the polyline's jump from 0 to 1/R at the arc's start is spread over at least 2 m
    assert np.abs(np.diff(line.curvature_1pm)).max() < (1 / radius_m) * line.s_m[1] / 2.0
    assert line.heading_at(line.length_m) == pytest.approx(math.pi / 2, abs=0.01)


def test_a_straight_polyline_gives_a_straight_line_with_x_as_arc_length():
    line = ReferencePath.road_line([(-20.0, 3.5), (0.0, 3.5), (180.0, 3.5)])
    assert np.abs(line.curvature_1pm).max() < 1e-12 and np.abs(line.psi_rad).max() < 1e-12
    s, d = line.to_frenet([-20.0, 50.0, 200.0], [3.5, 4.7, 2.0])
    np.testing.assert_allclose(s, [0.0, 70.0, 220.0], atol=1e-9)  # past the end: along the line extended
    np.testing.assert_allclose(d, [0.0, 1.2, -1.5], atol=1e-9)


@pytest.mark.parametrize("radius_m", [30.0, 50.0])
def test_to_frenet_inverts_to_cartesian_and_measures_the_offset_from_the_arc(radius_m):
    line = ReferencePath.road_line(bend(radius_m))
    s = np.linspace(-5.0, line.length_m + 5.0, 101)
    d = np.linspace(-3.0, 3.0, 101)
    x, y = line.to_cartesian(s, d)
    s_back, d_back = line.to_frenet(x, y)
    # inverse to a micrometre, against the interpolated tangents' normals; the chords' normals
    # (1.7 mrad apart at each sample) sent points back up to 5 mm along the line
    np.testing.assert_allclose(d_back, d, rtol=0, atol=1e-6)
    np.testing.assert_allclose(s_back, s, rtol=0, atol=1e-6)
    on_arc = (s > 32.0) & (s < 28.0 + radius_m * math.pi / 2)
    np.testing.assert_allclose(np.hypot(x, y - radius_m)[on_arc], radius_m - d[on_arc], atol=0.03)


@pytest.mark.parametrize("offset_m", [-3.5, 3.5, 10.0])
def test_to_frenet_finds_the_foot_on_an_arc_to_its_chords_sag(offset_m):
    """Points placed off a 30 m arc sampled every 0.1 m come back within its chords' sag (0.04 mm)
    of their feet on the true arc; projected on the chords, up to 7 mm along it."""
    radius_m = 30.0
    arc = np.linspace(0.0, 60.0, 601)
    line = ReferencePath(radius_m * np.sin(arc / radius_m), radius_m - radius_m * np.cos(arc / radius_m), arc / radius_m, np.full(arc.size, 1 / radius_m))
    s = np.random.default_rng(0).uniform(1.0, 59.0, 2000)
    x, y = (radius_m - offset_m) * np.sin(s / radius_m), radius_m - (radius_m - offset_m) * np.cos(s / radius_m)
    s_back, d_back = line.to_frenet(x, y)
    np.testing.assert_allclose(s_back, s, rtol=0, atol=5e-5)
    np.testing.assert_allclose(d_back, offset_m, rtol=0, atol=5e-5)


def test_frenet_gives_the_pose_relative_to_the_path():
    line = ReferencePath.road_line(bend(30.0))
    x, y = line.to_cartesian(40.0, 0.5)
    s, e_y, e_psi = line.frenet(float(x), float(y), float(line.heading_at(40.0)) + 0.1)
    assert (s, e_y, e_psi) == (pytest.approx(40.0, abs=1e-3), pytest.approx(0.5, abs=1e-6), pytest.approx(0.1, abs=1e-9))


def test_a_road_line_needs_two_distinct_points():
    with pytest.raises(ValueError, match="two distinct"):
        ReferencePath.road_line([(1.0, 1.0), (1.0, 1.0)])


@pytest.mark.parametrize("lane", [0, 1])
def test_a_curved_scenarios_frame_has_the_curvature_its_road_was_built_with(lane):
    """A TOML road built along a curve gives the planner that curve's own curvature, offset to the
    ego's lane (kappa / (1 - d kappa)), not a fit through the lane's polyline (which overshoots)."""
    import dataclasses

    from planner.scenario import load_bundled

    scenario = load_bundled("curve_30m_41kmh")
    scenario = dataclasses.replace(scenario, ego=dataclasses.replace(scenario.ego, lane=lane))
    frame, kappa = scenario.frame, scenario.road.reference.samples["curvature_1pm"]
    d = lane * scenario.road.lanes[0].width_m
    arc = 1 / 30.0 / (1 - d / 30.0)
    assert kappa.max() == pytest.approx(1 / 30.0, rel=1e-12)
    assert frame.curvature_1pm.max() == pytest.approx(arc, rel=1e-12) and frame.curvature_1pm.min() == 0.0
    on_arc = frame.curvature_1pm == frame.curvature_1pm.max()
    assert np.diff(frame.s_m)[on_arc[1:]].sum() == pytest.approx(77.164 * (1 - d / 30.0), rel=2e-3)  # the file's arc, offset
    x, y = frame.to_cartesian(frame.s_m, np.zeros_like(frame.s_m))
    assert np.abs(scenario.ego_lane.lateral_offset_m(x, y)).max() < 0.002  # on the lane's centre line
    fitted = ReferencePath.road_line(scenario.ego_lane.centre_xy_m)
    assert fitted.curvature_1pm.max() > 1.01 * arc  # what the frame was before


def test_a_road_without_a_reference_curve_gets_the_fitted_frame():
    from planner.scenario import load_bundled

    scenario = load_bundled("single_obstacle_30kmh")
    assert scenario.road.reference is None
    fitted = ReferencePath.road_line(scenario.ego_lane.centre_xy_m)
    assert np.array_equal(scenario.frame.x_m, fitted.x_m) and np.array_equal(scenario.frame.curvature_1pm, fitted.curvature_1pm)


def test_many_points_find_the_feet_one_point_finds():
    """Two or more points find their nearest samples through a k-d tree, one by a scan
    (:data:`planner.reference.NEAREST_BY_SCAN`): the same feet, around a bend and beyond its ends."""
    line = ReferencePath.road_line(bend(30.0))
    rng = np.random.default_rng(3)
    s = rng.uniform(-5.0, line.length_m + 5.0, 400)
    x, y = line.to_cartesian(s, rng.uniform(-6.0, 6.0, s.size))
    together = np.array(line.to_frenet(x, y))
    alone = np.array([line.to_frenet(xi, yi) for xi, yi in zip(x, y)]).T
    np.testing.assert_allclose(together, alone, rtol=0, atol=1e-12)
    np.testing.assert_allclose(together[0], s, rtol=0, atol=1e-6)
