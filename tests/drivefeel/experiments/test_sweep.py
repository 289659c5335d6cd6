"""Evaluation sweeps on Dask: real local clusters, real closed loops (single-track plant, a 6 s
scenario), a real MLflow store in sqlite. No mocks.

The main grid is 2 scenarios x 2 S x 2 models = 8 points, of which the 4 on a scenario file that
does not load fail on their worker; it runs in a plain loop, on 1 worker and on 2, which must
agree. Workers and a whole client are killed (SIGKILL, by process id) mid-sweep.
"""

from __future__ import annotations

import ctypes
import dataclasses
import hashlib
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
from click.testing import CliRunner

from drivefeel.cli import main
from drivefeel.experiments.settings import LoopSettings
from drivefeel.experiments.sweep.grid import expand
from drivefeel.experiments.sweep.point import point_scenario, run_point
from drivefeel.experiments.sweep.run import run_sweep
from drivefeel.experiments.sweep.spec import SweepError, load_sweep
from drivefeel.experiments.sweep.table import VOLATILE_COLUMNS, results_table
from drivefeel.experiments.sweep.tracking import EXPERIMENT
from models import export
from planner import codegen
from planner.scenario import load_bundled
from planner.settings import PlannerSettings
from tests.support import REPO, fixture_champion_document, mlflow_copy
from vehicle.plant import PlantSettings

SHORT = """
name = "short_obstacle_30kmh"
duration_s = 6.0
[road]
lanes = 2
lane_width_m = 3.5
start_x_m = -20.0
length_m = 100.0
[ego]
lane = 0
speed_kmh = 30.0
[[obstacles]]
x_m = 30.0
lane = 0
length_m = 4.0
width_m = 1.8
"""


def write_sweep(path: Path, name: str, grid: str, plant: str = "st") -> Path:
    path.write_text(f'name = "{name}"\nplant = "{plant}"\n[grid]\n{grid}\n', encoding="utf-8")
    return path


@pytest.fixture(scope="module")
def root(tmp_path_factory, mlflow_template):
    """Inputs (a short scenario, one that does not load, a fixture champion) and an MLflow store
    (a copy of the migrated template)."""
    import mlflow

    root = tmp_path_factory.mktemp("sweep")
    (root / "short.toml").write_text(SHORT, encoding="utf-8")
    (root / "broken.toml").write_text(SHORT.replace("lanes = 2", "lanes = 2\nbanking_deg = 3"), encoding="utf-8")
    export.write(root / "model.json", fixture_champion_document())
    uri = mlflow_copy(mlflow_template, root)
    mlflow.MlflowClient(uri).create_experiment(EXPERIMENT, artifact_location=(root / "mlruns").as_uri())
    return root


@pytest.fixture(scope="module")
def uri(root):
    return f"sqlite:///{root / 'mlflow.db'}"


@pytest.fixture(scope="module")
def grid_file(root):
    return write_sweep(root / "grid.toml", "grid", f'scenarios = ["{root / "short.toml"}", "{root / "broken.toml"}"]\nS = [30, 80]\nmodels = ["{root / "model.json"}", "none"]')


@pytest.fixture(scope="module")
def plain_loop(root, grid_file):
    points = expand(load_sweep(grid_file), root / "loop" / "grid")
    return results_table([run_point(p) for p in points])


@pytest.fixture(scope="module")
def one_worker(root, grid_file, uri):
    return run_sweep(load_sweep(grid_file), root / "one", workers=1, tracking_uri=uri)


@pytest.fixture(scope="module")
def two_workers(root, grid_file, uri):
    return run_sweep(load_sweep(grid_file), root / "two", workers=2, tracking_uri=uri)


def stable(table: pd.DataFrame) -> pd.DataFrame:
    return table.drop(columns=list(VOLATILE_COLUMNS))


def snapshot(folder: Path) -> dict[str, tuple[bytes, int]]:
    return {p.name: (p.read_bytes(), p.stat().st_mtime_ns) for p in sorted((folder / "points").glob("*.json"))}


