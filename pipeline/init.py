"""``drivefeel init``: a ``session.toml`` skeleton from the run files' own channels and units.

A new user's first session.toml is mostly copying: the logger's channel names, their units, one
``[[runs]]`` entry per file. :func:`skeleton` reads what the files say about themselves (MDF4:
every channel group's channels with the units the file states, the master channel as time; CSV:
the header, a unit in brackets after a name or in a units row under it; Parquet: the column names)
and writes that out, with a canonical signal guessed where the name and the unit make it obvious.

Guessing (:data:`GUESSES`, first rule that matches wins, each canonical signal once): a channel's
name is cut into lower-case words (``IMU.acc_y`` -> imu acc y, ``VehicleSpeed`` -> vehicle speed)
and its unit gives a dimension; a rule names words the channel must have and the dimension its
unit must measure. A unit the file does not state is guessed from a last word that spells one
(``speed_kmh``, ``t_s``), else left empty. Every guessed line carries ``# REVIEW: guessed from
name/unit``; a channel no rule matches is listed commented out. Nothing is written here: the
CLI writes the texts (atomically) and never over an existing session.
"""

from __future__ import annotations

import csv
import io
import json
import re
from dataclasses import dataclass
from pathlib import Path

from schemas.checks import ID_PATTERN
from schemas.questionnaire import COLUMNS
from schemas.session import DEFAULT_SCALE, GEOMETRY, RUN_FILE_SUFFIXES, TESTS
from schemas.signals import SIGNALS
from schemas.units import UNITS, canonical_unit

REVIEW = "# REVIEW: guessed from name/unit"
#: The folder of a session that run files from elsewhere are copied into.
RUNS_FOLDER = "runs"


class InitError(ValueError):
    """A log file init cannot read, or a session it must not write over: one line, named."""


@dataclass(frozen=True)
class Guess:
    """A rule of :data:`GUESSES`: the canonical signal of a channel whose name has one word of
    each set in ``all_of`` (and none of ``none_of``), or is one of ``names``; its unit, where
    known, must measure the signal's dimension. ``note`` follows the REVIEW mark."""

    canonical: str
    all_of: tuple[frozenset[str], ...] = ()
    names: frozenset[str] = frozenset()
    none_of: frozenset[str] = frozenset()
    note: str = ""

    def matches(self, words: list[str]) -> bool:
        if set(words) & self.none_of:
            return False
        joined = "".join(words)
        return joined in self.names or (bool(self.all_of) and all(set(words) & group for group in self.all_of))


def _words(*groups: str) -> tuple[frozenset[str], ...]:
    return tuple(frozenset(group.split()) for group in groups)


ACCELERATION = "acc accel acceleration a"
#: The guessing rules, in the order they are tried (see the module's docstring).
GUESSES: tuple[Guess, ...] = (
    Guess("t_s", _words("time timestamp zeit t")),
    Guess("vx_mps", _words("speed velocity vel"), frozenset({"vx", "v", "vxmps"}), frozenset("wheel engine lateral lat vy y z rpm".split())),
    Guess("ay_mps2", _words(ACCELERATION, "y lat lateral"), frozenset({"ay", "accy", "latacc", "ayg"}),
          note="; ISO 8855 is y left: add sign = -1 where the sensor's y points right"),
    Guess("ax_mps2", _words(ACCELERATION, "x lon long longitudinal"), frozenset({"ax", "accx", "longacc"})),
    Guess("az_mps2", _words(ACCELERATION, "z vert vertical"), frozenset({"az", "accz", "vertacc"}),
          note="; ISO 8855 is z up: add sign = -1 where the sensor's z points down"),
    Guess("yaw_rate_radps", _words("yaw", "rate"), frozenset({"yawrate", "wz", "gyroz", "gz"}),
          note="; positive counter-clockwise seen from above: add sign = -1 where the sensor's z points down"),
    Guess("yaw_rate_radps", _words("gyro gyr omega", "z"),
          note="; positive counter-clockwise seen from above: add sign = -1 where the sensor's z points down"),
    Guess("steering_wheel_rad", _words("steering steer swa"), frozenset({"swa"}), frozenset("rate speed torque velocity".split()),
          note="; a steering-wheel angle (a road-wheel angle is steer_rad)"),
    Guess("psi_rad", _words("heading psi yaw"), none_of=frozenset({"rate", "acc"})),
    Guess("x_m", _words("pos position", "x"), frozenset({"x", "posx"})),
    Guess("y_m", _words("pos position", "y"), frozenset({"y", "posy"})),
)
#: Last words of a channel name that spell a unit (``speed_kmh``, ``t_s``).
UNIT_WORDS = {
    "s": "s", "ms": "ms", "kmh": "km/h", "kph": "km/h", "mph": "mph", "mps": "m/s", "mps2": "m/s^2",
    "g": "g", "radps": "rad/s", "degps": "deg/s", "dps": "deg/s", "rad": "rad", "deg": "deg", "m": "m",
}  # fmt: skip
_BRACKETED_UNIT = re.compile(r"^(?P<name>.*?)\s*[\[(](?P<unit>[^\[\]()]+)[\])]\s*$")


