"""The evaluation recording: a real (tiny) paper suite, recorded and read back with the SDK's reader.

The suite runs A, B and the double obstacle on the single-track plant (about 10 s); every value
read back is compared with the folder's own files, the heat map with the planner's fields and the
judges with :mod:`drivefeel.experiments.judges`. A real ``drivefeel simulate`` folder of a curved
scenario with an oncoming car checks the curved road and the moving boxes.
"""

from __future__ import annotations

import dataclasses
import json
import shutil

import numpy as np
import pandas as pd
import pytest
import rerun as rr

from drivefeel.experiments.closedloop import run_closed_loop, write_run
from drivefeel.experiments.judges import (
    NUPLAN_COMFORT,
    SETTLED_OFFSET_M,
    nuplan_signals,
)
from drivefeel.experiments.suite import write_suite
from drivefeel.review.evaluation import (
    LIMITS,
    RUN_RGB,
    SIGNALS,
    evaluation_blueprint,
    field_rgb,
    load_evaluation,
    record_evaluation,
)
from drivefeel.review.recording import (
    LABEL_RGB,
    LATERAL_SCALE,
    PANEL_ASPECT,
    VIEW_FOV_Y_RAD,
    ReviewError,
)
from planner import fields
from planner.scenario import Weights, load_bundled
from schemas.labels import POINT_CATEGORIES
from tests import rrd
from tests.support import fast_loop, views_of
from vehicle.params import vehicle

CAR = vehicle()


def f32(values) -> np.ndarray:
    return np.asarray(values, float).astype(np.float32)


@pytest.fixture(scope="module")
def folder(tmp_path_factory, tiny_suite):
    """The shared ``tiny_suite`` (the fixture champion's), written as `drivefeel evaluate` writes it."""
    out = tmp_path_factory.mktemp("evaluation") / "paper"
    write_suite(tiny_suite, out, {"suite": "paper", "vehicle": CAR.name, "model": {"source": "fixture.json", "classifier": "minimum_risk_bayes", "sha256": "0" * 64}})
    return out


@pytest.fixture(scope="module")
def summary(folder) -> dict:
    return json.loads((folder / "summary.json").read_text())


@pytest.fixture(scope="module")
def recording(folder):
    return record_evaluation(folder)


def log_of(folder, run) -> pd.DataFrame:
    return pd.read_parquet(folder / "logs" / f"{run}.parquet")


def scenario_of(summary, run):
    entry = summary["scenarios"][run]
    return dataclasses.replace(load_bundled(entry["scenario"]), weights=Weights(**entry["weights"]))


def past_cm(log, scenario) -> np.ndarray:
    """The car's front past the first obstacle's near face, cm, worked out here on the straight road: x along it."""
    first = min(scenario.obstacles, key=lambda o: o.x_m)
    return np.round((log["x_m"].to_numpy() + CAR.length_m / 2 - (first.x_m - first.length_m / 2)) * 100)


def test_the_recording_is_written_beside_the_folder_with_the_layouts_entities(folder, summary, recording):
    assert recording == folder / "recording.rrd" and rrd.verify(recording).returncode == 0
    found = rrd.archetypes(recording)
    assert "TextDocument" in found["/evaluation/info"]
    assert list(summary["scenarios"]) == ["A", "B", "double_obstacle"]
    for run in summary["scenarios"]:
        scene = {"/scene/road": "LineStrips3D", "/scene/lanes": "LineStrips3D", "/scene/obstacles": "Boxes3D", "/last_points": "Points3D", "/path": "LineStrips3D", "/car": "Boxes3D", "/horizon": "LineStrips3D"}
        expected = scene | {"": "ViewCoordinates", "/path_points": "Points3D", "/judges/lateral_offset_m": "Scalars", "/judges/settled": "Scalars", "/markers/psychological": "Scalars", "/markers/physical": "Scalars"}
        expected |= {f"/signals/{c}": "Scalars" for c in SIGNALS} | {f"/limits/{c}": "Scalars" for c in LIMITS} | {f"/judges/{c.name}": "Scalars" for c in NUPLAN_COMFORT}
        for suffix, archetype in expected.items():
            assert archetype in found[f"/runs/{run}{suffix}"], (run, suffix)
        for suffix, archetype in scene.items():  # straight roads: the scene again, stretched across
            assert archetype in found[f"/lateral_x5/runs/{run}{suffix}"], (run, suffix)
        assert "/scene/field" not in {e.removeprefix(f"/runs/{run}") for e in found}
    assert {e for e in found if e.startswith("/fields/")} == {"/fields/single_obstacle_30kmh_S50_L10", "/fields/double_obstacle_30kmh_S20_L10"}  # A's and B's scene and weights S, L are one
    assert {e for e in found if e.startswith("/comfort_limits/")} == {f"/comfort_limits/{c.name}" for c in NUPLAN_COMFORT}
    assert "Transform3D" in found["/lateral_x5"]


