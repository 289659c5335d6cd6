"""The potential fields (the last points to steer are in tests/vehicle/test_steering_point.py)."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from planner import fields
from vehicle.params import vehicle

EGO = vehicle()
OBSTACLE = SimpleNamespace(x_m=50.0, y_m=0.0, psi_rad=0.0, length_m=4.0, width_m=1.8)
SETTINGS = fields.FieldSettings()
HALF_LENGTH = (OBSTACLE.length_m + EGO.length_m) / 2 + SETTINGS.longitudinal_margin_m
HALF_WIDTH = (OBSTACLE.width_m + EGO.width_m) / 2 + SETTINGS.lateral_margin_m


def obstacle_field(*obstacles):
    return fields.obstacle_field(list(obstacles) or [OBSTACLE], EGO.length_m, EGO.width_m)


def value(field, x, y) -> float:
    return float(field(x, y))


def test_obstacle_field_peaks_at_the_obstacle_and_is_shaped_like_the_combined_footprint():
    f = obstacle_field()
    assert value(f, 50.0, 0.0) == pytest.approx(1 / SETTINGS.xi)
    boundary = 1 / (1 + SETTINGS.xi)
    # on the boundary of the space the ego's centre must keep out of, ahead and beside
    assert value(f, 50.0 + HALF_LENGTH, 0.0) == pytest.approx(boundary)
    assert value(f, 50.0, HALF_WIDTH) == pytest.approx(boundary)
    assert value(f, 50.0 - HALF_LENGTH, 0.0) == pytest.approx(boundary)
    # stretched along x: the same distance costs more ahead than beside
    assert value(f, 50.0 - 3.0, 0.0) > value(f, 50.0, -3.0)
    xs = np.linspace(0.0, 49.0, 50)
    assert np.all(np.diff([value(f, x, 0.0) for x in xs]) > 0)  # rises all the way in


def test_a_turned_obstacle_turns_its_field():
    turned = SimpleNamespace(**{**vars(OBSTACLE), "psi_rad": math.pi / 2})
    f, g = obstacle_field(), obstacle_field(turned)
    for dx, dy in ((3.0, 0.5), (-1.0, 2.0), (0.0, 4.0)):
        assert value(g, 50.0 - dy, dx) == pytest.approx(value(f, 50.0 + dx, dy))


def test_fields_add_up_over_obstacles():
    other = SimpleNamespace(**{**vars(OBSTACLE), "x_m": 80.0, "y_m": 3.5})
    both = obstacle_field(OBSTACLE, other)
    for x, y in ((40.0, 1.0), (65.0, 2.0), (80.0, 3.0)):
        assert value(both, x, y) == pytest.approx(value(obstacle_field(OBSTACLE), x, y) + value(obstacle_field(other), x, y))


def test_road_field_is_flat_in_the_lane_and_rises_towards_each_edge():
    f = fields.road_field(-1.75, 5.25, EGO.width_m)
    assert value(f, 0.0, 0.0) < 1e-9 and value(f, 0.0, 3.5) < 1e-9  # both lane centres: nothing
    inside = (-1.75 + SETTINGS.edge_margin_m + EGO.width_m / 2, 5.25 - SETTINGS.edge_margin_m - EGO.width_m / 2)
    ys = np.linspace(inside[1], 6.0, 40)
    assert np.all(np.diff([value(f, 0.0, y) for y in ys]) > 0)
    # beyond the onset it grows like the square of the intrusion
    deep = 1.0
    assert value(f, 0.0, inside[1] + deep) == pytest.approx(deep**2, rel=0.01)
    assert value(f, 0.0, inside[0] - deep) == pytest.approx(deep**2, rel=0.01)
    assert value(f, 0.0, inside[1] + deep) == pytest.approx(value(f, 100.0, inside[1] + deep))  # straight road: no x


def test_the_grid_is_the_same_function_and_gradients_are_finite():
    import casadi

    f = obstacle_field()
    x, y = np.linspace(30, 70, 41), np.linspace(-2, 6, 17)
    grid = fields.on_grid(f, x, y)
    assert grid.shape == (17, 41)
    assert grid[8, 20] == pytest.approx(value(f, x[20], y[8]))
    # the expression on plain numbers is the same formula
    assert float(fields.obstacle_potential(x[5], y[3], OBSTACLE, EGO.length_m, EGO.width_m)) == pytest.approx(grid[3, 5])
    px, py = casadi.SX.sym("x"), casadi.SX.sym("y")
    total = fields.obstacle_potential(px, py, OBSTACLE, EGO.length_m, EGO.width_m) + fields.road_potential(py, -1.75, 5.25, EGO.width_m)
    gradient = casadi.Function("g", [px, py], [casadi.gradient(total, casadi.vertcat(px, py))])
    rng = np.random.default_rng(0)
    for px_, py_ in zip(rng.uniform(-100, 200, 500), rng.uniform(-30, 30, 500)):
        assert np.all(np.isfinite(np.array(gradient(px_, py_))))


def test_field_settings_are_checked():
    with pytest.raises(ValueError):
        fields.FieldSettings(xi=0.0)
