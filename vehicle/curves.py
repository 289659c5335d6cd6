"""Plane curves given by their curvature along the arc length: straights, arcs and clothoids.

One definition of the integration, shared by the field tests' curves (:mod:`fieldsim.drivers`)
and the curved roads of scenario files (:mod:`planner.scenario`): the heading is the integral of
the curvature and the position the integral of the heading's direction, both by the trapezoidal
rule over an evenly sampled curvature profile. Curvatures are signed, ISO 8855: positive turns
left (counter-clockwise), so a left curve of radius R has curvature 1/R.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

#: Sampling step of :class:`Curve`'s integration. The trapezoidal rule's position error over a
#: length L is about L h^2 kappa^2 / 12: 0.05 mm over 300 m of a 30 m radius.
CURVE_STEP_M = 0.05


@dataclass(frozen=True)
class Piece:
    """A stretch of a curve over which the curvature changes linearly from start to end.

    A straight has both curvatures 0, an arc both 1/R, a clothoid (Euler spiral) two different
    ones; build them with :func:`straight`, :func:`arc` and :func:`clothoid`.
    """

    length_m: float
    start_curvature_1pm: float
    end_curvature_1pm: float


def straight(length_m: float) -> Piece:
    return Piece(length_m, 0.0, 0.0)


def arc(length_m: float, radius_m: float) -> Piece:
    """An arc of signed radius ``radius_m`` (positive turns left)."""
    return Piece(length_m, 1.0 / radius_m, 1.0 / radius_m)


def clothoid(length_m: float, start_curvature_1pm: float, end_curvature_1pm: float) -> Piece:
    """A transition whose curvature changes linearly from ``start`` to ``end`` over its length."""
    return Piece(length_m, start_curvature_1pm, end_curvature_1pm)


def knots(pieces: Sequence[Piece]) -> tuple[np.ndarray, np.ndarray]:
    """Arc lengths and curvatures at the pieces' ends, between which the curvature is linear.

    Raises ValueError where two pieces meet at different curvatures (a curve's curvature is
    continuous here: put a clothoid between them) or a piece has no positive length.
    """
    if not pieces:
        raise ValueError("a curve needs at least one piece")
    for i, piece in enumerate(pieces):
        if not piece.length_m > 0:
            raise ValueError(f"piece {i} has length {piece.length_m!r}; each piece needs a positive length")
        if i and piece.start_curvature_1pm != pieces[i - 1].end_curvature_1pm:
            raise ValueError(f"piece {i} starts at curvature {piece.start_curvature_1pm} 1/m where piece {i - 1} ends at {pieces[i - 1].end_curvature_1pm} 1/m; join them with a clothoid")
    s = np.cumsum([0.0, *(piece.length_m for piece in pieces)])
    return s, np.array([pieces[0].start_curvature_1pm, *(piece.end_curvature_1pm for piece in pieces)])


def sampled_curvature(pieces: Sequence[Piece], step_m: float) -> tuple[np.ndarray, np.ndarray]:
    """The curvature profile every ``step_m`` from 0 to short of the pieces' total length."""
    s_knots, curvature_knots = knots(pieces)
    s = np.arange(0.0, s_knots[-1], step_m)
    return s, np.interp(s, s_knots, curvature_knots)