def test_the_stretched_scene_is_the_scene_scaled_across_by_its_transform(static, temporal, summary):
    assert [[1.0, LATERAL_SCALE, 1.0]] in rrd.column(static, "/lateral_x5", "Transform3D:scale")
    for run in summary["scenarios"]:
        for part in ("scene/road", "scene/obstacles", "path"):
            assert rrd.Rows(static[f"/lateral_x5/runs/{run}/{part}"]) == rrd.Rows(static[f"/runs/{run}/{part}"])
        plans = temporal[f"/runs/{run}/horizon"].column("time").to_pylist()
        assert temporal[f"/lateral_x5/runs/{run}/car"].column("time").to_pylist() == plans  # the stretched car at the planner's rate


def test_the_info_document_is_the_report(folder, static):
    assert rrd.column(static, "/evaluation/info", "TextDocument:text")[0] == [(folder / "report.md").read_text()]
    assert rrd.column(static, "/evaluation/info", "TextDocument:media_type")[0] == ["text/markdown"]


def test_each_signal_is_the_logs_column_row_for_row_and_solve_times_only_where_the_planner_solved(folder, summary, temporal, static):
    for run in summary["scenarios"]:
        log = log_of(folder, run)
        for column in SIGNALS:
            t, values = rrd.scalars(temporal, f"/runs/{run}/signals/{column}")
            if column == "plan_solve_ms":
                solved = log[log["plan_solve_s"].notna()]
                assert 0 < len(t) == len(solved) < len(log)
                np.testing.assert_allclose(t, solved["t_s"], atol=1e-9)
                np.testing.assert_array_equal(values, solved["plan_solve_s"].to_numpy() * 1e3)
            else:
                assert len(t) == len(log)
                np.testing.assert_allclose(t, log["t_s"], atol=1e-9)
                np.testing.assert_array_equal(values, log[column].to_numpy())
            assert rrd.column(static, f"/runs/{run}/signals/{column}", "SeriesLines:names")[0] == [f"{run} {SIGNALS[column]}"]


def test_every_signal_is_also_on_the_distance_past_the_first_obstacle(folder, summary, temporal):
    for run in summary["scenarios"]:
        log, scenario = log_of(folder, run), scenario_of(summary, run)
        for column in ("ay_mps2", "steer_rad"):
            table = temporal[f"/runs/{run}/signals/{column}"]
            np.testing.assert_allclose(table.column("past_obstacle_cm").to_numpy(), past_cm(log, scenario), atol=1)  # the lane's spline frame, to rounding
        assert temporal[f"/runs/{run}/car"].column("past_obstacle_cm").to_numpy()[0] < 0 < temporal[f"/runs/{run}/car"].column("past_obstacle_cm").to_numpy()[-1]


def test_a_is_blue_and_b_orange_in_every_signal_and_path(summary, static):
    for run, rgb in RUN_RGB.items():
        for column in SIGNALS:
            assert rrd.column(static, f"/runs/{run}/signals/{column}", "SeriesLines:colors")[0] == rrd.packed(rgb)
        assert rrd.column(static, f"/runs/{run}/path", "LineStrips3D:colors")[0] == rrd.packed(rgb)


