"""``drivefeel ingest``: raw sessions in, a validated canonical store and quarantine reports out.

The store (``PROCESSED_DIR``)::

    samples/<session_id>.parquet       canonical samples of the session's valid runs
    sessions.parquet                   one row per ingested run: the session's and the run's metadata
    questionnaire.parquet              one row per ingested run: the driver's five answers
    quarantine/<session_id>/report.json  every failure of the session, and what was kept out
    reports/<session_id>/report.md     every session's readable report, with figures per run
    manifest.json                      content hashes of each session's inputs, the rules used

Sessions are processed one at a time and committed one at a time (samples, tables, report, then
the manifest), under a lock, each file written atomically; raw files are only ever read.
"""

from __future__ import annotations

import json
import shutil
import tomllib
import traceback
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np
import pandas as pd

from foundation.catalog import Store
from foundation.files import (
    hash_tree,
    locked,
    read_manifest,
    remove_stale_temporaries,
    sha256,
    write_json,
    write_parquet,
)
from pipeline import dataset
from pipeline import report as readable
from pipeline.failures import Failure
from pipeline.plausibility import Checked, SessionFiles, check_plausibility
from pipeline.readers import DialectError, RawRun, read_csv, read_mdf, read_parquet
from pipeline.runlog import canonical_runs, cut_runs
from pipeline.session import (
    SESSION_FILE,
    LoadedSession,
    RunSpec,
    SessionSpec,
    dialect_of,
    load_session,
)
from pipeline.settings import IngestSettings
from schemas.questionnaire import COLUMNS
from schemas.session import GEOMETRY_KEYS, Dialect
from vehicle.conditioning import conditioned, mounting_problem, mounting_rotation
from vehicle.indices import with_sample_indices

STORE_FORMAT = 1
READER_THREADS = 2
PREFETCH_SESSIONS = 1


@dataclass
class SessionOutcome:
    """What ingestion did with one session folder."""

    session_id: str
    status: str  # ingested | partial | quarantined | up_to_date | removed
    runs_ingested: int = 0
    runs_quarantined: int = 0
    interpolated_samples: int = 0
    failures: list[Failure] = field(default_factory=list)
    report: Path | None = None
    formats: dict[str, dict] = field(default_factory=dict)  # each file read (in the session): the format and dialect used
    warnings: list[Failure] = field(default_factory=list)  # plausibility findings of severity warning: the runs went in


@dataclass
class IngestResult:
    outcomes: list[SessionOutcome]
    quarantined_sessions: list[str]
    dataset: pd.DataFrame | None = None  # runs.parquet as rebuilt by this ingest; None when unchanged

    @property
    def clean(self) -> bool:
        """True when nothing in the store is quarantined."""
        return not self.quarantined_sessions


@dataclass
class _Batch:
    """One processed session, ready to commit."""

    outcome: SessionOutcome
    samples: pd.DataFrame | None
    runs: pd.DataFrame
    questionnaire: pd.DataFrame
    report: dict | None


def _read_table(file: str, data: bytes, names: list[str], dialect: Dialect) -> RawRun | None:
    """A CSV or Parquet run file's mapped channels; None for the formats that need more."""
    suffix = Path(file).suffix.lower()
    if suffix == ".csv":
        return read_csv(data, names, dialect)
    if suffix == ".parquet":
        return read_parquet(data, names)
    return None


def _names(channel_names, event_channel: str | None) -> tuple[str, ...]:
    """The raw channels to read from a run's file: the mapped ones and its event channel."""
    return tuple(dict.fromkeys([*channel_names, *([event_channel] if isinstance(event_channel, str) else [])]))


def _read_run(spec: SessionSpec, folder: Path, run: RunSpec, data: bytes | None, settings: IngestSettings) -> RawRun:
    if data is None:  # a symbolic link that the schema found to stay inside the session
        with open(folder / run.file, "rb") as handle:
            data = handle.read()
    names = list(_names((c.raw_name for c in spec.channels), run.event_channel))
    table = _read_table(run.file, data, names, run.dialect)
    if table is not None:
        return table
    time = next(c for c in spec.channels if c.canonical == "t_s")
    events = (run.event_channel,) if run.event_channel else ()
    return read_mdf(data, names, time.raw_name, time.factor, spec.resample_hz, settings.rules.mdf_dropout_factor, events)


