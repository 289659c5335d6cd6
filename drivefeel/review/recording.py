"""What every drivefeel recording shares: a reproducible stream, an atomic save, the viewer.

A recording is always written to a file first (a temporary name, renamed when complete), then
opened in the Rerun viewer when there is a display to show it on; headless, the file is the
result. ``rerun FILE.rrd`` (the viewer the SDK installs) opens it later, or anywhere.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import numpy as np

from foundation.files import atomic_write
from schemas.labels import POINT_CATEGORIES, label_rgb

#: The application id of every drivefeel recording.
APPLICATION_ID = "drivefeel"
#: The first timeline: seconds from the start of a run (a duration).
TIMELINE = "time"
#: The second timeline of obstacle manoeuvres: how far the car is past the obstacle's near face
#: along the road, in cm, negative before it. Rerun's timelines are integer sequences or times; a
#: distance in whole centimetres keeps the last points to steer (distances) exact to 1 cm, and runs
#: at one speed but different onsets line up on it, which a time to the obstacle would not give a
#: car that brakes or speeds up.
DISTANCE_TIMELINE = "past_obstacle_cm"
#: The lateral exaggeration of the "lateral ×5" scene views: the scene is logged a second time
#: under :data:`LATERAL_ROOT`, whose ``Transform3D`` scales y (across a straight road) by it.
LATERAL_SCALE = 5.0
LATERAL_ROOT = "/lateral_x5"
#: Rerun's default 3D eye (a 55° vertical field of view) and the width over height of the panel the
#: framing assumes: a wider panel shows more road on either side, a narrower one crops the ends.
#: Two scenes side by side over the plots, in a 1600 x 900 viewer, are about 800 x 380 px each.
VIEW_FOV_Y_RAD = math.radians(55.0)
PANEL_ASPECT = 2.0
#: The margin around a framed manoeuvre, a share of its extent on each axis.
FRAME_MARGIN = 0.15
#: A path point belongs to the manoeuvre (and is framed) once the car is this far across from its
#: lane's centre (a session's run: from where it started): beyond a driver's wander in the lane
#: (up to about 0.4 m in the demo's 80 km/h runs) and a planner's tracking error on a bend (up to
#: 0.3 m on overtaking_curve_50m_53kmh), well within an avoidance's lane change (3.5 m).
FRAMED_OFFSET_M = 0.5


#: Label colours (RGB bytes), from :data:`schemas.labels.LABEL_COLOURS`.
LABEL_RGB = {label: label_rgb(label) for label in POINT_CATEGORIES}


class ReviewError(ValueError):
    """Input a recording cannot be made from; ``message`` names the file, the key and the rule."""

    def __init__(self, message: str):
        super().__init__(message)
        self.message = message


def write_recording(path: Path | str, recording_id: str, name: str, blueprint, log: Callable) -> Path:
    """Write the recording that ``log(stream)`` makes to ``path``, with ``blueprint`` as its layout.

    The stream sends no wall-clock ``log_time``, no log tick and no start time, and its ids are
    fixed, so the same input gives the same content. Nothing is left at ``path`` unless the whole
    recording was written.
    """
    import rerun as rr


    path = Path(path)

    def write(tmp: Path) -> None:
        stream = rr.RecordingStream(APPLICATION_ID, recording_id=recording_id, send_properties=False)
        stream.set_log_time_enabled(False)
        stream.set_log_tick_enabled(False)
        stream.save(tmp, default_blueprint=blueprint)
        stream.send_recording_name(name)
        log(stream)
        stream.flush()
        stream.disconnect()

    atomic_write(path, write)
    return path


def has_display() -> bool:
    """Whether a viewer window can be shown here (macOS and Windows always; Linux with X or Wayland)."""
    return sys.platform in ("darwin", "win32") or bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


def open_viewer(path: Path) -> None:
    """Open ``path`` in the Rerun viewer the SDK installed, without waiting for it to close."""
    subprocess.Popen([sys.executable, "-m", "rerun", str(path)], stdin=subprocess.DEVNULL, start_new_session=True)


def index_columns(t_s, past_cm=None) -> list:
    """The rows' indexes: ``t_s`` on :data:`TIMELINE` and, given, ``past_cm`` on :data:`DISTANCE_TIMELINE`."""
    import rerun as rr

    indexes = [rr.TimeColumn(TIMELINE, duration=np.asarray(t_s, float))]
    if past_cm is not None:
        indexes.append(rr.TimeColumn(DISTANCE_TIMELINE, sequence=np.asarray(past_cm, np.int64)))
    return indexes


def past_obstacle_cm(past_m) -> np.ndarray:
    """Distances past an obstacle (m) as :data:`DISTANCE_TIMELINE` values, whole centimetres."""
    return np.round(np.asarray(past_m, float) * 100.0).astype(np.int64)


def send_series(stream, entity: str, t_s, values, past_cm=None) -> None:
    """A time series on :data:`TIMELINE` (and :data:`DISTANCE_TIMELINE` given ``past_cm``), bulk-logged as one column.

    ``values`` of shape (n, k) are k series from one entity (as limit lines are)."""
    import rerun as rr

    stream.send_columns(entity, indexes=index_columns(t_s, past_cm), columns=rr.Scalars.columns(scalars=np.asarray(values, float)))


def series_style(stream, entity: str, name: str | list[str], rgb: tuple[int, int, int] | list | None = None) -> None:
    """The series' name (and colour), logged once, statically; lists for an entity of several series."""
    import rerun as rr

    colours = None if rgb is None else (list(rgb) if isinstance(rgb, list) else [rgb])
    stream.log(entity, rr.SeriesLines(names=name, colors=colours), static=True)


