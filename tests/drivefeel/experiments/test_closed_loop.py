"""The closed loop (planner, tracker, plant) on every bundled scenario, random layouts, an
infeasible wall, CommonRoad files and the ``drivefeel simulate`` command.

The loops run on the single-track plant (the fast option); one runs on the multi-body plant,
the default. The planner's own-model tests are in ``test_mpc_planner.py``.
"""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pandas as pd
import pytest
import shapely
from click.testing import CliRunner
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from drivefeel.cli import main
from drivefeel.experiments.closedloop import (
    HORIZON_STATES,
    LANE_KEEPING_BRAKE,
    PAST_SIGNALS,
    STOPPED,
    _Safety,
    densified_plan,
    executed_peaks,
    format_summary,
    path_indices,
    resolve_scenario,
    run_closed_loop,
    stitched_state,
)
from drivefeel.experiments.settings import LoopSettings
from foundation.catalog import Store
from models import export
from models.classifiers import CLASSIFIERS
from planner import prediction
from planner.mpc_planner import PEAK_INDICES, PathPlanner
from planner.scenario import (
    StaticObstacle,
    bundled,
    load_bundled,
)
from planner.settings import PlannerSettings
from schemas.signals import INDEX_COLUMNS
from tests.support import COMMONROAD, labelled_indices
from vehicle.conditioning import Conditioning, conditioned
from vehicle.indices import (
    Aggregates,
    DerivativeFilter,
    running_indices,
    settled_samples,
    with_sample_indices,
)
from vehicle.params import vehicle
from vehicle.plant import PlantSettings

CAR = vehicle()
FAST = LoopSettings(plant=PlantSettings(model="st"))
needs_commonroad = pytest.mark.skipif(not COMMONROAD.is_dir(), reason=f"the shared CommonRoad scenarios are not at {COMMONROAD}")


# every bundled scenario with an obstacle to avoid, straight and curved
AVOIDING = [p.stem for p in bundled() if load_bundled(p.stem).obstacles]


@pytest.fixture(scope="module", params=AVOIDING)
def loop(request):
    scenario = load_bundled(request.param)
    return scenario, run_closed_loop(scenario, CAR, settings=FAST)


def test_no_collision_road_edge_never_crossed_and_back_in_the_original_lane(loop):
    scenario, result = loop
    s = result.summary
    assert s["status"] == "completed" and s["fallbacks"] == 0, result.fallbacks
    assert not s["collision"] and s["min_clearance_m"] > 0.3
    assert not s["left_road"] and s["min_road_margin_m"] > 0.0
    assert s["back_in_lane_s"] is not None and s["back_in_lane_s"] > 0.0  # it left the lane and came back
    assert abs(s["final_lateral_offset_m"]) < 0.3


def test_steering_starts_no_later_than_the_larger_last_point_to_steer(loop):
    scenario, result = loop
    s = result.summary
    larger = max(s["psychological_last_point_m"], s["physical_last_point_m"])
    assert s["steering_onset_m"] >= larger


def test_the_log_holds_states_inputs_horizons_and_solver_reports(loop):
    scenario, result = loop
    log, horizons = result.log, result.horizons
    assert np.allclose(np.diff(log["t_s"]), FAST.tracker.dt_s)
    for column in ("x_m", "y_m", "psi_rad", "vx_mps", "ay_mps2", "yaw_rate_radps", "steer_rad", "steer_cmd_rad", "lateral_jerk_mps3", "mode", "plan_status", "plan_iterations", "plan_solve_s", "tracker_status"):
        assert column in log.columns
    planned = log["plan_solve_s"].notna()
    per_plan = round(FAST.planner_period_s / FAST.tracker.dt_s)
    assert planned.sum() == horizons["plan"].nunique() == len(range(0, len(log), per_plan))
    assert (horizons.groupby("plan").size() == FAST.planner.horizon_steps + 1).all()
    assert horizons["accepted"].all()
    # a plan starts from the state measured when it was made, or, stitched, from the plan in
    # force's own state then, within the stitching distances of the measured one
    first = horizons[horizons["k"] == 0].reset_index(drop=True)
    measured = log.loc[planned].reset_index(drop=True)
    assert np.array_equal(first["t_s"], measured["t_s"])
    assert np.array_equal(first["stitched"], measured["plan_stitched"] == 1)
    assert not first["stitched"].iloc[0] and first["stitched"].any()
    fresh = ~first["stitched"]
    assert np.allclose(first.loc[fresh, ["x_m", "y_m", "psi_rad"]], measured.loc[fresh, ["x_m", "y_m", "psi_rad"]])
    offset = first[["x_m", "y_m"]].to_numpy() - measured[["x_m", "y_m"]].to_numpy()
    heading = first["psi_rad"].to_numpy()
    across = -offset[:, 0] * np.sin(heading) + offset[:, 1] * np.cos(heading)
    along = offset[:, 0] * np.cos(heading) + offset[:, 1] * np.sin(heading)
    stitched = first["stitched"].to_numpy()
    assert (np.abs(across[stitched]) <= FAST.stitch_lateral_m).all() and (np.abs(along[stitched]) <= FAST.stitch_longitudinal_m).all()
    assert result.summary["plans_stitched"] == int(stitched.sum())


