"""Reading recordings back with the SDK's own reader (``rerun.chunk.RrdReader``), for the review tests."""

from __future__ import annotations

import json
import subprocess
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np
import pyarrow as pa

ROW_ID = "rerun.controls.RowId"


def archetypes(path: Path) -> dict[str, set[str]]:
    """Entity path -> the archetypes logged there (short names: ``Scalars``, ``Points3D``...)."""
    from rerun.chunk import RrdReader

    found: dict[str, set[str]] = defaultdict(set)
    for chunk in RrdReader(path).store().stream():
        for name in chunk.to_record_batch().schema.names:
            if ":" in name:
                found[chunk.entity_path].add(name.split(":")[0])
    return dict(found)


def tables(path: Path, static: bool = False) -> dict[str, pa.Table]:
    """Entity path -> its temporal rows (or its static ones), row ids dropped, sorted by ``time``."""
    from rerun.chunk import RrdReader

    batches: dict[str, list[pa.RecordBatch]] = defaultdict(list)
    for chunk in RrdReader(path).store().stream():
        if chunk.is_static != static:
            continue
        batch = chunk.to_record_batch()
        batches[chunk.entity_path].append(batch.drop_columns([ROW_ID]) if ROW_ID in batch.schema.names else batch)
    out = {}
    for entity, parts in batches.items():
        table = pa.concat_tables([pa.Table.from_batches([b]) for b in parts], promote_options="permissive")
        out[entity] = table.sort_by("time") if "time" in table.column_names else table
    return out


def packed(rgb) -> list[int]:
    """RGB rows as Rerun stores colours: one uint32 0xRRGGBBAA each, opaque."""
    rgb = np.asarray(rgb, np.uint32).reshape(-1, 3)
    return ((rgb[:, 0] << 24) | (rgb[:, 1] << 16) | (rgb[:, 2] << 8) | 0xFF).tolist()


def column(found: dict[str, pa.Table], entity: str, component: str) -> list:
    """One component's values at ``entity`` of :func:`tables`, row by row, as Python objects."""
    return found[entity].column(component).to_pylist()


def heat_map(found: dict[str, pa.Table], entity: str) -> tuple[np.ndarray, np.ndarray, float, np.ndarray]:
    """A heat map of :func:`drivefeel.review.recording.grid_mesh`: its grid's x and y (from the
    rectangle's corners and the texture's size), its height z and its pixels (len(y), len(x), 3)."""
    [corners] = column(found, entity, "Mesh3D:vertex_positions")
    [[image]] = column(found, entity, "Mesh3D:albedo_texture_format")
    [[pixels]] = column(found, entity, "Mesh3D:albedo_texture_buffer")
    corners = np.asarray(corners, float)
    (x0, y0, z), (x1, y1, _) = corners[0], corners[2]
    width, height = image["width"], image["height"]
    return np.linspace(x0, x1, width), np.linspace(y0, y1, height), float(z), np.asarray(pixels, np.uint8).reshape(height, width, 3)


def scalars(found: dict[str, pa.Table], entity: str) -> tuple[np.ndarray, np.ndarray]:
    """A time series: its times (s) and values."""
    table = found[entity]
    times = table.column("time").cast(pa.int64()).to_numpy() / 1e9
    values = np.array([row[0] for row in table.column("Scalars:scalars").to_pylist()])
    return times, values


class Rows:
    """An entity's rows, compared as a multiset: equal when, row for row in some order, the rows
    as JSON (keys sorted) are the same.

    Arrow decides first: the same columns (by name) holding the same values in time order are the
    same rows, and nothing is converted. Only when Arrow sees a difference (NaN is never equal to
    itself in Arrow, and rows of one time may come in another order) are the rows compared as
    sorted JSON text, row by row, which is slow on the large recordings.
    """

    def __init__(self, table: pa.Table):
        self.table = table.select(sorted(table.column_names))

    def json(self) -> list[str]:
        return sorted(json.dumps(row, sort_keys=True, default=str) for row in self.table.to_pylist())

    def __eq__(self, other) -> bool:
        if not isinstance(other, Rows):
            return NotImplemented
        return self.table.equals(other.table) or self.json() == other.json()

    def __repr__(self) -> str:
        return f"Rows({self.table.num_rows} rows: {', '.join(self.table.column_names)})"


def content(path: Path) -> dict[str, Rows]:
    """Everything in the recording, comparable across writes: entity -> its :class:`Rows`."""
    rows = {}
    for static in (True, False):
        for entity, table in tables(path, static).items():
            rows[f"{entity} static={static}"] = Rows(table)
    return rows


def verify(path: Path) -> subprocess.CompletedProcess:
    """``rerun rrd verify`` on the file."""
    return subprocess.run([sys.executable, "-m", "rerun", "rrd", "verify", str(path)], capture_output=True, text=True, timeout=120)