def _format_used(run: RunSpec) -> dict:
    """How a run file was read, for the report and the manifest."""
    suffix = Path(run.file).suffix.lower()
    if suffix == ".csv":
        return {"format": "csv", **run.dialect.as_dict()}
    if suffix == ".parquet":
        return {"format": "parquet", "time": run.dialect.time}
    return {"format": "mdf4", "time": "master channel"}


@dataclass
class _Scan:
    """A session folder hashed, and, when it needs processing, its CSV/Parquet run files being
    parsed (a future of ``_parse_ahead``'s result)."""

    folder: Path
    tree: dict
    inputs: dict[str, str]
    up_to_date: SessionOutcome | None
    parsed: Future | None


def _parse_ahead(tree: dict) -> dict[tuple[str, tuple[str, ...], Dialect], RawRun | Exception]:
    """Parse the CSV and Parquet files that session.toml names, before it is validated.

    Only bytes already read from inside the folder are parsed (``hash_tree`` follows no link), so
    this reads nothing a failed rule would have kept out; ``_process`` uses a result only for the
    same file, channel names and dialect that the validated session asks for.
    """
    try:
        document = tomllib.loads(tree[SESSION_FILE][1].decode("utf-8"))
        reads = {
            (run["file"], _names(document["channels"], run.get("event_channel")), dialect_of(document.get("format", {}), run.get("format")))
            for run in document["runs"]
        }
    except Exception:  # unusable metadata: _process reports it
        return {}
    parsed = {}
    for file, names, dialect in reads:
        data = tree.get(file, (None, None))[1] if isinstance(file, str) else None
        if data is None:
            continue
        try:
            table = _read_table(file, data, list(names), dialect)
        except Exception as error:
            table = error
        if table is not None:
            parsed[(file, names, dialect)] = table
    return parsed


def _held_back(loaded: LoadedSession, ingested: set[str]) -> list[dict]:
    """The questionnaire rows kept out of the store, as written, for the report."""
    if loaded.answers is None or "run_id" not in loaded.answers:
        return []
    return loaded.answers[~loaded.answers["run_id"].isin(ingested)].to_dict(orient="records")


