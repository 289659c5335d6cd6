"""Readers for run files: CSV and Parquet through pyarrow, MDF4 through asammdf.

Each reader takes the file's bytes (read once, also hashed for the manifest) and returns the mapped
raw channels as they stand in the file, under the logger's own names, plus the mapped names the
file lacks. Nothing is converted here.
"""

from __future__ import annotations

import io
from dataclasses import dataclass

import numpy as np
import pyarrow as pa


@dataclass(frozen=True)
class RawRun:
    """A run file's mapped channels (an Arrow table, one row per sample as in the file) and the
    mapped channels it lacks."""

    table: pa.Table
    missing: tuple[str, ...]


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


def read_mdf(data: bytes, names: list[str], time_name: str | None, time_factor: float, resample_hz: float | None) -> RawRun:
    """Resample an MDF4 file's channel groups onto one uniform time base.

    The time base spans the interval every mapped channel covers (no extrapolation), at
    ``resample_hz`` or, by default, the rate of the fastest mapped channel; values are
    interpolated linearly (asammdf's ``Signal.interp``). The master time (seconds) is reported
    under ``time_name``, in the unit the channel map declares for it (``time_factor`` to SI).
    """
    from asammdf import MDF

    mdf = MDF(io.BytesIO(data))
    try:
        masters = {mdf.groups[g].channels[mdf.masters_db[g]].name for g in mdf.masters_db}
        wanted = [n for n in names if n != time_name or n not in masters]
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
    columns = {n: np.asarray(s.interp(grid).samples, dtype=float) for n, s in zip(present, signals)}
    if time_name is not None and time_name not in columns:
        columns = {time_name: grid / time_factor, **columns}
    return RawRun(pa.table(columns), missing)