# ----------------------------------------------------------------------------- the sweep file


@pytest.mark.parametrize(
    ("text", "key", "rule"),
    [
        ('name = "x"\ncolour = 1\n[grid]\nscenarios = ["a"]', "colour", "known_key"),
        ('name = "x"\n[grid]\nscenarios = ["a"]\nspeed = [30]', "grid.speed", "known_key"),
        ('name = "x"\n[grid]\nS = [30]', "grid.scenarios", "required_key"),
        ('name = "x"', "grid", "required_key"),
        ('name = "x y"\n[grid]\nscenarios = ["a"]', "name", "id_pattern"),
        ('name = "x"\nplant = "kart"\n[grid]\nscenarios = ["a"]', "plant", "known_plant"),
        ('name = "x"\ncompile = "yes"\n[grid]\nscenarios = ["a"]', "compile", "boolean"),
        ('name = "x"\n[grid]\nscenarios = []', "grid.scenarios", "non_empty"),
        ('name = "x"\n[grid]\nscenarios = "a"', "grid.scenarios", "list"),
        ('name = "x"\n[grid]\nscenarios = ["a"]\nS = [30, "80"]', "grid.S[2]", "number"),
        ('name = "x"\n[grid]\nscenarios = ["a"]\nR = [-1]', "grid.R[1]", "non_negative"),
        ('name = "x"\n[grid]\nscenarios = ["a"]\nspeeds_kmh = [30, 0]', "grid.speeds_kmh[2]", "positive"),
        ('name = "x"\n[grid]\nscenarios = ["a"]\nS = [30, 30.0]', "grid.S[2]", "unique"),
        ('name = "x"\n[grid]\nscenarios = ["a"]\nstyles = ["wild"]', "grid.styles[1]", "known_style"),
        ('name = "x"\n[grid]\nscenarios = ["a", 3]', "grid.scenarios[2]", "text"),
        ('name = "x"\n[grid\nscenarios = ["a"]', "", "toml_syntax"),
    ],
)
def test_sweep_file_errors_name_the_file_the_key_and_the_rule(tmp_path, text, key, rule):
    path = tmp_path / "bad.toml"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(SweepError) as caught:
        load_sweep(path)
    assert (caught.value.key, caught.value.rule) == (key, rule)
    assert str(path) in str(caught.value)


def test_the_example_sweep_file_reads():
    spec = load_sweep(REPO / "sweeps" / "styles.toml")
    assert (spec.name, spec.plant, spec.grid.size()) == ("styles", "st", 36)


def test_the_command_refuses_a_bad_file_and_missing_inputs_with_exit_2_before_anything_runs(tmp_path, root):
    bad = write_sweep(tmp_path / "bad.toml", "bad", 'scenarios = ["single_obstacle_30kmh"]\nQ = [1, -2]')
    unknown = write_sweep(tmp_path / "unknown.toml", "unknown", 'scenarios = ["single_obstacle_30kmh", "single_obstacle_99kmh"]')
    missing = write_sweep(tmp_path / "missing.toml", "missing", f'scenarios = ["single_obstacle_30kmh"]\nmodels = ["none", "{tmp_path / "nowhere.json"}"]')
    nofile = write_sweep(tmp_path / "nofile.toml", "nofile", f'scenarios = ["{tmp_path / "nowhere.toml"}"]')
    for path, key, rule in ((bad, "grid.Q[2]", "non_negative"), (unknown, "grid.scenarios[2]", "known_scenario"), (missing, "grid.models[2]", "file_exists"), (nofile, "grid.scenarios[1]", "file_exists")):
        result = CliRunner().invoke(main, ["sweep", str(path), "--out", str(tmp_path / "out"), "--tracking-uri", f"sqlite:///{tmp_path / 'no.db'}"])
        assert result.exit_code == 2, result.output
        assert key in result.output and f"rule {rule}" in result.output and "Traceback" not in result.output
        assert not (tmp_path / "out" / path.stem).exists()
    assert not (tmp_path / "no.db").exists()
    result = CliRunner().invoke(main, ["sweep", str(bad), "--scheduler", "tcp://127.0.0.1:9", "--workers", "2"])
    assert result.exit_code == 2 and "--workers" in result.output