def test_the_summary_fits_one_screen(loop):
    scenario, result = loop
    text = format_summary(result.summary)
    assert len(text.splitlines()) <= 12 and scenario.name in text and "collision          no" in text


def test_the_multi_body_plant_the_default_avoids_too():
    scenario = load_bundled("single_obstacle_60kmh")
    s = run_closed_loop(scenario, CAR).summary
    assert s["settings"]["plant"]["model"] == "mb"
    assert not s["collision"] and not s["left_road"] and s["back_in_lane_s"] is not None
    assert s["steering_onset_m"] >= max(s["psychological_last_point_m"], s["physical_last_point_m"])


@pytest.mark.parametrize("source", [*(path.stem for path in bundled()), "ZAM_Over-1_1.xml", "ZAM_Tutorial-1_2_T-1.xml"])
def test_the_road_end_is_where_the_lane_polyline_ends(source):
    """``_Safety.before_the_end`` projects with the planner's frame, not onto the lane's polyline:
    on every bundled and shared road the two agree on points around the road's end and across
    it, but within 1 cm of the threshold."""
    if source.endswith(".xml"):
        if not COMMONROAD.is_dir():
            pytest.skip(f"the shared CommonRoad scenarios are not at {COMMONROAD}")
        scenario = resolve_scenario(str(COMMONROAD / source))
    else:
        scenario = load_bundled(source)
    frame, line, safety = scenario.frame, scenario.ego_lane.centre_line, _Safety(scenario, CAR)
    s, d = np.meshgrid(np.linspace(frame.length_m - 8.0, frame.length_m + 3.0, 111), np.linspace(-4.0, 4.0, 9))
    x, y = frame.to_cartesian(s.ravel(), d.ravel())
    threshold = line.length - np.hypot(CAR.length_m, CAR.width_m) / 2
    along = shapely.line_locate_point(line, shapely.points(x, y))
    clear = np.abs(along - threshold) > 0.01
    assert clear.sum() > 0.9 * clear.size
    np.testing.assert_array_equal(safety.before_the_end(x, y)[clear], (along < threshold)[clear])