def _process(scan: _Scan, raw_root: Path, settings: IngestSettings) -> _Batch:
    """Validate one session and build its outputs in memory; reads only the session's files."""
    folder, tree = scan.folder, scan.tree
    loaded: LoadedSession = load_session(folder, {name: data for name, (_, data) in tree.items()})
    failures = list(loaded.failures)
    spec = loaded.spec
    session_id = folder.name
    samples = None
    runs = pd.DataFrame()
    questionnaire = pd.DataFrame()
    rejected = set(loaded.rejected_runs)
    warnings: list[Failure] = []
    kept = []
    if spec is not None:
        files = {run.run_id: (folder / run.file).as_posix() for run in spec.runs}
        parsed = scan.parsed.result() if scan.parsed is not None else {}
        run_formats = {run.file: _format_used(run) for run in spec.runs}

        def key(run: RunSpec) -> tuple[str, tuple[str, ...], Dialect]:
            return run.file, _names((c.raw_name for c in spec.channels), run.event_channel), run.dialect

        def read(run: RunSpec) -> RawRun | tuple[str, str]:
            """The file's channels, or the rule and message of why it cannot be read (not the
            exception: its traceback would keep a half-opened file alive)."""
            try:
                found = parsed.get(key(run))
                if isinstance(found, Exception):
                    raise found
                return found or _read_run(spec, folder, run, tree.get(run.file, (None, None))[1], settings)
            except DialectError as error:
                return "csv_dialect", str(error)
            except Exception as error:  # a corrupt or foreign file: report it, whatever the reader raised
                return "readable", f"cannot be read: {error}"

        # What was not parsed ahead (MDF4, links inside the folder) is parsed here, two files at
        # a time: pyarrow and asammdf work without the GIL. A file that several runs share is read once.
        first_of: dict[tuple, RunSpec] = {}
        for run in spec.runs:
            first_of.setdefault(key(run), run)
        with ThreadPoolExecutor(max_workers=READER_THREADS) as pool:
            read_files = dict(zip(first_of, pool.map(read, first_of.values())))
        whole = {}
        for run in spec.runs:
            found = read_files[key(run)]
            if isinstance(found, RawRun):
                whole[run.run_id] = found
                continue
            rule, message = found
            failures.append(Failure(files[run.run_id], rule, message, run_id=run.run_id))
            rejected.add(run.run_id)
        time = next(c for c in spec.channels if c.canonical == "t_s")
        raw_runs, cut_failures = cut_runs(whole, spec.runs, time, files, (folder / SESSION_FILE).as_posix())
        failures += cut_failures
        rejected |= {f.run_id for f in cut_failures}
        canonical = canonical_runs(raw_runs, files, spec.channels, settings.rules)
        failures += canonical.failures
        rejected |= canonical.rejected
        kept = [r for r in spec.runs if r.run_id in canonical.stats.index]
        if kept:
            samples, checked = _conditioned_and_checked(canonical.samples, spec, loaded, folder, files, settings)
            failures += checked.failures
            warnings += checked.warnings
            rejected |= checked.rejected
            kept = [r for r in kept if r.run_id not in checked.rejected]
            if checked.rejected:
                samples = samples[~samples["run_id"].isin(checked.rejected)].reset_index(drop=True)
                samples["run_id"] = samples["run_id"].cat.remove_unused_categories()
        if kept:
            samples.insert(0, "session_id", pd.Categorical.from_codes(np.zeros(len(samples), dtype=int), categories=[session_id]))
            runs = pd.DataFrame(
                [
                    {
                        "session_id": spec.session_id,
                        "date": spec.date,
                        "track": spec.track,
                        "vehicle": spec.vehicle,
                        "simulated": spec.simulated,
                        "description": spec.description,
                        "run_id": r.run_id,
                        "driver_id": r.driver_id,
                        "test": r.test,
                        "target_speed_mps": r.target_speed_mps,
                        **{k: r.geometry.get(k) for k in GEOMETRY_KEYS},
                        "source_file": (folder / r.file).relative_to(raw_root).as_posix(),
                        "source_sha256": tree[r.file][0] if r.file in tree else None,
                        "n_samples": int(canonical.stats.at[r.run_id, "n_samples"]),
                        "duration_s": float(canonical.stats.at[r.run_id, "duration_s"]),
                        "sample_rate_hz": float(canonical.stats.at[r.run_id, "sample_rate_hz"]),
                        "interpolated_samples": int(canonical.stats.at[r.run_id, "interpolated_samples"]),
                        "scale_min": spec.scale[0],
                        "scale_max": spec.scale[1],
                    }
                    for r in kept
                ]
            )
            runs = runs.astype({k: float for k in GEOMETRY_KEYS})
            questionnaire = loaded.questionnaire[loaded.questionnaire["run_id"].isin([r.run_id for r in kept])]
            questionnaire = questionnaire.assign(session_id=session_id)[["session_id", *COLUMNS]]
    if not kept:
        samples = None
    n_ingested = len(runs)
    interpolated = int(runs["interpolated_samples"].sum()) if n_ingested else 0
    if spec is None:
        status = "quarantined"
    elif failures:
        status = "partial" if n_ingested else "quarantined"
    else:
        status = "ingested"
    formats = {**loaded.questionnaire_format, **(run_formats if spec is not None else {})}
    outcome = SessionOutcome(session_id, status, n_ingested, len(rejected), interpolated, failures, warnings=warnings, formats=formats)
    report = None
    if failures or warnings:
        held_back = _held_back(loaded, set(runs["run_id"]) if n_ingested else set())
        report = _report(outcome, spec is None, sorted(rejected), held_back)
    return _Batch(outcome, samples, runs, questionnaire, report)


def _conditioned_and_checked(
    canonical: pd.DataFrame, spec: SessionSpec, loaded: LoadedSession, folder: Path, files: dict[str, str], settings: IngestSettings
) -> tuple[pd.DataFrame, Checked]:
    """The session's canonical samples conditioned (mounting, gravity, low-pass), with the
    per-sample indices, and what the plausibility rules found in them."""
    toml = (folder / SESSION_FILE).as_posix()
    problem = mounting_problem(mounting_rotation(*spec.imu_mounting_deg), {c.canonical for c in spec.channels})
    run_ids = set(map(str, canonical["run_id"].unique()))
    if problem is not None:
        failure = Failure(toml, "imu_mounting", f"cannot turn the IMU into vehicle axes: {problem}", "logger.imu_mounting_deg", value=str(spec.imu_mounting_deg))
        return canonical, Checked(failures=[failure], rejected=run_ids)
    samples = with_sample_indices(conditioned(canonical, settings.conditioning, spec.imu_mounting_deg), settings.derivatives)
    lost = sorted(map(str, samples.loc[~np.isfinite(samples[["ay_mps2", "yaw_rate_radps"]].to_numpy()).all(axis=1), "run_id"].unique()))
    failures = [
        Failure(files[r], "imu_mounting", "the IMU's mounting rotation needs a channel this file lacks (see [logger] imu_mounting_deg)", "logger.imu_mounting_deg", run_id=r)
        for r in lost
    ]
    questionnaire_file = next(iter(loaded.questionnaire_format))  # the one the spec was read with
    names = SessionFiles(toml, (folder / questionnaire_file).as_posix(), files)
    checked = check_plausibility(samples[~samples["run_id"].isin(lost)] if lost else samples, spec, loaded.questionnaire, names, settings.plausibility)
    return samples, Checked(checked.warnings, failures + checked.failures, checked.rejected | set(lost))


