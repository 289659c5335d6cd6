"""Schemas for ``session.toml``: the session's fields, its channel map and its ``[[runs]]`` table.

``session.toml`` is turned into three frames before validation (one row for the session, one row
per channel, one row per run entry, indexed from 1 as they appear in the file) so that every
failure names the key (column) and the entry (row).
"""

from __future__ import annotations

import codecs
import functools
from dataclasses import asdict, dataclass
from pathlib import Path

import pandas as pd
import pandera.pandas as pa

from schemas.checks import (
    elementwise,
    id_check,
    is_date,
    is_integer,
    is_number,
    is_positive,
    is_text,
    optional,
    presence_schema,
    required,
)
from schemas.signals import REQUIRED_SIGNALS, SIGNALS
from schemas.units import UNITS, canonical_unit

TESTS = ("turning", "obstacle_avoidance")
RUN_FILE_SUFFIXES = (".csv", ".parquet", ".mf4", ".mdf")
GEOMETRY: dict[str, tuple[str, ...]] = {
    "turning": ("curve_radius_m",),
    "obstacle_avoidance": ("obstacle_x_m", "obstacle_width_m", "lane_width_m"),
}
GEOMETRY_KEYS: tuple[str, ...] = tuple(dict.fromkeys(key for keys in GEOMETRY.values() for key in keys))
DEFAULT_SCALE = (1, 10)
QUESTIONNAIRE_SUFFIXES = (".csv", ".xlsx")
#: How a run file's time column counts: numbers since the log's start ("elapsed", in the t_s
#: channel's unit, s or ms), Unix epoch numbers ("unix", same units), or ISO-8601 date-times text.
TIME_FORMATS = ("elapsed", "unix", "iso8601")
WINDOW_KEYS = ("start_s", "end_s", "event_channel", "event_value")
MOUNTING_ANGLES = ("roll", "pitch", "yaw")


def is_mounting(value) -> bool:
    """``[logger] imu_mounting_deg``: a table of some of roll, pitch and yaw, each a number of degrees."""
    return isinstance(value, dict) and set(value) <= set(MOUNTING_ANGLES) and all(is_number(v) for v in value.values())


@dataclass(frozen=True)
class Dialect:
    """How a CSV file is written: what ``[format]`` (a run's ``format`` table, the
    ``[questionnaire]`` table) declares. The defaults are RFC 4180 CSV as pandas/pyarrow write it.

    Attributes
    ----------
    delimiter : str
        The one character between fields.
    decimal : str
        The decimal separator of numbers, "." or ",".
    encoding : str
        The text encoding, any name Python's codecs know ("utf-8", "latin-1", "cp1252").
    skip_rows : int
        Lines before the header row (a logger's preamble).
    units_row : bool
        The line after the header holds each column's unit; it is checked against ``[channels]``.
    comment : str | None
        Lines starting with this text are skipped wherever they are.
    time : str
        How the time column counts (``TIME_FORMATS``); applies to CSV and Parquet run files.
    """

    delimiter: str = ","
    decimal: str = "."
    encoding: str = "utf-8"
    skip_rows: int = 0
    units_row: bool = False
    comment: str | None = None
    time: str = "elapsed"

    def as_dict(self) -> dict:
        return asdict(self)


def _is_encoding(value) -> bool:
    try:
        return isinstance(value, str) and codecs.lookup(value) is not None
    except LookupError:
        return False


def dialect_columns(prefix: str, given, keys: tuple[str, ...] = tuple(Dialect.__dataclass_fields__)) -> dict[str, pa.Column]:
    """The optional dialect keys (``Dialect``'s fields, or the subset ``keys``) as ``prefix`` + key,
    those of them in ``given`` only: a schema's every column costs a deep copy when it is built,
    and most sessions declare no dialect."""
    checks = {
        "delimiter": elementwise(lambda v: isinstance(v, str) and len(v) == 1 and v not in "\r\n\"", "delimiter", "must be one character"),
        "decimal": elementwise(lambda v: v in (".", ","), "decimal", "must be '.' or ','"),
        "encoding": elementwise(_is_encoding, "encoding", "must be a text encoding Python knows, e.g. 'utf-8', 'latin-1', 'cp1252'"),
        "skip_rows": elementwise(lambda v: is_integer(v) and v >= 0, "skip_rows", "must be an integer >= 0"),
        "units_row": elementwise(lambda v: isinstance(v, bool), "boolean", "must be true or false"),
        "comment": elementwise(is_text, "text", "must be a non-empty string"),
        "time": elementwise(lambda v: v in TIME_FORMATS, "time_format", f"must be one of {', '.join(TIME_FORMATS)}"),
    }
    return {f"{prefix}{key}": optional(checks[key]) for key in keys if f"{prefix}{key}" in given}