def test_a_second_sweep_on_the_same_folder_is_refused_while_the_first_runs(tmp_path):
    from filelock import FileLock

    spec = load_sweep(write_sweep(tmp_path / "s.toml", "s", 'scenarios = ["single_obstacle_30kmh"]'))
    with FileLock(tmp_path / "out" / ".s.sweep.lock"), pytest.raises(SweepError) as caught:  # as a running sweep holds it
        run_sweep(spec, tmp_path / "out", client="tcp://127.0.0.1:9")
    assert caught.value.rule == "one_sweep_at_a_time" and not (tmp_path / "out" / "s").exists()


def test_points_are_the_product_in_grid_order_keyed_by_parameters_inputs_and_settings(tmp_path, root):
    (tmp_path / "a.toml").write_text(SHORT, encoding="utf-8")
    spec = load_sweep(write_sweep(tmp_path / "s.toml", "s", f'scenarios = ["{tmp_path / "a.toml"}", "single_obstacle_30kmh"]\nspeeds_kmh = [30, 50]\nS = [30, 80]\nmodels = ["{root / "model.json"}", "none"]'))
    points = expand(spec, tmp_path / "out" / "s")
    assert [(p.index, p.scenario.split("/")[-1], p.speed_kmh, p.S, p.model.split("/")[-1]) for p in points[:5]] == [
        (0, "a.toml", 30.0, 30.0, "model.json"),
        (1, "a.toml", 30.0, 30.0, "none"),
        (2, "a.toml", 30.0, 80.0, "model.json"),
        (3, "a.toml", 30.0, 80.0, "none"),
        (4, "a.toml", 50.0, 30.0, "model.json"),
    ]
    assert len(points) == spec.grid.size() == 16 and len({p.key for p in points}) == 16
    assert [p.key for p in expand(spec, tmp_path / "out" / "s")] == [p.key for p in points]
    assert points[0].model_sha256 == hashlib.sha256((root / "model.json").read_bytes()).hexdigest() and points[1].model_sha256 is None
    # an input's content changes only its points' keys; a setting (the plant) changes every key
    (tmp_path / "a.toml").write_text(SHORT.replace("duration_s = 6.0", "duration_s = 6.5"), encoding="utf-8")
    edited = expand(spec, tmp_path / "out" / "s")
    assert [a.key != b.key for a, b in zip(points, edited)] == [p.scenario.endswith("a.toml") for p in points]
    assert not {p.key for p in expand(dataclasses.replace(spec, plant="mb"), tmp_path / "out" / "s")} & {p.key for p in edited}


def test_the_points_run_with_the_callers_base_loop_but_the_files_plant_and_compile_flag_and_their_keys_cover_it(tmp_path):
    spec = load_sweep(write_sweep(tmp_path / "s.toml", "s", 'scenarios = ["single_obstacle_30kmh"]\nS = [30, 80]'))
    base = LoopSettings(planner_period_s=0.2, plant=PlantSettings(model="mb", steer_lag_s=0.1), planner=PlannerSettings(horizon_steps=40, compile=True))
    default, based = expand(spec, tmp_path / "out"), expand(spec, tmp_path / "out", loop=base)
    assert all(p.loop == LoopSettings(plant=PlantSettings(model="st"), planner=PlannerSettings(compile=False)) for p in default)
    expected = dataclasses.replace(base, plant=dataclasses.replace(base.plant, model="st"), planner=dataclasses.replace(base.planner, compile=False))
    assert all(p.loop == expected for p in based)
    assert not {p.key for p in default} & {p.key for p in based} and len({p.settings_sha256 for p in based}) == 1