def test_a_wall_across_the_road_ends_in_the_braking_fallback_not_an_exception():
    base = load_bundled("single_obstacle_30kmh")
    road = base.road
    right, left = road.right_edge_xy_m[0][1], road.left_edge_xy_m[0][1]
    wall = StaticObstacle(x_m=55.0, y_m=(right + left) / 2, length_m=1.0, width_m=left - right, name="wall")
    result = run_closed_loop(dataclasses.replace(base, name="wall", obstacles=(wall,)), CAR, settings=FAST)
    s = result.summary
    assert s["status"] == STOPPED
    assert result.fallbacks["fallback"].iloc[-1] == LANE_KEEPING_BRAKE
    assert result.fallbacks["reason"].str.contains("wall").any()
    assert not s["collision"] and s["min_clearance_m"] > 0.0
    assert result.log["vx_mps"].iloc[-1] <= FAST.stop_speed_mps
    assert (result.log.loc[result.log["mode"] == LANE_KEEPING_BRAKE, "brake_mps2"] >= FAST.comfortable_brake_mps2).all()


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@example(speed_kmh=60.0, x_m=57.5, y_m=0.0, length_m=2.0, width_m=2.0, second=30.0)  # fatrop stalled here; IPOPT rescues it
@example(speed_kmh=60.0, x_m=62.0, y_m=0.4375, length_m=4.25, width_m=1.625, second=33.0)  # a turned corner past the road's end read as leaving the road
@given(
    speed_kmh=st.sampled_from([30.0, 60.0]),
    x_m=st.floats(45.0, 70.0),
    y_m=st.floats(-0.6, 0.6),
    length_m=st.floats(2.0, 5.0),
    width_m=st.floats(1.0, 2.0),
    second=st.one_of(st.none(), st.floats(30.0, 45.0)),
)
def test_random_layouts_with_a_gap_never_crash_and_never_collide(speed_kmh, x_m, y_m, length_m, width_m, second):
    """One obstacle in the ego's lane (the other lane free beside it), and maybe a second in the
    other lane far enough behind it to come back in between."""
    base = load_bundled("single_obstacle_30kmh")
    obstacles = [StaticObstacle(x_m=x_m, y_m=y_m, length_m=length_m, width_m=width_m, name="first")]
    if second is not None:
        obstacles.append(StaticObstacle(x_m=x_m + second, y_m=3.5, length_m=4.0, width_m=1.8, name="second"))
    speed = speed_kmh / 3.6
    duration = (obstacles[-1].x_m + 30.0) / speed
    scenario = dataclasses.replace(base, obstacles=tuple(obstacles), ego=dataclasses.replace(base.ego, speed_mps=speed), duration_s=min(duration, 14.0))
    result = run_closed_loop(scenario, CAR, settings=FAST)
    assert not result.summary["collision"], (result.summary, result.fallbacks)


def test_a_confidence_model_enters_the_planner_and_the_loop_still_avoids():
    X, y = labelled_indices()
    model = export.load(export.document(CLASSIFIERS["minimum_risk_bayes"]().fit(X, y), "minimum_risk_bayes"))
    scenario = load_bundled("single_obstacle_30kmh")
    result = run_closed_loop(scenario, CAR, model, FAST)
    without = run_closed_loop(scenario, CAR, settings=FAST)
    assert result.summary["status"] == "completed" and result.summary["fallbacks"] == 0, result.fallbacks
    assert not result.summary["collision"] and not result.summary["left_road"]
    assert not np.allclose(result.log["y_m"], without.log["y_m"], atol=1e-3)  # the term changes the path


def test_a_replan_starts_from_the_plan_in_force_while_the_car_is_within_the_stitching_distances():
    times = np.array([0.0, 0.1, 0.2, 0.6])
    plan = np.column_stack([times * 10.0, times, np.full(4, 0.1), np.zeros(4), np.full(4, 0.05), np.full(4, 0.02)])
    planned = stitched_state(plan, times, 0.15, np.array([1.5, 0.1, 0.1, 0.0, 0.05, 0.02]), FAST)
    assert np.allclose(planned, [1.5, 0.15, 0.1, 0.0, 0.05, 0.02])  # the plan's own state at 0.15 s
    measured = np.array([1.5, 0.15 + 0.6, 0.1, 0.0, 0.0, 0.0])  # 0.6 m across: beyond 0.5 m
    assert stitched_state(plan, times, 0.15, measured, FAST) is measured
    behind = np.array([1.5 - 3.0, 0.15, 0.1, 0.0, 0.0, 0.0])  # 3 m along: beyond 2.5 m
    assert stitched_state(plan, times, 0.15, behind, FAST) is behind
    near = np.array([1.5, 0.15, 0.1, 0.0, 0.0, 0.0])
    assert stitched_state(plan, times, 0.7, near, FAST) is near  # past the plan's end
    off = dataclasses.replace(FAST, stitch_lateral_m=0.0)
    assert stitched_state(plan, times, 0.15, near + [0.0, 1e-3, 0, 0, 0, 0], off) is not planned


