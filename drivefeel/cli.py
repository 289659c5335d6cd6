"""The ``drivefeel`` command: the composition root, which parses arguments and calls the stages.

Nothing imports it. Every command that reads or writes the store takes the same ``--store``
(:mod:`foundation.catalog`) and the settings tree (:mod:`drivefeel.settings`). The stages pull
pandas, MLflow, Rerun and CasADi, so they are imported inside the commands that need them and
``drivefeel --help`` starts at once.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import click

from foundation.catalog import DEFAULT_STORE, Store
from foundation.tracking import tracking_uri as resolve_tracking_uri
from schemas.labels import LABELS

MAX_PRINTED_FAILURES = 10

store_option = click.option(
    "--store",
    "store_dir",
    default=DEFAULT_STORE,
    show_default=True,
    type=click.Path(file_okay=False, path_type=Path),
    help="The processed store: every dataset the command reads or writes lives inside it (docs/architecture.md).",
)
tracking_option = click.option("--tracking-uri", default=None, help="MLflow tracking URI (default $MLFLOW_TRACKING_URI, else sqlite:///mlflow.db).")
plant_option = click.option("--plant", "plant_model", type=click.Choice(["mb", "st"]), default=None, help="Plant: CommonRoad multi-body, or single-track (fast); default: loop.plant.model of the settings (mb).")


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.option("--config", type=click.Path(dir_okay=False, path_type=Path), help="Settings file (default ./drivefeel.toml when present).")
@click.option("--set", "overrides", multiple=True, metavar="KEY=VALUE", help="Override one setting, e.g. ingest.rules.max_gap_s=0.2.")
@click.pass_context
def main(ctx: click.Context, config: Path | None, overrides: tuple[str, ...]) -> None:
    """drivefeel: occupant confidence from test-track sessions, for obstacle-avoidance planning."""
    ctx.obj = {"config": config, "overrides": overrides}


def _settings(ctx: click.Context):
    from drivefeel.settings import load_settings
    from foundation.config import SettingsError

    try:
        return load_settings(ctx.obj["config"], ctx.obj["overrides"])
    except SettingsError as error:
        raise click.UsageError(str(error)) from None


@main.command()
@click.argument("raw_dir", default="data/raw", type=click.Path(file_okay=False, path_type=Path))
@click.option("--store", "--out", "out_dir", default=DEFAULT_STORE, show_default=True, type=click.Path(file_okay=False, path_type=Path), help="The processed store to bring up to date (--out is the same).")
@click.option("--workers", type=click.IntRange(min=1), default=None, help="Validate the sessions on a local Dask cluster of this many processes.")
@click.option("--scheduler", default=None, metavar="ADDRESS", help="Validate the sessions on a running Dask cluster (tcp://HOST:8786); its workers must see RAW_DIR at the same path (give it absolute).")
@click.option("--no-figures", is_flag=True, help="Write the readable reports (reports/<session>/report.md) without their figures, about 0.2 s of CPU each.")
@click.pass_context
def ingest(ctx: click.Context, raw_dir: Path, out_dir: Path, workers: int | None, scheduler: str | None, no_figures: bool) -> None:
    """Validate the sessions in RAW_DIR (default data/raw) and bring the store up to date.

    Exits 0 when everything is in the store, 1 when anything is quarantined. The store is
    written here, under its lock, whichever machines validate.
    """
    if not raw_dir.is_dir():
        raise click.UsageError(f"raw directory {raw_dir} does not exist")
    if (raw_dir / "session.toml").is_file():
        # Not accepted as a one-session raw folder: the store would then drop every other session.
        raise click.UsageError(
            f"{raw_dir} is a session folder (it holds session.toml); give the folder of sessions above it: "
            f"drivefeel ingest {raw_dir.resolve().parent}"
        )
    if scheduler and workers:
        raise click.UsageError("--workers sizes a local cluster; with --scheduler the scheduler's workers validate")
    settings = _settings(ctx)
    from foundation.cluster import ClusterError, dask_client
    from foundation.files import LockTimeout
    from pipeline.ingest import ingest as run_ingest

    def run(client=None):
        return run_ingest(
            raw_dir,
            out_dir,
            settings.ingest,
            progress=sys.stderr.isatty(),
            on_wait=lambda: click.echo(f"waiting for another ingest to release {out_dir} ...", err=True),
            dataset_settings=settings.dataset,
            client=client,
            figures=not no_figures,
        )

    try:
        if workers or scheduler:
            with dask_client(scheduler, workers) as client:
                result = run(client)
        else:
            result = run()
    except ClusterError as error:
        click.echo(f"error: {error}", err=True)
        sys.exit(2)
    except LockTimeout as error:
        click.echo(f"error: {error}", err=True)
        sys.exit(3)
    _print_summary(result, out_dir)
    sys.exit(0 if result.clean else 1)


@main.command("init")
@click.argument("logs", nargs=-1, required=True, type=click.Path(exists=True, dir_okay=False, path_type=Path))
@click.option("--out", "session_dir", required=True, type=click.Path(file_okay=False, path_type=Path), help="The session folder to create (its name is the session id), e.g. data/raw/track-2026-11-20.")
def init_command(logs: tuple[Path, ...], session_dir: Path) -> None:
    """Start a session from its run files: a session.toml skeleton and an empty questionnaire.

    Reads each LOG's channels and the units it states (MDF4), or its header (CSV, Parquet); guesses
    the canonical signals where name and unit make them obvious, each such line marked
    `# REVIEW: guessed from name/unit`; writes one [[runs]] entry per file with the keys to fill.
    Run files outside SESSION_DIR are copied into SESSION_DIR/runs/. Never writes over an existing
    session. Then edit both files and run `drivefeel check SESSION_DIR`.
    """
    import shutil

    from foundation.files import atomic_write
    from pipeline.init import InitError, skeleton
    from pipeline.session import QUESTIONNAIRE_FILES, SESSION_FILE

    questionnaire = QUESTIONNAIRE_FILES[0]  # questionnaire.csv
    session_dir = _named(session_dir)
    existing = [session_dir / name for name in (SESSION_FILE, *QUESTIONNAIRE_FILES) if (session_dir / name).exists()]
    if existing:
        click.echo(f"error: {existing[0]} exists [session_exists]: drivefeel init never writes over a session; choose another --out, or edit the session and run `drivefeel check {session_dir}`", err=True)
        sys.exit(2)
    try:
        made = skeleton(session_dir, list(logs))
    except InitError as error:
        click.echo(f"error: {error}", err=True)
        sys.exit(2)
    copies = {session_dir / name: log for name, log in made.files.items() if (session_dir / name).resolve() != log.resolve()}
    clashing = [target for target, log in copies.items() if target.exists() and target.read_bytes() != log.read_bytes()]
    if clashing:
        click.echo(f"error: {clashing[0]} exists and differs from {copies[clashing[0]]}: rename one of them", err=True)
        sys.exit(2)
    for target, log in copies.items():
        if not target.exists():
            atomic_write(target, lambda tmp, log=log: shutil.copyfile(log, tmp))
            click.echo(f"copied {log} to {target}")
    atomic_write(session_dir / questionnaire, lambda tmp: tmp.write_text(made.questionnaire_csv, encoding="utf-8"))
    atomic_write(session_dir / SESSION_FILE, lambda tmp: tmp.write_text(made.session_toml, encoding="utf-8"))
    guessed = sum(line.canonical is not None for line in made.channels)
    click.echo(f"wrote {session_dir / SESSION_FILE}: {len(made.channels)} channels, {guessed} guessed (marked REVIEW), {len(made.channels) - guessed} listed commented out; {len(made.files)} [[runs]] " + ("entry" if len(made.files) == 1 else "entries") + " to fill")
    click.echo(f"wrote {session_dir / questionnaire}: the header only; add one row per run")
    click.echo(f"next: review and fill both, then run `drivefeel check {session_dir}`")


@main.command()
@click.argument("session_dir", type=click.Path(exists=True, file_okay=False, path_type=Path))
@click.pass_context
def check(ctx: click.Context, session_dir: Path) -> None:
    """Validate one session as `ingest` would, without writing a store, and print its report.

    Exits 0 when the session would ingest cleanly, 1 when anything in it would be quarantined,
    2 when SESSION_DIR is not a session folder.
    """
    settings = _settings(ctx)
    from pipeline.ingest import check_session, session_folders
    from pipeline.session import SESSION_FILE

    session_dir = _named(session_dir)
    if not (session_dir / SESSION_FILE).exists():
        inside = [f.name for f in session_folders(session_dir) if (f / SESSION_FILE).exists()]
        if inside:
            click.echo(f"error: {session_dir} holds sessions ({', '.join(inside)}), it is not one: check one of them, e.g. `drivefeel check {session_dir / inside[0]}`", err=True)
            sys.exit(2)
    outcome, report = check_session(session_dir, settings.ingest)
    said = {
        "ingested": f"would ingest cleanly: {outcome.runs_ingested} runs",
        "partial": f"would ingest {outcome.runs_ingested} runs and quarantine {outcome.runs_quarantined}",
        "quarantined": "would be quarantined as a whole" if report and report["session_quarantined"] else f"would quarantine all {outcome.runs_quarantined} runs",
    }[outcome.status]
    click.echo(f"{outcome.session_id}: {said}" + (f", {outcome.interpolated_samples} missing samples interpolated" if outcome.interpolated_samples else ""))
    for failure in outcome.failures:
        click.echo(f"    {failure.describe()}")
    for warning in (report or {}).get("warnings", []):
        click.echo(f"    warning: {_described(warning)}")
    sys.exit(0 if outcome.status == "ingested" else 1)


def _named(folder: Path) -> Path:
    """A session folder as a path that ends in its name (``.`` and ``..`` resolved): the name is the session id."""
    return folder if folder.name not in ("", "..") else folder.resolve()


def _described(entry: dict) -> str:
    """A failure or warning of a report.json, as one line (:meth:`pipeline.failures.Failure.describe`)."""
    from pipeline.failures import Failure

    known = {k: v for k, v in entry.items() if k in Failure.__dataclass_fields__}
    try:
        return Failure(**known).describe()
    except TypeError:  # an entry of another shape: say it as it is
        return ", ".join(f"{k}={v}" for k, v in entry.items())


@main.command("simulate-sessions")
@click.option("--out", "out_dir", required=True, type=click.Path(file_okay=False, path_type=Path), help="Raw directory to write the sessions into.")
@click.option("--drivers", "n_drivers", default=10, show_default=True, type=click.IntRange(min=1), help="Number of simulated drivers.")
@click.option("--seed", default=2026, show_default=True, type=int, help="Seed of every random draw; the same seed gives the same sessions.")
@click.option("--replace", is_flag=True, help="Regenerate sessions of the same name that already exist.")
@click.option("--workers", default=1, show_default=True, type=click.IntRange(min=1), help="Processes simulating runs in parallel (results do not depend on it).")
@click.pass_context
def simulate_sessions(ctx: click.Context, out_dir: Path, n_drivers: int, seed: int, replace: bool, workers: int) -> None:
    """Simulate both field tests (turning, obstacle avoidance) and write them as raw sessions.

    The sessions say simulated = true; docs/simulated-data.md describes the drivers, the logger
    and the questionnaire model. Settings: the [simulate] table of drivefeel.toml.
    """
    settings = _settings(ctx).simulate
    from tqdm import tqdm

    from fieldsim.sessions import SimulationError, plan
    from fieldsim.sessions import simulate_sessions as simulate

    bar = tqdm(total=len(plan(n_drivers, settings)), unit="run", disable=not sys.stderr.isatty())
    try:
        written = simulate(out_dir, n_drivers, seed, settings, replace=replace, workers=workers, on_run=lambda _: bar.update())
    except SimulationError as error:
        raise click.UsageError(str(error)) from None
    finally:
        bar.close()
    for folder in written:
        click.echo(f"wrote {folder}")


@main.command("ahp")
@click.argument("matrix_file", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--json", "as_json", is_flag=True, help="Print the result as JSON.")
@click.option("--cr-limit", type=float, default=None, help="Largest acceptable consistency ratio (default: dataset.questionnaire.cr_limit, 0.10).")
@click.pass_context
def ahp_command(ctx: click.Context, matrix_file: Path, as_json: bool, cr_limit: float | None) -> None:
    """Weights, lambda_max, CI and CR of the pairwise-comparison matrix in MATRIX_FILE.

    MATRIX_FILE is a CSV of numbers or fractions (1/3), one row per item, optionally with a first
    row of item names, or a TOML file with `matrix = [[...]]` and optionally `items = [...]`.
    Exits 0 for a consistent matrix, 1 when its CR exceeds the limit, 2 when it is not a
    positive, square, reciprocal matrix.
    """
    import json

    from pipeline.ahp import AhpError, analyse, read_matrix

    limit = cr_limit if cr_limit is not None else _settings(ctx).dataset.questionnaire.cr_limit
    try:
        items, matrix = read_matrix(matrix_file)
        result = analyse(matrix, cr_limit=None)
    except AhpError as error:
        click.echo(f"error: {matrix_file}: {error}", err=True)
        sys.exit(2)
    names = items or [f"item {i + 1}" for i in range(len(result.weights))]
    consistent = result.cr <= limit
    if as_json:
        click.echo(json.dumps({**result.as_dict(), "items": names, "random_index": result.random_index, "cr_limit": limit, "consistent": consistent}))
    else:
        width = max(len(n) for n in names)
        for name, weight in zip(names, result.weights):
            click.echo(f"{name:<{width}}  {weight:.4f}")
        click.echo(f"lambda_max {result.lambda_max:.4f}  CI {result.ci:.4f}  RI {result.random_index:.2f}  CR {result.cr:.4f} (limit {limit:.2f})")
    if not consistent:
        click.echo(f"inconsistent: CR {result.cr:.3f} exceeds {limit:.2f}; revise the judgements", err=True)
        sys.exit(1)


@main.command()
@store_option
@click.option("--data", "data_path", default=None, type=click.Path(dir_okay=False, path_type=Path), help="The labelled dataset (default: the store's runs.parquet).")
@click.option("--raw", "raw_dir", default="data/raw", show_default=True, type=click.Path(file_okay=False, path_type=Path), help="The raw folder the store was ingested from: its simulated sessions' simulation.json give Table 2 the ceiling rows of the simulator's truth.")
@tracking_option
@click.pass_context
def train(ctx: click.Context, store_dir: Path, data_path: Path | None, raw_dir: Path, tracking_uri: str | None) -> None:
    """Cross-validate the four classifiers, log them to MLflow, register the champion.

    Folds are grouped by driver by default ([models.cv] scheme = group | stratified | loo).
    Prints the comparison table in the form of the paper's Table 2 and the champion. Table 2
    also has the trivial baselines; the classifiers on the five indices plus the candidates of
    `drivefeel screen` named in [models] extra_features (none by default); and, when the store's
    sessions are simulated, the ceiling from the simulator's truth (simulation.json in --raw).
    None of these can be champion: the champion is a model of the five indices the planner feeds.
    """
    settings = _settings(ctx)
    from models.ceiling import TruthError, locate
    from models.evaluation import format_confusion, format_table
    from models.training import TrainingError
    from models.training import train as run_training
    from pipeline.screen import EXTRA_CANDIDATES, store_candidates

    # The candidates' formulas are the screening stage's (pipeline.screen) and training may not
    # import another stage: this composition root computes them and hands training the values.
    extras = settings.models.extra_features
    unknown = [name for name in extras if name not in EXTRA_CANDIDATES]
    if unknown:
        raise click.UsageError(f"models.extra_features: unknown candidate(s) {', '.join(unknown)}; known: {', '.join(EXTRA_CANDIDATES)}")
    uri = resolve_tracking_uri(tracking_uri)
    try:
        candidates = store_candidates(store_dir, settings.ingest.derivatives, settings.dataset.aggregates) if extras else None
        truth = locate(Store(store_dir), raw_dir)
        result = run_training(data_path or Store(store_dir).runs, settings.models, uri, candidates=candidates, truth=truth)
    except (TrainingError, TruthError, FileNotFoundError) as error:
        click.echo(f"error: {error}", err=True)
        sys.exit(2)
    for warning in result.warnings:
        click.echo(f"warning: {warning}", err=True)
    click.echo(format_table(result.table))
    if extras:
        click.echo(f"candidates (models.extra_features): {', '.join(extras)}")
    if result.ceiling_note:
        click.echo(f"simulator truth: {result.ceiling_note}")
    if result.fold_note:
        click.echo(f"folds: {result.fold_note}")
    click.echo(f"champion: {result.reason}")
    click.echo(f"\n{result.champion}: out-of-fold confusion matrix (mean over repeats [95 % interval])")
    click.echo(format_confusion(result.champion_scores))
    click.echo(f"registered {settings.models.registered_model} version {result.model_version} as @{settings.models.alias} ({uri}, run {result.parent_run_id})")
    if result.alias_version != result.model_version:
        click.echo(f"@{settings.models.alias} is version {result.alias_version}: a training that overlapped this one registered it later")


@main.command("export")
@click.option("--model", "model_uri", default="models:/drivefeel-confidence@champion", show_default=True, help="The registered model to export.")
@store_option
@click.option("--out", "out_path", default=None, type=click.Path(dir_okay=False, path_type=Path), help="The JSON file to write (default: the store's confidence-model.json).")
@tracking_option
def export_command(model_uri: str, store_dir: Path, out_path: Path | None, tracking_uri: str | None) -> None:
    """Write a registered model's planner export (plain JSON), checked by the loader."""
    from mlflow.exceptions import MlflowException

    from models.export import ExportError
    from models.training import export_model

    out_path = out_path or Store(store_dir).confidence_model
    try:
        model = export_model(model_uri, out_path, resolve_tracking_uri(tracking_uri))
    except (ExportError, MlflowException) as error:
        click.echo(f"error: {model_uri}: {error}", err=True)
        sys.exit(2)
    click.echo(f"wrote {out_path}: {model.classifier}, classes {', '.join(model.classes)}")