def test_the_judges_are_nuplans_signals_with_their_bounds_and_the_settling_time(folder, summary, temporal, static):
    times = np.concatenate([log_of(folder, run)["t_s"].to_numpy()[[0, -1]] for run in summary["scenarios"]])
    for check in NUPLAN_COMFORT:
        table = temporal[f"/comfort_limits/{check.name}"]
        np.testing.assert_allclose(table.column("time").cast("int64").to_numpy() / 1e9, [times.min(), times.max()], atol=1e-9)
        assert rrd.column(temporal, f"/comfort_limits/{check.name}", "Scalars:scalars") == [[check.high, check.low]] * 2
    assert rrd.column(temporal, "/settling_limits/lateral_offset_m", "Scalars:scalars") == [[SETTLED_OFFSET_M, -SETTLED_OFFSET_M]] * 2
    for run in summary["scenarios"]:
        log, judged = log_of(folder, run), nuplan_signals(log_of(folder, run))
        for check in NUPLAN_COMFORT:
            t, values = rrd.scalars(temporal, f"/runs/{run}/judges/{check.name}")
            np.testing.assert_allclose(t, judged["t_s"], atol=1e-9)
            np.testing.assert_array_equal(values, judged[check.name].to_numpy())
        t, offset = rrd.scalars(temporal, f"/runs/{run}/judges/lateral_offset_m")
        np.testing.assert_allclose(offset, log["y_m"] - scenario_of(summary, run).ego_lane.centre_xy_m[0][1], atol=1e-9)  # straight lanes: y off the centre
        settling_s = summary["runs"][run]["judges"]["settling_s"]
        t, _ = rrd.scalars(temporal, f"/runs/{run}/judges/settled")
        assert settling_s is not None and t == pytest.approx([log["t_s"].iloc[0] + settling_s], abs=1e-9)
    (text,) = rrd.column(static, "/groups/A_vs_B_single_obstacle_30kmh/judges", "TextDocument:text")[0]
    for run in ("A", "B"):
        onset = summary["runs"][run]["judges"]["manoeuvre_onset_m"]
        assert f"| {run} | " in text and f"{onset:.2f}" in text


def test_the_last_points_to_steer_are_the_summarys_on_the_distance_and_on_the_lane(summary, temporal, static):
    for run in summary["scenarios"]:
        scenario = scenario_of(summary, run)
        first = min(scenario.obstacles, key=lambda o: o.x_m)
        points = []
        for point in ("psychological", "physical"):
            metres = summary["runs"][run][f"{point}_last_point_m"]
            table = temporal[f"/runs/{run}/markers/{point}"]
            assert table.column("past_obstacle_cm").to_pylist() == [round(-metres * 100)] and "time" not in table.column_names
            points.append((first.x_m - first.length_m / 2 - metres, scenario.ego_lane.centre_xy_m[0][1]))
        np.testing.assert_allclose(f32(rrd.column(static, f"/runs/{run}/last_points", "Points3D:positions")[0])[:, :2], f32(points), atol=1e-3)


def test_the_limits_are_the_planners_and_the_vehicles_as_plus_and_minus_at_the_first_and_last_time(folder, summary, temporal):
    planner = summary["settings"]["loop"]["planner"]
    expected = {"ay_mps2": planner["max_lateral_acceleration_mps2"], "yaw_rate_radps": planner["max_yaw_rate_radps"], "sideslip_rad": planner["max_sideslip_rad"], "steer_rad": CAR.max_steer_rad}
    for run in summary["scenarios"]:
        log = log_of(folder, run)
        for column, limit in expected.items():
            table = temporal[f"/runs/{run}/limits/{column}"]
            np.testing.assert_allclose(table.column("time").cast("int64").to_numpy() / 1e9, [log["t_s"].iloc[0], log["t_s"].iloc[-1]], atol=1e-9)
            assert rrd.column(temporal, f"/runs/{run}/limits/{column}", "Scalars:scalars") == [[limit, -limit]] * 2


def test_the_path_and_its_points_are_the_executed_positions_coloured_by_label(folder, summary, static):
    for run in summary["scenarios"]:
        log = log_of(folder, run)
        xyz = f32(np.column_stack([log["x_m"], log["y_m"], np.zeros(len(log))]))
        (strip,) = rrd.column(static, f"/runs/{run}/path", "LineStrips3D:strips")[0]
        np.testing.assert_array_equal(f32(strip), xyz)
        points = rrd.column(static, f"/runs/{run}/path_points", "Points3D:positions")[0]
        assert len(points) == len(log)
        np.testing.assert_array_equal(f32(points), xyz)
        colours = rrd.column(static, f"/runs/{run}/path_points", "Points3D:colors")[0]
        if run in ("A", "B"):
            assert colours == rrd.packed([LABEL_RGB[label] for label in log["label"]])
        else:
            assert "label" not in log.columns and len(set(colours)) == 1 and colours[0] not in rrd.packed(list(LABEL_RGB.values()))