def marker_style(stream, entity: str, name: str, rgb: tuple[int, int, int]) -> None:
    """A series drawn as markers only (a last point to steer, the time a run settled)."""
    import rerun as rr

    stream.log(entity, rr.SeriesPoints(names=name, colors=[rgb], markers="diamond", marker_sizes=6.0), static=True)


def series_view(name: str, contents: list[str]):
    """A time series view without a legend (legends covered the data): its name says what is drawn and how it is coloured.

    Its x axis spans all the data on whichever timeline is chosen: by default the web viewer
    showed a sequence timeline (``past_obstacle_cm``) only some 20 m around the time cursor, which
    opens at the timeline's end, past every run's data, so the plots came up empty (seen in
    Chromium, ``make review-check``)."""
    import rerun.blueprint as rrb

    everything = rrb.TimeRange(start=rrb.TimeRangeBoundary.infinite(), end=rrb.TimeRangeBoundary.infinite())
    return rrb.TimeSeriesView(origin="/", contents=contents, name=name, plot_legend=rrb.PlotLegend(visible=False), axis_x=rrb.TimeAxis(view_range=everything))


def log_lateral_root(stream) -> None:
    """The entity every "lateral ×5" scene hangs under: y scaled by :data:`LATERAL_SCALE`."""
    import rerun as rr

    stream.log(LATERAL_ROOT, rr.Transform3D(scale=[1.0, LATERAL_SCALE, 1.0]), static=True)
    stream.log(LATERAL_ROOT, rr.ViewCoordinates.FLU, static=True)


def manoeuvre_bounds(points_xy: np.ndarray, fallback_xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The lowest and highest (x, y) of ``points_xy`` (what matters: the car off its lane's centre,
    the obstacles, the last points to steer), or of ``fallback_xy`` where there is none."""
    chosen = np.asarray(points_xy, float).reshape(-1, 2)
    if not len(chosen):
        chosen = np.asarray(fallback_xy, float).reshape(-1, 2)
    return chosen.min(axis=0), chosen.max(axis=0)


def framed_eye(low_xy, high_xy, y_scale: float = 1.0, min_extent_m: float = 8.0):
    """Eye controls that frame the box ``low_xy``..``high_xy`` (y scaled by ``y_scale``) from above,
    with :data:`FRAME_MARGIN` around it, in a panel :data:`PANEL_ASPECT` wide for its height."""
    low, high = np.asarray(low_xy, float) * [1.0, y_scale], np.asarray(high_xy, float) * [1.0, y_scale]
    length, width = (np.maximum(high - low, [min_extent_m, min_extent_m / PANEL_ASPECT]) * (1 + 2 * FRAME_MARGIN)).tolist()
    height_m = max(length / PANEL_ASPECT, width) / (2 * math.tan(VIEW_FOV_Y_RAD / 2))
    return top_down(tuple(float(v) for v in (low + high) / 2), height_m)


def colormap_rgb(values, vmin: float, vmax: float, name: str = "viridis") -> np.ndarray:
    """``values`` (any shape) as RGB bytes of a matplotlib colour map over [vmin, vmax]: shape + (3,)."""
    from matplotlib import colormaps

    scaled = np.clip((np.asarray(values, float) - vmin) / (vmax - vmin if vmax > vmin else 1.0), 0.0, 1.0)
    return (colormaps[name](scaled)[..., :3] * 255).round().astype(np.uint8)


def grid_mesh(x: np.ndarray, y: np.ndarray, rgb: np.ndarray, z: float = 0.0):
    """A flat heat map over the evenly spaced grid x by y (z constant): ``rr.Mesh3D``, one rectangle
    from (x[0], y[0]) to (x[-1], y[-1]) textured with the image ``rgb`` of shape (len(y), len(x), 3),
    whose pixel (i, j) is at (x[j], y[i]) (row-major over y, as :func:`planner.fields.on_grid`
    returns values; texture coordinates on the first and last pixels' centres).

    A textured rectangle rather than a mesh with a coloured vertex per grid node: the nodes'
    positions, colours and triangles took 4.7 MB of the demo evaluation's 12.7 MB recording, its
    heat maps; the image is 3 bytes a node.
    """
    import rerun as rr

    x, y = np.asarray(x, float), np.asarray(y, float)
    nx, ny = len(x), len(y)
    u0, u1 = 0.5 / nx, 1.0 - 0.5 / nx
    v0, v1 = 0.5 / ny, 1.0 - 0.5 / ny
    corners = [(x[0], y[0], z), (x[-1], y[0], z), (x[-1], y[-1], z), (x[0], y[-1], z)]
    return rr.Mesh3D(
        vertex_positions=corners,
        triangle_indices=[(0, 1, 2), (0, 2, 3)],
        vertex_texcoords=[(u0, v0), (u1, v0), (u1, v1), (u0, v1)],
        albedo_texture=np.ascontiguousarray(np.asarray(rgb, np.uint8).reshape(ny, nx, 3)),
    )


def top_down(centre_xy: tuple[float, float], height_m: float):
    """Eye controls that look straight down on the plane at ``centre_xy``, x to the right, y (left) up."""
    import rerun.blueprint as rrb

    x, y = centre_xy
    return rrb.EyeControls3D(position=[x, y, height_m], look_target=[x, y, 0.0], eye_up=[0.0, 1.0, 0.0])