def test_planner_b_at_10_kmh_stays_on_the_road_and_executes_its_plans_unwinding(fixture_champion):
    """Planned from the measured state, each plan's steering unwind was postponed period after
    period (the tracker executes a tenth of it before the next plan starts from the unwound state)
    and planner B drove off the road at 10 km/h; stitched, the plans hold."""
    result = run_closed_loop(load_bundled("single_obstacle_10kmh"), CAR, fixture_champion, FAST)
    summary = result.summary
    assert summary["status"] == "completed" and not summary["collision"] and not summary["left_road"], summary
    assert summary["fallbacks"] == 0 and summary["plans_stitched"] > summary["planner_solves"] / 2
    # the car goes no further across than the plans made while it steered out said it would
    log, horizons = result.log, result.horizons
    out = log.loc[log["y_m"].idxmax(), "t_s"]
    earlier = horizons[(horizons["t_s"] <= out - 1.0) & (horizons["t_s"] >= out - 3.0)]
    assert log["y_m"].max() <= earlier.groupby("plan")["y_m"].max().max() + 0.1


@needs_commonroad
def test_a_straight_commonroad_road_in_its_global_frame_runs():
    tutorial = resolve_scenario(str(COMMONROAD / "ZAM_Tutorial-1_2_T-1.xml"))
    s = run_closed_loop(dataclasses.replace(tutorial, duration_s=3.0), CAR, settings=FAST).summary
    assert s["status"] == "completed" and not s["collision"] and not s["left_road"]


def turned(points, angle: float):
    c, s = np.cos(angle), np.sin(angle)
    return tuple((c * x - s * y, s * x + c * y) for x, y in np.asarray(points).tolist())


def test_a_road_turned_in_the_plane_is_driven_the_same_way_turned():
    """The planner plans along the road, not along x: the same scenario turned by 0.6 rad gives
    the same path, turned, to a centimetre."""
    base = dataclasses.replace(load_bundled("single_obstacle_30kmh"), duration_s=8.0)
    angle = 0.6
    road = dataclasses.replace(
        base.road,
        lanes=tuple(dataclasses.replace(lane, centre_xy_m=turned(lane.centre_xy_m, angle)) for lane in base.road.lanes),
        right_edge_xy_m=turned(base.road.right_edge_xy_m, angle),
        left_edge_xy_m=turned(base.road.left_edge_xy_m, angle),
    )
    (o,) = base.obstacles
    ((ox, oy),) = turned([(o.x_m, o.y_m)], angle)
    ((ex, ey),) = turned([(base.ego.x_m, base.ego.y_m)], angle)
    moved = dataclasses.replace(base, road=road, obstacles=(dataclasses.replace(o, x_m=ox, y_m=oy, psi_rad=angle),), ego=dataclasses.replace(base.ego, x_m=ex, y_m=ey, psi_rad=angle))
    straight, rotated = (run_closed_loop(s, CAR, settings=FAST).log for s in (base, moved))
    back = np.array(turned(np.column_stack([rotated["x_m"], rotated["y_m"]]), -angle))
    assert len(straight) == len(rotated)
    assert np.abs(back[:, 1] - straight["y_m"]).max() < 0.01 and np.abs(back[:, 0] - straight["x_m"]).max() < 0.01
    assert straight["y_m"].max() > 2.0  # it did avoid


@pytest.mark.parametrize("name", [p.stem for p in bundled() if not load_bundled(p.stem).obstacles])
def test_an_empty_curve_is_driven_in_its_lane_at_the_steady_state_the_curve_calls_for(name):
    scenario = load_bundled(name)
    result = run_closed_loop(scenario, CAR, settings=FAST)
    s = result.summary
    assert s["status"] == "completed" and s["fallbacks"] == 0 and not s["left_road"] and s["back_in_lane_s"] == 0.0, s
    offset = scenario.ego_lane.lateral_offset_m(result.log["x_m"].to_numpy(), result.log["y_m"].to_numpy())
    assert np.abs(offset).max() < 0.3 and abs(s["final_lateral_offset_m"]) < 0.05
    # on the arc the car holds the lateral acceleration the radius and speed call for
    speed = scenario.ego.speed_mps
    assert s["max_abs_ay_mps2"] == pytest.approx(speed**2 * scenario.road.reference.max_curvature_1pm(0.0), rel=0.1)


