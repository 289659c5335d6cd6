"""The evaluation recording: a real (tiny) paper suite, recorded and read back with the SDK's reader.

The suite runs A, B and the double obstacle on the single-track plant (about 10 s); every value
read back is compared with the folder's own files, and the heat map with the planner's fields.
"""

from __future__ import annotations

import dataclasses
import json
import shutil

import numpy as np
import pandas as pd
import pytest
import rerun as rr

from drivefeel.experiments.suite import write_suite
from drivefeel.review.evaluation import (
    LIMITS,
    SIGNALS,
    evaluation_blueprint,
    field_rgb,
    record_evaluation,
)
from drivefeel.review.recording import LABEL_RGB, ReviewError
from planner import fields
from planner.scenario import Weights, load_bundled
from schemas.labels import POINT_CATEGORIES
from tests import rrd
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


def test_the_recording_is_written_beside_the_folder_with_the_layouts_entities(folder, summary, recording):
    assert recording == folder / "recording.rrd" and rrd.verify(recording).returncode == 0
    found = rrd.archetypes(recording)
    assert "TextDocument" in found["/evaluation/info"]
    assert list(summary["scenarios"]) == ["A", "B", "double_obstacle"]
    for run in summary["scenarios"]:
        expected = {"": "ViewCoordinates", "/scene/road": "LineStrips3D", "/scene/lanes": "LineStrips3D", "/scene/obstacles": "Boxes3D", "/scene/field": "Mesh3D", "/path": "LineStrips3D", "/path_points": "Points3D", "/car": "Boxes3D", "/horizon": "LineStrips3D"}
        expected |= {f"/signals/{c}": "Scalars" for c in SIGNALS} | {f"/limits/{c}": "Scalars" for c in LIMITS}
        for suffix, archetype in expected.items():
            assert archetype in found[f"/runs/{run}{suffix}"], (run, suffix)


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
    for run in summary["scenarios"]:
        scenario, log = scenario_of(summary, run), log_of(folder, run)
        entity = f"/runs/{run}/scene/field"
        positions = np.array(rrd.column(static, entity, "Mesh3D:vertex_positions")[0])
        x, y = np.unique(positions[:, 0]), np.unique(positions[:, 1])
        assert len(positions) == len(x) * len(y) and np.all(positions[:, 2] == np.float32(-0.05))
        right, left = scenario.road.right_edge_xy_m[0][1], scenario.road.left_edge_xy_m[0][1]
        assert x[0] <= log["x_m"].min() and x[-1] >= log["x_m"].max() and y[0] == pytest.approx(right) and y[-1] == pytest.approx(left)
        w = scenario.weights
        values = w.S * fields.on_grid(fields.obstacle_field(list(scenario.obstacles), CAR.length_m, CAR.width_m, settings), x, y) + w.L * fields.on_grid(fields.road_field(right, left, CAR.width_m, settings), x, y)
        assert values.max() > 100 * max(values.min(), 1e-9)  # a heat map with something to show
        expected = rrd.packed(field_rgb(values, top))
        assert rrd.column(static, entity, "Mesh3D:vertex_colors")[0] == expected


def test_the_same_folder_recorded_twice_gives_the_same_content(folder, recording, tmp_path):
    again = record_evaluation(folder, tmp_path / "again.rrd")
    assert again == tmp_path / "again.rrd"
    assert rrd.content(again) == rrd.content(recording)


def views(container) -> list:
    """Every view under a blueprint container, depth first."""
    found = []
    for part in container.contents:
        found += views(part) if hasattr(part, "contents") and not hasattr(part, "origin") else [part]
    return found


def test_the_blueprint_puts_a_and_b_side_by_side_over_their_signals_with_a_tab_per_other_run():
    eyes = {run: ((0.0, 0.0), 50.0) for run in ("A", "B", "S30", "double_obstacle")}
    tabs = evaluation_blueprint(eyes).root_container.contents
    assert [tab.name for tab in tabs] == ["planner A and planner B", "S30", "double_obstacle", "report"]
    first = views(tabs[0])
    assert [v.origin for v in first if v.class_identifier == "3D"] == ["/runs/A", "/runs/B"]
    series = [v for v in first if v.class_identifier == "TimeSeries"]
    assert len(series) == len(SIGNALS)
    for view, column in zip(series, SIGNALS):
        assert view.contents == [f"/runs/A/signals/{column}", f"/runs/B/signals/{column}"] + ([f"/runs/A/limits/{column}"] if column in LIMITS else [])
    assert [v.origin for v in views(tabs[1]) if v.class_identifier == "3D"] == ["/runs/S30"]
    assert tabs[-1].origin == "/evaluation/info"
    alone = evaluation_blueprint({"A": ((0.0, 0.0), 50.0), "double_obstacle": ((0.0, 0.0), 50.0)}).root_container.contents
    assert alone[0].name == "planner A" and [v.origin for v in views(alone[0]) if v.class_identifier == "3D"] == ["/runs/A"]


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
    """Here A's points take every category: the three labels and out of the domain, four colours."""
    copy = copy_of(folder, tmp_path)
    log = pd.read_parquet(copy / "logs" / "A.parquet")
    log["label"] = np.array(list(LABEL_RGB))[np.arange(len(log)) % len(LABEL_RGB)]
    log.to_parquet(copy / "logs" / "A.parquet")
    colours = rrd.column(rrd.tables(record_evaluation(copy), static=True), "/runs/A/path_points", "Points3D:colors")[0]
    assert colours == rrd.packed([LABEL_RGB[label] for label in log["label"]]) and len(set(colours)) == len(POINT_CATEGORIES) == 4