def _loop_settings(settings, plant_model: str | None):
    """The settings tree's closed loop, with ``--plant`` over ``loop.plant.model`` when given."""
    import dataclasses

    if plant_model is None:
        return settings.loop
    return dataclasses.replace(settings.loop, plant=dataclasses.replace(settings.loop.plant, model=plant_model))


def _confidence_model(model_ref: str, champion_path: Path, tracking_uri: str | None):
    """The planner's confidence model and its provenance; exits 2 with the reason when it cannot be had."""
    from models.export import ExportError
    from models.training import load_confidence_model

    try:
        return load_confidence_model(model_ref, champion_path, resolve_tracking_uri(tracking_uri))
    except (ExportError, OSError) as error:
        click.echo(f"error: {model_ref}: {error}", err=True)
        sys.exit(2)


@main.command()
@click.argument("scenario")
@click.option("--model", "model_ref", default="none", show_default=True, help="The planner's confidence model: an export FILE.json or a registered model URI; 'none' leaves the term out (R = 0).")
@store_option
@click.option("--out", "out_dir", default=None, type=click.Path(file_okay=False, path_type=Path), help="Folder for the run's folder <out>/<scenario>/ (default: the store's simulations/).")
@plant_option
@tracking_option
@click.pass_context
def simulate(ctx: click.Context, scenario: str, model_ref: str, store_dir: Path, out_dir: Path | None, plant_model: str | None, tracking_uri: str | None) -> None:
    """Run one closed loop (planner, tracker, plant) on SCENARIO and summarise it.

    SCENARIO is a bundled scenario's name (e.g. single_obstacle_30kmh), a scenario TOML file or a
    CommonRoad XML file (2018b or 2020a: the route to the goal, curved or straight, static and
    moving obstacles). Writes log.parquet, horizons.parquet,
    fallbacks.parquet, summary.json and solution.xml (the driven trajectory as a CommonRoad
    solution) to <out>/<scenario>/. The [planner] settings (style,
    weights) override the scenario's weights; [loop] sets the loop, plant, planner and tracker.
    """
    settings = _settings(ctx)
    from drivefeel.experiments.closedloop import (
        format_summary,
        resolve_scenario,
        run_closed_loop,
        write_run,
    )
    from drivefeel.experiments.solution import header_for
    from drivefeel.experiments.suite import styled
    from foundation.catalog import LoopRunFolder
    from foundation.config import as_dict
    from planner.scenario import ScenarioError
    from vehicle.params import vehicle

    try:
        loaded = styled(resolve_scenario(scenario), settings.planner)
    except ScenarioError as error:
        click.echo(f"error: {error}", err=True)
        sys.exit(2)
    try:
        header = header_for(loaded)
    except ScenarioError as error:
        header = None
        click.echo(f"note: {error}", err=True)
    store = Store(store_dir)
    folder = LoopRunFolder(out_dir / loaded.name) if out_dir is not None else store.simulation(loaded.name)
    confidence, model_provenance = _confidence_model(model_ref, folder.champion, tracking_uri)
    loop = _loop_settings(settings, plant_model)
    car = vehicle()
    provenance = {"scenario": scenario, "plant": loop.plant.model, "model": model_provenance, "vehicle": car.name, "settings": as_dict(settings) | {"loop": as_dict(loop)}}
    result = run_closed_loop(loaded, car, confidence, loop)
    paths = write_run(result, folder.root, provenance, solution=(car, header) if header is not None else None)
    click.echo(format_summary(result.summary))
    click.echo(f"wrote {', '.join(str(p) for p in paths.values())}")


