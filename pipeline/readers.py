"""Readers for run files (CSV and Parquet through pyarrow, MDF4 through asammdf) and for the
questionnaire (CSV through pandas, .xlsx through openpyxl).

Each reader takes the file's bytes (read once, also hashed for the manifest) and returns the mapped
raw channels as they stand in the file, under the logger's own names, plus the mapped names the
file lacks. Nothing is converted here. A CSV is read in the dialect the session declares
(``schemas.session.Dialect``); where the header does not split in it, the reader says which
dialect the file looks like instead of guessing.
"""

from __future__ import annotations

import csv
import io
import re
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
import pyarrow as pa

from schemas.session import Dialect
from schemas.units import canonical_unit

#: Delimiters a header is tried with when it does not split with the declared one.
_DELIMITER_NAMES = {";": "semicolon", "\t": "tab", "|": "pipe", ",": "comma"}
_DECIMAL_COMMA = re.compile(r"\d,\d")
_HEAD_BYTES = 1 << 16


@dataclass(frozen=True)
class RawRun:
    """A run file's mapped channels (an Arrow table, one row per sample as in the file), the
    mapped channels it lacks, and the units the file itself states for its channels (MDF4 does;
    CSV and Parquet do not)."""

    table: pa.Table
    missing: tuple[str, ...]
    units: dict[str, str] = field(default_factory=dict)
    first_row: int = 1  # the number of the table's first row in the file (a run cut from a longer log starts later)


class DialectError(ValueError):
    """A CSV file whose header does not split in the declared dialect; the message says what it looks like."""


def _select(table: pa.Table, names: list[str], units: dict[str, str] | None = None) -> RawRun:
    present = [n for n in names if n in table.column_names]
    stated = {n: u for n, u in (units or {}).items() if n in present and u}
    return RawRun(table.select(present), tuple(n for n in names if n not in present), stated)


def without_comments(data: bytes, dialect: Dialect) -> bytes:
    """The file's bytes without the lines that start with the dialect's comment prefix."""
    if dialect.comment is None:
        return data
    prefix = dialect.comment.encode(dialect.encoding)
    return b"".join(line for line in data.splitlines(keepends=True) if not line.lstrip().startswith(prefix))


def _head(data: bytes, dialect: Dialect, lines: int) -> list[list[str]]:
    """The first ``lines`` rows after the skipped ones, split in the dialect (comments removed before)."""
    text = data[:_HEAD_BYTES].decode(dialect.encoding, errors="replace").splitlines()[dialect.skip_rows : dialect.skip_rows + lines]
    return list(csv.reader(text, delimiter=dialect.delimiter))


def suggest_dialect(data: bytes, dialect: Dialect, table: str) -> str | None:
    """Why the header reads as one column, when another delimiter splits it: "looks
    semicolon-separated: set [format] delimiter = ';' (and decimal = ',')". ``table`` is where the
    session sets the dialect. None when the header splits, or nothing better is seen. A decimal
    separator that is also the delimiter cannot be read at all, and says so."""
    if dialect.decimal == dialect.delimiter:
        return f"decimal = {dialect.decimal!r} is also the delimiter: set {table} delimiter to the file's, e.g. ';'"
    rows = _head(data, dialect, 3)
    if not rows or len(rows[0]) > 1:
        return None
    header = dialect.delimiter.join(rows[0])
    for delimiter, name in _DELIMITER_NAMES.items():
        if delimiter != dialect.delimiter and len(header.split(delimiter)) > 1:
            body = "\n".join(dialect.delimiter.join(r) for r in rows[1:])
            decimal = " (and decimal = ',')" if delimiter != "," and dialect.decimal != "," and _DECIMAL_COMMA.search(body) else ""
            shown = "\\t" if delimiter == "\t" else delimiter
            return (
                f"the header reads as one column with delimiter {dialect.delimiter!r}; the file looks {name}-separated: "
                f"set {table} delimiter = '{shown}'{decimal}"
            )
    return None


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _units(cells: list[str]) -> list[str]:
    """A units row's cells, without the brackets loggers put around units ("[km/h]", "(s)")."""
    return [c.strip().strip("[]()").strip() for c in cells]


def read_csv(data: bytes, names: list[str], dialect: Dialect = Dialect()) -> RawRun:
    """A CSV run file's mapped channels, read in ``dialect``; a units row gives ``RawRun.units``."""
    import pyarrow.csv as pacsv

    data = without_comments(data, dialect)
    hint = suggest_dialect(data, dialect, "[format]")
    if hint is not None:
        raise DialectError(hint)
    head = _head(data, dialect, 2)
    cells = _units(head[1]) if len(head) == 2 else []
    numbers = [c for c in cells if _is_number(c.replace(dialect.decimal, "."))]
    units = dict(zip(head[0], cells)) if dialect.units_row else {}
    if dialect.units_row and numbers:
        raise DialectError(
            f"units_row = true, but the line after the header holds numbers, not units (found {numbers[0]!r}): "
            "set units_row = false in [format] if the file has no units row"
        )
    if not dialect.units_row and not numbers and any(canonical_unit(c) is not None for c in cells):
        shown = ", ".join(repr(c) for c in head[1][:3])
        raise DialectError(f"the line after the header holds units ({shown}, …), not samples: set [format] units_row = true")
    read = pacsv.ReadOptions(skip_rows=dialect.skip_rows, skip_rows_after_names=int(dialect.units_row), encoding=dialect.encoding)
    parse = pacsv.ParseOptions(delimiter=dialect.delimiter)
    # Strings that mean "no sample" in logger exports become missing values, not parse errors.
    convert = pacsv.ConvertOptions(
        null_values=["", "NaN", "nan", "NA", "null"], strings_can_be_null=True, decimal_point=dialect.decimal
    )
    return _select(pacsv.read_csv(pa.BufferReader(data), read, parse, convert), names, units)