#: The dialect keys a questionnaire CSV takes (it has no units row and no time column).
QUESTIONNAIRE_DIALECT_KEYS = ("delimiter", "decimal", "encoding", "skip_rows", "comment")


def session_fields_schema(folder_name: str, given=()) -> pa.DataFrameSchema:
    """The session's own fields; its id must also be the name of its folder. ``given`` names the
    fields the session has (the dialect keys are checked where given)."""
    return pa.DataFrameSchema(
        {
            "session_id": required(
                id_check(),
                elementwise(lambda v: v == folder_name, "matches_folder", f"must equal the folder name {folder_name!r}"),
            ),
            "date": required(elementwise(is_date, "iso_date", "must be a date, YYYY-MM-DD")),
            "track": required(elementwise(is_text, "text", "must be a non-empty string")),
            "vehicle": required(elementwise(is_text, "text", "must be a non-empty string")),
            "simulated": required(elementwise(lambda v: isinstance(v, bool), "boolean", "must be true or false")),
            "description": optional(elementwise(lambda v: isinstance(v, str), "text", "must be a string")),
            "questionnaire.scale": optional(
                elementwise(
                    lambda v: isinstance(v, list) and len(v) == 2 and all(map(is_integer, v)) and v[0] < v[1],
                    "scale",
                    "must be [lowest, highest], two integers in rising order",
                )
            ),
            "logger.resample_hz": optional(elementwise(is_positive, "positive", "must be a number > 0")),
            "questionnaire.file": optional(
                elementwise(
                    lambda v: isinstance(v, str) and Path(v).suffix.lower() in QUESTIONNAIRE_SUFFIXES,
                    "file_format",
                    f"must end in one of {', '.join(QUESTIONNAIRE_SUFFIXES)}",
                )
            ),
            "questionnaire.sheet": optional(elementwise(is_text, "text", "must be a non-empty string")),
            **dialect_columns("questionnaire.", given, QUESTIONNAIRE_DIALECT_KEYS),
            **dialect_columns("format.", given),
            "logger.imu_mounting_deg": optional(
                elementwise(
                    is_mounting,
                    "imu_mounting",
                    "must be a table {roll = …, pitch = …, yaw = …} of the IMU frame's angles to the vehicle's in degrees (a missing one is 0)",
                )
            ),
        },
        strict=True,
        name="session.toml",
    )


def _unit_fits(unit, signal) -> bool:
    """The unit measures the dimension of the signal (or one of them is unknown: other rules say so)."""
    known = canonical_unit(unit) if isinstance(unit, str) else None
    return known is None or signal not in SIGNALS or UNITS[known][0] == SIGNALS[signal].dimension


def channels_schema(signals: pd.Series) -> pa.DataFrameSchema:
    """The ``[channels]`` map, indexed by raw name: canonical name, unit and optional sign/scale.

    ``signals`` gives the canonical name each raw channel is mapped to (for the unit's dimension).
    """
    return pa.DataFrameSchema(
        {
            "canonical": required(
                elementwise(lambda v: v in SIGNALS, "known_signal", f"must be one of {', '.join(SIGNALS)}"),
                pa.Check(lambda s: ~s.duplicated(keep=False), name="unique_signal", error="a canonical signal is mapped twice"),
            ),
            "unit": required(
                elementwise(
                    lambda v: isinstance(v, str) and canonical_unit(v) is not None,
                    "known_unit",
                    f"must be one of {', '.join(UNITS)}",
                ),
                pa.Check(
                    lambda units: pd.Series([_unit_fits(u, signals.get(raw)) for raw, u in units.items()], index=units.index),
                    name="unit_dimension",
                    error="the unit does not measure what the signal is",
                ),
            ),
            "sign": optional(elementwise(lambda v: v in (-1, 1) and not isinstance(v, bool), "sign", "must be 1 or -1")),
            "scale": optional(elementwise(is_positive, "positive", "must be a number > 0")),
        },
        strict=True,
        name="session.toml [channels]",
    )


def required_signals_schema() -> pa.DataFrameSchema:
    """Indexed by the required canonical signals: is each one mapped in ``[channels]``?"""
    return presence_schema(
        "required_signal", f"every required signal ({', '.join(REQUIRED_SIGNALS)}) must be mapped", "session.toml [channels]"
    )


