"""What every drivefeel recording shares: a reproducible stream, an atomic save, the viewer.

A recording is always written to a file first (a temporary name, renamed when complete), then
opened in the Rerun viewer when there is a display to show it on; headless, the file is the
result. ``rerun FILE.rrd`` (the viewer the SDK installs) opens it later, or anywhere.
"""

from __future__ import annotations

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
#: The one timeline: seconds from the start of a run (a duration).
TIMELINE = "time"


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


def send_series(stream, entity: str, t_s, values) -> None:
    """A time series on :data:`TIMELINE`, bulk-logged as one column."""
    import rerun as rr

    stream.send_columns(entity, indexes=[rr.TimeColumn(TIMELINE, duration=np.asarray(t_s, float))], columns=rr.Scalars.columns(scalars=np.asarray(values, float)))


def series_style(stream, entity: str, name: str, rgb: tuple[int, int, int] | None = None) -> None:
    """The series' legend name (and colour), logged once, statically."""
    import rerun as rr

    stream.log(entity, rr.SeriesLines(names=name, colors=None if rgb is None else [rgb]), static=True)


def colormap_rgb(values, vmin: float, vmax: float, name: str = "viridis") -> np.ndarray:
    """``values`` (any shape) as RGB bytes of a matplotlib colour map over [vmin, vmax]: shape + (3,)."""
    from matplotlib import colormaps

    scaled = np.clip((np.asarray(values, float) - vmin) / (vmax - vmin if vmax > vmin else 1.0), 0.0, 1.0)
    return (colormaps[name](scaled)[..., :3] * 255).round().astype(np.uint8)


def grid_mesh(x: np.ndarray, y: np.ndarray, rgb: np.ndarray, z: float = 0.0):
    """A flat heat map: ``rr.Mesh3D`` over the grid x by y (z constant), vertex ``rgb`` of shape (len(y), len(x), 3).

    Vertex (i, j) sits at (x[j], y[i]); row-major, as :func:`planner.fields.on_grid` returns values.
    """
    import rerun as rr

    xx, yy = np.meshgrid(np.asarray(x, float), np.asarray(y, float))
    positions = np.column_stack([xx.ravel(), yy.ravel(), np.full(xx.size, z)])
    nx, ny = len(x), len(y)
    corner = (np.arange(ny - 1)[:, None] * nx + np.arange(nx - 1)[None, :]).ravel()
    triangles = np.concatenate([np.column_stack([corner, corner + 1, corner + nx + 1]), np.column_stack([corner, corner + nx + 1, corner + nx])])
    return rr.Mesh3D(vertex_positions=positions, triangle_indices=triangles, vertex_colors=np.asarray(rgb, np.uint8).reshape(-1, 3))


def top_down(centre_xy: tuple[float, float], height_m: float):
    """Eye controls that look straight down on the plane at ``centre_xy``, x to the right, y (left) up."""
    import rerun.blueprint as rrb

    x, y = centre_xy
    return rrb.EyeControls3D(position=[x, y, height_m], look_target=[x, y, 0.0], eye_up=[0.0, 1.0, 0.0])
