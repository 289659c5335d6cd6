"""The planner evaluations: the paper's suite on a small fixture champion, its report and MLflow runs.

The suite runs here on the single-track plant with fewer S values and speeds than the paper's,
to keep the test short; `drivefeel evaluate` runs the whole suite.
"""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pandas as pd
import pytest
from click.testing import CliRunner

from drivefeel.cli import main
from drivefeel.experiments.closedloop import path_indices, run_closed_loop
from drivefeel.experiments.figures import label_counts
from drivefeel.experiments.settings import LoopSettings, SuiteSettings
from drivefeel.experiments.suite import (
    EXPERIMENT,
    VARIATION_COLUMNS,
    log_to_mlflow,
    path_labels,
    run_loops,
    run_paper_suite,
    styled,
    summary_document,
    write_suite,
)
from drivefeel.experiments.variations import paired_table
from drivefeel.settings import load_settings
from foundation.catalog import EvaluationFolder
from foundation.config import SettingsError
from foundation.files import read_parquet_metadata
from models import export
from models.training import ModelSettings, export_model, train
from planner.scenario import load_bundled
from planner.settings import DRIVING_STYLES, PlannerConfig
from schemas.signals import INDEX_COLUMNS
from tests.support import mlflow_copy, mlflow_state_restored, run_tiny_suite
from vehicle.indices import run_indices, running_indices
from vehicle.params import vehicle
from vehicle.plant import PlantSettings

CAR = vehicle()
SMALL = SuiteSettings(sweep_S=(30.0, 50.0, 80.0), speed_scenarios=("single_obstacle_30kmh", "single_obstacle_60kmh"), variations=1)
FAST = LoopSettings(plant=PlantSettings(model="st"))


@pytest.fixture(scope="module")
def champion(fixture_champion):
    return fixture_champion


@pytest.fixture(scope="module")
def suite(champion):
    return run_paper_suite(CAR, champion, SMALL, FAST)


def test_the_ab_table_counts_every_point_of_each_path(suite):
    ab = suite.tables["ab"]
    assert list(zip(ab["scenario"], ab["run"])) == [("single_obstacle_30kmh", "A"), ("single_obstacle_30kmh", "B"), ("single_obstacle_60kmh", "A_single_obstacle_60kmh"), ("single_obstacle_60kmh", "single_obstacle_60kmh")]
    for row in ab.itertuples():
        assert row.good + row.normal + row.poor + row.gentler_than_domain + row.out_of_domain == row.points == len(suite.runs[row.run].log) == len(suite.labels[row.run])
    assert not ab["collision"].any()


def test_planner_a_has_no_confidence_term_and_b_has_it(suite):
    for a, b in (("A", "B"), ("A_single_obstacle_60kmh", "single_obstacle_60kmh")):
        assert suite.runs[a].summary["settings"] == suite.runs[b].summary["settings"]
        assert not np.allclose(suite.runs[a].log["y_m"], suite.runs[b].log["y_m"], atol=1e-3)


def test_the_champion_labels_each_point_on_the_manoeuvre_so_far_as_its_training_runs(suite, champion):
    """A point is judged on the indices aggregated over the path up to it, as the export's features
    say (mean speed, peaks so far); outside the training domain it is one of the two categories out of it."""
    log = suite.runs["B"].log
    X = path_indices(log)
    assert list(X.columns) == list(export.INDEX_COLUMNS) and np.isfinite(X.to_numpy()).all()
    so_far = running_indices(X, champion.aggregates)
    assert so_far.iloc[-1].to_dict() == pytest.approx(run_indices(X.assign(session_id="s", run_id="r"), champion.aggregates)[list(export.INDEX_COLUMNS)].iloc[0].to_dict())
    assert (np.diff(so_far["ay_mps2"]) >= 0).all() and so_far["ay_mps2"].iloc[-1] == pytest.approx(X["ay_mps2"].abs().max())
    predicted = np.asarray(champion.classes)[np.argmin(champion.evaluate(so_far.to_numpy())[0], axis=1)]
    expected = np.where(champion.in_domain(so_far.to_numpy()), predicted, champion.point_categories(so_far.to_numpy()))
    assert not set(expected[~champion.in_domain(so_far.to_numpy())]) - {"gentler_than_domain", "out_of_domain"}
    assert np.array_equal(path_labels(log, champion), expected)


