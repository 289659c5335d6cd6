"""The field-test simulator: deterministic per seed, ingestible in SI, safe, and as specified.

Most checks run small simulations on the fast single-track plant ("st"); only the regeneration of
the committed demo runs needs the default multi-body plant, because that is what made them. The
references are independent of the simulator's own bookkeeping where that is possible: ingestion
(not the logger) converts the logged files, footprints are rebuilt from the ingested positions,
and the committed files are compared byte for byte.
"""

from __future__ import annotations

import ast
import dataclasses
import datetime as dt
import json
import math
import tomllib
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import shapely
from click.testing import CliRunner
from scipy.optimize import brentq

from drivefeel.cli import main
from fieldsim import drivers, logger, rater, sessions
from fieldsim.settings import Rater, SimulationSettings
from pipeline.ingest import ingest
from tests.support import DEMO_RAW, REPO, as_logged
from vehicle import footprint
from vehicle.params import vehicle

G = 9.80665
DEG = math.pi / 180
DEFAULTS = SimulationSettings()
ST = dataclasses.replace(DEFAULTS, plant=dataclasses.replace(DEFAULTS.plant, model="st"))
# One curve and two speeds, one driver; every second run as MDF4 so that the small simulation
# has an MDF4 run (r002 at 80 km/h) besides CSV ones.
SMALL = dataclasses.replace(
    ST,
    design=dataclasses.replace(DEFAULTS.design, curve_radii_m=(30.0,), obstacle_speeds_kmh=(30.0, 80.0)),
    logger=dataclasses.replace(DEFAULTS.logger, mdf_every=2),
)
SMALL_SEED = 11
POPULATION_DRIVERS, POPULATION_SEED = 12, 7
DEMO_DRIVERS, DEMO_SEED = 10, 2026
AHP_WEIGHTS_PERCENT = np.array([9, 18, 18, 18, 37])  # the paper's 0.09/0.18/0.18/0.18/0.37, exact
ITEMS = ["q1", "q2", "q3", "q4", "q5"]


def tree(root: Path) -> dict[str, bytes]:
    """Every file below ``root`` by its relative path."""
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()}


def assert_same_tree(actual: dict[str, bytes], expected: dict[str, bytes]) -> None:
    assert sorted(actual) == sorted(expected)
    differing = [name for name in expected if actual[name] != expected[name]]
    assert not differing, f"files differ: {differing}"


@pytest.fixture(scope="module")
def small(tmp_path_factory) -> Path:
    """The small simulation, written once for the module."""
    raw = tmp_path_factory.mktemp("small") / "raw"
    sessions.simulate_sessions(raw, 1, SMALL_SEED, SMALL)
    return raw


@dataclasses.dataclass
class Population:
    outcomes: list[sessions.RunOutcome]
    drivers: dict[str, dict]  # driver_id -> profile, from simulation.json


@pytest.fixture(scope="module")
def population(tmp_path_factory) -> Population:
    """12 drivers through both tests on the st plant (72 runs, on 2 workers)."""
    raw = tmp_path_factory.mktemp("population") / "raw"
    outcomes: list[sessions.RunOutcome] = []
    sessions.simulate_sessions(raw, POPULATION_DRIVERS, POPULATION_SEED, ST, workers=2, on_run=outcomes.append)
    truth = json.loads((raw / f"sim{POPULATION_SEED}-obstacle" / "simulation.json").read_text())
    return Population(outcomes, {d["driver_id"]: d for d in truth["drivers"]})


def driver_of(outcome: sessions.RunOutcome) -> str:
    return f"d{outcome.planned.driver_index + 1:02d}"


@pytest.fixture(scope="module")
def demo(demo_store) -> Path:
    """The committed demo sessions ingested into a temporary store (the shared ``demo_store``)."""
    result = demo_store.result
    assert result.clean, result.quarantined_sessions
    return demo_store.path


# --- determinism -------------------------------------------------------------------------------