def _report(outcome: SessionOutcome, session_quarantined: bool, runs: list[str], held_back: list[dict]) -> dict:
    """``quarantine/<session_id>/report.json``: every failure, and what was kept out."""
    return {
        "session_id": outcome.session_id,
        "status": outcome.status,
        "session_quarantined": session_quarantined,
        "runs_ingested": outcome.runs_ingested,
        "quarantined_runs": runs,
        "quarantined_questionnaire_rows": held_back,
        "formats": outcome.formats,
        "failures": [f.as_dict() for f in outcome.failures],
        "warnings": [w.as_dict() for w in outcome.warnings],
    }


def _unchanged_inputs(known: dict | None, out: Path, session_id: str, rules_hash: str, figures: bool = True) -> dict | None:
    """The inputs a session was last ingested from, when the same rules made it and its outputs
    (with ``figures``, its runs' figures too) are all still in the store: the same inputs again
    leave it alone."""
    if not known or known["rules_hash"] != rules_hash:
        return None
    samples_file, report = _outputs(out, session_id)
    store = Store(out)
    expected = [store.readable_report(session_id)] + ([samples_file] if known["runs_ingested"] else [])
    if figures:
        expected += [store.report_figures(session_id) / name for run_id in known["runs_ingested"] for name in readable.figure_files(run_id)]
    expected += [report] if known["failures"] else []
    return known["inputs"] if all(p.exists() for p in expected) else None


def _up_to_date(session_id: str, known: dict) -> SessionOutcome:
    return SessionOutcome(session_id, "up_to_date", len(known["runs_ingested"]), known["runs_quarantined"], known["interpolated_samples"])


def validate_session(folder: Path, raw_root: Path, settings: IngestSettings, unchanged: dict | None) -> tuple[dict[str, str], _Batch | None]:
    """One session, hashed and (unless its inputs are ``unchanged``) validated: what a Dask worker
    does for ``drivefeel ingest --workers/--scheduler``. Reads only the session's files; writes nothing."""
    tree = hash_tree(folder)
    inputs = {name: digest for name, (digest, _) in tree.items()}
    if inputs == unchanged:
        return inputs, None
    return inputs, _process_or_quarantine(_Scan(folder, tree, inputs, None, None), raw_root, settings)


def check_session(folder: Path, settings: IngestSettings = IngestSettings()) -> tuple[SessionOutcome, dict | None]:
    """One session validated exactly as ``ingest`` would (``drivefeel check``): what would happen
    to it, and its report (None when nothing failed). Reads only the session's files; writes nothing."""
    _, batch = validate_session(folder, folder.parent, settings, None)
    return batch.outcome, batch.report


def _process_or_quarantine(scan: _Scan, raw_root: Path, settings: IngestSettings) -> _Batch:
    """``_process``, with a session that trips a fault of drivefeel's own quarantined and reported
    (with the traceback, for a bug report) so that the other sessions still go in."""
    try:
        return _process(scan, raw_root, settings)
    except Exception as error:
        failure = Failure(scan.folder.as_posix(), "internal_error", f"drivefeel failed on this session: {error!r}; please report it")
        outcome = SessionOutcome(scan.folder.name, "quarantined", failures=[failure])
        report = {**_report(outcome, True, [], []), "traceback": traceback.format_exc()}
        return _Batch(outcome, None, pd.DataFrame(), pd.DataFrame(), report)


