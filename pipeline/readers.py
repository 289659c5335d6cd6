"""Readers for run files: CSV and Parquet through pyarrow, MDF4 through asammdf.

Each reader takes the file's bytes (read once, also hashed for the manifest) and returns the mapped
raw channels as they stand in the file, under the logger's own names, plus the mapped names the
file lacks. Nothing is converted here.
"""

from __future__ import annotations

import io
from dataclasses import dataclass, field

import numpy as np
import pyarrow as pa


@dataclass(frozen=True)
class RawRun:
    """A run file's mapped channels (an Arrow table, one row per sample as in the file), the
    mapped channels it lacks, and the units the file itself states for its channels (MDF4 does;
    CSV and Parquet do not)."""

    table: pa.Table
    missing: tuple[str, ...]
    units: dict[str, str] = field(default_factory=dict)


def _select(table: pa.Table, names: list[str]) -> RawRun:
    present = [n for n in names if n in table.column_names]
    return RawRun(table.select(present), tuple(n for n in names if n not in present))


def read_csv(data: bytes, names: list[str]) -> RawRun:
    import pyarrow.csv as pacsv

    # Strings that mean "no sample" in logger exports become missing values, not parse errors.
    convert = pacsv.ConvertOptions(null_values=["", "NaN", "nan", "NA", "null"], strings_can_be_null=True)
    return _select(pacsv.read_csv(pa.BufferReader(data), convert_options=convert), names)


def read_parquet(data: bytes, names: list[str]) -> RawRun:
    import pyarrow.parquet as pq

    return _select(pq.read_table(pa.BufferReader(data)), names)


def _outside_samples(timestamps: np.ndarray, grid: np.ndarray, gap_factor: float) -> np.ndarray:
    """Grid points that fall inside a gap of the channel's own samples.

    A gap is an interval longer than ``gap_factor`` times the channel's median interval; the
    points within it are missing samples, left to the gap rule instead of being bridged here.
    """
    dt = np.diff(timestamps)
    if dt.size == 0:
        return np.zeros(grid.size, dtype=bool)
    gap_after = dt > gap_factor * np.median(dt)
    before = np.clip(np.searchsorted(timestamps, grid, side="right") - 1, 0, dt.size - 1)
    return gap_after[before] & (grid > timestamps[before]) & (grid < timestamps[before + 1])


def read_mdf(
    data: bytes, names: list[str], time_name: str | None, time_factor: float, resample_hz: float | None, gap_factor: float
) -> RawRun:
    """Resample an MDF4 file's channel groups onto one uniform time base.

    The time base spans the interval every mapped channel covers (no extrapolation), at
    ``resample_hz`` or, by default, the rate of the fastest mapped channel; values (physical, after
    the file's own conversions) are interpolated linearly, integers too. Grid points inside a gap
    of a channel's own samples (see ``_outside_samples``) are missing. Time comes from the groups'
    master channels (seconds), whatever their name, and is reported under ``time_name``, in the
    unit the channel map declares for it (``time_factor`` to SI).
    """
    from asammdf import MDF

    mdf = MDF(io.BytesIO(data))
    try:
        wanted = [n for n in names if n != time_name]
        present = [n for n in wanted if n in mdf.channels_db]
        missing = tuple(n for n in wanted if n not in mdf.channels_db)
        signals = [mdf.get(n) for n in present]
    finally:
        mdf.close()
    if not signals:
        return RawRun(pa.table({}), missing)
    if resample_hz is None:
        resample_hz = max(1.0 / float(np.median(np.diff(s.timestamps))) for s in signals if len(s.timestamps) > 1)
    start = max(float(s.timestamps[0]) for s in signals)
    end = min(float(s.timestamps[-1]) for s in signals)
    grid = start + np.arange(int(np.floor((end - start) * resample_hz + 1e-9)) + 1) / resample_hz
    columns = {}
    for name, signal in zip(present, signals):
        timestamps = np.asarray(signal.timestamps, dtype=float)
        # np.interp, not Signal.interp: asammdf rounds an integer channel's interpolation back to integers.
        values = np.interp(grid, timestamps, np.asarray(signal.samples, dtype=float))
        values[_outside_samples(timestamps, grid, gap_factor)] = np.nan
        columns[name] = values
    if time_name is not None and time_name not in columns:
        columns = {time_name: grid / time_factor, **columns}
    units = {n: s.unit for n, s in zip(present, signals) if s.unit}
    return RawRun(pa.table(columns), missing, units)