def test_same_seed_gives_the_same_bytes_on_any_number_of_workers(small, tmp_path):
    """Regenerating must give the committed files back, MDF4 included, however it is parallelised."""
    expected = tree(small)
    assert any(name.endswith(".mf4") for name in expected) and any(name.endswith(".csv") for name in expected)
    sessions.simulate_sessions(tmp_path / "again", 1, SMALL_SEED, SMALL, workers=1)
    assert_same_tree(tree(tmp_path / "again"), expected)
    sessions.simulate_sessions(tmp_path / "parallel", 1, SMALL_SEED, SMALL, workers=2)
    assert_same_tree(tree(tmp_path / "parallel"), expected)


def test_a_different_seed_gives_different_signals(small, tmp_path):
    """A seed that changed nothing would make every 'independent' simulation the same one."""
    sessions.simulate_sessions(tmp_path, 1, SMALL_SEED + 1, SMALL)
    for session in ("turning", "obstacle"):
        mine, other = small / f"sim{SMALL_SEED}-{session}", tmp_path / f"sim{SMALL_SEED + 1}-{session}"
        runs = sorted(p.name for p in (mine / "runs").iterdir())
        assert runs == sorted(p.name for p in (other / "runs").iterdir())
        assert all((mine / "runs" / name).read_bytes() != (other / "runs" / name).read_bytes() for name in runs)
        assert json.loads((mine / "simulation.json").read_text())["drivers"] != json.loads((other / "simulation.json").read_text())["drivers"]


# --- ingestion and units -----------------------------------------------------------------------

L = DEFAULTS.logger
# Mean |ingested - truth| must stay within the worst session bias + one noise sd + half a quantum
# (E|noise| is 0.8 sd), each converted to SI as ingestion converts it.
MEAN_ERROR_BOUND = {
    "vx_mps": (L.speed_noise_kmh + L.speed_quantum_kmh / 2) / 3.6,  # 0.015 m/s
    "ax_mps2": (L.acceleration_bias_g + L.acceleration_noise_g + L.acceleration_quantum_g / 2) * G,  # 0.050 m/s^2
    "ay_mps2": (L.acceleration_bias_g + L.acceleration_noise_g + L.acceleration_quantum_g / 2) * G,
    "yaw_rate_radps": (L.yaw_rate_bias_degps + L.yaw_rate_noise_degps + L.yaw_rate_quantum_degps / 2) * DEG,  # 0.0027 rad/s
    "steer_rad": (L.steering_wheel_noise_deg + L.steering_wheel_quantum_deg / 2) / L.steering_ratio * DEG,  # 2.7e-4 rad
    "x_m": L.position_noise_m + L.position_quantum_m / 2,  # 0.021 m
    "y_m": L.position_noise_m + L.position_quantum_m / 2,
    "psi_rad": (L.heading_noise_deg + L.heading_quantum_deg / 2) * DEG,  # 0.0018 rad
}


def test_generated_sessions_ingest_clean(small, tmp_path):
    """What the simulator writes must be what ``drivefeel ingest`` reads, without a single failure."""
    result = ingest(small, tmp_path)
    assert result.clean, result.quarantined_sessions
    assert sorted(o.session_id for o in result.outcomes) == [f"sim{SMALL_SEED}-obstacle", f"sim{SMALL_SEED}-turning"]
    for outcome in result.outcomes:
        assert outcome.status == "ingested" and outcome.failures == [] and outcome.runs_quarantined == 0
        assert outcome.interpolated_samples == 0
    assert len(pd.read_parquet(tmp_path / "sessions.parquet")) == len(sessions.plan(1, SMALL)) == 3


def tick(frame: pd.DataFrame) -> np.ndarray:
    """The 100 Hz sample number of each row (ingested and simulated times differ by rounding)."""
    return np.rint(frame["t_s"].to_numpy() * L.rate_hz).astype(int)


