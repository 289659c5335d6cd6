"""Figures for the planner evaluation report, after the paper's Figures 9-12.

Three kinds: the dynamics of one closed-loop run against its limits (Figure 9), the paths of several
runs on the scenario's road (Figures 10 and 11), and each planner's path coloured by the confidence
label of its points (Figure 12).

Figures are made with :class:`matplotlib.figure.Figure`, not pyplot, so that no backend or global
state is touched by whoever imports this module; savefig picks the Agg renderer for PNG by itself.
Every PNG is written atomically and without the "Software" metadata entry (which carries
matplotlib's version), so the same inputs give the same bytes on the same matplotlib.

All inputs are SI and ISO 8855 (x forward, y left); angles are shown in degrees for reading only.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pandas as pd
import shapely
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from foundation.files import atomic_write
from planner.scenario import Scenario
from schemas.labels import LABEL_COLOURS

#: The confidence labels in the order the legend lists them, with the colour each is drawn in.

_DPI = 120
#: How far past the runs' x range the path figures reach on each side, as a share of that range.
_X_MARGIN_SHARE = 0.05


def dynamics(log: pd.DataFrame, limits: Mapping[str, float], path: Path) -> Path:
    """Plot sideslip, lateral acceleration, front-wheel angle and yaw rate against time.

    Each panel carries its limit as dashed lines at plus and minus, so a reader sees at a glance
    how close the run came to what the planner was allowed.

    Parameters
    ----------
    log : pandas.DataFrame
        A closed-loop log with ``t_s, sideslip_rad, ay_mps2, steer_rad, yaw_rate_radps``.
    limits : mapping of str to float
        ``max_sideslip_rad, max_lateral_acceleration_mps2, max_steer_rad, max_yaw_rate_radps``.
    path : pathlib.Path
        Where the PNG goes.

    Returns
    -------
    pathlib.Path
        ``path``, once written.
    """
    panels = (
        ("sideslip [deg]", np.degrees(log["sideslip_rad"]), math.degrees(limits["max_sideslip_rad"])),
        ("lateral acceleration [m/s²]", log["ay_mps2"], limits["max_lateral_acceleration_mps2"]),
        ("front-wheel angle [deg]", np.degrees(log["steer_rad"]), math.degrees(limits["max_steer_rad"])),
        ("yaw rate [deg/s]", np.degrees(log["yaw_rate_radps"]), math.degrees(limits["max_yaw_rate_radps"])),
    )
    fig = Figure(figsize=(7.0, 8.0), layout="constrained")
    axes = fig.subplots(len(panels), 1, sharex=True)
    for ax, (ylabel, values, limit) in zip(axes, panels):
        ax.plot(log["t_s"], values, color="tab:blue")
        for bound in (limit, -limit):
            ax.axhline(bound, color="black", linestyle="--", linewidth=0.8)
        ax.set_ylabel(ylabel)
        ax.grid(True, linewidth=0.3)
    axes[-1].set_xlabel("t [s]")
    return _save(fig, path)


def paths(runs: Mapping[str, pd.DataFrame], scenario: Scenario, path: Path, title: str = "") -> Path:
    """Plot the paths of several runs on the scenario's road, one line per run.

    Parameters
    ----------
    runs : mapping of str to pandas.DataFrame
        Legend label to closed-loop log (with ``x_m, y_m``), drawn in the mapping's order.
    scenario : planner.scenario.Scenario
        Gives the road and the obstacles drawn under the paths.
    path : pathlib.Path
        Where the PNG goes.
    title : str, optional
        The axes' title; none if empty.

    Returns
    -------
    pathlib.Path
        ``path``, once written.
    """
    fig = Figure(figsize=(10.0, 3.5), layout="constrained")
    ax = fig.subplots()
    _draw_road(ax, scenario)
    for label, log in runs.items():
        ax.plot(log["x_m"], log["y_m"], label=label)
    ax.set_xlim(_x_range_m(runs.values()))
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    if title:
        ax.set_title(title)
    ax.legend(loc="best")
    return _save(fig, path)


def confidence_paths(
    logs: Mapping[str, pd.DataFrame], labels: Mapping[str, np.ndarray], scenario: Scenario, path: Path
) -> Path:
    """Plot each planner's path with its points coloured by confidence label, one panel per planner.

    The panels share their axes so that the planners' paths can be compared by eye, and each
    legend counts the labels in its panel so that the share of poor points need not be guessed.

    Parameters
    ----------
    logs : mapping of str to pandas.DataFrame
        Planner name to closed-loop log (with ``x_m, y_m``), one panel each, top to bottom.
    labels : mapping of str to numpy.ndarray
        Planner name to one label per log row, each of :data:`LABEL_COLOURS`.
    scenario : planner.scenario.Scenario
        Gives the road and the obstacles drawn under the paths.
    path : pathlib.Path
        Where the PNG goes; returned once it is written.

    Raises
    ------
    ValueError
        If the planners in ``logs`` and ``labels`` differ, a planner has not one label per row,
        or a label is not one of :data:`LABEL_COLOURS`.
    """
    if set(logs) != set(labels):
        raise ValueError(f"logs are for {sorted(logs)} but labels for {sorted(labels)}")
    fig = Figure(figsize=(10.0, 2.8 * len(logs)), layout="constrained")
    axes = fig.subplots(len(logs), 1, sharex=True, sharey=True, squeeze=False)[:, 0]
    for ax, (planner, log) in zip(axes, logs.items()):
        point_labels = np.asarray(labels[planner])
        if len(point_labels) != len(log):
            raise ValueError(f"{planner}: {len(point_labels)} labels for {len(log)} log rows")
        counts = label_counts(point_labels)
        _draw_road(ax, scenario)
        for label, colour in LABEL_COLOURS.items():
            chosen = point_labels == label
            x_m, y_m = log["x_m"].to_numpy()[chosen], log["y_m"].to_numpy()[chosen]
            ax.scatter(x_m, y_m, s=6, color=colour, label=f"{label} ({counts[label]})")
        ax.set_title(planner)
        ax.set_ylabel("y [m]")
        ax.legend(loc="best", markerscale=2)
    axes[0].set_xlim(_x_range_m(logs.values()))
    axes[-1].set_xlabel("x [m]")
    return _save(fig, path)


def label_counts(labels: np.ndarray) -> dict[str, int]:
    """How many points carry each confidence label, every label present even at zero.

    Parameters
    ----------
    labels : numpy.ndarray
        One of :data:`LABEL_COLOURS`' keys per point.

    Returns
    -------
    dict of str to int
        Label to count, in :data:`LABEL_COLOURS`' order.

    Raises
    ------
    ValueError
        If a label is not one of :data:`LABEL_COLOURS`, which would otherwise go undrawn.
    """
    values, counts = np.unique(np.asarray(labels, dtype=str), return_counts=True)
    unknown = set(values) - set(LABEL_COLOURS)
    if unknown:
        raise ValueError(f"unknown confidence labels {sorted(unknown)}; expected {list(LABEL_COLOURS)}")
    found = dict(zip(values, counts))
    return {label: int(found.get(label, 0)) for label in LABEL_COLOURS}


def _draw_road(ax: Axes, scenario: Scenario) -> None:
    """Draw the road's edges (solid), the boundaries between its lanes (dashed) and its obstacles (filled)."""
    for edge in (scenario.road.right_edge_xy_m, scenario.road.left_edge_xy_m):
        x, y = np.asarray(edge, dtype=float).T
        ax.plot(x, y, color="black", linewidth=1.2)
    lanes = scenario.road.lanes
    for right, left in itertools.pairwise(lanes):
        x, y = _midline(right.centre_xy_m, left.centre_xy_m).T
        ax.plot(x, y, color="grey", linestyle="--", linewidth=0.8)
    for obstacle in scenario.obstacles:
        x, y = obstacle.polygon.exterior.xy
        ax.fill(x, y, facecolor="lightgrey", edgecolor="black", linewidth=0.8)


