"""Footprints on the plane: the vehicle's rectangle along a path, its clearance to obstacles and road.

Geometry is shapely's (vectorised over a path's samples); only the placing of the rectangle is ours.
"""

from __future__ import annotations

import numpy as np
import shapely


def footprints(x_m, y_m, psi_rad, length_m: float, width_m: float) -> np.ndarray:
    """One rectangle per sample, centred on ``(x_m, y_m)`` and turned by ``psi_rad`` (array of polygons)."""
    x, y, psi = (np.asarray(v, dtype=float) for v in (x_m, y_m, psi_rad))
    local = 0.5 * np.array([[length_m, width_m], [-length_m, width_m], [-length_m, -width_m], [length_m, -width_m]])
    cos, sin = np.cos(psi)[:, None], np.sin(psi)[:, None]
    corners = np.stack([x[:, None] + cos * local[:, 0] - sin * local[:, 1], y[:, None] + sin * local[:, 0] + cos * local[:, 1]], axis=-1)
    return shapely.polygons(corners)


def obstacle(near_face_x_m: float, length_m: float, width_m: float, centre_y_m: float = 0.0):
    """An axis-aligned box obstacle whose near face (the one approached in +x) is at ``near_face_x_m``."""
    return shapely.box(near_face_x_m, centre_y_m - width_m / 2, near_face_x_m + length_m, centre_y_m + width_m / 2)


def clearance_m(shapes: np.ndarray, other) -> np.ndarray:
    """Distance from each footprint to ``other``; 0 where they touch or overlap."""
    return shapely.distance(shapes, other)


def road_margin_m(shapes: np.ndarray, road) -> np.ndarray:
    """How far each footprint stays inside ``road``: its distance to the road's edge, or, where it
    leaves the road, minus how far its worst corner is outside."""
    inside = shapely.within(shapes, road)
    outside = ~inside
    margin = np.empty(len(shapes))
    margin[inside] = shapely.distance(shapes[inside], road.boundary)
    if outside.any():
        corners = shapely.points(shapely.get_coordinates(shapes[outside])).reshape(int(outside.sum()), -1)
        margin[outside] = -shapely.distance(corners, road).max(axis=1)
    return margin