def test_ingested_signals_are_the_simulated_truth_in_si_units(small, tmp_path):
    """Ingestion must undo the logger's km/h, g, deg, steering-wheel ratio and right-pointing IMU y axis
    (the signals as converted: the low-pass would take the simulated motion above its cut-off too)."""
    ingest(small, tmp_path, as_logged())
    seen_formats = set()
    for planned in sessions.plan(1, SMALL):
        session_id = sessions.session_ids(SMALL_SEED)[planned.session]
        samples = pd.read_parquet(tmp_path / "samples" / f"{session_id}.parquet")
        samples = samples[samples["run_id"] == planned.run_id]
        truth = sessions.simulate_run(planned, 1, SMALL_SEED, SMALL).run.truth
        merged = samples.assign(tick=tick(samples)).merge(truth.assign(tick=tick(truth)), on="tick", suffixes=("", "_truth"))
        # the MDF4 run's 20 Hz GNSS group ends up to 0.04 s before its 100 Hz group; nothing else is lost
        assert len(merged) == len(samples) >= len(truth) - 4, planned
        for signal, bound in MEAN_ERROR_BOUND.items():
            error = float((merged[signal] - merged[f"{signal}_truth"]).abs().mean())
            assert error < bound, f"{planned.run_id} ({planned.file_format}) {signal}: mean error {error:.3g} > {bound:.3g}"
        assert np.corrcoef(merged["ay_mps2"], merged["ay_mps2_truth"])[0, 1] > 0.99  # sign and scale
        seen_formats.add(planned.file_format)
        if planned.session == "turning":  # a left curve: a_y and r positive, though the IMU logs -a_y
            curve = merged[merged["yaw_rate_radps_truth"] > 0.5 * merged["yaw_rate_radps_truth"].max()]
            assert (curve["ay_mps2"] > 0).all() and (curve["yaw_rate_radps"] > 0).all()
            raw = pd.read_csv(small / session_id / "runs" / f"{planned.run_id}.csv")
            assert (raw.loc[curve["tick"], "AccY"] < 0).all()
            assert raw["VehicleSpeed"].median() == pytest.approx(3.6 * truth["vx_mps"].median(), rel=0.01)  # km/h on file
        if planned.file_format == "mf4":
            from asammdf import MDF

            mdf = MDF(small / session_id / "runs" / f"{planned.run_id}.mf4")
            gnss, dynamics = mdf.get("PosX").timestamps, mdf.get("AccY").timestamps
            mdf.close()
            assert np.diff(gnss) == pytest.approx(np.full(len(gnss) - 1, 1 / L.gnss_rate_hz))
            assert np.diff(dynamics) == pytest.approx(np.full(len(dynamics) - 1, 1 / L.rate_hz))
            between = merged[merged["tick"] % round(L.rate_hz / L.gnss_rate_hz) != 0]  # resampled between GNSS fixes
            assert len(between) > 0.7 * len(merged)
            for signal in ("x_m", "y_m", "psi_rad"):
                assert float((between[signal] - between[f"{signal}_truth"]).abs().mean()) < MEAN_ERROR_BOUND[signal]
    assert seen_formats == {"csv", "mf4"}


# --- safety: on the road, off the obstacle -----------------------------------------------------


def test_every_simulated_run_stays_on_the_road_and_off_the_obstacle(population):
    """A simulated driver who hits the obstacle or leaves the road would make a run no track keeps."""
    outcomes = population.outcomes
    assert len(outcomes) == POPULATION_DRIVERS * 6
    assert {o.planned.parameter for o in outcomes if o.planned.session == "obstacle"} == {10.0, 30.0, 60.0, 80.0}
    assert {o.planned.parameter for o in outcomes if o.planned.session == "turning"} == {30.0, 50.0}
    for o in outcomes:
        assert o.run.min_road_margin_m > 0, f"{o.planned}: off the road by {-o.run.min_road_margin_m:.3f} m"
        if o.planned.session == "obstacle":
            assert o.run.min_obstacle_clearance_m > 0, f"{o.planned}: touches the obstacle"
        else:
            assert o.run.min_obstacle_clearance_m is None


