"""The catalog: every dataset drivefeel reads or writes, by name, under one store.

A store is one folder (``data/processed`` by default, ``--store`` on every command). Everything
a command writes goes inside it, so two stores never mix:

==========================================  ===============================================================
``samples/<session>.parquet``               canonical per-sample signals of a session's runs (``ingest``)
``sessions.parquet``                        one row per ingested run: session and run metadata (``ingest``)
``questionnaire.parquet``                   one row per ingested run: the five answers (``ingest``)
``runs.parquet``                            the labelled dataset: run-level indices, answers, score, label (``ingest``)
``manifest.json``                           content hashes of the inputs and settings (``ingest``)
``quarantine/<session>/report.json``        what failed in a session: file, column, row, rule (``ingest``)
``reports/<session>/report.md``             every session's readable report, and its ``figures/`` (``ingest``)
``confidence-model.json``                   the champion's planner export (``export``)
``simulations/<scenario>/``                 one closed loop (``simulate``), see :class:`LoopRunFolder`
``evaluations/<suite>/``                    a planner evaluation (``evaluate``), see :class:`EvaluationFolder`
``sweeps/<name>/``                          a sweep of closed loops (``sweep``), see :class:`SweepFolder`
``recordings/``                             Rerun recordings of ``view session`` and ``view model``
==========================================  ===============================================================

Paths only: reading and writing stay with the stages (files at the edges).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

DEFAULT_STORE = Path("data/processed")


@dataclass(frozen=True)
class Store:
    """The datasets of one processed store."""

    root: Path = DEFAULT_STORE

    def __post_init__(self):
        object.__setattr__(self, "root", Path(self.root))

    @property
    def samples_dir(self) -> Path:
        return self.root / "samples"

    def samples(self, session_id: str) -> Path:
        """A session's per-sample rows."""
        return self.samples_dir / f"{session_id}.parquet"

    @property
    def sessions(self) -> Path:
        return self.root / "sessions.parquet"

    @property
    def questionnaire(self) -> Path:
        return self.root / "questionnaire.parquet"

    @property
    def runs(self) -> Path:
        return self.root / "runs.parquet"

    @property
    def manifest(self) -> Path:
        return self.root / "manifest.json"

    def quarantine(self, session_id: str) -> Path:
        """The folder of a quarantined session's report."""
        return self.root / "quarantine" / session_id

    def quarantine_report(self, session_id: str) -> Path:
        return self.quarantine(session_id) / "report.json"

    def reports(self, session_id: str) -> Path:
        """The folder of a session's readable report (every session, ingested or not)."""
        return self.root / "reports" / session_id

    def readable_report(self, session_id: str) -> Path:
        """A session's report in Markdown: what became of it and of each run, with figures."""
        return self.reports(session_id) / "report.md"

    def report_figures(self, session_id: str) -> Path:
        """The PNG figures of a session's readable report, per run."""
        return self.reports(session_id) / "figures"

    @property
    def confidence_model(self) -> Path:
        return self.root / "confidence-model.json"

    @property
    def recordings(self) -> Path:
        return self.root / "recordings"

    @property
    def simulations(self) -> Path:
        return self.root / "simulations"

    @property
    def evaluations(self) -> Path:
        return self.root / "evaluations"

    @property
    def sweeps(self) -> Path:
        return self.root / "sweeps"

    def simulation(self, scenario: str) -> LoopRunFolder:
        return LoopRunFolder(self.simulations / scenario)

    def evaluation(self, suite: str) -> EvaluationFolder:
        return EvaluationFolder(self.evaluations / suite)

    def sweep(self, name: str) -> SweepFolder:
        return SweepFolder(self.sweeps / name)


@dataclass(frozen=True)
class LoopRunFolder:
    """One closed loop's files (``drivefeel simulate``)."""

    root: Path

    @property
    def log(self) -> Path:
        return self.root / "log.parquet"

    @property
    def horizons(self) -> Path:
        return self.root / "horizons.parquet"

    @property
    def fallbacks(self) -> Path:
        return self.root / "fallbacks.parquet"

    @property
    def summary(self) -> Path:
        return self.root / "summary.json"

    @property
    def solution(self) -> Path:
        """The driven trajectory as a CommonRoad solution file (:mod:`drivefeel.experiments.solution`)."""
        return self.root / "solution.xml"

    @property
    def champion(self) -> Path:
        """The export a registered model was resolved to, kept beside what used it."""
        return self.root / "champion.json"


@dataclass(frozen=True)
class EvaluationFolder:
    """A planner evaluation's files (``drivefeel evaluate``)."""

    root: Path

    def log(self, run: str) -> Path:
        """A closed loop's log, one row per control step."""
        return self.root / "logs" / f"{run}.parquet"

    def horizons(self, run: str) -> Path:
        """Every plan a closed loop made."""
        return self.root / "horizons" / f"{run}.parquet"

    def variations(self, scenario: str) -> Path:
        """A scenario's Table 3 variations: every closed loop's path and signals, A's and B's."""
        return self.root / "variations" / f"{scenario}.parquet"

    def variation_judges(self, scenario: str) -> Path:
        """A scenario's Table 3 variations: each closed loop's judged figures."""
        return self.root / "variations" / f"{scenario}_judges.parquet"

    @property
    def figures(self) -> Path:
        return self.root / "figures"

    @property
    def summary(self) -> Path:
        return self.root / "summary.json"

    @property
    def report(self) -> Path:
        return self.root / "report.md"

    @property
    def recording(self) -> Path:
        return self.root / "recording.rrd"

    @property
    def champion(self) -> Path:
        return self.root / "champion.json"


@dataclass(frozen=True)
class SweepFolder:
    """A sweep's files (``drivefeel sweep``)."""

    root: Path

    @property
    def points(self) -> Path:
        return self.root / "points"

    def point(self, key: str) -> Path:
        return self.points / f"{key}.json"

    @property
    def results(self) -> Path:
        return self.root / "results.parquet"

    @property
    def document(self) -> Path:
        return self.root / "sweep.json"

    @property
    def models(self) -> Path:
        """Exports of the registered models the sweep resolved."""
        return self.root / "models"