def test_the_cars_footprint_follows_the_log_on_time(folder, summary, temporal):
    for run in summary["scenarios"]:
        log = log_of(folder, run)
        table = temporal[f"/runs/{run}/car"]
        assert table.num_rows == len(log)
        np.testing.assert_allclose(table.column("time").cast("int64").to_numpy() / 1e9, log["t_s"], atol=1e-9)
        centres = f32([row[0] for row in rrd.column(temporal, f"/runs/{run}/car", "Boxes3D:centers")])
        np.testing.assert_array_equal(centres[:, :2], f32(log[["x_m", "y_m"]]))
        quaternions = np.array([row[0] for row in rrd.column(temporal, f"/runs/{run}/car", "Boxes3D:quaternions")])
        np.testing.assert_allclose(quaternions, np.column_stack([np.zeros((len(log), 2)), np.sin(log["psi_rad"] / 2), np.cos(log["psi_rad"] / 2)]), atol=1e-7)
        half_sizes = np.array([row[0] for row in rrd.column(temporal, f"/runs/{run}/car", "Boxes3D:half_sizes")])
        np.testing.assert_allclose(half_sizes[:, :2], np.tile([CAR.length_m / 2, CAR.width_m / 2], (len(log), 1)), rtol=1e-6)


def test_each_plan_is_one_strip_at_the_time_it_was_made_equal_to_the_horizons_table(folder, summary, temporal):
    accepted_colours = set()
    for run in summary["scenarios"]:
        horizons = pd.read_parquet(folder / "horizons" / f"{run}.parquet")
        plans = [group.sort_values("k") for _, group in horizons.groupby("plan")]
        table = temporal[f"/runs/{run}/horizon"]
        assert table.num_rows == horizons["plan"].nunique() == len(plans)
        np.testing.assert_allclose(table.column("time").cast("int64").to_numpy() / 1e9, [p["t_s"].iloc[0] for p in plans], atol=1e-9)
        strips = rrd.column(temporal, f"/runs/{run}/horizon", "LineStrips3D:strips")
        colours = rrd.column(temporal, f"/runs/{run}/horizon", "LineStrips3D:colors")
        for plan, (strip,), colour in zip(plans, strips, colours):
            np.testing.assert_array_equal(f32(strip), f32(np.column_stack([plan["x_m"], plan["y_m"], np.zeros(len(plan))])))
            accepted_colours.add((bool(plan["accepted"].iloc[0]), colour[0]))
    assert len({accepted for accepted, _ in accepted_colours}) == len(accepted_colours)  # one colour per verdict


def test_the_scene_is_the_runs_scenario(summary, static):
    for run in summary["scenarios"]:
        scenario = scenario_of(summary, run)
        obstacles = scenario.obstacles
        entity = f"/runs/{run}/scene/obstacles"
        assert rrd.column(static, entity, "Boxes3D:labels")[0] == [o.name for o in obstacles]
        np.testing.assert_array_equal(f32(rrd.column(static, entity, "Boxes3D:centers")[0])[:, :2], f32([(o.x_m, o.y_m) for o in obstacles]))
        np.testing.assert_array_equal(f32(rrd.column(static, entity, "Boxes3D:half_sizes")[0])[:, :2], f32([(o.length_m / 2, o.width_m / 2) for o in obstacles]))
        road = rrd.column(static, f"/runs/{run}/scene/road", "LineStrips3D:strips")[0]
        assert len(road) == 2 + len(scenario.road.lanes) - 1
        np.testing.assert_array_equal(f32(road[0])[:, :2], f32(scenario.road.right_edge_xy_m))
        np.testing.assert_array_equal(f32(road[1])[:, :2], f32(scenario.road.left_edge_xy_m))
        lanes = rrd.column(static, f"/runs/{run}/scene/lanes", "LineStrips3D:strips")[0]
        assert [f32(s)[:, :2].tolist() for s in lanes] == [f32(lane.centre_xy_m).tolist() for lane in scenario.road.lanes]
        assert rrd.column(static, f"/runs/{run}", "ViewCoordinates:xyz")[0] == rr.ViewCoordinates.FLU.as_component_batches()[0].as_arrow_array().to_pylist()  # ISO 8855