def test_committed_obstacle_runs_clear_the_obstacle_in_the_logged_positions(demo):
    """Recomputed from what the logger recorded, not from what the simulator says about itself."""
    car, design = vehicle(), DEFAULTS.design
    runs = pd.read_parquet(demo / "sessions.parquet")
    obstacle_runs = runs[runs["test"] == "obstacle_avoidance"]
    assert len(obstacle_runs) >= 40
    samples = pd.read_parquet(demo / "samples" / f"{obstacle_runs['session_id'].iloc[0]}.parquet")
    for run in obstacle_runs.itertuples():
        logged = samples[samples["run_id"] == run.run_id]
        shapes = footprint.footprints(logged["x_m"], logged["y_m"], logged["psi_rad"], car.length_m, car.width_m)
        box = footprint.obstacle(run.obstacle_x_m, design.obstacle_length_m, run.obstacle_width_m)
        clearance = float(footprint.clearance_m(shapes, box).min())
        corners_y = shapely.get_coordinates(shapes)[:, 1]
        noise = "logged positions carry ~2 cm of GNSS noise (Logger.position_noise_m), so the logged minimum sits a few cm below the true one"
        assert clearance > 0, f"{run.run_id}: footprint touches the obstacle ({clearance:.3f} m); {noise}"
        assert -run.lane_width_m / 2 < corners_y.min() and corners_y.max() < 1.5 * run.lane_width_m, f"{run.run_id}: off the road; {noise}"


def test_committed_ground_truth_reports_positive_clearance_and_road_margin():
    """The simulator's own account of the demo agrees with the logged positions' (above)."""
    for session in ("turning", "obstacle"):
        truth = json.loads((DEMO_RAW / f"sim{DEMO_SEED}-{session}" / "simulation.json").read_text())
        assert truth["simulated"] is True and truth["seed"] == DEMO_SEED
        assert len(truth["runs"]) == DEMO_DRIVERS * (2 if session == "turning" else 4)
        for run_id, run in truth["runs"].items():
            assert run["min_road_margin_m"] > 0, (session, run_id)
            if session == "obstacle":
                assert run["min_obstacle_clearance_m"] > 0, run_id
            else:
                assert run["min_obstacle_clearance_m"] is None


# --- the committed demo ------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("session", "run_id", "file_format", "parameter"),
    [("turning", "r001", "csv", 30.0), ("obstacle", "r024", "mf4", 60.0), ("obstacle", "r034", "csv", 80.0)],
)
def test_committed_demo_runs_regenerate_byte_for_byte(session, run_id, file_format, parameter, tmp_path):
    """The demo is only reproducible if a run, on its own, gives its committed file and answers back."""
    planned = next(p for p in sessions.plan(DEMO_DRIVERS, DEFAULTS) if (p.session, p.run_id) == (session, run_id))
    assert (planned.file_format, planned.parameter) == (file_format, parameter)
    outcome = sessions.simulate_run(planned, DEMO_DRIVERS, DEMO_SEED, DEFAULTS)
    folder = DEMO_RAW / sessions.session_ids(DEMO_SEED)[session]
    path = tmp_path / f"{run_id}.{file_format}"
    if file_format == "csv":
        logger.write_csv(path, outcome.record, DEFAULTS.logger)
    else:
        date = dt.date.fromisoformat(tomllib.loads((folder / "session.toml").read_text())["date"])
        start = dt.datetime.combine(date, dt.time(9, 0), dt.timezone.utc) + dt.timedelta(minutes=5 * int(run_id[1:]))
        logger.write_mdf(path, outcome.record, DEFAULTS.logger, start)
    assert path.read_bytes() == (folder / "runs" / path.name).read_bytes()
    committed = pd.read_csv(folder / "questionnaire.csv").set_index("run_id").loc[run_id]
    assert committed["driver_id"] == f"d{planned.driver_index + 1:02d}"
    assert outcome.answers == committed[ITEMS].astype(int).tolist()