def words(name: str) -> list[str]:
    """A channel name as lower-case words: split at non-alphanumerics and camelCase humps."""
    spaced = re.sub(r"([a-z0-9])([A-Z])", r"\1 \2", name)
    return [w.lower() for w in re.split(r"[^A-Za-z0-9]+", spaced) if w]


def name_words(name: str) -> list[str]:
    """The words of a channel name without the unit it spells (``ay [m/s^2]`` -> ay, ``v_kmh`` -> v)."""
    bracketed = _BRACKETED_UNIT.match(name)
    found = words(bracketed["name"] if bracketed and canonical_unit(bracketed["unit"]) else name)
    return found[:-1] if len(found) > 1 and found[-1] in UNIT_WORDS else found


@dataclass(frozen=True)
class LogChannels:
    """What one run file says about its channels: name -> the unit it states (None where it
    states none), the master (time) channel of an MDF4 file, and notes for the reviewer."""

    channels: dict[str, str | None]
    master: str | None = None
    notes: tuple[str, ...] = ()
    date: str | None = None


def _mdf_channels(path: Path) -> LogChannels:
    from asammdf import MDF

    mdf = MDF(path)
    try:
        channels: dict[str, str | None] = {}
        master = None
        for index, group in enumerate(mdf.groups):
            master_index = mdf.masters_db.get(index)
            for k, channel in enumerate(group.channels):
                if k == master_index:
                    master = master or channel.name
                    continue
                channels.setdefault(channel.name, channel.unit or None)
        start = getattr(mdf.header, "start_time", None)
    finally:
        mdf.close()
    if master is not None:
        channels = {master: "s", **channels}  # asammdf gives master channels in seconds
    return LogChannels(channels, master, date=start.date().isoformat() if start is not None else None)


def _csv_channels(path: Path) -> LogChannels:
    with open(path, encoding="utf-8-sig", newline="") as handle:
        head = [line for line, _ in zip(handle, range(2))]
    if not head:
        raise InitError(f"{path}: the file is empty: a CSV run file needs a header row of channel names")
    try:
        dialect = csv.Sniffer().sniff(head[0], delimiters=",;\t")
    except csv.Error:
        dialect = csv.excel
    rows = list(csv.reader(io.StringIO("".join(head)), dialect))
    notes = [] if dialect.delimiter == "," else [f"the columns are separated by {dialect.delimiter!r}, not ','"]
    names = [cell.strip() for cell in rows[0]]
    units: list[str | None] = [None] * len(names)
    second = [cell.strip() for cell in rows[1]] if len(rows) > 1 else []
    if second and any(canonical_unit(cell) for cell in second) and not any(_is_number(cell) for cell in second):
        units = [cell or None for cell in second] + [None] * (len(names) - len(second))
        notes.append("the row under the header holds units, not samples")
    return LogChannels(dict(zip(names, units)), notes=tuple(notes))


def _is_number(text: str) -> bool:
    try:
        float(text.replace(",", "."))
    except ValueError:
        return False
    return True