def integrate(curvature_1pm, step_m: float, x0_m: float = 0.0, y0_m: float = 0.0, psi0_rad: float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Position and heading along a curvature profile sampled every ``step_m``, from a start pose.

    Returns ``(x_m, y_m, psi_rad)``, one per sample of ``curvature_1pm`` (the first is the start).
    """
    curvature = np.asarray(curvature_1pm, float)
    heading = psi0_rad + np.concatenate([[0.0], np.cumsum(0.5 * (curvature[1:] + curvature[:-1]) * step_m)])
    x = x0_m + np.concatenate([[0.0], np.cumsum(0.5 * (np.cos(heading[1:]) + np.cos(heading[:-1])) * step_m)])
    y = y0_m + np.concatenate([[0.0], np.cumsum(0.5 * (np.sin(heading[1:]) + np.sin(heading[:-1])) * step_m)])
    return x, y, heading


def pose_along(samples: dict[str, np.ndarray], s_m) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(x, y, psi)`` of a sampled line (``s_m``, ``x_m``, ``y_m``, ``psi_rad``: arc length,
    position, unwrapped heading) at the arc lengths ``s_m``: the position on the chords, the
    heading interpolated between samples; beyond the first and last samples along their tangents."""
    s = np.asarray(s_m, float)
    inside = np.clip(s, samples["s_m"][0], samples["s_m"][-1])
    beyond = s - inside
    psi = np.interp(inside, samples["s_m"], samples["psi_rad"])
    x = np.interp(inside, samples["s_m"], samples["x_m"]) + beyond * np.cos(psi)
    y = np.interp(inside, samples["s_m"], samples["y_m"]) + beyond * np.sin(psi)
    return x, y, psi


def offset_along(samples: dict[str, np.ndarray], s_m, d_m) -> tuple[np.ndarray, np.ndarray]:
    """The points ``d_m`` to the left of a sampled line (ISO 8855: negative is right) at its arc
    lengths ``s_m``: along the normal of :func:`pose_along`, the inverse of :func:`feet_on`."""
    x, y, psi = pose_along(samples, s_m)
    d = np.asarray(d_m, float)
    return x - d * np.sin(psi), y + d * np.cos(psi)


def feet_on(samples: dict[str, np.ndarray], nearest: np.ndarray, x_m: np.ndarray, y_m: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(s, d)`` of the points ``(x_m, y_m)`` (1-D) on a sampled line (as :func:`pose_along`'s,
    with ``curvature_1pm``): the arc length of each point's foot, where the line's normal
    (:func:`pose_along`) passes through it, and its offset along that normal (ISO 8855: left
    positive). The one projection onto a sampled line, for the curves of roads
    (:meth:`Curve.stations`) and the planner's paths and frame (``planner.reference``), exactly
    inverse to stepping ``d`` along the normal at ``s``.

    From each point's nearest sample (``nearest``, an index per point, found by the caller), two
    Newton steps along the line: the tangential distance over ``1 - d kappa``, the rate at which
    the foot of a point ``d`` off the line moves with it. A tangent projection alone is off by
    ``delta d kappa`` (4 mm at 5 m off a 30 m radius, a sample spacing of 5 cm); a chord
    projection likewise, by the angle between a chord's normal and the tangent's."""
    along = samples["s_m"][nearest]
    for _ in range(2):
        x, y, psi = pose_along(samples, along)
        c, s = np.cos(psi), np.sin(psi)
        tangential, offset = c * (x_m - x) + s * (y_m - y), c * (y_m - y) - s * (x_m - x)
        inside = (along >= samples["s_m"][0]) & (along <= samples["s_m"][-1])
        kappa = np.where(inside, np.interp(along, samples["s_m"], samples["curvature_1pm"]), 0.0)
        along = along + tangential / np.maximum(1.0 - offset * kappa, 0.1)
    x, y, psi = pose_along(samples, along)
    return along, np.cos(psi) * (y_m - y) - np.sin(psi) * (x_m - x)


@dataclass(frozen=True)
class Curve:
    """A curve of pieces from a start pose, sampled every :data:`CURVE_STEP_M` or less.

    Attributes
    ----------
    pieces : tuple of Piece
    x0_m, y0_m, psi0_rad : float
        Where it starts and its heading there.
    """

    pieces: tuple[Piece, ...]
    x0_m: float = 0.0
    y0_m: float = 0.0
    psi0_rad: float = 0.0

    @property
    def length_m(self) -> float:
        return float(knots(self.pieces)[0][-1])

    @functools.cached_property
    def samples(self) -> dict[str, np.ndarray]:
        """``s_m``, ``x_m``, ``y_m``, ``psi_rad`` and ``curvature_1pm`` from start to end inclusive,
        evenly spaced by at most :data:`CURVE_STEP_M`."""
        s_knots, curvature_knots = knots(self.pieces)
        n = max(2, math.ceil(s_knots[-1] / CURVE_STEP_M) + 1)
        s = np.linspace(0.0, s_knots[-1], n)
        curvature = np.interp(s, s_knots, curvature_knots)
        x, y, psi = integrate(curvature, s[1] - s[0], self.x0_m, self.y0_m, self.psi0_rad)
        return {"s_m": s, "x_m": x, "y_m": y, "psi_rad": psi, "curvature_1pm": curvature}

    def pose_at(self, s_m) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(x, y, psi)`` at arc lengths ``s_m`` (clamped to the curve), interpolated between samples."""
        return pose_along(self.samples, np.clip(s_m, 0.0, self.samples["s_m"][-1]))

    def offset_at(self, s_m, d_m) -> tuple[np.ndarray, np.ndarray]:
        """The points ``d_m`` to the left of the curve (ISO 8855: negative is right) at ``s_m`` (clamped to the curve)."""
        return offset_along(self.samples, np.clip(s_m, 0.0, self.samples["s_m"][-1]), d_m)

    @functools.cached_property
    def _nearest(self):
        from scipy.spatial import cKDTree

        return cKDTree(np.column_stack([self.samples["x_m"], self.samples["y_m"]]))

    def stations(self, x_m, y_m) -> tuple[np.ndarray, np.ndarray]:
        """Arc length along the curve and signed offset from it (left positive) of points: their
        feet on the sampled curve (:func:`feet_on`; its chords stray from the curve by
        ``h^2 kappa / 8``, 0.02 mm on a 15 m radius). Points before the start or past the end get s
        clamped to the curve and the offset square to its first or last tangent; points nearer
        another stretch of the curve than their own (a road that comes back beside itself closer
        than the offset) are placed on the nearer stretch."""
        x, y = np.broadcast_arrays(np.asarray(x_m, float), np.asarray(y_m, float))
        p = self.samples
        _, i = self._nearest.query(np.column_stack([x.ravel(), y.ravel()]))
        along, offset = feet_on(p, i, x.ravel(), y.ravel())
        return np.clip(along, 0.0, p["s_m"][-1]).reshape(x.shape), offset.reshape(x.shape)

    def offset_lengths_m(self, d_m: float) -> np.ndarray:
        """Arc length along the line ``d_m`` to the left, at each of :attr:`samples` (shorter than
        the curve's on the inside of a bend, by ``1 - d kappa``)."""
        x, y = self.offset_at(self.samples["s_m"], d_m)
        return np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(x), np.diff(y)))])

    def max_curvature_1pm(self, d_m: float) -> float:
        """The largest curvature of the line ``d_m`` to the left (``kappa / (1 - d kappa)``);
        infinite where that line folds back (``d kappa >= 1``: the offset exceeds the radius)."""
        kappa = np.array([v for piece in self.pieces for v in (piece.start_curvature_1pm, piece.end_curvature_1pm)])
        if (d_m * kappa >= 1.0).any():
            return math.inf
        return float(np.max(np.abs(kappa / (1.0 - d_m * kappa))))

    def offset_polyline(self, d_m: float, chord_error_m: float) -> np.ndarray:
        """The line ``d_m`` to the left as an ``(n, 2)`` polyline whose chords stray at most
        ``chord_error_m`` from it: evenly spaced samples of the curve, the first and last always,
        only those two on a straight curve.

        Samples ``h`` apart along the curve are ``h (1 - d kappa)`` apart on the offset line, whose
        radius is ``(1 - d kappa) / kappa``, so its chords' sagitta ``chord^2 / (8 r)`` is
        ``h^2 kappa (1 - d kappa) / 8``.
        """
        if not math.isfinite(self.max_curvature_1pm(d_m)):
            raise ValueError(f"the line {d_m} m to the left of the curve folds back: the offset exceeds a radius")
        p = self.samples
        n = len(p["s_m"])
        step = p["s_m"][1] - p["s_m"][0]
        bend = float(np.max(np.abs(p["curvature_1pm"] * (1.0 - d_m * p["curvature_1pm"]))))
        stride = n - 1 if bend == 0 else max(1, int(math.sqrt(8 * chord_error_m / bend) // step))
        keep = np.unique(np.append(np.arange(0, n, stride), n - 1))
        x, y = p["x_m"][keep] - d_m * np.sin(p["psi_rad"][keep]), p["y_m"][keep] + d_m * np.cos(p["psi_rad"][keep])
        return np.column_stack([x, y])