def test_committed_demo_is_small_and_spans_the_design_and_the_scale(demo):
    """A demo that misses a speed or a class of score cannot demonstrate the classifier."""
    size = sum(p.stat().st_size for p in DEMO_RAW.rglob("*") if p.is_file())
    assert size <= 10 * 2**20, f"{size / 2**20:.1f} MB under data/raw"
    for folder in (p for p in DEMO_RAW.iterdir() if p.is_dir()):
        assert tomllib.loads((folder / "session.toml").read_text())["simulated"] is True, folder.name
    runs = pd.read_parquet(demo / "sessions.parquet")
    assert runs["simulated"].all()
    assert len(runs) >= 60 and runs["driver_id"].nunique() >= 8
    assert set(runs["test"]) == {"turning", "obstacle_avoidance"}
    obstacle_speeds = runs.loc[runs["test"] == "obstacle_avoidance", "target_speed_mps"] * 3.6
    assert set(np.round(obstacle_speeds, 6)) == {10.0, 30.0, 60.0, 80.0}
    answers = pd.read_parquet(demo / "questionnaire.parquet")[ITEMS].to_numpy()
    # AHP-weighted score in hundredths, in integers: 7.00 must not come out as 6.9999999
    score = answers @ AHP_WEIGHTS_PERCENT
    # below 5 / [5, 7) / 7 and above: the intended poor / normal / good cut points
    poor, normal, good = (score < 500).sum(), ((score >= 500) & (score < 700)).sum(), (score >= 700).sum()
    assert min(poor, normal, good) >= 10, (poor, normal, good)


# --- the rater ---------------------------------------------------------------------------------

QUIET = dataclasses.replace(Rater(), mood_sd=0.0, answer_noise_sd=0.0)
NEUTRAL = rater.RaterStyle(sensitivity_factor=(1.0,) * 5, leniency=0.0)
SCALE = sessions.SCALE
INDEX_STRAINS = {"lateral_acceleration": 0.5, "lateral_jerk": 0.5, "yaw_rate": 0.5, "yaw_acceleration": 0.5}


def quiet_answers(**extra: float) -> list[int]:
    strains = {**INDEX_STRAINS, "late_onset": 0.0, "dwell": 0.0, "near_miss": 0.0, **extra}
    return rater.answers(strains, NEUTRAL, QUIET, SCALE, np.random.default_rng(0))


def test_rater_answers_depend_on_more_than_the_indices():
    """Same lateral acceleration, jerk, yaw rate and yaw acceleration (speed is no strain), different answers."""
    calm = quiet_answers()
    assert calm == quiet_answers()  # noise-free: the differences below are the strains'
    near_miss = quiet_answers(near_miss=1.0)
    assert near_miss != calm and near_miss[4] < calm[4]
    assert quiet_answers(late_onset=1.0) != calm
    assert quiet_answers(dwell=1.0) != calm


def test_rater_answers_are_integers_on_the_scale():
    """Ingestion rejects answers off the scale or not integers, extreme strains included."""
    rng = np.random.default_rng(3)
    style = rater.rater_style(Rater(), rng)
    seen = set()
    for _ in range(300):
        strains = {name: float(rng.choice([0.0, rng.uniform(0, 1.5), rng.uniform(0, 20)])) for name in rater.STRAINS}
        answers = rater.answers(strains, style, Rater(), SCALE, rng)
        assert len(answers) == 5 and all(type(a) is int and SCALE[0] <= a <= SCALE[1] for a in answers), answers
        seen.update(answers)
    assert {SCALE[0], SCALE[1]} <= seen  # the clipping was exercised at both ends