def test_simulate_command_writes_the_log_and_summary(tmp_path):
    result = CliRunner().invoke(main, ["simulate", "single_obstacle_80kmh", "--plant", "st", "--out", str(tmp_path)])
    assert result.exit_code == 0, result.output
    assert "collision          no" in result.output and "steering onset" in result.output
    folder = tmp_path / "single_obstacle_80kmh"
    summary = json.loads((folder / "summary.json").read_text())
    assert summary["collision"] is False and summary["provenance"]["plant"] == "st"
    log = pd.read_parquet(folder / "log.parquet")
    assert len(log) == round(summary["duration_s"] / FAST.tracker.dt_s) + 1
    assert pd.read_parquet(folder / "horizons.parquet")["plan"].nunique() == summary["planner_solves"]
    assert (folder / "solution.xml").is_file()  # the driven trajectory as a CommonRoad solution
    assert not list(folder.glob(".*"))  # no temporary files left


def test_simulate_command_refuses_bad_input_with_a_message(tmp_path):
    runner = CliRunner()
    unknown = runner.invoke(main, ["simulate", "no_such_scenario", "--out", str(tmp_path)])
    assert unknown.exit_code == 2 and "no_such_scenario" in unknown.output and "Traceback" not in unknown.output
    bad_model = tmp_path / "model.json"
    bad_model.write_text("{}")
    refused = runner.invoke(main, ["simulate", "single_obstacle_30kmh", "--model", str(bad_model), "--out", str(tmp_path)])
    assert refused.exit_code == 2 and "model.json" in refused.output
    assert not (tmp_path / "single_obstacle_30kmh").exists()


# --------------------------------------------------------------------------- one definition of the model's input


