"""Plane curves from their curvature: closed-form arcs and clothoids, the offset polylines' chord
error, and the field tests' turning path, which must be what fieldsim integrated before the move."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely
from scipy.special import fresnel

from fieldsim.drivers import PATH_STEP_M, Path
from vehicle import curves


def test_an_arc_ends_where_the_circle_puts_it():
    radius_m, angle_rad = 30.0, math.pi / 2
    curve = curves.Curve((curves.arc(radius_m * angle_rad, radius_m),), x0_m=1.0, y0_m=2.0)
    p = curve.samples
    assert p["s_m"][-1] == radius_m * angle_rad and np.diff(p["s_m"]).max() <= curves.CURVE_STEP_M
    assert (p["x_m"][-1], p["y_m"][-1]) == pytest.approx((1.0 + radius_m * math.sin(angle_rad), 2.0 + radius_m * (1 - math.cos(angle_rad))), abs=1e-5)
    assert p["psi_rad"][-1] == pytest.approx(angle_rad, abs=1e-12)
    # every sample lies on the circle about (1, 32)
    np.testing.assert_allclose(np.hypot(p["x_m"] - 1.0, p["y_m"] - 32.0), radius_m, atol=1e-5)


def test_a_right_arc_turns_clockwise():
    curve = curves.Curve((curves.arc(10.0, -20.0),))
    x, y, psi = curve.pose_at(10.0)
    assert psi == pytest.approx(-0.5) and y < 0


def test_a_clothoid_follows_the_fresnel_integrals():
    length_m, end_curvature_1pm = 40.0, 1 / 30.0
    curve = curves.Curve((curves.clothoid(length_m, 0.0, end_curvature_1pm),))
    scale = math.sqrt(math.pi * length_m / end_curvature_1pm)  # A sqrt(pi), A^2 = L / kappa
    s = np.linspace(0.0, length_m, 9)
    fresnel_s, fresnel_c = fresnel(s / scale)
    x, y, psi = curve.pose_at(s)
    # the trapezoidal rule's error, about L h^2 max|d2(cos, sin psi)/ds2| / 12, is 1.4e-5 m here
    np.testing.assert_allclose(x, scale * fresnel_c, atol=2e-5)
    np.testing.assert_allclose(y, scale * fresnel_s, atol=2e-5)
    np.testing.assert_allclose(psi, s**2 * end_curvature_1pm / (2 * length_m), atol=1e-12)


def test_pieces_must_join_at_one_curvature():
    with pytest.raises(ValueError, match="clothoid"):
        curves.knots((curves.straight(10.0), curves.arc(10.0, 30.0)))
    with pytest.raises(ValueError, match="positive length"):
        curves.knots((curves.straight(0.0),))
    s, kappa = curves.knots((curves.straight(10.0), curves.clothoid(5.0, 0.0, 0.1), curves.arc(3.0, 10.0)))
    np.testing.assert_array_equal(s, [0.0, 10.0, 15.0, 18.0])
    np.testing.assert_array_equal(kappa, [0.0, 0.0, 0.1, 0.1])


@pytest.mark.parametrize("d_m", [-1.75, 0.0, 5.25])
def test_an_offset_polyline_strays_less_than_its_chord_error(d_m: float):
    curve = curves.Curve((curves.straight(20.0), curves.clothoid(17.0, 0.0, 1 / 30), curves.arc(60.0, 30.0), curves.clothoid(17.0, 1 / 30, 0.0)))
    chord_error_m = 1e-3
    polyline = curve.offset_polyline(d_m, chord_error_m)
    s = np.linspace(0.0, curve.length_m, 20001)
    exact = shapely.points(*curve.offset_at(s, d_m))
    stray = shapely.distance(exact, shapely.LineString(polyline))
    assert stray.max() <= chord_error_m
    # coarse enough to matter: more than a third of the allowed error is used
    assert stray.max() > chord_error_m / 3
    assert len(polyline) < len(s) / 10


def test_a_straight_offset_polyline_is_its_two_ends():
    curve = curves.Curve((curves.straight(200.0),), x0_m=-20.0)
    np.testing.assert_allclose(curve.offset_polyline(3.5, 1e-3), [[-20.0, 3.5], [180.0, 3.5]], atol=1e-12)


def test_a_line_offset_beyond_the_radius_folds_back():
    curve = curves.Curve((curves.arc(20.0, 5.0),))
    assert curve.max_curvature_1pm(-1.0) == pytest.approx(1 / 6)
    assert curve.max_curvature_1pm(5.0) == math.inf
    with pytest.raises(ValueError, match="folds back"):
        curve.offset_polyline(5.25, 1e-3)


def integrated_before_the_move(curvature: np.ndarray, step_m: float, x0_m: float):
    """``fieldsim.drivers.Path.from_curvature`` as it was before the integration moved to
    ``vehicle.curves`` (commit 88e57e3): the oracle the moved code must reproduce."""
    heading = np.concatenate([[0.0], np.cumsum(0.5 * (curvature[1:] + curvature[:-1]) * step_m)])
    x = x0_m + np.concatenate([[0.0], np.cumsum(0.5 * (np.cos(heading[1:]) + np.cos(heading[:-1])) * step_m)])
    y = np.concatenate([[0.0], np.cumsum(0.5 * (np.sin(heading[1:]) + np.sin(heading[:-1])) * step_m)])
    return x, y


@pytest.mark.parametrize("radius_m", [30.0, 50.0])
def test_the_turning_runs_path_is_what_fieldsim_integrated_before_the_move(radius_m: float):
    speed_mps, lead_s, transition_s, run_out_s, angle_deg = 11.0, 2.0, 1.5, 2.0, 180.0  # TestDesign's defaults
    lead, transition, run_out = speed_mps * lead_s, speed_mps * transition_s, speed_mps * run_out_s
    arc = radius_m * math.radians(angle_deg) - transition
    lengths = [5.0 + lead, transition, arc, transition, run_out + 30.0]
    # the profile as turning_run sampled it before
    knots = np.cumsum([0.0, *lengths])
    s_before = np.arange(0.0, knots[-1], PATH_STEP_M)
    curvature_before = np.interp(s_before, knots, [0.0, 0.0, 1 / radius_m, 1 / radius_m, 0.0, 0.0])
    pieces = (curves.straight(lengths[0]), curves.clothoid(transition, 0.0, 1 / radius_m), curves.arc(arc, radius_m), curves.clothoid(transition, 1 / radius_m, 0.0), curves.straight(lengths[4]))
    s, curvature = curves.sampled_curvature(pieces, PATH_STEP_M)
    np.testing.assert_allclose(s, s_before, rtol=0, atol=1e-12)
    np.testing.assert_allclose(curvature, curvature_before, rtol=0, atol=1e-12)
    path = Path.from_curvature(curvature, PATH_STEP_M, x0_m=-5.0)
    x, y = integrated_before_the_move(curvature_before, PATH_STEP_M, -5.0)
    np.testing.assert_allclose(path.x, x, rtol=0, atol=1e-12)
    np.testing.assert_allclose(path.y, y, rtol=0, atol=1e-12)
    # and the path turns the design's angle
    assert path.heading[-1] == pytest.approx(math.radians(angle_deg), abs=1e-3)


def test_stations_give_back_the_arc_length_and_offset_points_were_placed_at():
    curve = curves.Curve((curves.straight(20.0), curves.clothoid(17.0, 0.0, 1 / 30), curves.arc(60.0, 30.0)), x0_m=3.0, psi0_rad=0.3)
    s = np.array([0.0, 10.0, 25.0, 50.0, 96.9])
    d = np.array([0.5, -1.75, 3.5, 5.25, -0.2])
    along, offset = curve.stations(*curve.offset_at(s, d))
    np.testing.assert_allclose(along, s, atol=1e-4)
    np.testing.assert_allclose(offset, d, atol=1e-4)
    # between the samples too: along the nearest sample's tangent, 4 mm off at 5 m from the arc
    rng = np.random.default_rng(0)
    s, d = rng.uniform(0.0, 96.9, 2000), rng.uniform(-6.0, 6.0, 2000)
    along, offset = curve.stations(*curve.offset_at(s, d))
    np.testing.assert_allclose(along, s, rtol=0, atol=1e-6)
    np.testing.assert_allclose(offset, d, rtol=0, atol=1e-6)


def test_an_offset_line_is_shorter_inside_a_bend_by_its_offset_times_the_angle():
    radius_m, length_m = 30.0, 60.0
    curve = curves.Curve((curves.arc(length_m, radius_m),))
    for d_m in (-1.75, 3.5):
        assert curve.offset_lengths_m(d_m)[-1] == pytest.approx((radius_m - d_m) * length_m / radius_m, abs=1e-4)
    assert curve.offset_lengths_m(0.0)[-1] == pytest.approx(length_m, abs=1e-4)  # chords of the integrated samples