@dataclass
class _Tables:
    """The store's run-level tables, held in memory for one ingest and rewritten on each commit."""

    root: Path
    frames: dict[str, pd.DataFrame]

    @classmethod
    def read(cls, root: Path) -> "_Tables":
        store = Store(root)
        return cls(root, {name: pd.read_parquet(path) if path.exists() else pd.DataFrame() for name, path in (("sessions", store.sessions), ("questionnaire", store.questionnaire))})

    def replace(self, name: str, session_id: str, rows: pd.DataFrame) -> None:
        """Rewrite table ``name`` (``sessions`` or ``questionnaire``) with ``session_id``'s rows replaced by ``rows``."""
        table = self.frames[name]
        path = getattr(Store(self.root), name)
        kept = table[table["session_id"] != session_id] if len(table) else table
        if not len(kept) and not len(rows) and not path.exists():
            return
        table = pd.concat([t for t in (kept, rows) if len(t)], ignore_index=True) if len(kept) or len(rows) else rows
        if len(table):
            table = table.sort_values(["session_id", "run_id"], ignore_index=True)
        self.frames[name] = table
        write_parquet(path, table)


def _outputs(root: Path, session_id: str) -> tuple[Path, Path]:
    """A session's samples file and its quarantine report."""
    store = Store(root)
    return store.samples(session_id), store.quarantine_report(session_id)


def _commit(root: Path, tables: _Tables, batch: _Batch, manifest: dict, inputs: dict[str, str], rules_hash: str, figures: bool = True) -> None:
    """Write one session's outputs (its readable report with or without ``figures``), then record it in the manifest."""
    session_id = batch.outcome.session_id
    samples_file, report = _outputs(root, session_id)
    if batch.samples is not None:
        write_parquet(samples_file, batch.samples)
    else:
        samples_file.unlink(missing_ok=True)
    tables.replace("sessions", session_id, batch.runs)
    tables.replace("questionnaire", session_id, batch.questionnaire)
    if batch.report is not None:
        write_json(report, batch.report)
        batch.outcome.report = report
    elif report.parent.exists():
        shutil.rmtree(report.parent)
    readable.write(Store(root).readable_report(session_id), batch.report or _report(batch.outcome, False, [], []), batch.runs, batch.samples, figures)
    o = batch.outcome
    manifest["sessions"][session_id] = {
        "inputs": inputs,
        "rules_hash": rules_hash,
        "status": o.status,
        "runs_ingested": sorted(batch.runs["run_id"]) if len(batch.runs) else [],
        "runs_quarantined": o.runs_quarantined,
        "interpolated_samples": o.interpolated_samples,
        "failures": len(o.failures),
        "formats": o.formats,
        "warnings": len(o.warnings),
    }
    write_json(Store(root).manifest, manifest)


def _remove(root: Path, tables: _Tables, session_id: str, manifest: dict) -> None:
    samples_file, report = _outputs(root, session_id)
    samples_file.unlink(missing_ok=True)
    for folder in (report.parent, Store(root).reports(session_id)):
        if folder.exists():
            shutil.rmtree(folder)
    tables.replace("sessions", session_id, pd.DataFrame())
    tables.replace("questionnaire", session_id, pd.DataFrame())
    del manifest["sessions"][session_id]
    write_json(Store(root).manifest, manifest)


def session_folders(raw_root: Path) -> list[Path]:
    """Every folder directly below ``raw_root`` is a session, except hidden ones."""
    return sorted(p for p in raw_root.iterdir() if p.is_dir() and not p.name.startswith((".", "_")))


@dataclass
class _Run:
    """One ingest's shared state: where it reads and writes, under which rules, what it knew before."""

    raw_root: Path
    out: Path
    settings: IngestSettings
    tables: _Tables
    manifest: dict
    rules_hash: str
    previous: dict
    figures: bool = True

    def unchanged(self, folder: Path) -> dict | None:
        return _unchanged_inputs(self.previous.get(folder.name), self.out, folder.name, self.rules_hash, self.figures)

    def commit(self, batch: _Batch, inputs: dict[str, str]) -> None:
        _commit(self.out, self.tables, batch, self.manifest, inputs, self.rules_hash, self.figures)


