"""The footprint's margin to the road's edge, inside and outside, in one call."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from vehicle.footprint import footprints, road_margin_m

ROAD = shapely.box(0.0, -2.0, 100.0, 2.0)  # 4 m wide, along x


def test_the_margin_is_the_distance_to_the_edge_inside_and_the_worst_corner_outside():
    # a 4 m x 2 m car: centred, 0.5 m left, 1.5 m left (its left corners 0.5 m out), across the
    # road (its corners on the edges), and 1.2 m past the right edge with a 0.3 rad yaw
    x = np.array([50.0, 50.0, 50.0, 50.0, 50.0])
    y = np.array([0.0, 0.5, 1.5, 0.0, -2.2])
    psi = np.array([0.0, 0.0, 0.0, np.pi / 2, 0.3])
    shapes = footprints(x, y, psi, 4.0, 2.0)
    corner_y = -2.2 + 2.0 * np.sin(-0.3) - 1.0 * np.cos(0.3)  # its lowest corner: back right
    expected = [1.0, 0.5, -0.5, 0.0, -(-2.0 - corner_y)]
    np.testing.assert_allclose(road_margin_m(shapes, ROAD), expected, rtol=0, atol=1e-12)
    # each footprint's margin is its own, whatever else is in the call
    np.testing.assert_allclose([road_margin_m(shapes[k : k + 1], ROAD)[0] for k in range(len(shapes))], expected, rtol=0, atol=1e-12)


@pytest.mark.parametrize("y_m", [[0.0, 0.5], [3.0, 4.0]])
def test_all_inside_all_outside_and_none(y_m):
    shapes = footprints([20.0, 30.0], y_m, [0.0, 0.0], 4.0, 2.0)
    margin = road_margin_m(shapes, ROAD)
    assert margin.shape == (2,) and ((margin > 0).all() if y_m[0] == 0.0 else (margin < 0).all())
    assert road_margin_m(shapes[:0], ROAD).shape == (0,)