def test_the_sweep_runs_each_S_and_horizon_once_and_reuses_planner_b_for_the_scenarios_own(suite):
    sweep = suite.tables["s_sweep"]
    assert list(zip(sweep["horizon_s"], sweep["S"])) == [(h, S) for h in (3.0, 6.0) for S in SMALL.sweep_S]
    assert sweep.loc[(sweep["S"] == 50.0) & (sweep["horizon_s"] == 6.0), "run"].item() == "B"
    assert sweep["run"].is_unique
    for row in sweep.itertuples():
        assert suite.scenarios[row.run].weights.S == row.S and suite.loops[row.run].planner.max_horizon_s == row.horizon_s
    assert sweep.loc[sweep["horizon_s"] == 6.0, "horizon_m"].to_numpy() == pytest.approx(2 * sweep.loc[sweep["horizon_s"] == 3.0, "horizon_m"].to_numpy())


def test_onset_is_non_decreasing_in_S_where_the_horizon_does_not_decide_it(suite):
    """The paper's Figure 10: a larger S steers earlier. With a 3 s horizon (25 m at 30 km/h) every
    S steers once the obstacle comes into the horizon, just inside it; with the default 6 s
    (50 m) the onset and the clearance grow with S."""
    sweep = suite.tables["s_sweep"]
    short = sweep[sweep["horizon_s"] == 3.0]
    assert (short["steering_onset_m"] <= short["horizon_m"]).all()
    long = sweep[sweep["horizon_s"] == 6.0]
    assert long["steering_onset_m"].is_monotonic_increasing, long[["S", "steering_onset_m"]]
    assert long["min_clearance_m"].is_monotonic_increasing, long[["S", "min_clearance_m"]]


def test_speeds_double_obstacle_and_dynamics_tables(suite):
    speeds = suite.tables["speeds"]
    assert list(speeds["speed_kmh"].round()) == [30.0, 60.0]
    assert suite.scenarios["double_obstacle"].weights.S == 20.0
    dynamics = suite.tables["dynamics"].set_index("quantity")
    assert dynamics.loc["max_lateral_acceleration_mps2", "peak"] == pytest.approx(suite.runs["B"].log["ay_mps2"].abs().max())


def test_the_suite_folder_holds_logs_figures_summary_and_report_reproducibly(suite, tmp_path):
    provenance = {"suite": "paper", "vehicle": CAR.name, "model": {"source": "fixture.json", "classifier": "minimum_risk_bayes", "sha256": "0" * 64}}
    first = write_suite(suite, tmp_path / "one", provenance)
    second = write_suite(suite, tmp_path / "two", provenance)
    for key, path in first.items():
        assert path.read_bytes() == second[key].read_bytes(), key
    summary = json.loads(first["summary"].read_text())
    assert summary["tables"]["ab"][0]["points"] == len(suite.runs["A"].log)
    report = first["report"].read_text()
    for heading in ("Table 3", "Figure 10", "Figure 11", "Figure 9", "last points to steer"):
        assert heading in report
    for key in ("figure:ab", "figure:ab:single_obstacle_60kmh", "figure:s_sweep:H3", "figure:s_sweep:H6", "figure:double_obstacle", "figure:dynamics"):
        assert first[key].read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and first[key].name in report
    pd.testing.assert_frame_equal(pd.read_parquet(first["log:B"]), suite.runs["B"].log.assign(label=suite.labels["B"]))
    pd.testing.assert_frame_equal(pd.read_parquet(first["horizons:S80"]), suite.runs["S80"].horizons)
    assert not [p for p in (tmp_path / "one").rglob(".*")]


def test_table3s_variations_are_kept_one_row_group_per_variation_and_planner_with_the_figures_that_table3_pairs(suite, tmp_path):
    import pyarrow.parquet as pq

    paths = write_suite(suite, tmp_path / "out", {"suite": "paper", "vehicle": CAR.name})
    folder = EvaluationFolder(tmp_path / "out")
    assert list(suite.varied) == ["single_obstacle_30kmh", "single_obstacle_60kmh", "double_obstacle_30kmh"]
    settings = suite.settings
    for k, (scenario, varied) in enumerate(suite.varied.items()):
        assert paths[f"variations:{scenario}"] == folder.variations(scenario) and paths[f"variation_judges:{scenario}"] == folder.variation_judges(scenario)
        parquet = pq.ParquetFile(folder.variations(scenario))
        groups = [parquet.read_row_group(i).to_pandas() for i in range(parquet.num_row_groups)]
        assert [(g["variation"].iloc[0], g["planner"].iloc[0]) for g in groups] == [(v, p) for v in range(settings.variations) for p in ("A", "B")]
        assert all(g[["variation", "planner"]].nunique().tolist() == [1, 1] for g in groups)
        assert list(groups[0].columns) == ["variation", "planner", *VARIATION_COLUMNS] and (groups[0][list(VARIATION_COLUMNS)].dtypes == np.float32).all()
        assert np.diff(groups[0]["t_s"]).min() > 0 and groups[0]["x_m"].iloc[-1] > groups[0]["x_m"].iloc[0] + 50  # a path driven along the road
        obstacles = read_parquet_metadata(folder.variations(scenario))["obstacles"]
        assert len(obstacles) == settings.variations and obstacles[0] == varied.obstacles[0] and obstacles[0][0]["x_m"] != load_bundled(scenario).obstacles[0].x_m  # the draw moved it
        figures = pd.read_parquet(folder.variation_judges(scenario))
        assert list(zip(figures["variation"], figures["planner"])) == [(v, p) for v in range(settings.variations) for p in ("A", "B")]
        a, b = (figures[figures["planner"] == p].drop(columns=["variation", "planner"]).to_dict(orient="records") for p in ("A", "B"))
        table3 = suite.tables["table3"]
        again = paired_table(scenario, a, b, settings.interval_confidence, settings.interval_bootstrap, settings.variation_seed + k)
        pd.testing.assert_frame_equal(again, table3[table3["scenario"] == scenario].reset_index(drop=True))  # the figures Table 3 pairs