def test_a_speed_override_keeps_the_scenarios_stretch_of_road_and_weights_override_the_style(tmp_path):
    spec = load_sweep(write_sweep(tmp_path / "s.toml", "s", 'scenarios = ["single_obstacle_30kmh"]\nspeeds_kmh = [60, 10]\nstyles = ["prudent"]\nS = [45]'))
    base = load_bundled("single_obstacle_30kmh")
    end_x = base.road.right_edge_xy_m[-1][0]
    for point, speed in zip(expand(spec, tmp_path / "out"), (60, 10)):
        scenario = point_scenario(base, point)
        assert scenario.ego.speed_mps == pytest.approx(speed / 3.6)
        assert scenario.ego.speed_mps * scenario.duration_s == pytest.approx(base.ego.speed_mps * base.duration_s)
        assert scenario.ego.x_m + scenario.ego.speed_mps * scenario.duration_s <= end_x
        assert (scenario.weights.S, scenario.weights.R, scenario.weights.Q) == (45.0, 20.0, base.weights.Q)  # prudent's R, the grid's S
        assert scenario.obstacles == base.obstacles and scenario.road == base.road


def test_a_point_whose_inputs_do_not_load_or_changed_is_a_failed_record_not_an_exception(tmp_path, root):
    (tmp_path / "a.toml").write_text(SHORT, encoding="utf-8")
    (tmp_path / "garbage.json").write_text('{"format": "something else"}', encoding="utf-8")
    spec = load_sweep(write_sweep(tmp_path / "s.toml", "s", f'scenarios = ["{tmp_path / "a.toml"}"]\nmodels = ["{tmp_path / "garbage.json"}"]'))
    (point,) = expand(spec, tmp_path / "out")
    record = run_point(point)
    assert record["status"] == "failed" and record["error"].startswith("ExportError") and "Traceback" in record["traceback"]
    assert record["key"] == point.key and record["scenario"] == point.scenario and record["min_clearance_m"] is None
    (tmp_path / "a.toml").write_text(SHORT + "\n# edited after the client hashed it\n", encoding="utf-8")
    record = run_point(point)
    assert record["status"] == "failed" and record["error"].startswith("InputMismatch") and "not the client's" in record["error"]


# ----------------------------------------------------------------------------- the main grid


def test_the_sweep_gives_the_same_table_on_2_workers_as_on_1_and_as_a_plain_loop(plain_loop, one_worker, two_workers):
    assert len(plain_loop) == 8 and list(plain_loop["index"]) == list(range(8))
    pd.testing.assert_frame_equal(stable(one_worker.table), stable(plain_loop))
    pd.testing.assert_frame_equal(stable(two_workers.table), stable(plain_loop))
    assert one_worker.table["worker"].nunique() == 1 < two_workers.table["worker"].nunique() == 2
    pd.testing.assert_frame_equal(pd.read_parquet(two_workers.paths["results"]), two_workers.table)
    assert (one_worker.ran, one_worker.skipped, two_workers.ran, two_workers.skipped) == (8, 0, 8, 0)


def test_a_failing_point_is_recorded_with_its_error_and_the_rest_go_on(two_workers, root):
    table = two_workers.table
    broken = table["scenario"] == str(root / "broken.toml")
    assert (table.loc[broken, "status"] == "failed").all() and (table.loc[~broken, "status"] == "ok").all()
    assert table.loc[broken, "error"].str.contains("ScenarioError").all() and table.loc[broken, "error"].str.contains("banking_deg").all()
    ok = table[~broken]
    assert not ok["collision"].any() and ok["min_clearance_m"].gt(0).all() and ok["error"].isna().all()
    with_model = ok[ok["model"] == str(root / "model.json")]
    assert (with_model["good"] + with_model["normal"] + with_model["poor"] + with_model["gentler_than_domain"] + with_model["out_of_domain"] == with_model["points"]).all() and with_model["classifier"].eq("minimum_risk_bayes").all()
    assert ok.loc[ok["model"] == "none", "good"].isna().all()
    assert set(ok["S"]) == {30.0, 80.0} and ok["R"].eq(10.0).all() and ok["speed_kmh"].eq(30.0).all()  # the scenario's own where the grid says nothing
    for row in table.itertuples():
        assert json.loads((two_workers.paths["points"] / f"{row.key}.json").read_text())["status"] == row.status