def test_the_field_is_the_planners_cost_field_on_a_log_colour_scale_under_the_road(folder, summary, static):
    planner = summary["settings"]["loop"]["planner"]
    settings = fields.FieldSettings(**planner["fields"])
    top = max(entry["weights"]["S"] for entry in summary["scenarios"].values()) / settings.xi
    for run, entity in (("B", "/fields/single_obstacle_30kmh_S50_L10"), ("double_obstacle", "/fields/double_obstacle_30kmh_S20_L10")):
        scenario, log = scenario_of(summary, run), log_of(folder, run)
        x, y, z, pixels = rrd.heat_map(static, entity)
        assert z == np.float32(-0.05)
        right, left = scenario.road.right_edge_xy_m[0][1], scenario.road.left_edge_xy_m[0][1]
        assert y[0] == pytest.approx(right) and y[-1] == pytest.approx(left)
        assert x[0] <= min(o.x_m - o.length_m for o in scenario.obstacles) - 20 and x[-1] >= max(o.x_m + o.length_m for o in scenario.obstacles) + 20  # the manoeuvre and more
        assert x[-1] - x[0] < log["x_m"].max() - log["x_m"].min()  # not the whole road: beyond, the field is the road's alone
        w = scenario.weights
        values = w.S * fields.on_grid(fields.obstacle_field(list(scenario.obstacles), CAR.length_m, CAR.width_m, settings), x, y) + w.L * fields.on_grid(fields.road_field(right, left, CAR.width_m, settings), x, y)
        assert values.max() > 100 * max(values.min(), 1e-9)  # a heat map with something to show
        assert np.array_equal(pixels, field_rgb(values, top).reshape(pixels.shape))


def test_the_same_folder_recorded_twice_gives_the_same_content(folder, recording, tmp_path):
    again = record_evaluation(folder, tmp_path / "again.rrd")
    assert again == tmp_path / "again.rrd"
    assert rrd.content(again) == rrd.content(recording)


def visible_box(view) -> tuple[float, float, float, float]:
    """What a top-down 3D view shows (x0, x1, y0, y1) in a panel PANEL_ASPECT wide for its height."""
    x, y, height = view.properties["EyeControls3D"].position.as_arrow_array().to_pylist()[0]
    half = height * np.tan(VIEW_FOV_Y_RAD / 2)
    return x - half * PANEL_ASPECT, x + half * PANEL_ASPECT, y - half, y + half


def test_the_blueprint_has_a_tab_per_group_of_the_suite_with_scenes_framed_on_the_manoeuvre(folder, summary):
    evaluation = load_evaluation(folder)
    blueprint = evaluation_blueprint(evaluation)
    tabs = blueprint.root_container.contents
    assert [tab.name for tab in tabs] == ["A vs B, single_obstacle_30kmh", "S sweep, horizon 6 s", "speeds 30 km/h", "double obstacle", "report"]
    assert blueprint.time_panel.timeline == "past_obstacle_cm"
    first = list(views_of(tabs[0]))
    scenes = [v for v in first if v.class_identifier == "3D"]
    assert [str(v.name) for v in scenes] == ["A vs B, single_obstacle_30kmh, lateral ×5: A blue, B orange", "A vs B, single_obstacle_30kmh, true scale: A blue, B orange; points by label; field of A"]
    assert list(scenes[0].contents) == ["/lateral_x5/runs/A/**", "/lateral_x5/runs/B/**"] and list(scenes[1].contents) == ["/runs/A/**", "/runs/B/**", "/fields/single_obstacle_30kmh_S50_L10"]
    obstacle = scenario_of(summary, "A").obstacles[0]
    for view, scale in zip(scenes, (LATERAL_SCALE, 1.0)):
        x0, x1, y0, y1 = visible_box(view)
        paths = [log_of(folder, run) for run in ("A", "B")]
        assert x0 <= obstacle.x_m - 20 and x1 >= obstacle.x_m + 20  # the manoeuvre round the obstacle
        assert x0 > min(p["x_m"].min() for p in paths) + 10  # not the whole road: the straight lead-in is left out
        assert y0 <= min(p["y_m"].min() for p in paths) * scale and y1 >= max(p["y_m"].max() for p in paths) * scale
    series = [v for v in first if v.class_identifier == "TimeSeries"]
    assert len(series) == len(SIGNALS) + len(NUPLAN_COMFORT) + 1 and len(first) == len(series) + 3  # and the judges' table
    assert all(v.properties["PlotLegend"].visible.as_arrow_array().to_pylist() == [False] for v in series)
    # the x axis spans all the data (by default the viewer showed a window round the cursor, empty)
    assert all(v.properties["TimeAxis"].view_range.as_arrow_array().to_pylist() == [{"start": None, "end": None}] for v in series)
    markers = [f"/runs/{r}/markers/{p}" for r in ("A", "B") for p in ("psychological", "physical")]
    for view, column in zip(series, SIGNALS):
        assert list(view.contents) == [f"/runs/A/signals/{column}", f"/runs/B/signals/{column}"] + ([f"/runs/A/limits/{column}"] if column in LIMITS else []) + markers
        assert str(view.name).endswith("single_obstacle_30kmh: A blue, B orange")
    for view, check in zip(series[len(SIGNALS) :], NUPLAN_COMFORT):
        assert list(view.contents) == [f"/runs/A/judges/{check.name}", f"/runs/B/judges/{check.name}", f"/comfort_limits/{check.name}"]
    assert [v.origin for v in views_of(tabs[3]) if v.class_identifier == "3D"] == ["/", "/"]
    assert tabs[-1].origin == "/evaluation/info"
    assert len(list(views_of(blueprint.root_container))) == 4 * (3 + len(SIGNALS) + len(NUPLAN_COMFORT) + 1) + 1  # per group: two scenes, the judges' table, the plots