def test_the_planner_side_aggregate_of_a_recorded_run_at_its_end_is_the_run_s_training_row(demo_store):
    """What the closed loop hands the planner as the executed past (:func:`executed_peaks`), taken
    over a whole recorded run, is that run's row of runs.parquet: the same aggregates, the same
    differentiator. The epigraph carries these peaks exactly (no smooth maximum), so the only
    difference allowed is rounding. The store's samples are conditioned already (the low-pass),
    so they are read without conditioning them again."""
    as_stored = Conditioning(low_pass=False)
    runs = pd.read_parquet(demo_store.runs)
    samples = pd.read_parquet(Store(demo_store.path).samples_dir)
    for (session, run_id), run in list(samples.groupby(["session_id", "run_id"], sort=False))[::7]:
        row = runs[(runs["session_id"] == session) & (runs["run_id"] == run_id)].iloc[0]
        rows = run[list(PAST_SIGNALS)].to_numpy()
        peaks = executed_peaks(rows, PEAK_INDICES, Aggregates(), finished=True, conditioning=as_stored)
        assert peaks == pytest.approx(row[list(PEAK_INDICES)].to_numpy(dtype=float), rel=1e-9, abs=1e-12), (session, run_id)
        # while the run goes on, the past read at each sample is the finished run's running peak
        # over the settled samples: never more than the finished run's, equal up to them
        finished = running_indices(path_indices(run.reset_index(drop=True), as_stored), Aggregates())
        for k in (len(rows) // 3, len(rows) // 2, len(rows) - 1):
            so_far = executed_peaks(rows[: k + 1], PEAK_INDICES, Aggregates(), conditioning=as_stored)
            settled = settled_samples(k + 1, float(np.median(np.diff(run['t_s']))), DerivativeFilter())
            for j, name in enumerate(PEAK_INDICES):
                last = k if name in ("ay_mps2", "yaw_rate_radps") else settled - 1
                assert so_far[j] == pytest.approx(finished[name].iloc[last], rel=1e-9, abs=1e-12), (session, run_id, name, k)


def test_an_executed_path_s_indices_are_the_ingestion_s_conditioned_indices_of_its_signals():
    """The plant's raw signals go through the ingestion's conditioning and differentiator, as a
    run log does, so the planner and the evaluation read the features the classifier learnt."""
    log = run_closed_loop(load_bundled("single_obstacle_30kmh"), CAR, settings=FAST).log
    raw = log[["t_s", "vx_mps", "ay_mps2", "yaw_rate_radps"]].assign(interpolated=False)
    ingested = with_sample_indices(conditioned(raw, Conditioning()), DerivativeFilter())
    indices = path_indices(log)
    assert np.allclose(indices.to_numpy(), ingested[list(INDEX_COLUMNS)].to_numpy(), rtol=0.0, atol=1e-12)
    unfiltered = path_indices(log, Conditioning(low_pass=False))
    assert not np.allclose(indices["lateral_jerk_mps3"], unfiltered["lateral_jerk_mps3"], atol=1e-3)


def test_the_epigraph_carries_the_manoeuvre_s_peak_from_the_executed_past_through_the_horizon(fixture_champion):
    scenario = load_bundled("single_obstacle_60kmh")
    planner = PathPlanner(scenario, CAR, fixture_champion, PlannerSettings())
    assert planner.uses_confidence
    state = np.array([scenario.ego.x_m, scenario.ego.y_m, 0.0, 0.0, 0.0, 0.0])
    out = prediction.outputs(CAR)
    for past in (np.zeros(4), np.array([3.0, 0.3, 6.0, 1.0])):
        plan = planner.plan(state, past)
        assert plan.success, plan.status
        inputs = np.append(plan.inputs, 0.0)
        predicted = np.array([np.array(out(x, u, planner.speed_mps)[0]).ravel()[1:] for x, u in zip(plan.states, inputs)])
        peak_of_manoeuvre = np.maximum(past, np.abs(predicted).max(axis=0))
        # the constraints hold it at or above the manoeuvre's peak, the cost (tightened where the
        # envelope is flat) at it: the planner rates the peak itself, within the solver's tolerance
        assert plan.peaks == pytest.approx(peak_of_manoeuvre, abs=1e-4), (plan.peaks, peak_of_manoeuvre)


def test_planner_a_has_no_epigraph_and_a_model_aggregating_a_lateral_index_otherwise_is_refused(fixture_champion):
    scenario = load_bundled("single_obstacle_30kmh")
    assert not PathPlanner(dataclasses.replace(scenario, weights=dataclasses.replace(scenario.weights, R=0.0)), CAR, fixture_champion).uses_confidence
    rms = dataclasses.replace(fixture_champion, aggregates=Aggregates(ay_mps2="rms"))
    with pytest.raises(ValueError, match="ay_mps2 as rms"):
        PathPlanner(scenario, CAR, rms)


def test_the_plan_check_sees_an_obstacle_between_two_of_the_plans_points():
    """On the coarse steps at 80 km/h a plan's points are 5.5 m apart, more than the car's length:
    a post between two of its footprints must still refuse the plan, and the same plan clear of
    it pass."""
    base = load_bundled("single_obstacle_80kmh")
    t = np.arange(12) * 0.25
    states = np.zeros((t.size, len(HORIZON_STATES)))
    states[:, 0] = 22.0 * t
    post = StaticObstacle(x_m=(states[0, 0] + states[1, 0]) / 2, y_m=0.0, length_m=0.3, width_m=0.3, name="post")
    assert 22.0 * 0.25 - CAR.length_m > post.length_m  # the post fits between the points' footprints
    assert _Safety(dataclasses.replace(base, obstacles=(post,)), CAR).unsafe(states, t) == "the plan runs into post"
    aside = dataclasses.replace(post, y_m=CAR.width_m / 2 + 0.3)
    assert _Safety(dataclasses.replace(base, obstacles=(aside,)), CAR).unsafe(states, t) == ""


def test_a_densified_plan_stays_on_its_arc_between_the_points():
    """Points 5 m apart on a 30 m radius: their chords cut 0.1 m inside the arc, the splines
    through them stay within a few millimetres of it."""
    radius_m, t = 30.0, np.arange(10) * 0.25
    angle = 20.0 * t / radius_m
    states = np.zeros((t.size, len(HORIZON_STATES)))
    states[:, 0], states[:, 1], states[:, 2] = radius_m * np.sin(angle), radius_m * (1 - np.cos(angle)), angle
    x, y, psi, times = densified_plan(states, t, 0.5)
    assert np.hypot(np.diff(x), np.diff(y)).max() <= 0.5 * 1.001 and times[0] == t[0] and times[-1] == t[-1]
    assert np.abs(np.hypot(x, y - radius_m) - radius_m).max() < 5e-3
    np.testing.assert_allclose(psi, 20.0 * times / radius_m, atol=1e-12)