def test_mlflow_holds_a_parent_and_a_child_per_point(two_workers, uri):
    import mlflow

    client = mlflow.MlflowClient(uri)
    experiment = client.get_experiment_by_name(EXPERIMENT)
    parent = client.get_run(two_workers.parent_run_id)
    assert parent.info.experiment_id == experiment.experiment_id and parent.data.metrics["points"] == 8 and parent.data.metrics["failed"] == 4
    assert {a.path for a in client.list_artifacts(parent.info.run_id)} == {"results.parquet", "sweep.json"}
    children = client.search_runs([experiment.experiment_id], f"tags.mlflow.parentRunId = '{parent.info.run_id}'")
    assert sorted(r.data.params["key"] for r in children) == sorted(two_workers.table["key"])
    by_key = {r.data.params["key"]: r for r in children}
    for row in two_workers.table.itertuples():
        child = by_key[row.key]
        assert child.data.tags["status"] == row.status and child.info.status == ("FINISHED" if row.status == "ok" else "FAILED")
        assert child.data.params["S"] == str(row.S) and child.data.params["scenario"] == row.scenario
        if row.status == "ok":
            assert child.data.metrics["min_clearance_m"] == pytest.approx(row.min_clearance_m)
        else:
            assert child.data.tags["error"] == row.error and "min_clearance_m" not in child.data.metrics
    document = json.loads(two_workers.paths["sweep"].read_text())
    assert document["mlflow"][uri]["parent_run_id"] == parent.info.run_id and (document["points"], document["ok"], document["failed"]) == (8, 4, 4)


def test_a_rerun_keeps_the_done_points_retries_the_failed_ones_and_adds_children_to_the_same_parent(two_workers, grid_file, root, uri):
    import mlflow

    folder = two_workers.folder
    ok_keys = set(two_workers.table.loc[two_workers.table["status"] == "ok", "key"])
    before = snapshot(folder)
    result = CliRunner().invoke(main, ["sweep", str(grid_file), "--workers", "1", "--out", str(root / "two"), "--tracking-uri", uri])
    assert result.exit_code == 1, result.output
    assert "8 points, 4 run now (4 failed), 4 done before" in result.output and "banking_deg" in result.output
    after = snapshot(folder)
    assert {name: before[name] for name in before if name[:-5] in ok_keys} == {name: after[name] for name in after if name[:-5] in ok_keys}
    assert all(after[name][1] != before[name][1] for name in after if name[:-5] not in ok_keys)  # the failed ones ran again
    client = mlflow.MlflowClient(uri)
    children = client.search_runs([client.get_experiment_by_name(EXPERIMENT).experiment_id], f"tags.mlflow.parentRunId = '{two_workers.parent_run_id}'")
    assert len(children) == 12 and json.loads((folder / "sweep.json").read_text())["mlflow"][uri]["parent_run_id"] == two_workers.parent_run_id
    assert [m.step for m in client.get_metric_history(two_workers.parent_run_id, "ran")] == [0, 1]


# ----------------------------------------------------------------------------- killed workers and clients


@pytest.fixture(scope="module")
def cluster():
    from foundation.cluster import dask_client

    with dask_client(workers=2) as client:
        yield client


@pytest.fixture(scope="module")
def ok_grid(root):
    """Four points that all succeed."""
    return write_sweep(root / "ok.toml", "ok", f'scenarios = ["{root / "short.toml"}"]\nS = [30, 50, 80, 100]')


def _compile_at(source: str, directory: str, start: float):
    time.sleep(max(0.0, start - time.time()))
    library = codegen.shared_library(source, "probe", codegen.find_compiler(), ("-O1",), Path(directory))
    return str(library.path), library.compiled, os.getpid()