def test_a_folder_without_a_summary_is_refused_by_name_and_leaves_no_file(tmp_path):
    with pytest.raises(ReviewError) as error:
        record_evaluation(tmp_path)
    assert error.value.message == f"{tmp_path / 'summary.json'}: missing (rule: evaluation_folder) — run drivefeel evaluate first"
    assert list(tmp_path.iterdir()) == []


def copy_of(folder, tmp_path):
    """The folder copied without its recording, to change."""
    copy = tmp_path / "paper"
    shutil.copytree(folder, copy, ignore=shutil.ignore_patterns("*.rrd"))
    return copy


def _broken_copy(folder, tmp_path, breakage: str):
    copy = copy_of(folder, tmp_path)
    if breakage == "horizons":
        (copy / "horizons" / "B.parquet").unlink()
    elif breakage == "column":
        pd.read_parquet(copy / "logs" / "A.parquet").drop(columns="psi_rad").to_parquet(copy / "logs" / "A.parquet")
    elif breakage == "label":
        pd.read_parquet(copy / "logs" / "B.parquet").assign(label="awful").to_parquet(copy / "logs" / "B.parquet")
    else:
        summary = json.loads((copy / "summary.json").read_text())
        summary["scenarios"]["double_obstacle"]["scenario"] = "no_such_scenario"
        (copy / "summary.json").write_text(json.dumps(summary))
    return copy


@pytest.mark.parametrize(
    "breakage, where, rule",
    [("horizons", "horizons/B.parquet: missing", "evaluation_folder"), ("column", "logs/A.parquet: columns psi_rad missing", "columns"), ("label", "logs/B.parquet: label: ['awful'] not one of good, normal, poor", "labels"), ("scenario", "summary.json: scenarios.double_obstacle.scenario: no bundled scenario 'no_such_scenario'", "known_scenario")],
)
def test_a_broken_folder_is_refused_naming_the_file_key_and_rule_and_leaves_no_file(folder, tmp_path, breakage, where, rule):
    copy = _broken_copy(folder, tmp_path, breakage)
    with pytest.raises(ReviewError) as error:
        record_evaluation(copy)
    assert f"{copy}/{where}" in error.value.message and f"(rule: {rule})" in error.value.message
    assert not (copy / "recording.rrd").exists() and not [p for p in copy.iterdir() if p.name.startswith(".")]