def inside_folder(session_dir: Path, file) -> bool:
    """True when ``file`` names a path inside the session folder once symlinks are followed."""
    if not isinstance(file, str) or file == "":
        return False
    relative = Path(file)
    if relative.is_absolute() or ".." in relative.parts:
        return False
    root = session_dir.resolve()
    return (session_dir / relative).resolve().is_relative_to(root)


def _geometry_check(key: str, tests: pd.Series) -> pa.Check:
    """The key must be a positive number on runs whose test (``tests``, by entry) needs it."""
    needed_by = [test for test, keys in GEOMETRY.items() if key in keys]

    def check(values: pd.Series) -> pd.Series:
        return ~tests.reindex(values.index).isin(needed_by) | values.map(is_positive)

    return pa.Check(check, name="test_geometry", error=f"must be a number > 0 for {' and '.join(needed_by)} runs", ignore_na=False)


def _window_checks(windows: pd.DataFrame) -> dict[str, pa.Column]:
    """A run cut from a longer log: ``start_s``/``end_s`` (either may be left out: the log's
    start, its end), or ``event_channel`` with ``event_value``; not both kinds. ``windows`` holds
    every entry's four keys (missing where not given)."""
    given = windows.notna()
    by_time = given["start_s"] | given["end_s"]
    by_event = given["event_channel"] | given["event_value"]

    def order(ends: pd.Series) -> pd.Series:
        starts = windows["start_s"].reindex(ends.index)
        pairs = zip(starts, ends)
        return pd.Series([not (is_number(s) and is_number(e)) or s < e for s, e in pairs], index=ends.index)

    def one_kind(values: pd.Series) -> pd.Series:
        index = values.index
        return ~(by_time & by_event).reindex(index) & (given["event_channel"] == given["event_value"]).reindex(index)

    number = elementwise(is_number, "window_number", "must be a number (seconds on the log's time base, or the event's raw value)")
    kind = pa.Check(
        one_kind,
        name="window_keys",
        error="give start_s/end_s, or event_channel together with event_value, not both",
        ignore_na=False,
    )
    return {
        "start_s": pa.Column(object, [number], nullable=True),
        "end_s": pa.Column(object, [number, pa.Check(order, name="window_order", error="must be greater than start_s")], nullable=True),
        "event_channel": pa.Column(object, [elementwise(is_text, "text", "must be a non-empty string"), kind], nullable=True),
        "event_value": pa.Column(object, [number], nullable=True),
    }


def runs_schema(
    session_dir: Path, questionnaire_run_ids: pd.Series, tests: pd.Series, windows: pd.DataFrame, given=()
) -> pa.DataFrameSchema:
    """The ``[[runs]]`` entries, indexed by entry number, cross-checked against the questionnaire.

    ``tests`` gives each entry's test, which decides the geometry it needs; ``windows`` each
    entry's ``WINDOW_KEYS``. Every geometry and window key is a column (missing where an entry
    lacks it) so that a run without the geometry of its test fails. A run's ``format`` table
    arrives as ``format.<key>`` columns; ``given`` names the columns the entries have.
    """
    answered = set(questionnaire_run_ids)
    resolved = functools.cache(lambda file: inside_folder(session_dir, file))

    def inside(file) -> bool:
        return isinstance(file, str) and resolved(file)
    return pa.DataFrameSchema(
        {
            "run_id": required(
                id_check(),
                pa.Check(lambda s: ~s.duplicated(keep=False), name="unique_run_id", error="run ids must be unique in a session"),
                elementwise(lambda v: v in answered, "has_questionnaire_row", "the run has no row in the questionnaire"),
            ),
            "driver_id": required(id_check()),
            "test": required(elementwise(lambda v: v in TESTS, "known_test", f"must be one of {', '.join(TESTS)}")),
            "file": required(
                elementwise(inside, "file_inside_session", "must be a relative path inside the session folder"),
                elementwise(
                    lambda v: not inside(v) or (session_dir / v).is_file(),
                    "file_exists",
                    "the run file does not exist",
                ),
                elementwise(
                    lambda v: not isinstance(v, str) or Path(v).suffix.lower() in RUN_FILE_SUFFIXES,
                    "file_format",
                    f"must end in one of {', '.join(RUN_FILE_SUFFIXES)}",
                ),
            ),
            "target_speed_kmh": required(elementwise(is_positive, "positive", "must be a number > 0")),
            **{key: pa.Column(object, _geometry_check(key, tests), nullable=True) for key in GEOMETRY_KEYS},
            **(_window_checks(windows) if any(key in given for key in WINDOW_KEYS) else {}),
            **dialect_columns("format.", given),
        },
        strict=True,
        name="session.toml [[runs]]",
    )