def test_rater_source_knows_no_ahp_weights():
    """The AHP must find the weights in the answers; a rater that used them would hand them over."""
    source = (REPO / "fieldsim" / "rater.py").read_text()
    tree_ = ast.parse(source)
    docstrings = {id(node.body[0].value) for node in ast.walk(tree_) if isinstance(node, (ast.Module, ast.FunctionDef, ast.ClassDef)) and ast.get_docstring(node)}
    numbers = {node.value for node in ast.walk(tree_) if isinstance(node, ast.Constant) and isinstance(node.value, float)}
    words = [node.value for node in ast.walk(tree_) if isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in docstrings]
    words += [node.id for node in ast.walk(tree_) if isinstance(node, ast.Name)] + [node.attr for node in ast.walk(tree_) if isinstance(node, ast.Attribute)]
    words += [alias.name for node in ast.walk(tree_) if isinstance(node, (ast.Import, ast.ImportFrom)) for alias in node.names]
    assert not numbers & {0.09, 0.18, 0.37}
    assert "0.37" not in source and ".37" not in source
    assert not [w for w in words if "ahp" in w.lower() or "weight" in w.lower()]


# --- the drivers -------------------------------------------------------------------------------


def test_turning_speed_follows_the_drivers_tolerance(population):
    """v = sqrt(a_tol x belief x R): bolder (more tolerant) drivers take the same curve faster."""
    for radius in (30.0, 50.0):
        runs = [o for o in population.outcomes if o.planned.session == "turning" and o.planned.parameter == radius]
        tolerance = np.array([population.drivers[driver_of(o)]["lateral_acceleration_tolerance_mps2"] for o in runs])
        boldness = np.array([population.drivers[driver_of(o)]["boldness"] for o in runs])
        speed = np.array([o.run.target_speed_mps for o in runs])
        assert np.corrcoef(speed, tolerance)[0, 1] > 0.8  # measured 0.96-0.97 (seed 7)
        assert np.corrcoef(speed, boldness)[0, 1] > 0.5
        belief = speed**2 / (tolerance * radius)  # the misjudgement, log-normal sd 0.1
        assert np.all(np.abs(np.log(belief)) < 4 * DEFAULTS.population.speed_judgement_sd), belief
        driven = np.array([o.run.truth["vx_mps"].mean() for o in runs])
        assert driven == pytest.approx(speed, rel=0.02)  # and the plant drove that speed


def reach_fraction(clearance_margin_m: float) -> float:
    """The fraction of a minimum-jerk lane change at which the car is beside the obstacle."""
    design, car = DEFAULTS.design, vehicle()
    clear_y = (design.obstacle_width_m + car.width_m) / 2 + clearance_margin_m
    return brentq(lambda u: drivers.minimum_jerk(np.array(u)) - clear_y / design.lane_width_m, 0.0, 1.0, xtol=1e-12)


def obstacle_runs(population: Population) -> list[sessions.RunOutcome]:
    return [o for o in population.outcomes if o.planned.session == "obstacle"]


def test_obstacle_onset_is_earlier_for_a_larger_own_last_point_and_never_infeasible(population):
    """Onset distances are the paper's subject; a driver past the feasibility limit would crash."""
    car = vehicle()
    log_onset, log_own, at_limit = [], [], 0
    for speed_kmh in DEFAULTS.design.obstacle_speeds_kmh:
        runs = [o for o in obstacle_runs(population) if o.planned.parameter == speed_kmh]
        onset = np.array([o.run.onset_distance_m for o in runs])
        own = np.array([o.run.own_last_point_to_steer_m for o in runs])
        log_onset += list(np.log(onset) - np.log(onset).mean())  # within one speed
        log_own += list(np.log(own) - np.log(own).mean())
        shortest = drivers.shortest_lane_change_m(speed_kmh / 3.6, DEFAULTS.design.lane_width_m, car.wheelbase_m, DEFAULTS.population.max_planned_acceleration_mps2, ST.plant.steer_rate_limit_radps)
        for o, distance in zip(runs, onset):
            limit = shortest * reach_fraction(population.drivers[driver_of(o)]["clearance_margin_m"])
            assert distance >= limit - 1e-6, f"{o.planned}: onset {distance:.2f} m later than the feasible {limit:.2f} m"
            at_limit += distance < limit + 1e-6
    # pooled over the speeds, earlier onset for a larger own last point (the per-run factor and the
    # feasibility limit scatter it: r = 0.31 at seed 7; over seeds 1-40 it ranged 0.14-0.7)
    assert np.corrcoef(log_own, log_onset)[0, 1] > 0.2
    assert 0 < at_limit < len(log_onset)  # the limit binds for some runs, not all (21 of 48 at seed 7)