def test_an_unknown_vehicle_falls_back_to_the_default_and_says_so(folder, tmp_path):
    copy = copy_of(folder, tmp_path)
    summary = json.loads((copy / "summary.json").read_text())
    summary["provenance"]["vehicle"] = "no_such_car"
    (copy / "summary.json").write_text(json.dumps(summary))
    (text,) = rrd.column(rrd.tables(record_evaluation(copy), static=True), "/evaluation/info", "TextDocument:text")[0]
    assert text.startswith("The folder's vehicle 'no_such_car' is not a preset; the scenes use the default, bmw_320i.")


def test_every_label_has_its_colour(folder, tmp_path):
    """Here A's points take every category: the three labels and the two ways out of the domain, five colours."""
    copy = copy_of(folder, tmp_path)
    log = pd.read_parquet(copy / "logs" / "A.parquet")
    log["label"] = np.array(list(LABEL_RGB))[np.arange(len(log)) % len(LABEL_RGB)]
    log.to_parquet(copy / "logs" / "A.parquet")
    colours = rrd.column(rrd.tables(record_evaluation(copy), static=True), "/runs/A/path_points", "Points3D:colors")[0]
    assert colours == rrd.packed([LABEL_RGB[label] for label in log["label"]]) and len(set(colours)) == len(POINT_CATEGORIES) == 5


@pytest.fixture(scope="module")
def curved(tmp_path_factory):
    """``overtaking_curve_50m_53kmh`` (a 50 m curve, an obstacle on it and an oncoming car) run and
    written as ``drivefeel simulate`` does (single-track plant), and recorded."""
    scenario = load_bundled("overtaking_curve_50m_53kmh")
    folder = tmp_path_factory.mktemp("simulations") / scenario.name
    result = run_closed_loop(scenario, CAR, None, fast_loop())
    write_run(result, folder, {"scenario": scenario.name, "plant": "st", "model": None, "vehicle": CAR.name})
    return folder, scenario, result.log, record_evaluation(folder)


def test_a_simulation_of_a_curved_road_is_recorded_with_the_road_as_it_is_and_the_oncoming_car_on_the_time_line(curved):
    folder, scenario, log, recording = curved
    assert recording == folder / "recording.rrd" and rrd.verify(recording).returncode == 0
    static, temporal = rrd.tables(recording, static=True), rrd.tables(recording)
    root = f"/runs/{scenario.name}"
    road = rrd.column(static, f"{root}/scene/road", "LineStrips3D:strips")[0]
    np.testing.assert_array_equal(f32(road[1])[:, :2], f32(scenario.road.left_edge_xy_m))
    assert np.ptp(f32(road[1])[:, 1]) > 90  # round the 180° curve of radius 50 m
    (oncoming,) = scenario.moving
    table = temporal[f"{root}/scene/moving"]
    times = table.column("time").cast("int64").to_numpy() / 1e9
    np.testing.assert_allclose(times, log["t_s"], atol=1e-9)
    present = oncoming.trajectory.present(times)
    centres = rrd.column(temporal, f"{root}/scene/moving", "Boxes3D:centers")
    assert [len(c) for c in centres] == present.astype(int).tolist() and present.sum() > 10
    x, y, _ = oncoming.trajectory.pose_at(times[present])
    np.testing.assert_allclose(f32([c[0] for c, here in zip(centres, present) if here])[:, :2], f32(np.column_stack([x, y])), atol=1e-3)
    assert not any(e.startswith("/lateral_x5/runs") or e.startswith("/fields") for e in rrd.archetypes(recording))  # a curve is not stretched across, nor given the straight road's field
    tabs = evaluation_blueprint(load_evaluation(folder)).root_container.contents
    assert [tab.name for tab in tabs] == [scenario.name, "report"]
    assert [str(v.name) for v in views_of(tabs[0]) if v.class_identifier == "3D"] == [f"{scenario.name}, true scale: {scenario.name} green; points by label"]


@pytest.fixture(scope="module")
def varied_folder(tmp_path_factory, fixture_champion):
    """The tiny suite with one Table 3 variation of each scenario (30 km/h and the double obstacle), written and recorded."""
    from drivefeel.experiments.suite import run_paper_suite
    from tests.support import tiny_suite_settings

    suite = run_paper_suite(CAR, fixture_champion, dataclasses.replace(tiny_suite_settings(), variations=1), fast_loop())
    out = tmp_path_factory.mktemp("varied") / "paper"
    write_suite(suite, out, {"suite": "paper", "vehicle": CAR.name})
    record_evaluation(out)
    return out


