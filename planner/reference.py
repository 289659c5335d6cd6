"""A path along its arc length, and the road-aligned (Frenet) frame the planner plans in.

:class:`ReferencePath` is a path sampled along its arc length ``s``: the plan the planner hands to
the tracker, and the road's reference line (:meth:`ReferencePath.road_line`: the ego lane's centre
line as a smoothing cubic spline, so its curvature is continuous). A point's Frenet coordinates are
``(s, d)``: the arc length of its foot on the path and its offset along the path's left normal
there (ISO 8855: left positive); :meth:`ReferencePath.to_frenet` and
:meth:`ReferencePath.to_cartesian` go both ways (:func:`vehicle.curves.feet_on` and
:func:`vehicle.curves.offset_along`, the projection the road curves use too), inverse to each other
to 1e-13 m where the foot is unique (closer to the path than its radius of curvature): 2000 points
3.5 m and 10 m off a 30 m arc sampled every 0.1 m come back to where they were placed, and lie
within 0.03 mm along and 0.04 mm across of their feet on the true arc (the chords' sag). Beyond
its ends the path runs on along its end tangents, so a horizon that reaches past a road's end
still has coordinates.

Between samples the position is on the chords and the heading is interpolated; a road line is
sampled every :data:`ROAD_LINE_STEP_M`, where a chord strays from a 30 m arc by 0.04 mm and its
direction from the tangent by 1.7 mrad.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np

from vehicle.curves import feet_on, offset_along

#: The road line's sample spacing: the chord of a 30 m radius arc strays 0.1^2 / (8 * 30) m from it,
#: and its direction from the tangent's by at most 0.1 / (2 * 30) rad.
ROAD_LINE_STEP_M = 0.1
#: The road line's smoothing: the spline's RMS distance from the file's centre-line points (m). At
#: 1 mm it follows a 30 m arc given every 2 m to within 1.5 % in curvature (a ripple at the
#: points' spacing) and 0.2 mrad in heading at the line's ends (at 2 cm the ends swung by 9-18 mrad
#: and the curvature was 2.4 % short).
ROAD_LINE_TOLERANCE_M = 0.001
#: Chords longer than this get points inserted before the fit (a straight given by its two ends);
#: shorter ones are left alone: points inserted on a curve's chords put corners into it.
ROAD_LINE_LONGEST_CHORD_M = 10.0
#: Up to this many points, :meth:`ReferencePath.to_frenet` finds each one's nearest sample by a
#: scan of all samples (one point on the 50 m curve's 3465 samples in 20 us, where a k-d tree query
#: took 62 us, as a tracker's step asks); more go through a k-d tree (2 points 65 us against the
#: scan's 116, a plan's 31 points 0.19 ms against 1.2 ms, a run's 811 points 3.1 ms against 51 ms).
NEAREST_BY_SCAN = 1


@dataclass(frozen=True, eq=False)
class ReferencePath:
    """A path sampled along its arc length.

    Parameters
    ----------
    x_m, y_m : array
        Points of the path in the plant's frame, a fraction of a metre to a few metres apart.
    psi_rad : array
        Heading of the path's tangent at each point, continuous (not wrapped to +-pi).
    curvature_1pm : array
        Curvature at each point, positive to the left.

    The arc length ``s_m`` is the running sum of the chords. Between samples the path is linear
    in ``s``; beyond its ends it runs on along its first and last chords.
    """

    x_m: np.ndarray
    y_m: np.ndarray
    psi_rad: np.ndarray
    curvature_1pm: np.ndarray
    s_m: np.ndarray = field(init=False)

    def __post_init__(self):
        arrays = [np.asarray(a, dtype=float) for a in (self.x_m, self.y_m, self.psi_rad, self.curvature_1pm)]
        if len({a.shape for a in arrays}) != 1 or arrays[0].ndim != 1 or arrays[0].size < 2:
            raise ValueError("a reference path needs x, y, psi and curvature as 1-D arrays of one length, at least 2")
        if not all(np.isfinite(a).all() for a in arrays):
            raise ValueError("a reference path must be finite")
        chords = np.hypot(np.diff(arrays[0]), np.diff(arrays[1]))
        if not (chords > 0).all():
            raise ValueError("a reference path's points must be distinct, one after the other")
        if np.abs(np.diff(arrays[2])).max() >= math.pi / 2:
            raise ValueError("a reference path's heading must be continuous (unwrapped) and finely sampled")
        for name, a in zip(("x_m", "y_m", "psi_rad", "curvature_1pm"), arrays):
            object.__setattr__(self, name, a)
        object.__setattr__(self, "s_m", np.concatenate([[0.0], np.cumsum(chords)]))

    @classmethod
    def road_line(cls, points_xy_m, tolerance_m: float = ROAD_LINE_TOLERANCE_M, step_m: float = ROAD_LINE_STEP_M) -> ReferencePath:
        """A road's reference line through a polyline (a lane's centre line), with continuous curvature.

        The polyline's points (with points inserted on chords longer than
        :data:`ROAD_LINE_LONGEST_CHORD_M`) are fitted by a parametric smoothing cubic spline
        (``scipy.interpolate.splprep``, C2, so heading and curvature are continuous) that stays
        within ``tolerance_m`` RMS of them; it is then sampled every ``step_m`` of arc length, its
        heading and curvature taken from the spline's derivatives. A straight polyline gives a
        straight line (curvature 0 to rounding).
        """
        from scipy import interpolate

        points = np.asarray(points_xy_m, float)
        keep = np.concatenate([[True], np.hypot(*np.diff(points, axis=0).T) > 1e-9])
        points = points[keep]
        if len(points) < 2:
            raise ValueError("a road line needs at least two distinct points")
        pieces = [points[:1]]
        for a, b in zip(points[:-1], points[1:]):
            n = max(1, math.ceil(math.hypot(*(b - a)) / ROAD_LINE_LONGEST_CHORD_M))
            pieces.append(a + np.outer(np.arange(1, n + 1) / n, b - a))
        points = np.vstack(pieces)
        if len(points) < 4:  # a cubic needs four points: split the chords in three
            points = np.vstack([points[:1], *[a + np.outer(np.arange(1, 4) / 3, b - a) for a, b in zip(points[:-1], points[1:])]])
        s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))])
        tck, _ = interpolate.splprep([points[:, 0], points[:, 1]], u=s / s[-1], k=3, s=len(points) * tolerance_m**2)
        fine = np.linspace(0.0, 1.0, max(2, math.ceil(s[-1] / step_m) + 1))
        sx, sy = interpolate.splev(fine, tck)
        dx, dy = interpolate.splev(fine, tck, der=1)
        ddx, ddy = interpolate.splev(fine, tck, der=2)
        heading = np.unwrap(np.arctan2(dy, dx))
        curvature = (dx * ddy - dy * ddx) / np.hypot(dx, dy) ** 3
        return cls(np.asarray(sx), np.asarray(sy), heading, curvature)

    @property
    def length_m(self) -> float:
        return float(self.s_m[-1])

    def to_frenet(self, x_m, y_m) -> tuple[np.ndarray, np.ndarray]:
        """``(s, d)`` of points: the arc length of each one's foot on the path and its offset along
        the path's left normal there (:func:`vehicle.curves.feet_on`, from the nearest sample);
        beyond the first and last samples the path runs on along its end tangents."""
        x, y = np.broadcast_arrays(np.asarray(x_m, float), np.asarray(y_m, float))
        px, py = x.ravel(), y.ravel()
        if px.size <= NEAREST_BY_SCAN:
            nearest = np.argmin((self.x_m[:, None] - px) ** 2 + (self.y_m[:, None] - py) ** 2, axis=0)
        else:
            nearest = self._sample_tree.query(np.column_stack([px, py]))[1]
        s, d = feet_on(self._samples, nearest, px, py)
        return s.reshape(x.shape), d.reshape(x.shape)

    def frenet(self, x_m: float, y_m: float, psi_rad: float) -> tuple[float, float, float]:
        """``(s, e_y, e_psi)`` of a pose: its Frenet coordinates and its heading relative to the
        path, in [-pi, pi]."""
        s, d = self.to_frenet(x_m, y_m)
        return float(s), float(d), math.remainder(psi_rad - float(self.heading_at(s)), 2 * math.pi)

    def to_cartesian(self, s_m, d_m) -> tuple[np.ndarray, np.ndarray]:
        """``(x, y)`` of Frenet coordinates (the inverse of :meth:`to_frenet`): ``d`` along the
        left normal at ``s`` (:func:`vehicle.curves.offset_along`)."""
        s, d = np.broadcast_arrays(np.asarray(s_m, float), np.asarray(d_m, float))
        return offset_along(self._samples, s, d)

    @functools.cached_property
    def _sample_tree(self):
        """A k-d tree of the samples, for the nearest sample of many points at once."""
        from scipy.spatial import cKDTree

        return cKDTree(np.column_stack([self.x_m, self.y_m]))

    @functools.cached_property
    def _samples(self) -> dict[str, np.ndarray]:
        return {"s_m": self.s_m, "x_m": self.x_m, "y_m": self.y_m, "psi_rad": self.psi_rad, "curvature_1pm": self.curvature_1pm}

    def heading_at(self, s_m) -> np.ndarray:
        """The tangent's heading at the arc lengths ``s_m`` (the end values beyond the ends)."""
        return np.interp(s_m, self.s_m, self.psi_rad)

    def curvature_at(self, s_m) -> np.ndarray:
        """Curvature at the arc lengths ``s_m`` (the end values beyond the ends: a tracker's
        horizon that reaches past a plan's end keeps the plan's last curvature)."""
        return np.interp(s_m, self.s_m, self.curvature_1pm)
