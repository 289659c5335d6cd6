"""A raw session's metadata and questionnaire: parsed, validated, and turned into specs.

``load_session`` reads ``session.toml`` and the questionnaire of one session folder and applies
the schemas of ``schemas.session`` and ``schemas.questionnaire``. What fails at session level
makes the session unusable; what fails for one run entry or one questionnaire row keeps only
that run out.
"""

from __future__ import annotations

import datetime as dt
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import pandas as pd

from pipeline.failures import Failure, validate
from pipeline.readers import (
    DialectError,
    read_questionnaire_csv,
    read_questionnaire_xlsx,
)
from schemas.questionnaire import COLUMNS, ITEMS, parse_answers, questionnaire_schema
from schemas.session import (
    DEFAULT_SCALE,
    GEOMETRY_KEYS,
    MOUNTING_ANGLES,
    QUESTIONNAIRE_DIALECT_KEYS,
    WINDOW_KEYS,
    Dialect,
    channels_schema,
    inside_folder,
    required_signals_schema,
    runs_schema,
    session_fields_schema,
)
from schemas.signals import REQUIRED_SIGNALS
from schemas.units import canonical_unit, si_factor

SESSION_FILE = "session.toml"
QUESTIONNAIRE_FILES = ("questionnaire.csv", "questionnaire.xlsx")


@dataclass(frozen=True)
class Channel:
    """A raw channel and how it becomes a canonical signal: ``canonical = raw * factor``."""

    raw_name: str
    canonical: str
    unit: str
    factor: float


@dataclass(frozen=True)
class RunSpec:
    """One ``[[runs]]`` entry (its number in session.toml), in SI units. A run cut from a longer
    log has a window: ``start_s``/``end_s`` on the log's time base, or the span where the raw
    ``event_channel`` equals ``event_value``; ``dialect`` is how its file is written."""

    entry: int
    run_id: str
    driver_id: str
    test: str
    file: str
    target_speed_mps: float
    geometry: dict[str, float]
    dialect: Dialect = Dialect()
    start_s: float | None = None
    end_s: float | None = None
    event_channel: str | None = None
    event_value: float | None = None

    @property
    def cut(self) -> bool:
        """True when the run is a window of its file, not all of it."""
        return any(v is not None for v in (self.start_s, self.end_s, self.event_channel))


@dataclass(frozen=True)
class SessionSpec:
    """A session whose metadata passed: what ingestion needs to read and convert its runs."""

    session_id: str
    date: str
    track: str
    vehicle: str
    simulated: bool
    description: str
    scale: tuple[int, int]
    resample_hz: float | None
    channels: tuple[Channel, ...]
    runs: tuple[RunSpec, ...]
    imu_mounting_deg: tuple[float, float, float] = (0.0, 0.0, 0.0)  # roll, pitch, yaw of the IMU frame


@dataclass
class LoadedSession:
    """What ``load_session`` found: the spec (None when the session is unusable), the valid
    questionnaire rows (answers as integers), every failure, the run ids kept out, and the
    questionnaire as written (None when it could not be read)."""

    spec: SessionSpec | None
    questionnaire: pd.DataFrame
    failures: list[Failure] = field(default_factory=list)
    rejected_runs: set[str] = field(default_factory=set)
    answers: pd.DataFrame | None = None
    questionnaire_format: dict[str, dict] = field(default_factory=dict)  # its file (in the session): how it was read


def _flatten(document: dict, skip: tuple[str, ...] = ("channels", "runs")) -> dict:
    """Fields with their tables (``[questionnaire]``, ``[logger]``, ``[format]``) as dotted keys."""
    fields = {}
    for key, value in document.items():
        if key in skip:
            continue
        if isinstance(value, dict):
            fields.update({f"{key}.{k}": v for k, v in value.items()})
        else:
            fields[key] = value
    return fields


def dialect_of(session_format: dict, run_format: dict | None = None) -> Dialect:
    """The dialect a run file is read in: ``[format]``, with the run's own ``format`` table over it."""
    return Dialect(**{**session_format, **(run_format or {})})