@main.command()
@click.option("--suite", type=click.Choice(["paper"]), default="paper", show_default=True, help="The evaluations to run.")
@click.option("--model", "model_ref", default="models:/drivefeel-confidence@champion", show_default=True, help="Planner B's champion: a registered model URI, an export FILE.json, or 'none' (planner A alone).")
@store_option
@click.option("--out", "out_dir", default=None, type=click.Path(file_okay=False, path_type=Path), help="Folder for the suite's folder <out>/<suite>/ (default: the store's evaluations/).")
@plant_option
@tracking_option
@click.option("--recording/--no-recording", default=True, show_default=True, help="Write the Rerun recording <out>/<suite>/recording.rrd beside the report.")
@click.option("--passengers", "passengers_dir", default=None, type=click.Path(file_okay=False, path_type=Path), help="A simulated session's raw folder (with simulation.json): its simulated drivers rate A and B on Table 3's variations.")
@click.option("--workers", default=None, type=click.IntRange(min=1), help="Processes running the closed loops (default: one per CPU; results do not depend on it).")
@click.pass_context
def evaluate(ctx: click.Context, suite: str, model_ref: str, store_dir: Path, out_dir: Path | None, plant_model: str | None, tracking_uri: str | None, recording: bool, passengers_dir: Path | None, workers: int | None) -> None:
    """Run the paper's planner evaluations: A/B with the confidence model, the S sweep, the
    double obstacle, the four speeds and the 30 km/h dynamics.

    Writes logs, horizons, summary.json, report.md, figures and recording.rrd (Rerun) to
    <out>/<suite>/ and records an MLflow run per result in experiment drivefeel-planner. Weights: --set planner.style=prudent|default|brisk
    and --set planner.S=60 (or Q, L, R), before the command; the suite's scenarios: [suite].
    """
    settings = _settings(ctx)
    from drivefeel.experiments.passengers import PassengerError, session_passengers
    from drivefeel.experiments.suite import log_to_mlflow, run_paper_suite, write_suite
    from foundation.catalog import EvaluationFolder
    from foundation.config import as_dict
    from vehicle.params import vehicle

    uri = resolve_tracking_uri(tracking_uri)
    folder = EvaluationFolder(out_dir / suite) if out_dir is not None else Store(store_dir).evaluation(suite)
    model, model_provenance = _confidence_model(model_ref, folder.champion, uri)
    try:
        passengers = session_passengers(passengers_dir) if passengers_dir is not None else None
    except PassengerError as error:
        click.echo(f"error: {error}", err=True)
        sys.exit(2)
    car = vehicle()
    loop = _loop_settings(settings, plant_model)
    result = run_paper_suite(car, model, settings.suite, loop, settings.planner, progress=lambda message: click.echo(f"running {message} ...", err=True), passengers=passengers, workers=workers or os.cpu_count() or 1)
    provenance = {"suite": suite, "vehicle": car.name, "model": model_provenance, "settings": as_dict(settings) | {"loop": as_dict(loop)}}
    paths = write_suite(result, folder.root, provenance)
    if recording:
        from drivefeel.review.evaluation import record_evaluation

        paths["recording"] = record_evaluation(folder.root)
    run_id = log_to_mlflow(result, paths, provenance, uri)
    for name, table in result.tables.items():
        click.echo(f"\n{name}\n{table.to_string(index=False)}")
    click.echo(f"\nreport: {paths['report']}\nMLflow: experiment drivefeel-planner, run {run_id} ({uri})")
    if recording:
        click.echo(f"recording: {paths['recording']} (open it with: rerun {paths['recording']})")