def test_table3s_variations_are_one_tab_per_scenario_with_every_loops_path_signals_and_the_paired_judges(varied_folder):
    recording = varied_folder / "recording.rrd"
    found, temporal, static = rrd.archetypes(recording), rrd.tables(recording), rrd.tables(recording, static=True)
    table3 = pd.DataFrame(json.loads((varied_folder / "summary.json").read_text())["tables"]["table3"])
    scenarios = list(dict.fromkeys(table3["scenario"]))
    assert scenarios == ["single_obstacle_30kmh", "double_obstacle_30kmh"]
    for scenario in scenarios:
        root = f"/variations/{scenario}"
        traces = pd.read_parquet(varied_folder / "variations" / f"{scenario}.parquet")
        for scene in ("", "/lateral_x5"):
            assert "LineStrips3D" in found[f"{scene}{root}/scene/road"] and "Boxes3D" in found[f"{scene}{root}/scene/obstacles"]
        moved = load_evaluation(varied_folder).varied[scenario].runs[(0, "A")].scenario.obstacles
        assert rrd.column(static, f"{root}/scene/obstacles", "Boxes3D:centers")[0][0][:2] == pytest.approx([moved[0].x_m, moved[0].y_m])
        assert moved[0].x_m != load_bundled(scenario).obstacles[0].x_m  # the variation's obstacle, not the scenario's
        for planner, rgb in (("A", (31, 119, 180)), ("B", (255, 127, 14))):
            log = traces[(traces["variation"] == 0) & (traces["planner"] == planner)]
            strip = np.asarray(rrd.column(static, f"{root}/scene/paths/{planner}/v0", "LineStrips3D:strips")[0][0])
            assert np.allclose(strip[:, :2], log[["x_m", "y_m"]].to_numpy(float), atol=1e-4)
            assert rrd.column(static, f"{root}/scene/paths/{planner}/v0", "LineStrips3D:colors")[0] == rrd.packed(rgb)
            for column in ("ay_mps2", "lateral_jerk_mps3"):
                t, values = rrd.scalars(temporal, f"{root}/signals/{column}/{planner}/v0")
                assert np.allclose(t, log["t_s"], atol=1e-6) and np.allclose(values, log[column])
                assert "past_obstacle_cm" in temporal[f"{root}/signals/{column}/{planner}/v0"].column_names
        judges = rrd.column(static, f"{root}/judges", "TextDocument:text")[0][0]
        for row in table3[table3["scenario"] == scenario].itertuples():
            assert f"| {row.judge} |" in judges
        assert "## Each loop's judged figures" in judges
    blueprint = evaluation_blueprint(load_evaluation(varied_folder))
    tabs = blueprint.root_container.contents
    assert [tab.name for tab in tabs][-3:] == ["Table 3 variations, single_obstacle_30kmh", "Table 3 variations, double_obstacle_30kmh", "report"]
    views = list(views_of(tabs[-3]))
    assert [list(v.contents) for v in views[:4]] == [["/lateral_x5/variations/single_obstacle_30kmh/scene/**"], ["/variations/single_obstacle_30kmh/scene/**"], ["/variations/single_obstacle_30kmh/signals/ay_mps2/**"], ["/variations/single_obstacle_30kmh/signals/lateral_jerk_mps3/**"]]
    assert len(views) == 5 and views[-1].class_identifier == "TextDocument" and views[-1].origin == "/variations/single_obstacle_30kmh/judges"
    assert all(str(v.name).endswith("1 variations, A blue, B orange") for v in views[:4])
    assert all(v.properties["PlotLegend"].visible.as_arrow_array().to_pylist() == [False] for v in views[2:4])
    traces = pd.read_parquet(varied_folder / "variations" / "single_obstacle_30kmh.parquet")
    obstacle = load_evaluation(varied_folder).varied["single_obstacle_30kmh"].runs[(0, "A")].scenario.obstacles[0]
    for view, scale in zip(views[:2], (LATERAL_SCALE, 1.0)):
        x0, x1, y0, y1 = visible_box(view)
        assert x0 <= obstacle.x_m <= x1 and x0 > traces["x_m"].min() + 10  # the manoeuvre round the moved obstacle, not the lead-in
        assert y0 <= traces["y_m"].min() * scale and y1 >= traces["y_m"].max() * scale