def _questionnaire_file(fields: dict, files: Mapping[str, bytes | None]) -> str | list[str]:
    """The questionnaire's name in the session: ``[questionnaire] file``, else whichever of
    questionnaire.csv and questionnaire.xlsx is there (the list of both when both are)."""
    if "questionnaire.file" in fields:
        return fields["questionnaire.file"]
    found = [name for name in QUESTIONNAIRE_FILES if name in files]
    return found if len(found) > 1 else (found or [QUESTIONNAIRE_FILES[0]])[0]


def _object_frame(rows: list[dict], index: pd.Index, columns: tuple[str, ...] = ()) -> pd.DataFrame:
    frame = pd.DataFrame(rows, index=index, dtype=object)
    for column in columns:
        if column not in frame:
            frame[column] = None
    return frame.astype(object).where(frame.notna(), None)


def _contents(session_dir: Path, name: str, files: Mapping[str, bytes | None], shown: str) -> bytes | Failure:
    """A metadata file's bytes, as read with the session's hashes; a link must stay inside the folder."""
    if not inside_folder(session_dir, name) and name not in files:
        return Failure(shown, "file_inside_session", "must be a relative path inside the session folder")
    if name not in files:
        return Failure(shown, "file_exists", "the file does not exist")
    data = files[name]
    if data is None:
        if not inside_folder(session_dir, name):
            return Failure(shown, "file_inside_session", "a link leading out of the session folder")
        data = (session_dir / name).read_bytes()
    return data


def _read_questionnaire(data: bytes, name: str, dialect: Dialect, sheet: str | None) -> tuple[pd.DataFrame | None, list[Failure]]:
    """The questionnaire as text cells, one row per data row; its failure when it cannot be read."""
    if Path(name).suffix.lower() == ".xlsx":
        try:
            frame = read_questionnaire_xlsx(data, sheet, dialect.skip_rows)
        except KeyError as error:
            return None, [Failure(name, "sheet_exists", error.args[0], "questionnaire.sheet", None, None, sheet)]
        except Exception as error:  # openpyxl raises many kinds for a file that is no workbook
            return None, [Failure(name, "xlsx_syntax", f"cannot be read as an .xlsx workbook: {error}")]
    else:
        try:
            frame = read_questionnaire_csv(data, dialect)
        except DialectError as error:
            return None, [Failure(name, "csv_dialect", str(error))]
        except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as error:
            return None, [Failure(name, "csv_syntax", f"cannot be read as CSV: {error}")]
    frame.columns = [str(c).strip() for c in frame.columns]
    return frame, []