@main.command()
@click.argument("sweep_file", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--scheduler", default=None, metavar="ADDRESS", help="A running Dask scheduler, e.g. tcp://HOST:8786 (default: a local cluster of --workers processes).")
@click.option("--workers", default=None, type=click.IntRange(min=1), help="Processes of the local cluster, one thread each (default: one per CPU).")
@store_option
@click.option("--out", "out_dir", default=None, type=click.Path(file_okay=False, path_type=Path), help="Folder for the sweep's folder <out>/<name>/ (default: the store's sweeps/).")
@tracking_option
@click.pass_context
def sweep(ctx: click.Context, sweep_file: Path, scheduler: str | None, workers: int | None, store_dir: Path, out_dir: Path | None, tracking_uri: str | None) -> None:
    """Run the grid of closed loops in SWEEP_FILE (scenarios x speeds x styles x weights x
    models) on Dask, skipping the points a previous run finished.

    Writes <out>/<name>/points/<key>.json as each point finishes, results.parquet (every point,
    in grid order) and sweep.json, and records an MLflow parent run with a child per point in
    experiment drivefeel-sweeps. A failing point is recorded with its error and the rest go on.
    Exits 0 when every point is ok, 1 when any failed (a re-run retries them), 2 when the sweep
    cannot run. Every point starts from the settings' [loop]; the file's format: docs/scaling.md.
    """
    import os

    from drivefeel.experiments.sweep.run import run_sweep
    from drivefeel.experiments.sweep.spec import SweepError, load_sweep
    from foundation.tracking import redacted

    if scheduler and workers:
        raise click.UsageError("--workers sizes the local cluster; with --scheduler the scheduler's workers run the points")
    loop = _settings(ctx).loop
    uri = resolve_tracking_uri(tracking_uri)
    try:
        spec = load_sweep(sweep_file)
        result = run_sweep(spec, out_dir or Store(store_dir).sweeps, client=scheduler, workers=workers or os.cpu_count() or 1, tracking_uri=uri, progress=sys.stderr.isatty(), on_wait=lambda message: click.echo(message, err=True), loop=loop)
    except SweepError as error:
        click.echo(f"error: {error}", err=True)
        sys.exit(2)
    table, failed = result.table, result.failed
    click.echo(f"sweep {spec.name}: {len(table)} points, {result.ran} run now ({len(failed)} failed), {result.skipped} done before")
    for row in failed.head(MAX_PRINTED_FAILURES).itertuples():
        click.echo(f"    failed {row.index} {row.label}: {row.error}")
    if len(failed) > MAX_PRINTED_FAILURES:
        click.echo(f"    ... {len(failed) - MAX_PRINTED_FAILURES} more")
    click.echo(f"results: {result.paths['results']}\nMLflow: experiment drivefeel-sweeps, run {result.parent_run_id} ({redacted(uri)})")
    sys.exit(1 if len(failed) else 0)


@main.group()
def view() -> None:
    """Review in Rerun: a session, the classifier, an evaluation or a simulation.

    Each command writes a recording (.rrd) and opens it in the Rerun viewer where there is a
    display; with --save, or headless, it only writes the file and says where. Recordings go to
    the store's recordings/ (an evaluation's beside its report).
    """


def _show(make, out: Path | None, default: Path) -> None:
    """Write a recording with ``make(path)`` and open it, or say where it is."""
    from drivefeel.review.recording import ReviewError, has_display, open_viewer

    path = out or default
    try:
        make(path)
    except ReviewError as error:
        click.echo(f"error: {error.message}", err=True)
        sys.exit(2)
    if out is None and has_display():
        open_viewer(path)
        click.echo(f"opened {path} in the Rerun viewer")
    else:
        click.echo(("wrote" if out else "no display here: wrote") + f" {path}; open it with: rerun {path}")


save_option = click.option("--save", "save_path", default=None, type=click.Path(dir_okay=False, path_type=Path), help="Write the recording here and do not open a viewer.")


@view.command("session")
@click.argument("session_id")
@click.option("--run", "run_id", default=None, help="Only this run of the session.")
@store_option
@save_option
def view_session(session_id: str, run_id: str | None, store_dir: Path, save_path: Path | None) -> None:
    """A session's runs: signals and the five indices over time, paths, answers, scores, labels."""
    from drivefeel.review.session import record_session

    default = Store(store_dir).recordings / (f"session-{session_id}" + (f"-{run_id}" if run_id else "") + ".rrd")
    _show(lambda path: record_session(store_dir, session_id, path, run_id=run_id), save_path, default)


@view.command("model")
@click.option("--model", "model_ref", default=None, help="An export FILE.json or a registered model URI (models:/NAME@ALIAS); default: the store's confidence-model.json.")
@store_option
@click.option("--data", "data_path", default=None, type=click.Path(dir_okay=False, path_type=Path), help="The labelled runs it was trained on (default: the store's runs.parquet).")
@click.option("--x", "x_index", default="ay_mps2", show_default=True, help="The index along the plane's x axis.")
@click.option("--y", "y_index", default="lateral_jerk_mps3", show_default=True, help="The index along the plane's y axis.")
@tracking_option
@save_option
def view_model(model_ref: str | None, store_dir: Path, data_path: Path | None, x_index: str, y_index: str, tracking_uri: str | None, save_path: Path | None) -> None:
    """The classifier: training runs over two indices by label, class centres, decision regions
    and the confidence cost."""
    from drivefeel.review.classifier import record_classifier

    store = Store(store_dir)
    model_path = Path(model_ref) if model_ref else store.confidence_model
    if model_ref and model_ref.startswith("models:/"):
        model_path = store.recordings / "champion.json"
        _confidence_model(model_ref, model_path, tracking_uri)
    _show(lambda path: record_classifier(model_path, data_path or store.runs, path, x=x_index, y=y_index), save_path, store.recordings / "classifier.rrd")


@view.command("evaluation")
@click.argument("name", default="paper")
@store_option
@click.option("--evaluations", "evaluations_dir", default=None, type=click.Path(file_okay=False, path_type=Path), help="Where drivefeel evaluate wrote its folders (default: the store's evaluations/).")
@save_option
def view_evaluation(name: str, store_dir: Path, evaluations_dir: Path | None, save_path: Path | None) -> None:
    """An evaluation (default paper): scenes and fields, every plan's horizon, A's and B's paths
    coloured by category (good, normal, poor, or gentler than or out of the
    training domain), and the dynamics with their limits."""
    from drivefeel.review.evaluation import record_evaluation
    from foundation.catalog import EvaluationFolder

    folder = EvaluationFolder(evaluations_dir / name) if evaluations_dir is not None else Store(store_dir).evaluation(name)
    _show(lambda path: record_evaluation(folder.root, path), save_path, folder.recording)


@view.command("simulation")
@click.argument("scenario")
@store_option
@click.option("--simulations", "simulations_dir", default=None, type=click.Path(file_okay=False, path_type=Path), help="Where drivefeel simulate wrote its run folders (its --out; default: the store's simulations/).")
@save_option
def view_simulation(scenario: str, store_dir: Path, simulations_dir: Path | None, save_path: Path | None) -> None:
    """A `drivefeel simulate` run (SCENARIO: its folder's name): the scene as it is (curved roads,
    moving obstacles on the time line), the car, every plan, the signals and the judges."""
    from drivefeel.review.evaluation import record_evaluation
    from foundation.catalog import LoopRunFolder

    folder = LoopRunFolder(simulations_dir / scenario) if simulations_dir is not None else Store(store_dir).simulation(scenario)
    _show(lambda path: record_evaluation(folder.root, path, simulation=True), save_path, folder.root / "recording.rrd")


@main.command("config")
@click.pass_context
def config_command(ctx: click.Context) -> None:
    """Print every setting in effect as TOML: the defaults, then drivefeel.toml, then --set.

    `drivefeel config > drivefeel.toml` starts a project configuration to edit. Settings whose
    default is "none" (use the scenario's or the style's value) are left out: TOML has no null.
    """
    import tomli_w

    from foundation.config import as_dict

    def plain(value):
        if isinstance(value, dict):
            return {k: plain(v) for k, v in value.items() if v is not None}
        if isinstance(value, (tuple, list)):
            return [plain(v) for v in value]
        return value

    click.echo(tomli_w.dumps(plain(as_dict(_settings(ctx)))), nl=False)


@main.command()
@store_option
@click.option("--json", "as_json", is_flag=True, help="Print the table as JSON records.")
@click.option("--bootstrap", default=1000, show_default=True, type=click.IntRange(min=1), help="Bootstrap resamples for the confidence intervals.")
@click.option("--seed", default=0, show_default=True, type=int, help="Seed of the bootstrap.")
@click.pass_context
def screen(ctx: click.Context, store_dir: Path, as_json: bool, bootstrap: int, seed: int) -> None:
    """Rank candidate indices by Spearman correlation with the score, per test and overall.

    The candidates are wider than the model's five (longitudinal acceleration, steering rate,
    peak-to-peak and RMS values, lateral offset, duration); each row gives n, rho, its p-value and
    a bootstrap interval.
    """
    import json

    from pipeline.screen import as_json as records
    from pipeline.screen import format_table, screen_store

    settings = _settings(ctx)
    try:
        result = screen_store(store_dir, settings.ingest.derivatives, settings.dataset.aggregates, bootstrap=bootstrap, seed=seed)
    except FileNotFoundError as error:
        raise click.UsageError(str(error)) from None
    click.echo(json.dumps(records(result), indent=1) if as_json else format_table(result))


def _print_summary(result, out_dir: Path) -> None:
    done = [o for o in result.outcomes if o.status != "up_to_date"]
    current = [o for o in result.outcomes if o.status == "up_to_date"]
    if not result.outcomes:
        click.echo("no sessions found")
    for o in done:
        line = f"{o.session_id}: {o.status}"
        if o.status == "quarantined" and not o.runs_ingested and not o.runs_quarantined:
            internal = any(f.rule == "internal_error" for f in o.failures)
            line += " - drivefeel failed on this session" if internal else f" - session metadata failed: {len(o.failures)} failure(s), see report; no run was read"
        elif o.status != "removed":
            line += f" - {o.runs_ingested} runs in, {o.runs_quarantined} quarantined"
            if o.interpolated_samples:
                line += f", {o.interpolated_samples} missing samples interpolated"
            if o.warnings:
                line += f", {len(o.warnings)} warning(s)"
        click.echo(line)
        for failure in o.failures[:MAX_PRINTED_FAILURES]:
            click.echo(f"    {failure.describe()}")
        if len(o.failures) > MAX_PRINTED_FAILURES:
            click.echo(f"    ... {len(o.failures) - MAX_PRINTED_FAILURES} more")
        for warning in o.warnings[:MAX_PRINTED_FAILURES]:
            click.echo(f"    warning: {warning.describe()}")
        if o.report is not None:
            click.echo(f"    report: {o.report}")
    if current:
        click.echo(f"{len(current)} session(s) up to date" + ("" if done or result.dataset is not None else " - nothing to do"))
    if result.dataset is not None:
        counts = result.dataset["label"].value_counts()
        click.echo(f"{Store(out_dir).runs}: {len(result.dataset)} runs, " + ", ".join(f"{counts.get(label, 0)} {label}" for label in LABELS))
    total = sum(o.runs_ingested for o in result.outcomes)
    click.echo(f"store {out_dir}: {total} runs; " + (f"quarantined sessions: {', '.join(result.quarantined_sessions)}" if result.quarantined_sessions else "nothing quarantined"))


if __name__ == "__main__":
    main()
