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


def scalars(found: dict[str, pa.Table], entity: str) -> tuple[np.ndarray, np.ndarray]:
    """A time series: its times (s) and values."""
    table = found[entity]
    times = table.column("time").cast(pa.int64()).to_numpy() / 1e9
    values = np.array([row[0] for row in table.column("Scalars:scalars").to_pylist()])
    return times, values


def content(path: Path) -> dict[str, list[str]]:
    """Everything in the recording, comparable across writes: entity -> its rows, each as sorted JSON."""
    rows = {}
    for static in (True, False):
        for entity, table in tables(path, static).items():
            rows[f"{entity} static={static}"] = sorted(json.dumps(row, sort_keys=True, default=str) for row in table.to_pylist())
    return rows


def verify(path: Path) -> subprocess.CompletedProcess:
    """``rerun rrd verify`` on the file."""
    return subprocess.run([sys.executable, "-m", "rerun", "rrd", "verify", str(path)], capture_output=True, text=True, timeout=120)