def _parquet_channels(path: Path) -> LogChannels:
    import pyarrow.parquet as pq

    return LogChannels({name: None for name in pq.read_schema(path).names})


def log_channels(path: Path) -> LogChannels:
    """The channels a run file holds and the units it states; :class:`InitError` when it cannot be read."""
    suffix = path.suffix.lower()
    readers = {".mf4": _mdf_channels, ".mdf": _mdf_channels, ".csv": _csv_channels, ".parquet": _parquet_channels}
    if suffix not in readers:
        raise InitError(f"{path}: not a run file drivefeel reads: the name must end in one of {', '.join(RUN_FILE_SUFFIXES)}")
    try:
        return readers[suffix](path)
    except InitError:
        raise
    except Exception as error:  # a corrupt or foreign file, whatever its reader raised
        raise InitError(f"{path}: cannot be read as {suffix.lstrip('.').upper()}: {error}") from None


@dataclass(frozen=True)
class ChannelLine:
    """One channel of the skeleton: its canonical signal (None: not guessed), its unit as the
    file states it or as guessed from its name ("" when unknown), and the comment on its line."""

    raw_name: str
    canonical: str | None
    unit: str
    comment: str


def _unit_of(name: str, stated: str | None) -> tuple[str, str]:
    """The unit a channel is declared in, and where it came from: "file" (stated by the file),
    "name" (in brackets after the name, ``Speed [km/h]``, or its last word, ``speed_kmh``) or ""."""
    if stated:
        return stated, "file"
    bracketed = _BRACKETED_UNIT.match(name)
    if bracketed and canonical_unit(bracketed["unit"]):
        return bracketed["unit"].strip(), "name"
    found = words(name)
    if len(found) > 1 and found[-1] in UNIT_WORDS:
        return UNIT_WORDS[found[-1]], "name"
    return "", ""


def _dimension(canonical: str) -> str:
    return SIGNALS[canonical].dimension.replace("_", " ")


def guess_channels(found: dict[str, str | None], master: str | None) -> list[ChannelLine]:
    """Every channel with its guessed canonical signal, or none (see :data:`GUESSES`)."""
    taken: dict[str, str] = {}
    lines = []
    for name, stated in found.items():
        unit, origin = _unit_of(name, stated)
        known = canonical_unit(unit) if unit else None
        dimension = UNITS[known][0] if known else None
        if name == master:
            candidates = ["t_s"]
        else:
            candidates = [g.canonical for g in GUESSES if g.matches(name_words(name))]
        fitting = [c for c in candidates if dimension is None or SIGNALS[c].dimension == dimension]
        canonical = next((c for c in fitting if c not in taken), None)
        if canonical is None:
            if fitting:
                why = f"also looks like {fitting[0]}, already mapped from {taken[fitting[0]]!r}"
            elif candidates:
                why = f"its name says {candidates[0]}, but {unit!r} is not a unit of {_dimension(candidates[0])}"
            else:
                why = "no canonical signal matches its name and unit"
            lines.append(ChannelLine(name, None, unit, f"# not guessed: {why}; map it or leave it out"))
            continue
        taken[canonical] = name
        note = next((g.note for g in GUESSES if g.canonical == canonical and g.note), "")
        if name == master:
            note = "; the file's master channel (time), in seconds"
        if unit and not known:
            note += f"; {unit!r} is not a unit drivefeel knows: write one of {', '.join(UNITS)}"
        elif not unit:
            note += f"; the file states no unit: write a unit of {_dimension(canonical)}"
        elif origin == "name":
            note += "; the unit is read from the name"
        lines.append(ChannelLine(name, canonical, unit, REVIEW + note))
    return lines


def _string(text: str) -> str:
    """A TOML basic string (JSON's escapes are TOML's for these characters)."""
    return json.dumps(text, ensure_ascii=False)


def _run_id(stem: str, used: set[str]) -> str:
    base = re.sub(r"[^A-Za-z0-9_-]+", "-", stem).strip("-_") or "run"
    base = base if ID_PATTERN.fullmatch(base) else f"r{base}"
    run_id, k = base, 2
    while run_id in used:
        run_id, k = f"{base}-{k}", k + 1
    used.add(run_id)
    return run_id


