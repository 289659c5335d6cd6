"""Potential fields of the planner's cost: obstacles and road edges, written once in CasADi.

Each field is a CasADi expression of the ego's position; :func:`obstacle_field` and
:func:`road_field` wrap them as ``casadi.Function`` objects that the MPC embeds symbolically and
that :func:`on_grid` evaluates numerically (for heat maps and tests). No numpy twin exists.

Obstacle: the paper's form ``1 / (dx^2 + dy^2 + xi)`` (weighted by S in the cost), with dx and dy
measured in the obstacle's own axes and in units of the half-extents of the combined footprint
(obstacle plus ego, plus a margin). The field is therefore an elongated hill shaped like the
space the ego's centre must keep out of: on that footprint's boundary ``dx^2 + dy^2 = 1``. A round
hill of the plain form is narrower than the spacing of the prediction points at speed, and plans
tunnel through it; the stretched one is seen from every point along the obstacle.

Road: zero inside the lane and rising quadratically once the ego's side comes within
``edge_margin_m`` of an edge, through a softplus so that it is smooth. An inverse-distance edge
potential would act everywhere and push the car off the lane centre; this one does not.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np


class Box(Protocol):
    """An obstacle's footprint: centre, heading, length and width (SI, ISO 8855)."""

    x_m: float
    y_m: float
    psi_rad: float
    length_m: float
    width_m: float


@dataclass(frozen=True)
class FieldSettings:
    """Shape of the potential fields.

    Attributes
    ----------
    xi : float
        Keeps the obstacle field finite at its centre: its peak is ``1 / xi``.
    longitudinal_margin_m, lateral_margin_m : float
        Added to the combined half-length and half-width of obstacle and ego.
    edge_margin_m : float
        The road field starts when the ego's side is this close to an edge.
    edge_sharpness_1pm : float
        Sharpness of the softplus that smooths the road field's onset (1/m).
    """

    xi: float = 0.1
    longitudinal_margin_m: float = 1.0
    lateral_margin_m: float = 0.3
    edge_margin_m: float = 0.2
    edge_sharpness_1pm: float = 20.0

    def __post_init__(self):
        if min(self.xi, self.edge_sharpness_1pm) <= 0 or min(self.longitudinal_margin_m, self.lateral_margin_m, self.edge_margin_m) < 0:
            raise ValueError("xi and edge_sharpness_1pm must be > 0, the margins >= 0")


def keep_out_distance_squared(x, y, obstacle: Box, ego_length_m: float, ego_width_m: float, settings: FieldSettings = FieldSettings()):
    """``dx^2 + dy^2`` in the obstacle's axes, in units of the combined footprint's half-extents:
    1 on the boundary of the space the ego's centre must keep out of, below 1 inside it."""
    import casadi

    half_length = (obstacle.length_m + ego_length_m) / 2 + settings.longitudinal_margin_m
    half_width = (obstacle.width_m + ego_width_m) / 2 + settings.lateral_margin_m
    c, s = np.cos(obstacle.psi_rad), np.sin(obstacle.psi_rad)
    along = (c * (x - obstacle.x_m) + s * (y - obstacle.y_m)) / half_length
    across = (-s * (x - obstacle.x_m) + c * (y - obstacle.y_m)) / half_width
    return casadi.power(along, 2) + casadi.power(across, 2)


def obstacle_potential(x, y, obstacle: Box, ego_length_m: float, ego_width_m: float, settings: FieldSettings = FieldSettings()):
    """The obstacle field at (x, y) (CasADi expressions or numbers): 1 / (dx^2 + dy^2 + xi)."""
    return 1 / (keep_out_distance_squared(x, y, obstacle, ego_length_m, ego_width_m, settings) + settings.xi)


def _softplus(casadi, z):
    """log(1 + e^z), without overflow."""
    return casadi.fmax(z, 0) + casadi.log1p(casadi.exp(-casadi.fabs(z)))


def road_potential(y, right_edge_y_m: float, left_edge_y_m: float, ego_width_m: float, settings: FieldSettings = FieldSettings()):
    """The road field at lateral position y of a straight road along x (m^2 beyond the margin)."""
    import casadi

    k = settings.edge_sharpness_1pm
    left_intrusion = y + ego_width_m / 2 - (left_edge_y_m - settings.edge_margin_m)
    right_intrusion = (right_edge_y_m + settings.edge_margin_m) - (y - ego_width_m / 2)
    return casadi.power(_softplus(casadi, k * left_intrusion) / k, 2) + casadi.power(_softplus(casadi, k * right_intrusion) / k, 2)


def obstacle_field(obstacles: list[Box], ego_length_m: float, ego_width_m: float, settings: FieldSettings = FieldSettings()):
    """``casadi.Function`` (x, y) -> the sum of the obstacles' fields."""
    import casadi

    x, y = casadi.SX.sym("x"), casadi.SX.sym("y")
    total = sum((obstacle_potential(x, y, o, ego_length_m, ego_width_m, settings) for o in obstacles), casadi.SX(0))
    return casadi.Function("obstacle_field", [x, y], [total], ["x_m", "y_m"], ["potential"])


def road_field(right_edge_y_m: float, left_edge_y_m: float, ego_width_m: float, settings: FieldSettings = FieldSettings()):
    """``casadi.Function`` (x, y) -> the road field (independent of x on a straight road)."""
    import casadi

    x, y = casadi.SX.sym("x"), casadi.SX.sym("y")
    return casadi.Function("road_field", [x, y], [road_potential(y, right_edge_y_m, left_edge_y_m, ego_width_m, settings) + 0 * x], ["x_m", "y_m"], ["potential"])


def scene_field(obstacles: list[Box], right_edge_y_m: float, left_edge_y_m: float, ego_length_m: float, ego_width_m: float, S: float, L: float, settings: FieldSettings = FieldSettings()):
    """``casadi.Function`` (x, y) -> ``S * obstacle fields + L * road field``: the part of the
    planner's cost that the scene alone sets (the planner's stage cost and the review's heat map)."""
    import casadi

    x, y = casadi.SX.sym("x"), casadi.SX.sym("y")
    obstacle = obstacle_field(obstacles, ego_length_m, ego_width_m, settings)(x, y)
    road = road_field(right_edge_y_m, left_edge_y_m, ego_width_m, settings)(x, y)
    return casadi.Function("scene_field", [x, y], [S * obstacle + L * road], ["x_m", "y_m"], ["potential"])


def on_grid(field, x_m: np.ndarray, y_m: np.ndarray) -> np.ndarray:
    """``field`` evaluated on the grid x_m by y_m: an array of shape (len(y_m), len(x_m)), for heat maps."""
    xx, yy = np.meshgrid(np.asarray(x_m, float), np.asarray(y_m, float))
    values = field.map(xx.size)(xx.ravel()[None, :], yy.ravel()[None, :])
    return np.array(values).reshape(xx.shape)