def test_each_result_is_a_nested_mlflow_run_with_params_metrics_and_logs(suite, tmp_path, mlflow_template):
    import mlflow

    uri = mlflow_copy(mlflow_template, tmp_path)
    # the suite's experiment with its artifacts under tmp_path (log_to_mlflow would otherwise make it
    # with the default artifact root, ./mlruns of the working directory)
    mlflow.MlflowClient(uri).create_experiment(EXPERIMENT, artifact_location=(tmp_path / "mlruns").as_uri())
    provenance = {"suite": "paper", "vehicle": CAR.name, "model": {"source": "fixture.json", "version": "", "classifier": "minimum_risk_bayes", "sha256": "1" * 64, "data_sha256": "fixture"}}
    paths = write_suite(suite, tmp_path / "out", provenance)
    parent = log_to_mlflow(suite, paths, provenance, uri)
    client = mlflow.MlflowClient(uri)
    experiment = client.get_experiment_by_name(EXPERIMENT)
    children = client.search_runs([experiment.experiment_id], f"tags.mlflow.parentRunId = '{parent}'")
    assert {r.info.run_name for r in children} == set(suite.tables)
    ab = next(r for r in children if r.info.run_name == "ab")
    assert ab.data.metrics["A.good"] + ab.data.metrics["A.normal"] + ab.data.metrics["A.poor"] + ab.data.metrics["A.gentler_than_domain"] + ab.data.metrics["A.out_of_domain"] == len(suite.runs["A"].log)
    assert ab.data.params["model_sha256"] == "1" * 64 and ab.data.params["data_sha256"] == "fixture"
    assert ab.data.params["B.scenario"] == "single_obstacle_30kmh"
    sweep = next(r for r in children if r.info.run_name == "s_sweep")
    for horizon_s in SMALL.sweep_horizon_s:
        onsets = client.get_metric_history(sweep.info.run_id, f"H{horizon_s:g}.steering_onset_m")
        assert sorted(m.step for m in onsets) == [30, 50, 80]
    assert sweep.data.params["S80_H3.max_horizon_s"] == "3.0"
    assert {f.path for f in client.list_artifacts(sweep.info.run_id, "figures")} == {"figures/s_sweep_paths_H3.png", "figures/s_sweep_paths_H6.png"}
    logged = {f.path for f in client.list_artifacts(ab.info.run_id, "logs")}
    assert logged == {"logs/A.parquet", "logs/B.parquet", "logs/A_single_obstacle_60kmh.parquet", "logs/single_obstacle_60kmh.parquet"}
    assert ab.data.metrics["A_single_obstacle_60kmh.points"] == len(suite.runs["A_single_obstacle_60kmh"].log)


def test_the_summary_document_is_plain_json(suite):
    text = json.dumps(summary_document(suite, {"model": None}), allow_nan=False)
    assert "s_sweep" in text


def test_driving_styles_set_S_and_R_and_single_weights_override_them():
    double = load_bundled("double_obstacle_30kmh")
    assert styled(double, PlannerConfig()) is double  # default: the scenario's own S = 20
    prudent = styled(double, PlannerConfig(style="prudent")).weights
    assert (prudent.S, prudent.R) == (DRIVING_STYLES["prudent"].S, DRIVING_STYLES["prudent"].R)
    mixed = styled(double, PlannerConfig(style="brisk", S=45.0)).weights
    assert (mixed.S, mixed.R, mixed.Q) == (45.0, DRIVING_STYLES["brisk"].R, double.weights.Q)
    assert DRIVING_STYLES["prudent"].S > DRIVING_STYLES["brisk"].S  # the paper: a larger S suits prudent drivers