def _midline(a_xy_m, b_xy_m) -> np.ndarray:
    """The line halfway between two polylines, pairing points at the same share of each line's length.

    Pairing by share of length, at every node of either line, keeps the midline exact for lanes
    whose centre lines have their nodes in different places.
    """
    a, b = shapely.LineString(a_xy_m), shapely.LineString(b_xy_m)
    shares = np.unique(np.concatenate([_node_shares(a), _node_shares(b)]))
    points_a = shapely.get_coordinates(shapely.line_interpolate_point(a, shares, normalized=True))
    points_b = shapely.get_coordinates(shapely.line_interpolate_point(b, shares, normalized=True))
    return (points_a + points_b) / 2


def _node_shares(line: shapely.LineString) -> np.ndarray:
    """Each node's distance along ``line`` as a share of its length, from 0 to 1."""
    return shapely.line_locate_point(line, shapely.points(shapely.get_coordinates(line)), normalized=True)


def _x_range_m(logs) -> tuple[float, float]:
    """The runs' x range widened by :data:`_X_MARGIN_SHARE` on each side (by 1 m if the range has no width)."""
    x = np.concatenate([np.asarray(log["x_m"], dtype=float) for log in logs])
    low, high = float(np.nanmin(x)), float(np.nanmax(x))
    margin = _X_MARGIN_SHARE * (high - low) or 1.0
    return low - margin, high + margin


def _save(fig: Figure, path: Path) -> Path:
    """Write ``fig`` as a PNG atomically, without the matplotlib version in its metadata, so the same figure gives the same bytes."""
    path = Path(path)
    atomic_write(path, lambda tmp: fig.savefig(tmp, format="png", dpi=_DPI, metadata={"Software": None}))
    return path
