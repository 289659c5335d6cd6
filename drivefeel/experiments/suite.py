"""Planner evaluations: the paper's suite, run as closed loops and told as tables and figures.

The suite (:func:`run_paper_suite`, pure: scenarios and a model in, results out) holds the
paper's five results:

``ab``
    The same scenario with planner A (R = 0, no confidence term) and planner B (the champion's
    cost in the planner's objective). The champion then classifies every point of each executed
    path on the manoeuvre up to it (:func:`path_labels`), which gives the good / normal / poor
    counts of the paper's Table 3, beside each planner's clearance, peak |a_y|, peak |lateral
    jerk|, steering onset and time back in the lane; on the 30 km/h scenario and at 60 km/h.
``s_sweep``
    The obstacle-field weight S swept at 30 km/h (the paper's Figure 10): steering onset and
    clearance per S, with a 3 s horizon and with the planner's default 6 s. A 3 s horizon reaches
    only 25 m at 30 km/h, and there every S starts steering within about a metre of where the
    obstacle comes into the horizon, so the horizon, not S, sets the onset; the longer horizon
    shows what S does when the horizon does not decide.
``double_obstacle``
    The two cross-distributed obstacles at S = 20 and 30 km/h (Figure 11).
``speeds``
    One obstacle at 10, 30, 60 and 80 km/h, steering onset against both last points to steer.
``dynamics``
    Planner B's 30 km/h run: sideslip, lateral acceleration, front-wheel angle and yaw rate
    with their limits (Figure 9).

Every run but A's uses the champion when one is given (planner B is the method); without one,
every run is planner A and the A/B table is left out. Runs that the suite would repeat (planner
B at 30 km/h with the scenario's own S is the A/B's B, the sweep's S = 50 and the speeds' 30 km/h)
run once.

:func:`write_suite` writes ``<out>/<name>/``: ``logs/<run>.parquet`` per closed loop (A's and
B's with the champion's ``label`` of every point), ``horizons/<run>.parquet`` (every plan),
``variations/<scenario>.parquet`` and ``variations/<scenario>_judges.parquet`` (Table 3's
variations: :func:`write_variations`), ``summary.json`` (each run's bundled scenario and weights
among it) and ``report.md`` with the figures (:mod:`drivefeel.experiments.figures`); :func:`log_to_mlflow`
records the suite as a parent run with one nested run per result in experiment
``drivefeel-planner``.
"""

from __future__ import annotations

import dataclasses
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from drivefeel.experiments import figures
from drivefeel.experiments.closedloop import LoopResult, path_indices, run_closed_loop
from drivefeel.experiments.figures import label_counts
from drivefeel.experiments.judges import judge_metrics
from drivefeel.experiments.passengers import Passengers, passenger_verdict
from drivefeel.experiments.settings import LoopSettings, SuiteSettings
from drivefeel.experiments.variations import judged_figures, paired_table, variations
from foundation.catalog import EvaluationFolder
from foundation.files import (
    PARQUET_METADATA_KEY,
    atomic_write,
    json_ready,
    write_json,
    write_parquet,
)
from foundation.tracking import ensure_experiment, quiet_mlflow
from models import export
from planner.scenario import Scenario, load_bundled
from planner.settings import PlannerConfig
from schemas.labels import POINT_CATEGORIES
from vehicle.indices import running_indices
from vehicle.params import VehicleParams

#: The MLflow experiment of the planner evaluations.
EXPERIMENT = "drivefeel-planner"
#: The summary entries each result table carries, per closed loop.
#: The columns of a Table 3 variation's log the suite keeps (float32): its path and the signals the review plots.
VARIATION_COLUMNS = ("t_s", "x_m", "y_m", "ay_mps2", "lateral_jerk_mps3", "yaw_rate_radps")
RUN_METRICS = ("collision", "min_clearance_m", "max_abs_ay_mps2", "max_abs_lateral_jerk_mps3", "steering_onset_m", "psychological_last_point_m", "physical_last_point_m", "horizon_m", "back_in_lane_s", "fallbacks")