def test_workers_compiling_the_same_library_at_once_all_load_a_whole_one(cluster, tmp_path):
    """planner.codegen compiles into a temporary folder and renames: two workers racing for the
    same planner library both end with a complete one, and nothing is left behind."""
    if codegen.find_compiler() is None:
        pytest.skip("no C compiler")
    source = "double probe(double x) { return 2.0 * x + 1.0; }\n"
    start = time.time() + 1.0
    futures = [cluster.submit(_compile_at, source, str(tmp_path), start, pure=False, workers=[w]) for w in cluster.scheduler_info()["workers"]]
    results = cluster.gather(futures)
    assert len({pid for _, _, pid in results}) == 2 and len({path for path, _, _ in results}) == 1
    assert any(compiled for _, compiled, _ in results)
    probe = ctypes.CDLL(results[0][0]).probe
    probe.restype, probe.argtypes = ctypes.c_double, [ctypes.c_double]
    assert probe(2.0) == 5.0
    assert [p.name for p in tmp_path.iterdir()] == [Path(results[0][0]).name]


def test_a_worker_killed_mid_sweep_loses_no_finished_point_and_the_sweep_completes(cluster, ok_grid, root):
    killed, first = {}, {}

    def kill_a_busy_worker(record):
        if killed:
            return
        first["path"] = root / "killed" / "ok" / "points" / f"{record['key']}.json"
        first["bytes"] = first["path"].read_bytes()
        busy = [address for address, keys in cluster.processing().items() if keys]
        pids = cluster.run(os.getpid, workers=busy[:1])
        killed.update(pids)
        for pid in pids.values():
            os.kill(pid, signal.SIGKILL)

    result = run_sweep(load_sweep(ok_grid), root / "killed", client=cluster, on_point=kill_a_busy_worker)
    assert killed, "no worker was busy when the first point finished"
    assert (result.table["status"] == "ok").all() and result.ran == 4
    assert first["path"].read_bytes() == first["bytes"]
    for pid in killed.values():
        with pytest.raises(ProcessLookupError):
            os.kill(pid, 0)


def test_a_client_killed_mid_sweep_is_completed_by_a_rerun_which_then_has_nothing_to_do(ok_grid, root, uri):
    import mlflow

    out = root / "client"
    points = out / "ok" / "points"
    process = subprocess.Popen(
        [sys.executable, "-m", "drivefeel.cli", "sweep", str(ok_grid), "--workers", "2", "--out", str(out), "--tracking-uri", uri],
        cwd=REPO,
        start_new_session=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        deadline = time.monotonic() + 120
        while not list(points.glob("*.json")) and time.monotonic() < deadline and process.poll() is None:
            time.sleep(0.05)
        assert process.poll() is None, f"the sweep ended (exit {process.returncode}) before it could be killed"
        os.killpg(process.pid, signal.SIGKILL)  # the client and its cluster's workers, one process group
    finally:
        process.wait(timeout=30)
    first = {p.name: p.read_bytes() for p in points.glob("*.json")}
    assert 1 <= len(first) < 4, f"{len(first)} points were written before the kill"
    assert not (out / "ok" / "results.parquet").exists()

    result = run_sweep(load_sweep(ok_grid), out, workers=2, tracking_uri=uri)
    assert (result.table["status"] == "ok").all() and result.ran == 4 - len(first) and result.skipped == len(first)
    assert {name: (points / name).read_bytes() for name in first} == first
    assert not list(out.rglob(".*.tmp"))
    client = mlflow.MlflowClient(uri)
    children = client.search_runs([client.get_experiment_by_name(EXPERIMENT).experiment_id], f"tags.mlflow.parentRunId = '{result.parent_run_id}'")
    assert sorted(r.data.params["key"] for r in children) == sorted(result.table["key"])  # the killed client's points too

    before = snapshot(out / "ok")
    again = run_sweep(load_sweep(ok_grid), out, client="tcp://127.0.0.1:9", tracking_uri=uri)  # an address nothing listens on: no work, no connection
    assert (again.ran, again.skipped) == (0, 4) and snapshot(out / "ok") == before
    pd.testing.assert_frame_equal(again.table, result.table)
    assert len(client.search_runs([client.get_experiment_by_name(EXPERIMENT).experiment_id], f"tags.mlflow.parentRunId = '{result.parent_run_id}'")) == 4