def test_car_returns_to_its_original_lane(population):
    """Back in the right lane at the end, and, without the drivers' random corrections, on its centre.

    With them, drivers at 80 km/h wander about the lane centre before and after the manoeuvre
    alike (0.0008 1/m of curvature noise is 0.4 m/s^2 at 22 m/s; at seed 7 up to 0.27 m before
    steering and 0.36 m at the end), so 0.3 m holds for the noise-free drivers there and for the
    noisy ones up to 60 km/h (at most 0.16 m).
    """
    car, lane = vehicle(), DEFAULTS.design.lane_width_m
    for o in obstacle_runs(population):
        final_y = abs(float(o.run.truth["y_m"].iloc[-1]))
        assert final_y + car.width_m / 2 < lane / 2, f"{o.planned}: not back in the lane (|y| = {final_y:.2f} m)"
        if o.planned.parameter <= 60:
            assert final_y < 0.3, f"{o.planned}: |y| = {final_y:.2f} m"
    steady = dataclasses.replace(ST, population=dataclasses.replace(ST.population, steering_noise_curvature_1pm=(0.0, 0.0)))
    for planned in sessions.plan(POPULATION_DRIVERS, steady):
        if planned.session == "obstacle" and planned.parameter == 80.0:
            final_y = abs(float(sessions.simulate_run(planned, POPULATION_DRIVERS, POPULATION_SEED, steady).run.truth["y_m"].iloc[-1]))
            assert final_y < 0.3, f"{planned}: |y| = {final_y:.2f} m without steering noise"


# --- the command -------------------------------------------------------------------------------


def test_simulate_sessions_command_refuses_to_overwrite_unless_told(tmp_path):
    """A second simulation must not silently replace sessions someone may already have ingested."""
    out = tmp_path / "raw"
    small_design = ["--set", "simulate.plant.model=st", "--set", "simulate.design.obstacle_speeds_kmh=[30]", "--set", "simulate.design.curve_radii_m=[30]"]
    command = [*small_design, "simulate-sessions", "--out", str(out), "--drivers", "1", "--seed", "5"]
    runner = CliRunner()

    first = runner.invoke(main, command)
    assert first.exit_code == 0, first.output
    folders = sorted(p.name for p in out.iterdir())
    assert folders == ["sim5-obstacle", "sim5-turning"]
    assert "CommonRoad st model" in (out / "sim5-turning" / "session.toml").read_text()
    assert sorted(p.name for p in (out / "sim5-obstacle" / "runs").iterdir()) == ["r001.csv"]
    written = tree(out)
    stamps = {p: p.stat().st_mtime_ns for p in out.rglob("*")}

    again = runner.invoke(main, command)
    assert again.exit_code == 2
    assert str(out / "sim5-turning") in again.output and "--replace" in again.output
    assert tree(out) == written and {p: p.stat().st_mtime_ns for p in out.rglob("*")} == stamps

    (out / "sim5-turning" / "stale.txt").write_text("from before the replace")
    replaced = runner.invoke(main, [*command, "--replace"])
    assert replaced.exit_code == 0, replaced.output
    assert not (out / "sim5-turning" / "stale.txt").exists()
    assert tree(out) == written  # same seed, same files
    assert [p.name for p in out.iterdir() if p.name.startswith(".")] == []