@dataclass(frozen=True)
class Skeleton:
    """What ``drivefeel init`` writes: the texts of ``session.toml`` and ``questionnaire.csv``,
    and the run files by their name in the session (``runs/…``) with where they are now (copied
    there by the CLI where they are not inside the session folder already)."""

    session_toml: str
    questionnaire_csv: str
    files: dict[str, Path]
    channels: list[ChannelLine]


def session_file_name(session_dir: Path, log: Path) -> str:
    """A run file's name in the session: its path inside the folder, or ``runs/<its name>``."""
    resolved, root = log.resolve(), session_dir.resolve()
    return resolved.relative_to(root).as_posix() if resolved.is_relative_to(root) else f"{RUNS_FOLDER}/{log.name}"


def skeleton(session_dir: Path, logs: list[Path]) -> Skeleton:
    """The session skeleton for run files ``logs`` in ``session_dir`` (see the module docstring)."""
    files: dict[str, Path] = {}
    for log in logs:
        name = session_file_name(session_dir, log)
        if name in files and files[name].resolve() != log.resolve():
            raise InitError(f"{log}: a second file named {Path(name).name!r} ({files[name]}); rename one, each run file needs its own name in {RUNS_FOLDER}/")
        files[name] = log
    read = {name: log_channels(log) for name, log in files.items()}
    found: dict[str, str | None] = {}
    units_seen: dict[str, set[str]] = {}
    for channels in read.values():
        for raw, unit in channels.channels.items():
            found.setdefault(raw, unit)
            if unit:
                units_seen.setdefault(raw, set()).add(unit)
    master = next((c.master for c in read.values() if c.master), None)
    lines = guess_channels(found, master)
    dates = sorted({c.date for c in read.values() if c.date})

    out = [
        f"# session.toml skeleton written by `drivefeel init` from {len(files)} run file(s).",
        "# Lines marked REVIEW were guessed: check each. Fill every empty value, then run",
        "# `drivefeel check` on this folder. docs/data-format.md describes every key.",
        f"session_id = {_string(session_dir.name)}",
        f'date = {_string(dates[0])}  # REVIEW: guessed from the MDF header\'s start time' if dates else 'date = ""  # the day of the session, YYYY-MM-DD',
        'track = ""  # where the runs were driven',
        'vehicle = ""  # which vehicle',
        "simulated = false",
        'description = ""',
        "",
        "[questionnaire]",
        f"scale = [{DEFAULT_SCALE[0]}, {DEFAULT_SCALE[1]}]  # the answers' lowest and highest value",
        "",
        "[channels]  # raw channel -> canonical signal, unit; optional sign = -1, scale",
    ]
    for line in lines:
        key = _string(line.raw_name)
        if line.canonical is None:
            out.append(f"# {key} = {{ canonical = \"\", unit = {_string(line.unit)} }}  {line.comment}")
            continue
        comment = line.comment
        if len(units_seen.get(line.raw_name, ())) > 1:
            comment += f"; the files state different units: {', '.join(sorted(units_seen[line.raw_name]))}"
        missing_from = [name for name, c in read.items() if line.raw_name not in c.channels]
        if missing_from:
            comment += f"; not in {', '.join(missing_from)}"
        out.append(f"{key} = {{ canonical = {_string(line.canonical)}, unit = {_string(line.unit)} }}  {comment}")
    geometry = [f"# {key} = 0  # {test} runs, metres" for test, keys in GEOMETRY.items() for key in keys]
    used: set[str] = set()
    for name, log in files.items():
        out += ["", "[[runs]]"]
        out += [f"# {note}" for note in read[name].notes]
        out += [
            f"run_id = {_string(_run_id(Path(name).stem, used))}",
            'driver_id = ""  # who drove',
            f'test = ""  # {" | ".join(TESTS)}',
            f"file = {_string(name)}",
            "target_speed_kmh = 0  # the speed the driver was asked to hold, km/h",
            *geometry,
        ]
    return Skeleton("\n".join(out) + "\n", ",".join(COLUMNS) + "\n", files, lines)