@dataclass
class VariedRuns:
    """One scenario's Table 3 variations as the suite keeps them (their loops are not): every
    closed loop's path and signals (``traces``: ``variation``, ``planner`` and
    :data:`VARIATION_COLUMNS`), its judged figures (``figures``: the rows :func:`paired_table`
    compares) and each variation's static obstacles where the draw moved them (``obstacles``)."""

    traces: pd.DataFrame
    figures: pd.DataFrame
    obstacles: list[list[dict]]


@dataclass
class SuiteResult:
    """The suite's closed loops (by run name), their scenarios and loop settings, the five results
    as tables, and the settings the suite ran with."""

    runs: dict[str, LoopResult]
    scenarios: dict[str, Scenario]
    loops: dict[str, LoopSettings]
    labels: dict[str, np.ndarray]
    tables: dict[str, pd.DataFrame]
    settings: SuiteSettings
    loop: LoopSettings
    planner: PlannerConfig
    model_classes: tuple[str, ...] | None
    varied: dict[str, VariedRuns] = field(default_factory=dict)


def path_labels(log: pd.DataFrame, model) -> np.ndarray:
    """The champion's class at every point of an executed path, judged as its training runs were:
    on the manoeuvre up to that point (each index aggregated as the export says, e.g. the peak
    |a_y| so far and the mean speed so far). A point whose manoeuvre so far lies outside the
    training domain gets no label but the way it is out (``ConfidenceModel.point_categories``)."""
    return model.point_categories(running_indices(path_indices(log, model.conditioning, model.derivatives), model.aggregates).to_numpy())


def styled(scenario: Scenario, config: PlannerConfig) -> Scenario:
    """The scenario with the weights of ``config`` (its style's, then those given one by one)."""
    overrides = config.overrides()
    return dataclasses.replace(scenario, weights=dataclasses.replace(scenario.weights, **overrides)) if overrides else scenario


def _with_S(scenario: Scenario, S: float) -> Scenario:
    """The scenario with obstacle-field weight S; it keeps its (bundled) name, the run's name says S."""
    return dataclasses.replace(scenario, weights=dataclasses.replace(scenario.weights, S=S))


#: One closed loop of the suite: its label (for progress), scenario, whether it uses the model, its loop settings.
Job = tuple[str, Scenario, bool, LoopSettings]
_WORKER_MODELS: dict[str, object] = {}


def _worker_loop(scenario: Scenario, vehicle: VehicleParams, document: dict | None, loop: LoopSettings) -> LoopResult:
    """A closed loop in a worker process: the model rebuilt from its export document (once per process)."""
    model = None
    if document is not None:
        model = _WORKER_MODELS.get(document["checksum"])
        if model is None:
            model = _WORKER_MODELS[document["checksum"]] = export.load(document)
    return run_closed_loop(scenario, vehicle, model, loop)