def read_questionnaire_csv(data: bytes, dialect: Dialect) -> pd.DataFrame:
    """A questionnaire CSV as text cells (empty cells are empty strings), read in ``dialect``."""
    data = without_comments(data, dialect)
    frame = pd.read_csv(
        io.BytesIO(data),
        dtype=str,
        keep_default_na=False,
        skipinitialspace=True,
        sep=dialect.delimiter,
        encoding=dialect.encoding,
        skiprows=dialect.skip_rows,
    ).astype(object)
    hint = suggest_dialect(data, dialect, "[questionnaire]") if len(frame.columns) == 1 else None
    if hint is not None:
        raise DialectError(hint)
    return frame


def read_questionnaire_xlsx(data: bytes, sheet: str | None, skip_rows: int) -> pd.DataFrame:
    """A questionnaire sheet (the workbook's first unless ``sheet`` is named) as text cells: a
    number as written ("7", "7.5"), an empty cell as an empty string; empty rows are dropped.
    A missing sheet raises KeyError with a message naming the sheets there are."""
    import openpyxl

    book = openpyxl.load_workbook(io.BytesIO(data), read_only=True, data_only=True)
    try:
        if sheet is not None and sheet not in book.sheetnames:
            raise KeyError(f"the workbook has no sheet {sheet!r}; its sheets: {', '.join(book.sheetnames)}")
        rows = [
            ["" if v is None else str(v) for v in row]
            for row in (book[sheet] if sheet is not None else book.worksheets[0]).iter_rows(values_only=True)
        ][skip_rows:]
    finally:
        book.close()
    rows = [r for r in rows if any(c.strip() for c in r)]
    if not rows:
        return pd.DataFrame(dtype=object)
    header, body = rows[0], rows[1:]
    width = max(len(header), *(len(r) for r in body)) if body else len(header)
    header = [h if h else f"column {k + 1}" for k, h in enumerate(header + [""] * (width - len(header)))]
    return pd.DataFrame([r + [""] * (width - len(r)) for r in body], columns=header, dtype=object)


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


def _held(timestamps: np.ndarray, values: np.ndarray, grid: np.ndarray, tolerance: float) -> np.ndarray:
    """An event channel on the grid: the last value logged at or before each point (NaN before
    the first). A value logged within ``tolerance`` after a point (rounding of the grid) holds there."""
    before = np.searchsorted(timestamps, grid + tolerance, side="right") - 1
    held = values[np.clip(before, 0, None)].astype(float)
    held[before < 0] = np.nan
    return held


def read_mdf(
    data: bytes,
    names: list[str],
    time_name: str | None,
    time_factor: float,
    resample_hz: float | None,
    gap_factor: float,
    events: tuple[str, ...] = (),
) -> RawRun:
    """Resample an MDF4 file's channel groups onto one uniform time base.

    The time base spans the interval every mapped channel covers (no extrapolation), at
    ``resample_hz`` or, by default, the rate of the fastest mapped channel; values (physical, after
    the file's own conversions) are interpolated linearly, integers too. Grid points inside a gap
    of a channel's own samples (see ``_outside_samples``) are missing. Time comes from the groups'
    master channels (seconds), whatever their name, and is reported under ``time_name``, in the
    unit the channel map declares for it (``time_factor`` to SI). The ``events`` channels (markers
    that cut runs, logged when they change) hold their last value instead and do not narrow the span.
    """
    from asammdf import MDF

    mdf = MDF(io.BytesIO(data))
    try:
        wanted = [n for n in names if n != time_name and n not in events]
        present = [n for n in wanted if n in mdf.channels_db]
        missing = tuple(n for n in wanted if n not in mdf.channels_db)
        signals = [mdf.get(n) for n in present]
        markers = {n: mdf.get(n) for n in events if n in mdf.channels_db}
        missing += tuple(n for n in events if n not in mdf.channels_db)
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
    for name, marker in markers.items():
        columns[name] = _held(np.asarray(marker.timestamps, dtype=float), np.asarray(marker.samples), grid, 1e-6 / resample_hz)
    if time_name is not None and time_name not in columns:
        columns = {time_name: grid / time_factor, **columns}
    units = {n: s.unit for n, s in zip(present, signals) if s.unit}
    return RawRun(pa.table(columns), missing, units)