def test_planner_weights_come_from_set_and_bad_ones_are_refused():
    config = load_settings(None, ("planner.style=prudent", "planner.S=60")).planner
    assert config.overrides() == {"S": 60.0, "R": DRIVING_STYLES["prudent"].R}
    for bad in ("planner.style=wild", "planner.R=-1", "planner.T=1"):
        with pytest.raises(SettingsError):
            load_settings(None, (bad,))
    result = CliRunner().invoke(main, ["--set", "planner.style=wild", "evaluate", "--model", "none"])
    assert result.exit_code == 2 and "wild" in result.output and "Traceback" not in result.output


#: Timing columns differ from run to run; everything else in a log must not.
TIMINGS = ["plan_solve_s", "tracker_solve_s"]


def test_the_suite_reproduces_from_the_same_inputs(champion, tiny_suite):
    """The shared ``tiny_suite`` (run once per test run, maybe in another process) against a run
    of its own from the same builder: two independent computations from the same inputs."""
    one, two = tiny_suite, run_tiny_suite(champion)
    assert one.runs.keys() == two.runs.keys() == {"A", "B", "double_obstacle"}
    for name in one.runs:
        pd.testing.assert_frame_equal(one.runs[name].log.drop(columns=TIMINGS), two.runs[name].log.drop(columns=TIMINGS))
    for name in one.tables:
        pd.testing.assert_frame_equal(one.tables[name], two.tables[name])


@pytest.fixture(scope="module")
def demo_champion(tmp_path_factory, demo_store, mlflow_template):
    """The champion `make demo` exports: the committed sessions, ingested (the shared
    ``demo_store``) and trained as the demo does."""
    import mlflow

    root = tmp_path_factory.mktemp("mlflow")
    uri = mlflow_copy(mlflow_template, root)
    with mlflow_state_restored():
        mlflow.set_tracking_uri(uri)
        mlflow.create_experiment(ModelSettings().experiment, artifact_location=(root / "mlruns").as_uri())
        train(demo_store.runs, ModelSettings(), uri)
        yield export_model("models:/drivefeel-confidence@champion", root / "champion.json", uri)


def test_with_the_demo_champion_neither_planner_has_a_poor_point_at_30_kmh(demo_champion):
    """The paper's Table 3 at 30 km/h on the default (multi-body) plant, each point judged on the
    manoeuvre so far as the training runs were. Neither path has a normal or a poor point. Planner
    B's whole path lies outside the domain only by being gentler than the training runs (some of
    its peaks are below the gentlest run's), so the champion cannot rate it and the paper's "B has
    more good points" cannot be judged by it; none of its points is harsher or stranger than the
    training runs (out_of_domain)."""
    scenario = load_bundled("single_obstacle_30kmh")
    a_log, b_log = run_closed_loop(scenario, CAR).log, run_closed_loop(scenario, CAR, demo_champion).log
    a, b = (label_counts(path_labels(log, demo_champion)) for log in (a_log, b_log))
    for counts in (a, b):
        assert counts["poor"] == counts["normal"] == 0, (a, b)
    assert a["good"] > 0 and b["gentler_than_domain"] == len(b_log) and a["out_of_domain"] == b["out_of_domain"] == 0, (a, b)
    peaks = path_indices(b_log).abs().max()
    low = dict(zip(INDEX_COLUMNS, demo_champion.parameters["domain"]["low"]))
    assert any(peaks[name] < low[name] for name in INDEX_COLUMNS if name != "vx_mps")  # gentler than any run, not stranger

def test_closed_loops_on_worker_processes_are_the_ones_run_here(fixture_champion):
    """The suite's loops on two spawned workers (each rebuilding the model from its export
    document) give the same logs as in this process."""
    scenario = load_bundled("single_obstacle_30kmh")
    short = dataclasses.replace(scenario, duration_s=3.0)
    jobs = [("A", dataclasses.replace(short, weights=dataclasses.replace(short.weights, R=0.0)), False, FAST), ("B", short, True, FAST)]
    here = run_loops(jobs, CAR, fixture_champion, workers=1)
    there = run_loops(jobs, CAR, fixture_champion, workers=2)
    for a, b in zip(here, there):
        pd.testing.assert_frame_equal(a.log.drop(columns=["plan_solve_s", "tracker_solve_s"]), b.log.drop(columns=["plan_solve_s", "tracker_solve_s"]))
    assert not np.allclose(here[0].log["y_m"], here[1].log["y_m"])  # B is not A: the model reached the worker