def _in_threads(run: _Run, folders: list[Path], bar) -> list[SessionOutcome]:
    """The sessions on this machine. Four stages, one thread each, so that both cores work: the
    next sessions are read and hashed, and parsed (pyarrow, without the GIL), and the previous one
    is written while this one is validated. Commits stay in order, one at a time, as a crash must
    find them."""
    outcomes = []

    def scan(folder: Path) -> _Scan:
        tree = hash_tree(folder)
        inputs = {name: digest for name, (digest, _) in tree.items()}
        if inputs == run.unchanged(folder):
            return _Scan(folder, {}, inputs, _up_to_date(folder.name, run.previous[folder.name]), None)
        return _Scan(folder, tree, inputs, None, parser.submit(_parse_ahead, tree))

    with ThreadPoolExecutor(1) as reader, ThreadPoolExecutor(1) as parser, ThreadPoolExecutor(1) as writer:
        scans = [reader.submit(scan, folder) for folder in folders[:PREFETCH_SESSIONS]]
        commit = None
        for k, folder in enumerate(folders):
            if k + PREFETCH_SESSIONS < len(folders):
                scans.append(reader.submit(scan, folders[k + PREFETCH_SESSIONS]))
            scanned = scans[k].result()
            scans[k] = None
            if scanned.up_to_date is not None:
                outcomes.append(scanned.up_to_date)
            else:
                batch = _process_or_quarantine(scanned, run.raw_root, run.settings)
                if commit is not None:
                    commit.result()
                commit = writer.submit(run.commit, batch, scanned.inputs)
                outcomes.append(batch.outcome)
            bar.update()
        if commit is not None:
            commit.result()
    return outcomes


def _on_dask(run: _Run, folders: list[Path], bar, client) -> list[SessionOutcome]:
    """The sessions validated on a Dask cluster's workers (:func:`validate_session`), a few ahead
    per worker, and committed here in folder order, one at a time, as on one machine: the lock,
    the atomic writes and the manifest stay the client's."""
    ahead = 2 * max(1, len(client.scheduler_info().get("workers", {})))

    def submit(folder: Path):
        return client.submit(validate_session, folder, run.raw_root, run.settings, run.unchanged(folder), pure=False)

    futures = [submit(folder) for folder in folders[:ahead]]
    outcomes = []
    for k, folder in enumerate(folders):
        if k + ahead < len(folders):
            futures.append(submit(folders[k + ahead]))
        inputs, batch = futures[k].result()
        futures[k] = None
        if batch is None:
            outcomes.append(_up_to_date(folder.name, run.previous[folder.name]))
        else:
            run.commit(batch, inputs)
            outcomes.append(batch.outcome)
        bar.update()
    return outcomes


def ingest(
    raw_root: Path,
    out: Path,
    settings: IngestSettings = IngestSettings(),
    progress: bool = False,
    on_wait: Callable[[], None] | None = None,
    dataset_settings: dataset.DatasetSettings = dataset.DatasetSettings(),
    client=None,
    figures: bool = True,
) -> IngestResult:
    """Bring the store at ``out`` up to date with the sessions in ``raw_root``, then its ``runs.parquet``.

    Sessions whose inputs and rules are unchanged since the last ingest are left alone; the
    dataset is rebuilt only when a session or the dataset's configuration changed. With a Dask
    ``client`` (:func:`foundation.cluster.dask_client`) the sessions are validated on its workers,
    which must see ``raw_root`` at the same path; the result is the same. Without ``figures`` the
    readable reports have no figures (each costs about 0.2 s of CPU); a later ingest with them
    draws those missing.
    """
    from tqdm import tqdm

    rules = {
        "store_format": STORE_FORMAT,
        "rules": asdict(settings.rules),
        "derivatives": asdict(settings.derivatives),
        "conditioning": asdict(settings.conditioning),
        "plausibility": asdict(settings.plausibility),
    }
    rules_hash = sha256(json.dumps(rules, sort_keys=True).encode())
    outcomes: list[SessionOutcome] = []
    with locked(out, settings.lock_timeout_s, on_wait):
        remove_stale_temporaries(out)
        manifest = read_manifest(Store(out).manifest)
        manifest["rules"] = {**manifest.get("rules", {}), rules_hash: rules}
        tables = _Tables.read(out)
        folders = session_folders(raw_root)
        for gone in sorted(set(manifest["sessions"]) - {f.name for f in folders}):
            _remove(out, tables, gone, manifest)
            outcomes.append(SessionOutcome(gone, "removed"))
        run = _Run(raw_root, out, settings, tables, manifest, rules_hash, dict(manifest["sessions"]), figures)
        with tqdm(total=len(folders), unit="session", disable=not progress, desc="ingest", leave=False) as bar:
            outcomes += _in_threads(run, folders, bar) if client is None else _on_dask(run, folders, bar, client)
        rebuilt = dataset.update(out, manifest, tables.frames["sessions"], tables.frames["questionnaire"], dataset_settings, settings.derivatives, settings.conditioning)
    quarantined = sorted(s for s, entry in manifest["sessions"].items() if entry["failures"])
    return IngestResult(outcomes, quarantined, rebuilt)