def run_loops(jobs: list[Job], vehicle: VehicleParams, model, workers: int = 1, progress=None) -> list[LoopResult]:
    """The closed loops of ``jobs``, in order: here, or on ``workers`` processes (spawned; each
    rebuilds the model from its export document, so nothing but plain data crosses to them). A
    closed loop does not depend on where it ran."""
    if workers <= 1 or len(jobs) < 2:
        results = []
        for label, scenario, uses_model, loop in jobs:
            if progress:
                progress(label)
            results.append(run_closed_loop(scenario, vehicle, model if uses_model else None, loop))
        return results
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    document = model.document if model is not None else None
    with ProcessPoolExecutor(min(workers, len(jobs)), mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = {pool.submit(_worker_loop, scenario, vehicle, document if uses_model else None, loop): label for label, scenario, uses_model, loop in jobs}
        for future in as_completed(futures):
            if progress:
                progress(f"{futures[future]} done")
        return [future.result() for future in futures]


def _metrics(summary: dict) -> dict:
    return {key: summary[key] for key in RUN_METRICS} | judge_metrics(summary)


def _trace(log: pd.DataFrame, variation: int, planner: str) -> pd.DataFrame:
    """A variation's closed loop as :class:`VariedRuns` keeps it."""
    return log[list(VARIATION_COLUMNS)].astype(np.float32).assign(variation=np.int32(variation), planner=planner)[["variation", "planner", *VARIATION_COLUMNS]]


def _table3(vehicle: VehicleParams, model, settings: SuiteSettings, loop: LoopSettings, load, progress, passengers: Passengers | None, workers: int = 1) -> tuple[dict[str, pd.DataFrame], dict[str, VariedRuns]]:
    """Table 3 over variations (:mod:`drivefeel.experiments.variations`): A and B on the same
    variations of every speed scenario and the double obstacle; the paired judges, the per-point
    counts summed over the variations and, given simulated passengers, their verdict; and each
    scenario's variations (:class:`VariedRuns`)."""
    plant = dataclasses.replace(loop, plant=dataclasses.replace(loop.plant, model=settings.variation_plant))
    names = list(dict.fromkeys((*settings.speed_scenarios, settings.double_scenario)))
    drawn = {name: variations(load(name), settings.variations, settings.variation_seed + k, settings.obstacle_shift_m, settings.obstacle_offset_m, settings.speed_delta_kmh) for k, name in enumerate(names)}
    jobs: list[Job] = []
    for name in names:
        for i, scenario in enumerate(drawn[name]):
            jobs.append((f"{name} variation {i} A", dataclasses.replace(scenario, weights=dataclasses.replace(scenario.weights, R=0.0)), False, plant))
            jobs.append((f"{name} variation {i} B", scenario, True, plant))
    if progress:
        progress(f"Table 3: {settings.variations} variations of {len(names)} scenarios, A and B ({len(jobs)} closed loops)")
    results = iter(run_loops(jobs, vehicle, model, workers, progress))
    paired, counts, rated, varied = [], [], [], {}
    for k, name in enumerate(names):
        figures, loops = {"A": [], "B": []}, {"A": [], "B": []}
        totals = {"A": dict.fromkeys(POINT_CATEGORIES, 0), "B": dict.fromkeys(POINT_CATEGORIES, 0)}
        traces, rows = [], []
        for i, _ in enumerate(drawn[name]):
            for planner in ("A", "B"):
                result = next(results)
                labels = path_labels(result.log, model)
                figures[planner].append(judged_figures(result.summary, labels))
                traces.append(_trace(result.log, i, planner))
                rows.append({"variation": i, "planner": planner, **figures[planner][-1]})
                loops[planner].append(result)
                for label, count in label_counts(labels).items():
                    totals[planner][label] += count
        paired.append(paired_table(name, figures["A"], figures["B"], settings.interval_confidence, settings.interval_bootstrap, settings.variation_seed + k))
        varied[name] = VariedRuns(pd.concat(traces, ignore_index=True), pd.DataFrame(rows), [[dataclasses.asdict(o) for o in scenario.obstacles] for scenario in drawn[name]])
        counts += [{"scenario": name, "planner": planner, "variations": settings.variations, **totals[planner]} for planner in ("A", "B")]
        if passengers is not None:
            verdict = passenger_verdict(loops["A"], loops["B"], passengers, seed=settings.variation_seed + k, confidence=settings.interval_confidence, bootstrap=settings.interval_bootstrap)
            rated.append({"scenario": name, "passengers": len(passengers.drivers), "variations": settings.variations, **{f"{key}{part}": verdict[key][field] for key in ("mean_a", "mean_b", "mean_difference") for part, field in (("", "mean"), ("_low", "low"), ("_high", "high"))}, "prefer_b_share": verdict["prefer_b_share"]["share"], "prefer_b_low": verdict["prefer_b_share"]["exact_low"], "prefer_b_high": verdict["prefer_b_share"]["exact_high"], "simulated": True})
    found = {"table3": pd.concat(paired, ignore_index=True), "table3_points": pd.DataFrame(counts)}
    return found | ({"passengers": pd.DataFrame(rated)} if rated else {}), varied


def run_paper_suite(
    vehicle: VehicleParams,
    model=None,
    settings: SuiteSettings = SuiteSettings(),
    loop: LoopSettings = LoopSettings(),
    planner_config: PlannerConfig = PlannerConfig(),
    progress=None,
    passengers: Passengers | None = None,
    workers: int = 1,
) -> SuiteResult:
    """Run the paper's suite (see the module) with closed loops ``loop`` and the weights of
    ``planner_config``; ``progress(message)`` hears of each run. ``passengers`` (simulated
    drivers of a simulated session, :mod:`drivefeel.experiments.passengers`) rate A and B on
    Table 3's variations. ``workers`` processes run the closed loops (:func:`run_loops`)."""
    scenarios: dict[str, Scenario] = {}
    loops: dict[str, LoopSettings] = {}

    def load(name: str) -> Scenario:
        return styled(load_bundled(name), planner_config)

    base = load(settings.ab_scenario)
    b_name = "B" if model is not None else "A"
    pairs: list[tuple[str, str, str]] = []  # (scenario, planner A's run, planner B's run)
    if model is not None:
        scenarios["A"] = base
        pairs.append((settings.ab_scenario, "A", "B"))
    scenarios[b_name] = base
    own_horizon_s = loop.planner.max_horizon_s

    def run_of_S(S: float, horizon_s: float) -> str:
        if horizon_s == own_horizon_s:
            return b_name if S == base.weights.S else f"S{S:g}"
        return f"S{S:g}_H{horizon_s:g}"

    for horizon_s in settings.sweep_horizon_s:
        for S in settings.sweep_S:
            name = run_of_S(S, horizon_s)
            if name != b_name:
                scenarios[name] = _with_S(base, S)
                if horizon_s != own_horizon_s:
                    loops[name] = dataclasses.replace(loop, planner=dataclasses.replace(loop.planner, max_horizon_s=horizon_s))
    scenarios["double_obstacle"] = load(settings.double_scenario)
    def run_of_speed(name: str) -> str:
        return b_name if name == settings.ab_scenario else name

    for name in settings.speed_scenarios:
        if name != settings.ab_scenario:
            scenarios[name] = load(name)
    if model is not None:
        for name in settings.ab_extra_scenarios:
            b_run = run_of_speed(name) if name in settings.speed_scenarios else f"B_{name}"
            scenarios[f"A_{name}"] = scenarios.get(b_run) or load(name)
            scenarios.setdefault(b_run, scenarios[f"A_{name}"])
            pairs.append((name, f"A_{name}", b_run))
    planner_a = {a for _, a, _ in pairs}
    for a in planner_a:  # planner A runs without the confidence term: its record says R = 0
        scenarios[a] = dataclasses.replace(scenarios[a], weights=dataclasses.replace(scenarios[a].weights, R=0.0))
    for name in scenarios:
        loops.setdefault(name, loop)
    jobs = [(name, scenario, model is not None and name not in planner_a, loops[name]) for name, scenario in scenarios.items()]
    runs = dict(zip(scenarios, run_loops(jobs, vehicle, model, workers, progress)))
    labels = {run: path_labels(runs[run].log, model) for _, a, b in pairs for run in (a, b)}
    varied, varied_runs = _table3(vehicle, model, settings, loop, load, progress, passengers, workers) if model is not None and settings.variations else ({}, {})

    tables = {"judges": pd.DataFrame([{"run": name, "scenario": scenarios[name].name, "R": scenarios[name].weights.R if name not in planner_a and model is not None else 0.0, "collision": runs[name].summary["collision"], "left_road": runs[name].summary["left_road"], **judge_metrics(runs[name].summary)} for name in runs])}
    if model is not None:
        rows = []
        for scenario_name, a, b in pairs:
            for run, title in ((a, "A (R = 0)"), (b, f"B (R = {scenarios[b].weights.R:g}, {model.classifier or 'champion'})")):
                rows.append({"scenario": scenario_name, "planner": title, "run": run, **label_counts(labels[run]), "points": len(labels[run]), **_metrics(runs[run].summary)})
        tables["ab"] = pd.DataFrame(rows)
    tables["s_sweep"] = pd.DataFrame([{"S": S, "horizon_s": h, "run": run_of_S(S, h), **_metrics(runs[run_of_S(S, h)].summary)} for h in settings.sweep_horizon_s for S in settings.sweep_S])
    tables["double_obstacle"] = pd.DataFrame([{"run": "double_obstacle", "S": scenarios["double_obstacle"].weights.S, **_metrics(runs["double_obstacle"].summary)}])
    speed_rows = []
    for name in settings.speed_scenarios:
        s = runs[run_of_speed(name)].summary
        larger = max(v for v in (s["psychological_last_point_m"], s["physical_last_point_m"]) if v is not None)
        speed_rows.append({"scenario": name, "speed_kmh": load_bundled(name).ego.speed_mps * 3.6, **_metrics(s), "onset_at_or_before_larger_point": s["judges"]["manoeuvre_onset_m"] is not None and s["judges"]["manoeuvre_onset_m"] >= larger})
    tables["speeds"] = pd.DataFrame(speed_rows)
    tables |= varied
    dynamics = runs[b_name].log
    planner = loop.planner
    limits = {"max_sideslip_rad": planner.max_sideslip_rad, "max_lateral_acceleration_mps2": planner.max_lateral_acceleration_mps2, "max_yaw_rate_radps": planner.max_yaw_rate_radps, "max_steer_rad": vehicle.max_steer_rad}
    peaks = {"max_sideslip_rad": dynamics["sideslip_rad"].abs().max(), "max_lateral_acceleration_mps2": dynamics["ay_mps2"].abs().max(), "max_yaw_rate_radps": dynamics["yaw_rate_radps"].abs().max(), "max_steer_rad": dynamics["steer_rad"].abs().max()}
    tables["dynamics"] = pd.DataFrame([{"quantity": key, "peak": float(peaks[key]), "limit": limits[key], "within": bool(peaks[key] <= limits[key])} for key in limits])
    return SuiteResult(runs, scenarios, loops, labels, tables, settings, loop, planner_config, tuple(model.classes) if model is not None else None, varied_runs)


def write_variations(folder: EvaluationFolder, scenario: str, varied: VariedRuns) -> tuple[Path, Path]:
    """Write one scenario's Table 3 variations: the traces with one row group per variation and
    planner (a reader takes one loop without the rest) and each variation's obstacles in the
    schema's metadata, and the judged figures beside them; returns both paths."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    traces_path, figures_path = folder.variations(scenario), folder.variation_judges(scenario)
    table = pa.Table.from_pandas(varied.traces, preserve_index=False)
    table = table.replace_schema_metadata({**(table.schema.metadata or {}), PARQUET_METADATA_KEY: json.dumps({"scenario": scenario, "obstacles": varied.obstacles}).encode()})
    groups = varied.traces.groupby(["variation", "planner"], sort=False).indices

    def write(tmp: Path) -> None:
        with pq.ParquetWriter(tmp, table.schema, use_dictionary=["planner"]) as writer:
            for rows in groups.values():
                writer.write_table(table.take(rows))

    atomic_write(traces_path, write)
    write_parquet(figures_path, varied.figures)
    return traces_path, figures_path


def summary_document(result: SuiteResult, provenance: dict) -> dict:
    """The suite's ``summary.json``: its tables, each run's summary, the settings and provenance."""
    return json_ready(
        {
            "suite": "paper",
            "tables": {name: table.to_dict(orient="records") for name, table in result.tables.items()},
            "runs": {name: {k: v for k, v in run.summary.items() if k != "settings"} for name, run in result.runs.items()},
            "scenarios": {name: {"scenario": s.name, "weights": dataclasses.asdict(s.weights), "horizon_steps": result.loops[name].planner.horizon_steps, "max_horizon_s": result.loops[name].planner.max_horizon_s} for name, s in result.scenarios.items()},
            "settings": {"suite": dataclasses.asdict(result.settings), "loop": dataclasses.asdict(result.loop), "planner": dataclasses.asdict(result.planner)},
            "provenance": provenance,
        }
    )


def _markdown(table: pd.DataFrame, digits: int = 2) -> str:
    """A table as Markdown (numbers rounded, None as "-")."""

    def cell(value) -> str:
        if value is None or (isinstance(value, float) and not np.isfinite(value)):
            return "-"
        if isinstance(value, (bool, np.bool_)):
            return "yes" if value else "no"
        if isinstance(value, (float, np.floating)):
            return f"{value:.{digits}f}"
        return str(value)

    header = "| " + " | ".join(table.columns) + " |"
    rule = "|" + "|".join(" --- " for _ in table.columns) + "|"
    rows = ["| " + " | ".join(cell(v) for v in row) + " |" for row in table.itertuples(index=False)]
    return "\n".join([header, rule, *rows])


def report_markdown(result: SuiteResult, figure_paths: dict[str, str], provenance: dict) -> str:
    """The readable report: the independent judges of every run first, then the five results'
    tables, and links to their figures."""
    lines = ["# drivefeel planner evaluation: the paper suite", ""]
    model = provenance.get("model")
    lines.append(f"Model: {model['source']} ({model.get('classifier', '')}, export sha256 {model.get('sha256', '')[:12]})." if model else "No confidence model: every run is planner A (R = 0).")
    lines.append(f"Plant: {result.loop.plant.model}; vehicle: {provenance.get('vehicle', '')}. The sessions behind a demo champion are simulated.")
    overrides = result.planner.overrides()
    lines.append(f"Driving style: {result.planner.style}" + (f" (weights {', '.join(f'{k} = {v:g}' for k, v in overrides.items())} in every run; the sweep sets S)." if overrides else " (each scenario's own weights)."))
    lines.append("")
    judged = result.tables["judges"]
    passed = int(judged["comfortable"].sum())
    lines += [
        "## Independent judges",
        "",
        f"Judges that no planner optimises (`drivefeel/experiments/judges.py`): nuPlan's six comfort checks with its thresholds and filters ({passed} of {len(judged)} runs comfortable;"
        " `comfort_failed` names the checks a run failed), settling within 0.2 m of the lane centre with |a_y| < 0.5 m/s² (`settling_s`, from the run's start),"
        " RMS a_y over the last 3 s, crossings of the lane centre after the return (a weave), and the onset of the avoidance manoeuvre (`manoeuvre_onset_m`, which a steering wiggle cannot set).",
        "",
        _markdown(judged),
        "",
    ]
    if "table3" in result.tables:
        table3 = result.tables["table3"]
        verdicts = table3[table3["verdict"].isin(["B better", "B worse"])]
        lines += [
            "## Table 3 over scenario variations: B against A, judge by judge",
            "",
            f"A and B drove the same {result.settings.variations} variations of each scenario (obstacles moved by up to ±{result.settings.obstacle_shift_m:g} m along and ±{result.settings.obstacle_offset_m:g} m across the road,"
            f" the speed by up to ±{result.settings.speed_delta_kmh:g} km/h; {result.settings.variation_plant} plant). `mean_diff` is the mean of the paired differences B - A with its"
            f" {100 * result.settings.interval_confidence:g} % bootstrap interval; a verdict stands only where the interval excludes zero ({len(verdicts)} of {len(table3)}: "
            + (", ".join(f"{r.scenario} {r.judge} {r.verdict}" for r in verdicts.itertuples()) or "none") + "). `n` counts the pairs where both runs have a value (a run that never settles has no settling time).",
            "",
            _markdown(table3),
            "",
            "Points of every variation's path by the champion's label, each judged on the manoeuvre up to it as the training runs were; outside the training domain a point gets no label: `gentler_than_domain` counts the points whose manoeuvre so far is gentler than the training runs in some lateral index and would lie inside if those indices were raised to the typical training run's at that speed, `out_of_domain` the rest (harsher, at an untrained speed, or an unseen mix). The champion is the model planner B optimised: not a judge of B.",
            "",
            _markdown(result.tables["table3_points"]),
            "",
        ]
    if "passengers" in result.tables:
        lines += [
            "## SIMULATED passengers",
            "",
            "The simulated drivers of the simulated session (their own tolerances and the questionnaire rater that made the demo's answers, many draws of mood and noise) rate every variation A and B drove: the expected AHP score of each (1-10),"
            " the paired difference B - A with a bootstrap interval over passengers and variations, and the share of passengers whose expected score is higher for B (exact interval). They are a simulation, not people; they feel peaks, dwell, late onset and near misses, not a weave after the obstacle.",
            "",
            _markdown(result.tables["passengers"]),
            "",
        ]
    if "ab" in result.tables:
        lines += ["## Planner A against planner B (Table 3)", "", "Every point of each executed path, classified by the champion on the manoeuvre up to it (as its training runs were aggregated); outside the training domain `gentler_than_domain` where only gentleness puts it there, `out_of_domain` otherwise.", "", _markdown(result.tables["ab"]), ""]
        lines += [f"![A and B paths, {key.partition(':')[2] or result.settings.ab_scenario}]({path})" for key, path in figure_paths.items() if key.split(":")[0] == "ab"] + [""]
    lines += ["## Obstacle-field weight S at 30 km/h (Figure 10)", "", "Each S with horizons of up to each of `horizon_s` (the suite's `sweep_horizon_s`). Compare the onset with `horizon_m`, how far ahead the planner looks: an onset just inside it was set by the horizon, not by S.", "", _markdown(result.tables["s_sweep"]), ""]
    lines += [f"![paths per S, horizon up to {key.removeprefix('s_sweep:H')} s]({path})" for key, path in figure_paths.items() if key.startswith("s_sweep:")] + [""]
    lines += ["## Two cross-distributed obstacles, S = 20, 30 km/h (Figure 11)", "", _markdown(result.tables["double_obstacle"]), "", f"![double obstacle]({figure_paths['double_obstacle']})", ""]
    lines += ["## Four speeds against both last points to steer", "", _markdown(result.tables["speeds"]), ""]
    lines += ["## Dynamics of the 30 km/h run (Figure 9)", "", _markdown(result.tables["dynamics"], 3), "", f"![dynamics]({figure_paths['dynamics']})", ""]
    return "\n".join(lines)


def write_suite(result: SuiteResult, out_dir: Path | str, provenance: dict) -> dict[str, Path]:
    """Write the suite's folder (logs, figures, ``summary.json``, ``report.md``); returns the paths."""
    out_dir = Path(out_dir)
    folder = EvaluationFolder(out_dir)
    paths: dict[str, Path] = {}
    for name, run in result.runs.items():
        paths[f"log:{name}"] = folder.log(name)
        write_parquet(paths[f"log:{name}"], run.log.assign(label=result.labels[name]) if name in result.labels else run.log)
        paths[f"horizons:{name}"] = folder.horizons(name)
        write_parquet(paths[f"horizons:{name}"], run.horizons)
    for scenario, varied in result.varied.items():
        paths[f"variations:{scenario}"], paths[f"variation_judges:{scenario}"] = write_variations(folder, scenario, varied)
    b_name = "B" if "B" in result.runs else "A"
    figure_dir = folder.figures
    names = {}
    if "ab" in result.tables:
        for i, (scenario, rows) in enumerate(result.tables["ab"].groupby("scenario", sort=False)):
            a, b = rows["run"]
            panels = {"A (R = 0)": a, "B (with the confidence model)": b}
            key, file = ("ab", "ab_paths.png") if i == 0 else (f"ab:{scenario}", f"ab_paths_{scenario}.png")
            names[key] = figures.confidence_paths({t: result.runs[r].log for t, r in panels.items()}, {t: result.labels[r] for t, r in panels.items()}, result.scenarios[a], figure_dir / file)
    sweep = result.tables["s_sweep"]
    for horizon_s, rows in sweep.groupby("horizon_s", sort=False):
        sweep_runs = {f"S = {row.S:g}": result.runs[row.run].log for row in rows.itertuples()}
        names[f"s_sweep:H{horizon_s:g}"] = figures.paths(sweep_runs, result.scenarios[b_name], figure_dir / f"s_sweep_paths_H{horizon_s:g}.png", f"Paths for each obstacle-field weight S, 30 km/h, horizon up to {horizon_s:g} s ({rows['horizon_m'].iloc[0]:.0f} m)")
    names["double_obstacle"] = figures.paths({"S = 20": result.runs["double_obstacle"].log}, result.scenarios["double_obstacle"], figure_dir / "double_obstacle_path.png", "Two cross-distributed obstacles, 30 km/h")
    limits = {row.quantity: row.limit for row in result.tables["dynamics"].itertuples()}
    names["dynamics"] = figures.dynamics(result.runs[b_name].log, limits, figure_dir / "dynamics_30kmh.png")
    paths |= {f"figure:{k}": Path(v) for k, v in names.items()}
    relative = {k: str(Path(v).relative_to(out_dir)) for k, v in names.items()}
    paths["summary"] = folder.summary
    write_json(paths["summary"], summary_document(result, provenance))
    paths["report"] = folder.report
    text = report_markdown(result, relative, provenance)
    atomic_write(paths["report"], lambda tmp: tmp.write_text(text, encoding="utf-8"))
    return paths


def _table_metrics(kind: str, table: pd.DataFrame) -> list[tuple[str, float, int]]:
    """A result table as MLflow metrics ``(key, value, step)``: per run for the A/B table,
    per horizon with S as the step for the sweep, with the speed (km/h) as the step for the speeds."""
    metrics = []
    for row in table.to_dict(orient="records"):
        if kind in ("ab", "judges"):
            prefix, step = f"{row['run']}.", 0
        elif kind == "table3":
            prefix, step = f"{row['scenario']}.{row['judge']}.", 0
        elif kind == "passengers":
            prefix, step = f"{row['scenario']}.", 0
        elif kind == "table3_points":
            prefix, step = f"{row['scenario']}.{row['planner']}.", 0
        elif kind == "dynamics":
            prefix, step = f"{row.pop('quantity')}.", 0
        elif kind == "s_sweep":
            prefix, step = f"H{row['horizon_s']:g}.", int(round(row["S"]))
        else:
            prefix, step = "", int(round(row.get("S", row.get("speed_kmh", 0))))
        for key, value in row.items():
            if isinstance(value, (bool, np.bool_, int, float, np.integer, np.floating)) and np.isfinite(float(value)):
                metrics.append((prefix + key, float(value), step))
    return metrics


def log_to_mlflow(result: SuiteResult, paths: dict[str, Path], provenance: dict, tracking_uri: str) -> str:
    """Record the suite in experiment :data:`EXPERIMENT`: a parent run (summary, report and the
    Rerun recording when ``paths`` has one) and one nested run per result (scenario, weights and
    model as params; counts and figures as metrics; logs as artifacts).
    Returns the parent run's id."""

    mlflow = quiet_mlflow()
    mlflow.set_tracking_uri(tracking_uri)
    mlflow.set_experiment(experiment_id=ensure_experiment(EXPERIMENT, tracking_uri))
    model = provenance.get("model") or {}
    common = {"style": result.planner.style, "plant": result.loop.plant.model, "vehicle": provenance.get("vehicle", ""), "model_source": model.get("source", "none"), "model_version": model.get("version", ""), "model_sha256": model.get("sha256", ""), "data_sha256": model.get("data_sha256", "")}
    b_name = "B" if "B" in result.runs else "A"
    members = {
        "ab": list(result.tables["ab"]["run"]) if "ab" in result.tables else [],
        "s_sweep": list(dict.fromkeys(result.tables["s_sweep"]["run"])),
        "double_obstacle": ["double_obstacle"],
        "speeds": [b_name if n == result.settings.ab_scenario else n for n in result.settings.speed_scenarios],
        "judges": list(result.runs),
        "dynamics": [b_name],
        "table3": [],  # the variations are kept as tables (variations/), not as closed-loop logs
        "table3_points": [],
        "passengers": [],
    }
    with mlflow.start_run(run_name="paper suite") as parent:
        mlflow.log_params(common)
        mlflow.log_artifact(str(paths["summary"]))
        mlflow.log_artifact(str(paths["report"]))
        if "recording" in paths:
            mlflow.log_artifact(str(paths["recording"]))
        for kind, table in result.tables.items():
            with mlflow.start_run(run_name=kind, nested=True):
                runs = members[kind]
                mlflow.log_params({**common, "evaluation": kind, "runs": ",".join(runs)})
                mlflow.log_params({f"{name}.scenario": result.scenarios[name].name for name in runs})
                mlflow.log_params({f"{name}.weights": json.dumps(dataclasses.asdict(result.scenarios[name].weights)) for name in runs})
                mlflow.log_params({f"{name}.max_horizon_s": result.loops[name].planner.max_horizon_s for name in runs})
                for key, value, step in _table_metrics(kind, table):
                    mlflow.log_metric(key, value, step=step)
                for name in runs:
                    mlflow.log_artifact(str(paths[f"log:{name}"]), artifact_path="logs")
                for key, figure in paths.items():
                    if key.split(":")[:2] == ["figure", kind]:
                        mlflow.log_artifact(str(figure), artifact_path="figures")
        return parent.info.run_id