def load_session(session_dir: Path, files: Mapping[str, bytes | None]) -> LoadedSession:
    """Validate one session folder's metadata and questionnaire.

    ``files`` holds the folder's files by relative name, with their bytes (None for a symbolic
    link), as they were read for the manifest's hashes. Failures name files as ``session_dir``
    joined with the file's name in the session.
    """
    def rel(name: str) -> str:
        return (session_dir / name).as_posix()

    empty = pd.DataFrame(columns=list(COLUMNS))
    toml_name = rel(SESSION_FILE)
    data = _contents(session_dir, SESSION_FILE, files, toml_name)
    if isinstance(data, Failure):
        return LoadedSession(None, empty, [data])
    try:
        document = tomllib.loads(data.decode("utf-8"))
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as error:
        return LoadedSession(None, empty, [Failure(toml_name, "toml_syntax", f"not valid TOML: {error}")])

    def locate_field(case: dict) -> Failure:
        return Failure(toml_name, case["rule"], case["message"], case["column"], None, None, case["value"])

    def locate_channel(case: dict) -> list[Failure]:
        # An unknown key is reported once by pandera, for the column: name every channel that has it.
        raws = [case["index"]] if case["index"] is not None else [r for r, c in channels.items() if case["column"] in c]
        return [
            Failure(toml_name, case["rule"], case["message"], f'channels."{raw}".{case["column"]}', None, None, case["value"])
            for raw in raws
        ]

    def locate_signal(case: dict) -> Failure:
        signal = case["index"]
        message = f'no channel is mapped to {signal}: add its raw channel to [channels], e.g. Name = {{ canonical = "{signal}", unit = "…" }}'
        return Failure(toml_name, case["rule"], message, "channels")

    failures: list[Failure] = []
    fields = _flatten(document)
    failures += validate(session_fields_schema(session_dir.name, fields), _object_frame([fields], pd.Index([1])), locate_field)

    channels = document.get("channels")
    runs = document.get("runs")
    if not isinstance(channels, dict) or not all(isinstance(v, dict) for v in channels.values()):
        failures.append(Failure(toml_name, "structure", "needs a [channels] table of {canonical, unit} tables", "channels"))
        channels = {}
    if not isinstance(runs, list) or not runs or not all(isinstance(r, dict) for r in runs):
        failures.append(Failure(toml_name, "structure", "needs one or more [[runs]] tables", "runs"))
        runs = []
    if channels:
        index = pd.Index(list(channels), name="raw")
        signals = pd.Series({raw: c.get("canonical") for raw, c in channels.items()}, dtype=object)
        failures += validate(channels_schema(signals), _object_frame(list(channels.values()), index), locate_channel)
    mapped = {c.get("canonical") for c in channels.values()}
    present = pd.DataFrame({"present": [s in mapped for s in REQUIRED_SIGNALS]}, index=pd.Index(REQUIRED_SIGNALS))
    failures += validate(required_signals_schema(), present, locate_signal)

    scale = tuple(fields.get("questionnaire.scale", DEFAULT_SCALE)) if not failures else DEFAULT_SCALE
    answers, q_format = None, {}
    if not any((f.column or "").startswith("questionnaire.") for f in failures):
        q_file = _questionnaire_file(fields, files)
        if isinstance(q_file, list):
            message = f"both {' and '.join(q_file)} are in the folder: say which one to read with [questionnaire] file = …"
            failures.append(Failure(rel(q_file[0]), "one_questionnaire", message, "questionnaire.file"))
        else:
            q_name = rel(q_file)
            q_dialect = Dialect(**{k: fields[f"questionnaire.{k}"] for k in QUESTIONNAIRE_DIALECT_KEYS if f"questionnaire.{k}" in fields})
            sheet = fields.get("questionnaire.sheet")
            q_format = {q_file: {"format": Path(q_file).suffix.lower().lstrip("."), **_questionnaire_dialect(q_dialect, q_file, sheet)}}
            data = _contents(session_dir, q_file, files, q_name)
            answers, q_failures = (None, [data]) if isinstance(data, Failure) else _read_questionnaire(data, q_name, q_dialect, sheet)
            failures += q_failures
    if answers is not None:
        missing = [c for c in COLUMNS if c not in answers.columns]
        unknown = [c for c in answers.columns if c not in COLUMNS]
        failures += [Failure(q_name, "required_column", "a required column is missing", c) for c in missing]
        failures += [Failure(q_name, "known_column", "not a known key or column", c) for c in unknown]
    if failures:
        return LoadedSession(None, empty, failures, answers=answers, questionnaire_format=q_format)

    # Session level passed: from here on a failure keeps one run or one questionnaire row out.
    answers.index = pd.RangeIndex(1, len(answers) + 1, name="row")
    flat_runs = [_flatten(r, skip=()) for r in runs]  # a run's format table as format.<key>
    cut = any(key in r for r in runs for key in WINDOW_KEYS)  # window keys are checked where a run gives one
    run_frame = _object_frame(flat_runs, pd.RangeIndex(1, len(runs) + 1, name="entry"), GEOMETRY_KEYS + (WINDOW_KEYS if cut else ()))
    run_drivers = {r.get("run_id"): r.get("driver_id") for r in runs if isinstance(r.get("run_id"), str)}
    rejected: set[str] = set()

    def locate_run(case: dict) -> list[Failure]:
        # A key is reported once by pandera, for the column: an unknown key for every entry that
        # has it, a required key that no entry has for every entry.
        if case["index"] is not None:
            entries = [case["index"]]
        elif case["rule"] == "required_column":
            entries = list(range(1, len(runs) + 1))
        else:
            entries = [k for k, r in enumerate(flat_runs, 1) if case["column"] in r]
        # TOML has no null: a value missing from one entry is a key it lacks.
        rule, message = case["rule"], case["message"]
        if rule in ("required_column", "not_null"):
            rule, message = "required_column", f"this [[runs]] entry has no {case['column']}, a required key: add it"
        found = []
        for entry in entries:
            run_id = runs[entry - 1].get("run_id")
            run_id = run_id if isinstance(run_id, str) else None
            if run_id is not None:
                rejected.add(run_id)
            found.append(Failure(toml_name, rule, message, case["column"], entry, None, case["value"], run_id))
        return found

    schema = runs_schema(session_dir, answers["run_id"], run_frame["test"], run_frame.reindex(columns=list(WINDOW_KEYS)), run_frame.columns)
    failures += validate(schema, run_frame, locate_run)
    bad_entries = {f.row for f in failures if f.row is not None}
    bad_rows: set[int] = set()

    def locate_answer(case: dict) -> Failure:
        row = case["index"]
        run_id = answers.at[row, "run_id"] if row is not None else None
        if row is not None:
            bad_rows.add(row)
            if run_id in run_drivers:
                rejected.add(run_id)
        return Failure(q_name, case["rule"], case["message"], case["column"], row, None, case["value"], run_id if run_id in run_drivers else None)

    expected = answers["run_id"].map(lambda r: run_drivers.get(r) if isinstance(r, str) else None)
    failures += validate(questionnaire_schema(scale, run_drivers, expected, q_dialect.decimal), answers, locate_answer)

    channel_specs = tuple(
        Channel(raw, c["canonical"], canonical_unit(c["unit"]), si_factor(c["unit"]) * c.get("sign", 1) * c.get("scale", 1.0))
        for raw, c in channels.items()
    )
    session_format = document.get("format", {})
    run_specs = tuple(
        RunSpec(
            entry,
            r["run_id"],
            r["driver_id"],
            r["test"],
            r["file"],
            r["target_speed_kmh"] / 3.6,
            {k: float(r[k]) for k in GEOMETRY_KEYS if r.get(k) is not None},
            dialect_of(session_format, r.get("format")),
            **{k: r[k] for k in WINDOW_KEYS if r.get(k) is not None},
        )
        for entry, r in enumerate(runs, start=1)
        if entry not in bad_entries and r["run_id"] not in rejected
    )
    date = fields["date"]
    spec = SessionSpec(
        session_id=fields["session_id"],
        date=date.isoformat() if isinstance(date, dt.date) else date,
        track=fields["track"],
        vehicle=fields["vehicle"],
        simulated=fields["simulated"],
        description=fields.get("description", ""),
        scale=(int(scale[0]), int(scale[1])),
        resample_hz=fields.get("logger.resample_hz"),
        channels=channel_specs,
        runs=run_specs,
        imu_mounting_deg=tuple(float(fields.get("logger.imu_mounting_deg", {}).get(k, 0.0)) for k in MOUNTING_ANGLES),
    )
    kept = answers[~answers.index.isin(list(bad_rows))]
    kept = kept[kept["run_id"].isin({r.run_id for r in run_specs})]
    questionnaire = kept.reset_index(drop=True)[list(COLUMNS)]
    for item in ITEMS:
        questionnaire[item] = parse_answers(questionnaire[item], q_dialect.decimal).astype("int64")
    return LoadedSession(spec, questionnaire, failures, rejected, answers.reset_index(drop=True), q_format)


def _questionnaire_dialect(dialect: Dialect, file: str, sheet: str | None) -> dict:
    """What of the dialect a questionnaire was read with applies to its kind of file."""
    if Path(file).suffix.lower() == ".xlsx":
        return {"sheet": sheet, "skip_rows": dialect.skip_rows}
    return {k: getattr(dialect, k) for k in QUESTIONNAIRE_DIALECT_KEYS}
